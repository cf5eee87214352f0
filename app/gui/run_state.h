#pragma once
// The state of a background run (the optimizer, the stress suite), as the panels show it.

namespace pronk::gui {

enum class RunState { Idle, Running, Paused, Finished, Stopped, Failed };

inline const char* run_state_name(RunState s) {
  switch (s) {
    case RunState::Idle: return "idle";
    case RunState::Running: return "running";
    case RunState::Paused: return "paused";
    case RunState::Finished: return "finished";
    case RunState::Stopped: return "stopped";
    case RunState::Failed: return "failed";
  }
  return "?";
}

}  // namespace pronk::gui
