#pragma once
// Which physics engine a World runs (sim/world.h): the name presets and --engine use.
#include <optional>
#include <string_view>

namespace pronk::sim {

enum class EngineKind { Bullet, MuJoCo };

// "bullet", "mujoco"; and back (nullopt for another name).
const char* engine_name(EngineKind e);
std::optional<EngineKind> parse_engine(std::string_view name);
// Whether this build has MuJoCo (PRONK_WITH_MUJOCO).
bool mujoco_available();
// "bullet, mujoco" or "bullet": for messages.
const char* available_engines();

}  // namespace pronk::sim
