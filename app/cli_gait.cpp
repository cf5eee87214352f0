// `pronk gait --preset P | --pattern NAME [--json]`: the APS parameters of a preset or a
// built-in pattern, the gait they describe, its flight fraction and each leg's stance bars.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "gait/classify.h"
#include "gait/diagram.h"
#include "gait/patterns.h"
#include "preset/preset.h"

namespace pronk::app {
namespace {

struct GaitOptions {
  std::string preset;
  std::string pattern;
  bool json = false;
};

void print_json(const gait::ApsParams& a) {
  const auto intervals = gait::stance_intervals(a);
  nlohmann::ordered_json j;
  j["class"] = std::string(gait::class_name(gait::classify(a)));
  j["symmetrical"] = gait::is_symmetrical(a);
  j["flight_fraction"] = gait::gait_figures(a).flight_fraction;
  j["aps"] = {{"cycle_fore_s", a.cycle_fore_s}, {"cycle_hind_s", a.cycle_hind_s}, {"duty_fore", a.duty_fore},
              {"duty_hind", a.duty_hind},       {"lag_fore", a.lag_fore},         {"lag_pair", a.lag_pair},
              {"lag_hind", a.lag_hind}};
  j["legs"] = nlohmann::ordered_json::object();
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    auto bars = nlohmann::ordered_json::array();
    for (const auto& iv : intervals[leg]) bars.push_back({iv.start, iv.end});
    j["legs"][gait::kLegNames[leg]] = {{"stance", bars}};
  }
  std::cout << j.dump(2) << "\n";
}

// One row of the gait diagram: '#' where the leg is in stance at the column's middle.
std::string diagram_row(const std::vector<gait::Interval>& bars, int columns) {
  std::string row(columns, '.');
  for (int c = 0; c < columns; ++c) {
    const double x = (c + 0.5) / columns;
    for (const auto& b : bars)
      if (x >= b.start && x < b.end) row[c] = '#';
  }
  return row;
}

void print_text(const gait::ApsParams& a, const std::string& source) {
  const gait::GaitClass c = gait::classify(a);
  const gait::GaitFigures f = gait::gait_figures(a);
  const auto intervals = gait::stance_intervals(a);
  std::printf("gait       %s, %s\n", std::string(gait::class_label(c)).c_str(),
              gait::is_symmetrical(a) ? "symmetrical" : "asymmetrical");
  std::printf("from       %s\n", source.c_str());
  std::printf("cycle      D_f %.3f s   D_h %.3f s%s\n", a.cycle_fore_s, a.cycle_hind_s,
              a.steady() ? "" : "   (not steady: the hind pair runs on its own clock)");
  std::printf("duty       DF_f %.3f   DF_h %.3f\n", a.duty_fore, a.duty_hind);
  std::printf("lags       FL %.3f   PL %.3f   HL %.3f\n", a.lag_fore, a.lag_pair, a.lag_hind);
  std::printf("flight     %.3f of the time, %g flight phases per cycle%s\n", f.flight_fraction,
              f.flight_phases_per_cycle, a.steady() ? "" : " (mean of 100 fore cycles)");
  std::printf("in stance  %d to %d legs\n", f.min_legs_in_stance, f.max_legs_in_stance);
  std::printf("\nstance bars (fractions of %s)\n", a.steady() ? "the cycle" : "each pair's own cycle");
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    std::string bars;
    for (const auto& iv : intervals[leg]) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%s[%.3f, %.3f)", bars.empty() ? "" : " ", iv.start, iv.end);
      bars += buf;
    }
    std::printf("  %s  %s  %s\n", gait::kLegNames[leg], diagram_row(intervals[leg], 40).c_str(), bars.c_str());
  }
}

int run_gait(const GaitOptions& opt) {
  if (opt.preset.empty() == opt.pattern.empty()) {
    std::fprintf(stderr, "pronk gait: give either --preset FILE or --pattern NAME\n");
    return 2;
  }
  gait::ApsParams aps;
  std::string source;
  if (!opt.preset.empty()) {
    try {
      aps = preset::load(opt.preset).gait;
    } catch (const preset::PresetError& e) {
      for (const auto& f : e.errors()) std::fprintf(stderr, "pronk gait: %s: %s\n", e.source().c_str(), f.message.c_str());
      return 1;
    }
    source = opt.preset;
  } else {
    aps = gait::find_pattern(opt.pattern)->aps;   // IsMember checked the name
    source = "built-in pattern " + opt.pattern;
  }
  if (opt.json)
    print_json(aps);
  else
    print_text(aps, source);
  return 0;
}

}  // namespace

void add_gait_command(CLI::App& app) {
  auto opt = std::make_shared<GaitOptions>();
  auto* cmd = app.add_subcommand("gait", "Show a gait pattern: APS parameters, gait class, flight, stance bars");
  auto* preset_opt = cmd->add_option("--preset", opt->preset, "Preset file (JSON) whose gait section to show");
  std::vector<std::string> names;
  for (const auto& p : gait::builtin_patterns()) names.emplace_back(p.name);
  auto* pattern_opt =
      cmd->add_option("--pattern", opt->pattern, "Built-in pattern to show")->check(CLI::IsMember(names));
  preset_opt->excludes(pattern_opt);
  cmd->add_flag("--json", opt->json, "Machine-readable output (keys in design.md)");
  cmd->callback([opt] { set_exit_status(run_gait(*opt)); });
}

}  // namespace pronk::app
