#include "farm.h"

#include <cstdio>
#include <optional>

#include "command/robot.h"
#include "preset/preset.h"
#include "parallel/fingerprint.h"
#include "parallel/worker.h"

namespace pronk::app {
namespace {
parallel::Channel* g_job = nullptr;
}

void set_mpi_job(parallel::Channel* job) { g_job = job; }

bool is_worker_rank() { return g_job && g_job->rank() > 0; }

bool is_farm_command(std::string_view name) { return name == "optimize" || name == "stress"; }

std::filesystem::path farm_robot_dir(const std::string& robot_option, const std::string& preset) {
  try {
    const preset::Preset p = robot_option.empty() ? preset::load(preset) : preset::Preset{};
    return command::robot_dir_for(robot_option, p, preset);
  } catch (const std::exception&) {
    return {};
  }
}

int serve_farm(const std::string& command, const std::string& preset, int threads, const std::filesystem::path& robot_dir) {
  // A rank that cannot load the model still says hello: its fingerprint tells rank 0.
  std::optional<model::RobotModel> robot;
  try {
    robot = command::load_robot(robot_dir);
  } catch (const std::exception&) {
  }
  try {
    const auto end = parallel::serve(*g_job, parallel::fingerprint_of(command, preset, robot_dir), threads,
                                     robot ? &*robot : nullptr,
                                     parallel::FarmOptions::from_environment());
    return end == parallel::ServeEnd::stopped ? 0 : 1;
  } catch (const parallel::FarmError& e) {
    std::fprintf(stderr, "pronk %s: rank %d: %s\n", command.c_str(), g_job->rank(), e.what());
    return 1;
  }
}

std::unique_ptr<parallel::Coordinator> start_farm(const std::string& command, const std::string& preset, int threads,
                                                  const std::filesystem::path& robot_dir) {
  if (!g_job) return nullptr;
  return std::make_unique<parallel::Coordinator>(*g_job, parallel::fingerprint_of(command, preset, robot_dir), threads,
                                                 parallel::FarmOptions::from_environment());
}

}  // namespace pronk::app
