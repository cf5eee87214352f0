// `pronk atlas --out DIR [--gaits G,..] [--speeds FROM:TO:STEP] [--evals N] [--threads K]
// [--no-stress] [--json] [--figure F.png] [--quiet]`: the gait atlas (command/atlas.h).
// One cell per gait class and speed, each an optimization with its best preset; every
// finished cell is a file under DIR/cells, so a stopped atlas resumes by running the same
// command again. Prints a table (or the --json document) and draws cost of transport
// against speed, one curve per gait, the cheapest gait at each speed marked.
#include <imgui.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "command/atlas.h"
#include "commands.h"
#include "gui/plot_widget.h"
#include "imgui_png.h"
#include "io/atomic_file.h"
#include "io/read_file.h"

namespace pronk::app {
namespace {

namespace fs = std::filesystem;

struct AtlasOptions {
  std::string out = "atlas";
  std::string gaits;
  std::string speeds = "0.1:2.0:0.1";
  std::string presets = std::string(PRONK_SOURCE_DIR) + "/presets";
  int evals = 120;
  int threads = 0;
  double work_weight = 0.01;
  bool no_stress = false;
  bool json = false;
  bool quiet = false;
  std::string figure;
  std::string family;
  double family_stress = 0.9;
};

std::string duration_text(double s) {
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", int(s / 3600), int(std::fmod(s, 3600) / 60));
  else std::snprintf(buf, sizeof buf, "%dm%02ds", int(s / 60), int(std::fmod(s, 60)));
  return buf;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < s.size()) {
    const auto comma = s.find(',', start);
    out.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// Cost of transport against speed (log scale: the flight gaits' slow cells cost ten times
// the trot's): a curve per gait through its feasible cells, its cells that run off their
// speed as faint points, and the cheapest feasible gait at each speed marked white.
void draw_figure(const nlohmann::ordered_json& doc, const std::vector<std::string>& gaits, const std::string& out) {
  static const ImU32 colors[] = {IM_COL32(90, 160, 255, 255), IM_COL32(240, 90, 70, 255), IM_COL32(80, 200, 120, 255),
                                 IM_COL32(230, 190, 60, 255), IM_COL32(190, 110, 230, 255), IM_COL32(60, 200, 210, 255),
                                 IM_COL32(240, 140, 200, 255)};
  struct Points {
    std::vector<float> x, y;
  };
  std::map<std::string, Points> feasible, off_speed;
  Points cheapest;
  float x_max = 0.1f;
  for (const auto& c : doc["cells"]) {
    const float v = c["speed_mps"].get<float>();
    x_max = std::max(x_max, v);
    if (!c["runs"].get<bool>()) continue;
    Points& p = (c["feasible"].get<bool>() ? feasible : off_speed)[c["gait"].get<std::string>()];
    p.x.push_back(v);
    p.y.push_back(c["cost_of_transport"].get<float>());
    if (c["cheapest"].get<bool>()) cheapest.x.push_back(v), cheapest.y.push_back(c["cost_of_transport"].get<float>());
  }
  const render::Image image = draw_imgui_image(1200, 800, [&] {
    ImGui::Text("pronk atlas: cost of transport against speed");
    ImGui::TextDisabled("%zu cells; lines: the cells that run and track their speed within 10 %%; faint points: cells "
                        "that run off their speed; white: the cheapest gait at each speed", doc["cells"].size());
    std::vector<gui::PlotSeries> series;
    for (std::size_t i = 0; i < gaits.size(); ++i) {
      const ImU32 color = colors[i % (sizeof colors / sizeof *colors)];
      const ImU32 faint = (color & 0x00FFFFFFu) | (IM_COL32_A_MASK & IM_COL32(0, 0, 0, 150));
      const auto f = feasible.find(gaits[i]);
      const auto o = off_speed.find(gaits[i]);
      if (f == feasible.end() && o == off_speed.end()) continue;
      if (f != feasible.end()) {
        series.push_back({f->second.x, f->second.y, color, gaits[i].c_str(), false, 2.0f});
        series.push_back({f->second.x, f->second.y, color, "", true, 1.5f});
      }
      if (o != off_speed.end())
        series.push_back({o->second.x, o->second.y, faint, f == feasible.end() ? gaits[i].c_str() : "", true, 1.3f});
    }
    series.push_back({cheapest.x, cheapest.y, IM_COL32(255, 255, 255, 255), "cheapest", true, 3.0f});
    gui::PlotOptions o;
    o.x_min = 0.0f;
    o.x_max = x_max * 1.05f;
    o.log_y = true;
    o.x_ticks = true;
    gui::line_plot("cost of transport (positive work / m g d)",
                   ImVec2(0, ImGui::GetContentRegionAvail().y - ImGui::GetFrameHeightWithSpacing()), series, {}, o);
    ImGui::TextDisabled("x: commanded speed [m/s]");
  });
  render::write_png(image, out);
}

int run_atlas(const AtlasOptions& opt) {
  command::AtlasRequest request;
  try {
    request.gaits = opt.gaits.empty() ? std::vector<std::string>{} : split(opt.gaits);
    if (request.gaits.empty())
      for (const auto& g : command::atlas_gaits()) request.gaits.push_back(g.name);
    request.speeds = command::parse_speeds(opt.speeds);
    request.evals = opt.evals;
    request.threads = opt.threads;
    request.work_weight = opt.work_weight;
    request.stress = !opt.no_stress;
    request.pronk_version = PRONK_VERSION;
    command::check_atlas_request(request);
    fs::create_directories(fs::path(opt.out) / "cells");
    fs::create_directories(fs::path(opt.out) / "presets");
    if (!opt.figure.empty()) io::check_writable(opt.figure);
    if (!opt.family.empty()) io::check_writable(opt.family);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pronk atlas: %s\n", e.what());
    return 1;
  }
  const model::RobotModel robot = model::RobotModel::load_default();
  const std::size_t total = request.gaits.size() * request.speeds.size();
  std::vector<command::AtlasCell> cells;
  std::size_t done = 0, ran = 0;
  double ran_s = 0.0;
  const auto start = std::chrono::steady_clock::now();
  try {
    for (const auto& gait : request.gaits) {
      const command::AtlasGait* base = nullptr;
      for (const auto& g : command::atlas_gaits())
        if (g.name == gait) base = &g;
      fs::path warm;   // the best of the fastest slower cell that runs
      std::vector<command::AtlasCell> gait_cells;
      for (double speed : request.speeds) {
        ++done;
        const std::string stem = command::cell_stem(gait, speed);
        const fs::path cell_file = fs::path(opt.out) / "cells" / (stem + ".json");
        const fs::path preset_file = fs::path(opt.out) / "presets" / (stem + ".json");
        command::AtlasCell cell;
        const bool resumed = fs::exists(cell_file);
        if (resumed) {   // done in an earlier run
          cell = command::cell_from_json(
              nlohmann::json::parse(io::read_file(cell_file, std::size_t{1} << 20, "atlas cell")), cell_file.string());
        } else if (command::atlas_sweep_ended(gait_cells)) {
          cell = command::skipped_cell(gait, speed);
        } else {
          const preset::Preset from = warm.empty() ? command::atlas_start(*base, opt.presets) : preset::load(warm);
          const auto cell_start = std::chrono::steady_clock::now();
          auto last = cell_start;
          cell = command::run_atlas_cell(robot, from, gait, speed, request, preset_file, [&](int evals, int budget) {
            const auto now = std::chrono::steady_clock::now();
            if (opt.quiet || std::chrono::duration<double>(now - last).count() < 10.0) return;
            last = now;
            std::fprintf(stderr, "pronk atlas: [%zu/%zu] %s %.2f m/s: %d/%d roll-outs\n", done, total, gait.c_str(), speed,
                         evals, budget);
          });
          cell.preset = "presets/" + stem + ".json";
          io::write_file_atomically(cell_file, command::cell_json(cell).dump(2) + "\n");
          ++ran;
          ran_s += cell.wall_s;
        }
        cells.push_back(cell);
        gait_cells.push_back(cell);
        if (cell.runs) warm = preset_file;
        if (!opt.quiet) {
          const double eta = ran > 0 ? ran_s / double(ran) * double(total - done) : 0.0;
          char stress[32] = "-";
          if (cell.stress_score) std::snprintf(stress, sizeof stress, "%.2f", *cell.stress_score);
          std::fprintf(stderr, "pronk atlas: [%zu/%zu] %s %.2f m/s: %s, %.3f m/s, CoT %.3f, peak %.0f W, stress %s%s; ETA %s\n",
                       done, total, gait.c_str(), speed,
                       cell.skipped    ? "not searched, the two slower cells fell"
                       : cell.feasible ? (cell.within_limits ? "feasible" : "feasible beyond the limits")
                                       : (cell.runs ? "runs, off its speed" : "falls"),
                       cell.steady_speed_mps, cell.cost_of_transport, cell.peak_power_w, stress,
                       resumed ? " (from an earlier run)" : "",
                       ran > 0 ? duration_text(eta).c_str() : "-");
        }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pronk atlas: %s; %zu of %zu cells are done, run the same command to go on\n", e.what(),
                 cells.size(), total);
    return 1;
  }
  const auto doc = command::atlas_json(cells);
  io::write_file_atomically(fs::path(opt.out) / "atlas.json", doc.dump(2) + "\n");
  if (!opt.family.empty()) {
    try {
      const auto family = command::atlas_family(cells, opt.family_stress, opt.out, opt.family);
      io::write_file_atomically(opt.family, family.dump(2) + "\n");
      if (!opt.quiet) {
        std::string members;
        for (const auto& m : family["family"]["members"])
          members += (members.empty() ? "" : ", ") + fs::path(m["preset"].get<std::string>()).stem().string();
        std::fprintf(stderr, "pronk atlas: wrote %s, %zu members (%s)\n", opt.family.c_str(),
                     family["family"]["members"].size(), members.c_str());
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "pronk atlas: %s\n", e.what());
      return 1;
    }
  }
  if (!opt.figure.empty()) {
    try {
      draw_figure(doc, request.gaits, opt.figure);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "pronk atlas: %s\n", e.what());
      return 1;
    }
  }
  if (opt.json) {
    std::printf("%s\n", doc.dump(2).c_str());
  } else {
    std::printf("%-12s %6s  %-10s %8s %8s %8s %7s\n", "gait", "speed", "result", "steady", "CoT", "peak W", "stress");
    for (const auto& c : doc["cells"]) {
      const std::string result = c["skipped"].get<bool>()   ? "skipped"
                                 : c["feasible"].get<bool>() ? (c["cheapest"].get<bool>() ? "cheapest" : "feasible")
                                                             : (c["runs"].get<bool>() ? "off speed" : "falls");
      char stress[16] = "-";
      if (!c["stress_score"].is_null()) std::snprintf(stress, sizeof stress, "%.2f", c["stress_score"].get<double>());
      std::printf("%-12s %6.2f  %-10s %8.3f %8.3f %8.0f %7s\n", c["gait"].get<std::string>().c_str(),
                  c["speed_mps"].get<double>(), result.c_str(), c["steady_speed_mps"].get<double>(),
                  c["cost_of_transport"].get<double>(), c["peak_power_w"].get<double>(), stress);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%zu cells (%zu run now in %s); %s/atlas.json%s%s\n", cells.size(), ran, duration_text(wall).c_str(),
                opt.out.c_str(), opt.figure.empty() ? "" : ", ", opt.figure.c_str());
  }
  return 0;
}

}  // namespace

void add_atlas_command(CLI::App& app) {
  auto opt = std::make_shared<AtlasOptions>();
  auto* cmd = app.add_subcommand("atlas", "The gait atlas: each gait class optimized at each speed, its cost of transport, "
                                          "peak power and robustness (resumable)");
  cmd->add_option("--out", opt->out, "Folder for the cells, their presets and atlas.json (default atlas/)");
  cmd->add_option("--gaits", opt->gaits, "Gait classes, comma-separated (default: static_walk,trot,flying_trot,pace,bound,pronk,gallop)");
  cmd->add_option("--speeds", opt->speeds, "Speeds FROM:TO:STEP or A,B,C in m/s (default 0.1:2.0:0.1)");
  cmd->add_option("--presets", opt->presets, "Folder of the start presets (default: the source tree's presets/)");
  cmd->add_option("--evals", opt->evals, "Roll-outs per cell (default 120)");
  cmd->add_option("--threads", opt->threads, "Parallel roll-outs (default: all cores)");
  cmd->add_option("--work-weight", opt->work_weight, "Weight of the positive work per J and second (default 0.01)");
  cmd->add_flag("--no-stress", opt->no_stress, "Do not run pronk stress on each cell's best");
  cmd->add_flag("--json", opt->json, "Print {\"cells\": [...]} (keys in design.md)");
  cmd->add_option("--figure", opt->figure, "PNG of cost of transport against speed, one curve per gait");
  cmd->add_option("--family", opt->family, "Write the automatic gait the atlas found: a family preset of the cheapest "
                                           "feasible cell within the limits and robust at each speed (presets/auto.json's format)");
  cmd->add_option("--family-stress", opt->family_stress, "Least stress score of a family member (default 0.9)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--quiet", opt->quiet, "No progress lines");
  cmd->callback([opt] { set_exit_status(run_atlas(*opt)); });
}

}  // namespace pronk::app
