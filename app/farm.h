#pragma once
// The commands' side of `mpirun -np N pronk optimize|stress ...`: rank 0 runs the command
// with a parallel::Coordinator as its roll-out runner, the other ranks serve it
// (parallel/worker.h) and print nothing. A plain `pronk` has no farm and runs as before.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "parallel/channel.h"
#include "parallel/coordinator.h"

namespace pronk::app {

// Set once by main(): this process's MPI job, null for a plain process.
void set_mpi_job(parallel::Channel* job);
// A rank other than 0 of an MPI job.
bool is_worker_rank();
// The commands whose roll-outs a farm runs; in every other command the worker ranks
// have nothing to do and exit at once.
bool is_farm_command(std::string_view name);

// Worker ranks: serves rank 0's `command` on `preset` until rank 0 is done; returns the
// exit status. Prints only what rank 0 cannot: that rank 0 went silent.
// The robot folder of a farm command, for the handshake before rank 0 has reported any
// error: empty (StarlETH) when the preset or --robot cannot be read; rank 0 then says why.
std::filesystem::path farm_robot_dir(const std::string& robot_option, const std::string& preset);

// `robot_dir`: the command's robot (command::robot_dir_for; empty: StarlETH).
int serve_farm(const std::string& command, const std::string& preset, int threads,
               const std::filesystem::path& robot_dir);

// Rank 0: the farm after the handshake (every rank runs this build, robot model and
// preset), or null outside an MPI job. Throws parallel::FarmError.
std::unique_ptr<parallel::Coordinator> start_farm(const std::string& command, const std::string& preset, int threads,
                                                  const std::filesystem::path& robot_dir);

}  // namespace pronk::app
