#include "command/engine.h"

#include "command/error.h"
#include "io/one_line.h"

namespace pronk::command {

void apply_engine(const std::string& option, preset::Preset& p) {
  if (!option.empty()) {
    const auto kind = sim::parse_engine(option);
    if (!kind)
      throw CommandError(io::one_line("--engine " + option + ": expected bullet or mujoco (this build has: " +
                                      sim::available_engines() + ")"));
    p.simulation.engine = *kind;
  }
  if (p.simulation.engine == sim::EngineKind::MuJoCo && !sim::mujoco_available())
    throw CommandError(std::string(option.empty() ? "simulation.engine" : "--engine") +
                       " mujoco: this build has no MuJoCo (install libmujoco-dev and rebuild); it has: " +
                       sim::available_engines());
}

}  // namespace pronk::command
