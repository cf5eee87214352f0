// A build without MuJoCo (PRONK_WITH_MUJOCO off): asking for it is one clear error.
#include <stdexcept>

#include "sim/engine.h"

namespace pronk::sim {

bool mujoco_available() { return false; }

std::string mujoco_model_xml(const model::RobotModel&, const WorldSettings&) { return {}; }

std::unique_ptr<Engine> make_mujoco_engine(const model::RobotModel&, const WorldSettings&) {
  throw std::runtime_error("engine mujoco is not built in (install libmujoco-dev and rebuild); the engines are: bullet");
}

}  // namespace pronk::sim
