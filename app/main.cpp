// pronk: discover and tune agile quadruped gaits. Each subcommand lives in its own
// cli_<name>.cpp; this file only assembles them.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <memory>

#include "commands.h"
#include "farm.h"
#include "parallel/mpi_job.h"

namespace pronk::app {
namespace {
int g_exit_status = 0;
}
void set_exit_status(int status) { g_exit_status = status; }
int exit_status() { return g_exit_status; }
}  // namespace pronk::app

int main(int argc, char** argv) {
  // Under mpirun or srun this process is one rank of a job (parallel/mpi_job.h); the
  // channel lives until main returns, so MPI ends after every command's farm.
  std::unique_ptr<pronk::parallel::Channel> job;
  try {
    job = pronk::parallel::join_mpi_job(argc, argv);
  } catch (const pronk::parallel::FarmError& e) {
    std::fprintf(stderr, "pronk: %s\n", e.what());
    return 2;
  }
  pronk::app::set_mpi_job(job.get());
  // Only rank 0 prints: the other ranks serve the farm commands' roll-outs and have
  // nothing to do in any other command.
  const bool worker = pronk::app::is_worker_rank();
  if (worker && !(argc > 1 && pronk::app::is_farm_command(argv[1]))) return 0;

  CLI::App app{"pronk: discover and tune agile gaits for the StarlETH quadruped"};
  app.set_version_flag("--version", std::string("pronk ") + PRONK_VERSION);
  app.require_subcommand(0, 1);

  pronk::app::add_info_command(app);
  pronk::app::add_eval_command(app);
  pronk::app::add_stress_command(app);
  pronk::app::add_optimize_command(app);
  pronk::app::add_plot_command(app);
  pronk::app::add_atlas_command(app);
  pronk::app::add_new_command(app);
  pronk::app::add_gait_command(app);
  pronk::app::add_render_command(app);
  pronk::app::add_gui_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return worker ? 0 : app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return worker ? 0 : app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Usage errors: message and usage on stderr, exit status 2 (design.md).
    if (worker) return 2;
    std::fprintf(stderr, "pronk: %s\n\n%s", e.what(), app.help().c_str());
    return 2;
  } catch (const std::exception& e) {
    // The last line of defence: a command's own error that it did not catch (each
    // command reports its expected errors itself) is still one line and exit 1, not an
    // abort with a core dump.
    std::fprintf(stderr, "pronk: %s\n", e.what());
    return 1;
  }
  // `pronk` alone opens the GUI with the default preset.
  if (app.get_subcommands().empty()) return pronk::app::run_gui_default();
  return pronk::app::exit_status();
}
