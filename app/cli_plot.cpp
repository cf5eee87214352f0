// `pronk plot --history H.csv --out F.png [--size WxH] [--title T]`: the cost of every
// roll-out of a `pronk optimize` run against its number, with the best-so-far line, above
// a zoomed view of the same (the paper's Fig. 4). Drawn with Dear ImGui into an OSMesa
// buffer, so it needs no display.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "gui/plot_widget.h"
#include "imgui_png.h"
#include "io/atomic_file.h"
#include "optimize/history_csv.h"
#include "render/image.h"

namespace pronk::app {
namespace {

struct PlotOptions {
  std::string history;
  std::string out;
  std::string size = "1200x800";
  std::string title;
};

int run_plot(const PlotOptions& opt) {
  int w = 0, h = 0;
  if (std::sscanf(opt.size.c_str(), "%dx%d", &w, &h) != 2 || w < 320 || h < 240 || w > 4096 || h > 4096) {
    std::fprintf(stderr, "pronk plot: --size %s: expected WIDTHxHEIGHT between 320x240 and 4096x4096\n", opt.size.c_str());
    return 1;
  }
  optimize::CostHistory hist;
  try {
    hist = optimize::read_history(opt.history);
  } catch (const optimize::HistoryError& e) {
    std::fprintf(stderr, "pronk plot: %s\n", e.what());
    return 1;
  }
  try {
    io::check_writable(opt.out);
  } catch (const io::IoError& e) {
    std::fprintf(stderr, "pronk plot: %s\n", e.what());
    return 1;
  }

  const render::Image image = draw_imgui_image(w, h, [&] {
    const float x_max = hist.evaluation.back();
    const std::string title = opt.title.empty() ? opt.history : opt.title;
    ImGui::Text("%s", title.c_str());
    ImGui::TextDisabled("%zu roll-outs (%d fell), best cost %.4g at roll-out %.0f; cost per roll-out (blue), best so far (red)",
                        hist.cost.size(), hist.falls, hist.best.back(),
                        hist.evaluation[std::min_element(hist.cost.begin(), hist.cost.end()) - hist.cost.begin()]);
    const float plot_h = (ImGui::GetContentRegionAvail().y - ImGui::GetFrameHeightWithSpacing()) / 2;
    const gui::PlotSeries all[] = {{hist.evaluation, hist.cost, IM_COL32(80, 150, 255, 255), "cost", false, 1.0f},
                                   {hist.evaluation, hist.best, IM_COL32(240, 80, 60, 255), "best so far", false, 2.0f}};
    gui::PlotOptions full;
    full.x_min = 1;
    full.x_max = std::max(2.0f, x_max);
    gui::line_plot("all roll-outs", ImVec2(0, plot_h), all, {}, full);
    // The zoom: from the best cost to the median of the costs, where the search happens.
    std::vector<float> sorted = hist.cost;
    std::sort(sorted.begin(), sorted.end());
    gui::PlotOptions zoom = full;
    zoom.auto_y = false;
    const float lo = sorted.front(), hi = std::max(sorted[sorted.size() / 2], lo + 1e-3f);
    zoom.y_min = lo - 0.05f * (hi - lo);
    zoom.y_max = hi;
    gui::line_plot("zoomed: the best-so-far line", ImVec2(0, plot_h), all, {}, zoom);
    ImGui::TextDisabled("x: roll-out 1 .. %.0f", x_max);
  });
  try {
    render::write_png(image, opt.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pronk plot: %s\n", e.what());
    return 1;
  }
  std::printf("wrote %s: %zu roll-outs, best cost %.5g\n", opt.out.c_str(), hist.cost.size(), hist.best.back());
  return 0;
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto opt = std::make_shared<PlotOptions>();
  auto* cmd = app.add_subcommand("plot", "Plot a pronk optimize history (cost per roll-out and best so far, Fig. 4) to PNG");
  cmd->add_option("--history", opt->history, "History CSV written by pronk optimize --history")->required();
  cmd->add_option("--out", opt->out, "PNG to write")->required();
  cmd->add_option("--size", opt->size, "Image size WIDTHxHEIGHT (default 1200x800)");
  cmd->add_option("--title", opt->title, "Title line (default: the history's path)");
  cmd->callback([opt] { set_exit_status(run_plot(*opt)); });
}

}  // namespace pronk::app
