#pragma once
// Registration of the pronk subcommands. Each add_*_command attaches a subcommand
// whose callback runs the command and records its exit status with set_exit_status.
#include <CLI/CLI.hpp>

namespace pronk::app {

void set_exit_status(int status);
int exit_status();

void add_info_command(CLI::App& app);
void add_gait_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_stress_command(CLI::App& app);
void add_optimize_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_atlas_command(CLI::App& app);
void add_new_command(CLI::App& app);
void add_gui_command(CLI::App& app);
// --robot DIR on a command that rolls out (eval, stress, optimize, render, gui).
inline void add_robot_option(CLI::App* cmd, std::string& robot) {
  cmd->add_option("--robot", robot,
                  "Robot folder with a robot.json (assets/a1) or a shipped robot's name; default: the preset's "
                  "\"robot\" field, else StarlETH");
}

// --engine bullet|mujoco on a command that rolls out (command/engine.h).
inline void add_engine_option(CLI::App* cmd, std::string& engine) {
  cmd->add_option("--engine", engine, "Physics engine: bullet or mujoco (default: the preset's simulation.engine, else bullet); eval also takes both");
}

// The GUI with its default options, for `pronk` without a subcommand.
int run_gui_default();

}  // namespace pronk::app
