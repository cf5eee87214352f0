// libFuzzer target: `pronk optimize --resume`'s reader, GaitOptimizer::restore(text), on
// arbitrary text, with the optimizer of a shipped start preset. It either restores a state
// the search can go on from (best parameters valid for the preset, CMA-ES hands out finite
// candidates inside the box) or throws CmaesError with one readable line naming the file.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "model/robot_model.h"
#include "optimize/gait_optimizer.h"
#include "preset/preset.h"

namespace {

using namespace pronk;

struct Fixture {
  model::RobotModel robot = model::RobotModel::load_default();
  preset::Preset start = preset::load(std::string(PRONK_SOURCE_DIR) + "/presets/start/pronk_start.json");
  optimize::GaitOptimizer optimizer{robot, start.setup(), start.optimization, 1};
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void check_restored(const optimize::GaitOptimizer& opt, std::string_view text) {
  const rollout::Setup best = opt.best_setup();
  const auto errors = best.validate();
  fuzz::check(errors.empty(), "restored best parameters are not a valid setup",
              errors.empty() ? std::string() : errors.front().message);
  fuzz::check(std::isfinite(opt.best_cost()), "restored best cost is not finite");
  fuzz::check(opt.stage() >= 0, "negative curriculum stage");
  // The CMA-ES state on its own: the next generation must be finite and inside the box.
  optimize::Cmaes es = optimize::Cmaes::restore(nlohmann::json::parse(text.begin(), text.end()).at("cmaes"));
  fuzz::check(std::isfinite(es.sigma()) && es.sigma() > 0, "restored sigma");
  if (es.stopped()) return;
  const auto& lower = es.problem().lower;
  const auto& upper = es.problem().upper;
  for (const auto& x : es.ask()) {
    fuzz::check(x.allFinite(), "CMA-ES hands out a candidate that is not finite");
    for (Eigen::Index i = 0; i < x.size() && lower.size() == x.size(); ++i)
      fuzz::check(!std::isfinite(lower[i]) || (x[i] >= lower[i] && x[i] <= upper[i]), "a candidate outside the box");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.checkpoint.json";
  optimize::GaitOptimizer& opt = fixture().optimizer;
  try {
    opt.restore(text, source);
  } catch (const optimize::CmaesError& e) {
    fuzz::check_message(e.what(), source);
    return 0;
  }
  check_restored(opt, text);
  return 0;
}
