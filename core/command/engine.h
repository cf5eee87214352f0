#pragma once
// Which physics engine a command runs: `--engine` (bullet, mujoco), else the preset's
// simulation.engine, else Bullet. One rule for the CLI and the Python module.
#include <string>

#include "preset/preset.h"

namespace pronk::command {

// Sets p.simulation.engine from `option` (empty: keep the preset's) and checks this build
// has it. Throws CommandError naming --engine (or the preset's field) and the engines built in.
void apply_engine(const std::string& option, preset::Preset& p);

}  // namespace pronk::command
