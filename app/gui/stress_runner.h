#pragma once
// StressRunner: the robustness suite (rollout::run_stress) on a copy of the current
// parameters in one background thread, so frames and the live simulation go on while the
// roll-outs run. The worker replaces a snapshot under a mutex as each roll-out finishes
// and once at the end; the GUI polls it once a frame (design.md, Threads). No ImGui here.
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>

#include "gui/run_state.h"
#include "model/robot_model.h"
#include "rollout/setup.h"
#include "rollout/stress.h"

namespace pronk::gui {

struct StressSnapshot {
  RunState state = RunState::Idle;  // Running, then Finished, Stopped (cancelled) or Failed
  std::uint64_t version = 0;        // grows with every update
  std::size_t done = 0, total = 0;  // roll-outs
  bool cancelling = false;          // asked to stop, roll-outs under way still finishing
  rollout::Setup setup;             // what the run is of
  rollout::StressOptions options;
  std::optional<rollout::StressReport> report;  // once Finished
  std::string error;                            // why it failed (state Failed)
};

class StressRunner {
 public:
  // The model is copied so that the worker uses only what the runner owns: the
  // destructor joins the worker before that copy goes, whoever owned the original.
  explicit StressRunner(const model::RobotModel& model) : model_(model) {}
  ~StressRunner() { join(); }
  StressRunner(const StressRunner&) = delete;
  StressRunner& operator=(const StressRunner&) = delete;

  // Runs the suite on `setup` (copied). A run still going is cancelled and waited for
  // first. Throws std::invalid_argument for options naming no scenario, with no run started.
  void start(const rollout::Setup& setup, const rollout::StressOptions& options);
  // No further roll-out starts; returns at once (the ones under way finish, then the run
  // ends as Stopped). Nothing if no run is going.
  void cancel();
  // cancel() and wait for the worker.
  void join();

  bool active() const;
  StressSnapshot snapshot() const;
  std::uint64_t version() const;

 private:
  void work(const rollout::Setup& setup, const rollout::StressOptions& options, std::stop_token stop);
  void finish(RunState state, std::optional<rollout::StressReport> report, const std::string& error);

  const model::RobotModel model_;
  mutable std::mutex mutex_;
  StressSnapshot snapshot_;
  std::jthread worker_;  // last: it stops and joins before the members it uses go
};

}  // namespace pronk::gui
