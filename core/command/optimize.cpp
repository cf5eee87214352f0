#include "command/optimize.h"

#include <cstdlib>
#include <ctime>

namespace pronk::command {
namespace {

// "NAME" or "NAME=LO,HI", checked against the space.
optimize::FreeParam parse_free(const std::string& arg, const optimize::ParamSpace& space) {
  const auto eq = arg.find('=');
  optimize::FreeParam out;
  out.name = arg.substr(0, eq);
  if (!space.contains(out.name))
    throw CommandError("--free " + out.name +
                       " is not a parameter of the preset (names look like gait.duty_fore; see pronk optimize --list)");
  const auto& e = space.entry(out.name);
  out.lower = e.lower;
  out.upper = e.upper;
  if (eq == std::string::npos) return out;
  const std::string bounds = arg.substr(eq + 1);
  char* end = nullptr;
  out.lower = std::strtod(bounds.c_str(), &end);
  if (*end != ',') throw CommandError("--free " + arg + ": expected NAME=LOWER,UPPER");
  const char* rest = end + 1;
  out.upper = std::strtod(rest, &end);
  if (end == rest || *end != '\0') throw CommandError("--free " + arg + ": expected NAME=LOWER,UPPER");
  return out;
}

}  // namespace

optimize::OptimizationSettings optimize_settings(const preset::Preset& start, const std::string& preset_name,
                                                 const OptimizeRequest& request) {
  if (!start.family.empty())
    throw CommandError(preset_name + " is an automatic gait (a family of presets): optimize its members, one gait each");
  optimize::OptimizationSettings settings = start.optimization;
  if (!request.free.empty()) {
    const optimize::ParamSpace space(start.setup());
    settings.free.clear();
    for (const auto& arg : request.free) settings.free.push_back(parse_free(arg, space));
  }
  if (settings.free.empty())
    throw CommandError(preset_name + " has no free parameters: give --free NAME or an optimization.free section");
  if (request.evals != 0) settings.evaluations = request.evals;
  if (request.seed >= 0) settings.seed = static_cast<double>(request.seed);
  if (request.seconds != 0) settings.rollout_seconds = request.seconds;
  if (auto errors = settings.validate(); !errors.empty()) throw CommandError(param::join_messages(errors));
  return settings;
}

preset::Preset best_preset(const preset::Preset& start, const std::string& preset_name,
                           const optimize::OptimizationSettings& settings, const optimize::GaitOptimizer& optimizer,
                           double start_cost, const std::string& pronk_version) {
  preset::Preset best = start;
  best.set_setup(optimizer.best_setup());
  best.optimization = settings;
  best.description = "Optimized by pronk optimize from " + preset_name +
                     (start.description.empty() ? "" : ": " + start.description);
  best.provenance = optimize::Provenance{preset_name,  optimizer.last_report().evaluations, optimizer.best_cost(),
                                         start_cost, iso_date_utc(), pronk_version};
  return best;
}

std::string iso_date_utc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace pronk::command
