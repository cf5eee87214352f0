// The right column's tabs: the optimizer (free parameters, bounds, weights, budget,
// threads; Start/Pause/Stop; progress; every roll-out's cost with the best so far, as the
// paper's Fig. 4; preview and apply the best), the plots (panel_plots.cpp) and the
// stress suite (panel_stress.cpp).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "gui/gui_app.h"
#include "gui/plot_widget.h"
#include "gui/window_frame.h"

namespace pronk::gui {

namespace {

bool matches(const std::string& name, const char* filter) {
  if (!*filter) return true;
  std::string a = name, b = filter;
  std::transform(a.begin(), a.end(), a.begin(), ::tolower);
  std::transform(b.begin(), b.end(), b.begin(), ::tolower);
  return a.find(b) != std::string::npos;
}

}  // namespace

void GuiApp::draw_tabs_window() {
  if (begin_fixed_window("Analysis", layout_.tabs, ImGuiWindowFlags_NoTitleBar)) {
    if (ImGui::BeginTabBar("##right_tabs")) {
      const bool plots = ImGui::BeginTabItem("Plots");
      note("tab.plots");
      if (plots) {
        draw_plots_panel();
        ImGui::EndTabItem();
      }
      const bool optimizer =
          ImGui::BeginTabItem("Optimizer", nullptr, show_optimizer_tab_ ? ImGuiTabItemFlags_SetSelected : 0);
      show_optimizer_tab_ = false;
      note("tab.optimizer");
      if (optimizer) {
        draw_optimizer_panel();
        ImGui::EndTabItem();
      }
      const bool stress = ImGui::BeginTabItem("Stress");
      note("tab.stress");
      if (stress) {
        draw_stress_panel();
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
    }
  }
  ImGui::End();
}

void GuiApp::draw_optimizer_panel() {
  const float fs = ImGui::GetFontSize();
  const OptimizerSnapshot& s = opt_snapshot_;
  const bool active = s.state == RunState::Running || s.state == RunState::Paused;

  // Controls first: they are what one reaches for while a run goes on.
  ImGui::BeginDisabled(active);
  if (ImGui::Button("Start")) start_optimizer();
  note("optimizer.start");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!active);
  if (s.state == RunState::Paused) {
    if (ImGui::Button("Resume")) runner_->resume();
  } else if (ImGui::Button("Pause")) {
    runner_->pause();
  }
  note("optimizer.pause");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("between generations");
  ImGui::SameLine();
  if (ImGui::Button("Stop")) runner_->stop();
  note("optimizer.stop");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("after the current generation");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.best);
  bool preview = previewing_;
  if (ImGui::Checkbox("Preview best", &preview)) preview_best(preview);
  note("optimizer.preview");
  ImGui::SameLine();
  if (ImGui::Button("Apply")) apply_best();
  note("optimizer.apply");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("make the best candidate the current parameters (Ctrl+Z undoes it)");
  ImGui::EndDisabled();
  if (!opt_error_.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", opt_error_.c_str());
  if (s.state == RunState::Failed) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "failed: %s", s.error.c_str());

  // Progress.
  const auto& r = s.report;
  const int budget = std::max(r.budget, 1);
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "%s%s: %d / %d roll-outs", run_state_name(s.state),
                s.state == RunState::Paused && s.working ? " after this generation" : "", r.evaluations, r.budget);
  ImGui::ProgressBar(float(std::min(1.0, double(r.evaluations) / budget)), ImVec2(-FLT_MIN, 0), overlay);
  if (s.generations > 0)
    ImGui::Text("gen %d  best %.4g  sigma %.3g  %.1f eval/s  stage %d", r.generation, s.best_cost, r.sigma,
                r.evaluations_per_s, r.stage);
  else
    ImGui::TextDisabled("no generation yet");

  // Fig. 4: every roll-out's cost and the best so far.
  std::vector<float> x(s.costs.size()), y(s.costs.size()), best(s.best_so_far.size()), xf, yf;
  for (std::size_t i = 0; i < s.costs.size(); ++i) {
    x[i] = float(i + 1);
    y[i] = float(s.costs[i]);
    best[i] = float(s.best_so_far[i]);
    if (s.fell[i]) {
      xf.push_back(x[i]);
      yf.push_back(y[i]);
    }
  }
  PlotSeries series[] = {{x, y, IM_COL32(150, 190, 255, 255), "roll-out", true},
                         {xf, yf, IM_COL32(255, 110, 90, 255), "fell", true},
                         {x, best, IM_COL32(255, 215, 90, 255), "best so far", false, 2.0f}};
  PlotOptions po;
  po.x_min = 0.5f;
  po.x_max = float(std::max<std::size_t>(s.costs.size(), 8)) + 0.5f;
  po.symlog_y = true;  // falls cost 1000s, rewards can make a cost negative
  line_plot("cost per roll-out", ImVec2(0, 9.5f * fs), series, {}, po);

  // Settings (apply to the next Start).
  ImGui::BeginDisabled(active);
  ImGui::PushItemWidth(7.0f * fs);
  ImGui::InputInt("budget (roll-outs)", &opt_settings_.evaluations, 8, 64);
  opt_settings_.evaluations = std::max(opt_settings_.evaluations, 1);
  const double sec_lo = 0.2, sec_hi = 60.0;
  ImGui::DragScalar("roll-out s", ImGuiDataType_Double, &opt_settings_.rollout_seconds, 0.05f, &sec_lo, &sec_hi, "%.1f",
                    ImGuiSliderFlags_AlwaysClamp);
  ImGui::InputInt("population (0: auto)", &opt_settings_.population);
  opt_settings_.population = std::max(opt_settings_.population, 0);
  const int max_threads = int(std::max(1u, std::thread::hardware_concurrency()));
  ImGui::SliderInt("threads", &opt_threads_, 1, max_threads);
  ImGui::PopItemWidth();

  const auto& free = opt_settings_.free;
  char header[64];
  std::snprintf(header, sizeof header, "Free parameters (%zu ticked)###free", free.size());
  if (ImGui::CollapsingHeader(header, ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SetNextItemWidth(-FLT_MIN);
    ImGui::InputTextWithHint("##free_filter", "filter", free_filter_, sizeof free_filter_);
    ImGui::BeginChild("##free_list", ImVec2(0, 9.0f * fs), true);
    if (ImGui::BeginTable("##free", 3, ImGuiTableFlags_SizingStretchProp)) {
      ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthStretch, 2.0f);
      ImGui::TableSetupColumn("lower", ImGuiTableColumnFlags_WidthStretch, 1.0f);
      ImGui::TableSetupColumn("upper", ImGuiTableColumnFlags_WidthStretch, 1.0f);
      // The ticked parameters first, then the others that pass the filter.
      for (int pass = 0; pass < 2; ++pass) {
        setup_.visit([&](std::string_view sv, const double&, const param::Range& range) {
          const std::string name(sv);
          auto it = std::find_if(opt_settings_.free.begin(), opt_settings_.free.end(),
                                 [&](const optimize::FreeParam& f) { return f.name == name; });
          const bool ticked = it != opt_settings_.free.end();
          if ((pass == 0) != ticked || (!ticked && !matches(name, free_filter_))) return;
          ImGui::PushID(name.c_str());
          ImGui::TableNextRow();
          ImGui::TableSetColumnIndex(0);
          bool on = ticked;
          const bool toggled = ImGui::Checkbox(name.c_str(), &on);
          if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\nvalid: %s", name.c_str(), range.to_string().c_str());
          if (toggled) {
            if (on) {
              optimize::FreeParam f{name, range.typical_lower, range.typical_upper};
              if (!range.contains(f.lower)) f.lower = std::nextafter(range.lower, range.upper);
              if (!range.contains(f.upper)) f.upper = std::nextafter(range.upper, range.lower);
              opt_settings_.free.push_back(f);
            } else {
              opt_settings_.free.erase(it);
            }
          } else if (ticked) {
            ImGui::TableSetColumnIndex(1);
            ImGui::SetNextItemWidth(-FLT_MIN);
            double lo = it->lower, hi = it->upper;
            if (ImGui::DragScalar("##lo", ImGuiDataType_Double, &lo, float(0.005 * (hi - lo) + 1e-9), nullptr, nullptr, "%.4g") &&
                range.contains(lo) && lo < hi)
              it->lower = lo;
            ImGui::TableSetColumnIndex(2);
            ImGui::SetNextItemWidth(-FLT_MIN);
            if (ImGui::DragScalar("##hi", ImGuiDataType_Double, &hi, float(0.005 * (hi - lo) + 1e-9), nullptr, nullptr, "%.4g") &&
                range.contains(hi) && hi > it->lower)
              it->upper = hi;
          }
          ImGui::PopID();
        });
      }
      ImGui::EndTable();
    }
    ImGui::EndChild();
  }
  if (ImGui::CollapsingHeader("Cost weights (eq. 3)")) {
    if (ImGui::BeginTable("##weights", 2, ImGuiTableFlags_SizingStretchProp)) {
      opt_settings_.weights.visit([&](std::string_view name, double& w, const param::Range& range) {
        ImGui::PushID(std::string(name).c_str());
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::AlignTextToFramePadding();
        ImGui::TextUnformatted(std::string(name).c_str());
        ImGui::TableSetColumnIndex(1);
        ImGui::SetNextItemWidth(-FLT_MIN);
        double v = w;
        if (ImGui::InputDouble("##w", &v, 0, 0, "%.4g") && range.contains(v)) w = v;
        ImGui::PopID();
      });
      ImGui::EndTable();
    }
  }
  ImGui::EndDisabled();
}

}  // namespace pronk::gui
