// `pronk optimize --preset P [--free NAME[=LO,HI]...] [--evals N] [--threads K] [--seed S]
//                 [--out P2.json] [--history H.csv] [--resume CHECKPOINT]`
// CMA-ES on the preset's free parameters (Section III), headless: a progress line per
// generation, a checkpoint after each, the history of every roll-out as CSV (Fig. 4),
// and the best preset written at the end or when Ctrl-C stops the run.
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <cstdio>
#include <ctime>
#include <unistd.h>
#include <fstream>
#include <memory>
#include <optional>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "command/optimize.h"
#include "command/engine.h"
#include "command/robot.h"
#include "commands.h"
#include "farm.h"
#include "io/atomic_file.h"
#include "optimize/gait_optimizer.h"
#include "optimize/history_csv.h"
#include "preset/preset.h"

namespace pronk::app {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop = true; }

// Rank 0 of an MPI job: OpenMPI's mpirun (without --enable-recovery) ends every rank with
// SIGTERM, and SIGKILL a second later, when one rank dies; Slurm does so at the time
// limit. The last finished generation's checkpoint is on disk already, so all that is
// left is to say so; the message is made beforehand, as a handler may only write(), in
// one buffer while the handler may read the other.
char g_sigterm_text[2][1200];
std::atomic<const char*> g_sigterm_message{nullptr};
extern "C" void on_sigterm(int) {
  if (const char* m = g_sigterm_message.load()) {
    const ssize_t ignored = ::write(STDERR_FILENO, m, std::strlen(m));
    (void)ignored;
  }
  ::_exit(1);
}

// How a run stopped by a fault continues: `resumable` is the checkpoint of its last
// finished generation (empty: there is none yet).
std::string resume_advice(const std::string& resumable) {
  if (resumable.empty()) return "no generation finished, so there is no checkpoint: start the run again";
  return resumable + " holds the last finished generation: continue with --resume " + resumable;
}

void prepare_sigterm_message(const std::string& resumable) {
  static int next = 0;
  char* text = g_sigterm_text[next];
  next ^= 1;
  std::snprintf(text, sizeof g_sigterm_text[0],
                "pronk optimize: stopped by SIGTERM (mpirun sends it to every rank when one dies, unless run with "
                "--enable-recovery); %s\n",
                resume_advice(resumable).c_str());
  g_sigterm_message = text;
}

// A signal handler for as long as it is in scope.
class ScopedSignal {
 public:
  ScopedSignal(int signal, void (*handler)(int)) : signal_(signal), previous_(std::signal(signal, handler)) {}
  ~ScopedSignal() { std::signal(signal_, previous_); }
  ScopedSignal(const ScopedSignal&) = delete;
  ScopedSignal& operator=(const ScopedSignal&) = delete;

 private:
  int signal_;
  void (*previous_)(int);
};

struct OptimizeOptions {
  std::string preset;
  std::vector<std::string> free;
  int evals = 0;
  int threads = 0;
  long long seed = -1;
  double seconds = 0;
  std::string out;
  std::string history;
  std::string resume;
  std::string checkpoint;
  bool quiet = false;
  bool list = false;
  std::string robot;
  std::string engine;
};

std::string duration(double s) {
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  return buf;
}

// The history CSV: one row per roll-out with every cost term and free parameter.
class HistoryWriter {
 public:
  // Appending (a resumed run), rows past the checkpoint's `evaluations` go first: a run
  // ended between writing a generation's rows and its checkpoint would repeat them.
  HistoryWriter(const std::string& path, const optimize::GaitOptimizer& opt, bool append) : path_(path) {
    if (path.empty()) return;
    if (append) keep_rows_up_to(opt.evaluations());
    file_.open(path, append ? std::ios::app : std::ios::trunc);
    if (!file_) throw io::IoError(path + " cannot be written");
    if (!append) file_ << optimize::history_header(opt.space().free_names());
  }
  // Throws IoError when the rows cannot be written (a full disk, say): a history that
  // silently stops would look like a finished run.
  void write(const std::vector<optimize::RolloutRecord>& all, std::size_t from) {
    if (path_.empty()) return;
    for (std::size_t i = from; i < all.size(); ++i) file_ << optimize::history_row(all[i]);
    file_.flush();
    if (!file_) throw io::IoError(path_ + " cannot be written: " + std::strerror(errno));
  }

 private:
  void keep_rows_up_to(int evaluations) {
    std::ifstream in(path_);
    if (!in) return;
    std::string kept, line;
    bool dropped = false;
    for (bool header = true; std::getline(in, line); header = false) {
      // A row without its newline was cut short; a row's first field is its evaluation.
      const bool whole = !in.eof();
      const long evaluation = optimize::history_row_evaluation(line);
      if (header || (whole && evaluation > 0 && evaluation <= evaluations))
        kept += line + "\n";
      else
        dropped = true;
    }
    in.close();
    if (dropped) io::write_file_atomically(path_, kept);
  }

  std::string path_;
  std::ofstream file_;
};

// `--list`: every parameter of the preset by the name --free takes, its value, the set a
// preset accepts and, for the free ones, the search bounds (the preset's set, or --free's).
int list_parameters(const preset::Preset& start, const OptimizeOptions& opt) {
  optimize::OptimizationSettings settings = start.optimization;
  optimize::ParamSpace space(start.setup());
  try {
    if (!opt.free.empty()) settings = command::optimize_settings(start, opt.preset, {opt.free, 0, -1, 0});
    for (const auto& [follower, leader] : settings.ties) space.tie(follower, leader);
    for (const auto& f : settings.free) space.set_free(f.name, f.lower, f.upper);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pronk optimize: %s\n", e.what());
    return 1;
  }
  std::printf("%-44s %12s  %-22s %s\n", "parameter", "value", "valid", "search");
  for (const auto& e : space.entries()) {
    std::string search;
    if (e.free) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "free in [%g, %g]", e.lower, e.upper);
      search = buf;
    } else if (const auto tie = space.ties().find(e.name); tie != space.ties().end()) {
      search = "= " + tie->second;
    }
    std::printf("%-44s %12.6g  %-22s %s\n", e.name.c_str(), optimize::get_param(start.setup(), e.name),
                e.range.to_string().c_str(), search.c_str());
  }
  std::printf("%d parameters, %zu free\n", space.size(), space.free_names().size());
  return 0;
}

int run_optimize(const OptimizeOptions& opt) {
  if (is_worker_rank()) return serve_farm("optimize", opt.preset, opt.threads, farm_robot_dir(opt.robot, opt.preset));
  // Rank 0 of an MPI job: the handshake comes first, so that every later way out (a bad
  // preset, say) tells the workers to stop as the farm goes.
  std::unique_ptr<parallel::Coordinator> farm;
  try {
    farm = start_farm("optimize", opt.preset, opt.threads, farm_robot_dir(opt.robot, opt.preset));
  } catch (const parallel::FarmError& e) {
    std::fprintf(stderr, "pronk optimize: %s\n", e.what());
    return 1;
  }
  preset::Preset start;
  try {
    start = preset::load(opt.preset);
  } catch (const preset::PresetError& e) {
    std::fprintf(stderr, "pronk optimize: %s\n", e.what());
    return 1;
  }
  if (opt.list) return list_parameters(start, opt);
  optimize::OptimizationSettings settings;
  std::optional<model::RobotModel> loaded;
  try {
    loaded = command::load_robot_for(opt.robot, start, opt.preset);
    command::apply_engine(opt.engine, start);
    settings = command::optimize_settings(start, opt.preset, {opt.free, opt.evals, opt.seed, opt.seconds});
  } catch (const command::CommandError& e) {
    std::fprintf(stderr, "pronk optimize: %s\n", e.what());
    return 1;
  }
  const std::string out = opt.out.empty() ? "optimized.json" : opt.out;
  const std::string checkpoint = opt.checkpoint.empty() ? out + ".checkpoint.json" : opt.checkpoint;
  try {
    io::check_writable(out);
    io::check_writable(checkpoint);
    if (!opt.history.empty()) io::check_writable(opt.history);
  } catch (const io::IoError& e) {
    std::fprintf(stderr, "pronk optimize: %s\n", e.what());
    return 1;
  }

  const model::RobotModel& robot = *loaded;
  std::unique_ptr<optimize::GaitOptimizer> optimizer;
  try {
    optimizer = std::make_unique<optimize::GaitOptimizer>(robot, start.setup(), settings, opt.threads, farm.get());
    if (!opt.resume.empty()) {
      optimizer->restore_file(opt.resume);
      if (opt.evals != 0 && opt.evals != optimizer->settings().evaluations && !opt.quiet)
        std::printf("resuming %s: the run keeps its budget of %d roll-outs (--evals %d ignored)\n", opt.resume.c_str(),
                    optimizer->settings().evaluations, opt.evals);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pronk optimize: %s\n", e.what());
    return 1;
  }

  const auto& names = optimizer->space().free_names();
  // Where a run stopped by a fault continues from: the checkpoint of its last finished
  // generation (none yet: the one it resumed from, if any).
  std::string resumable = opt.resume;
  // SIGTERM, in an MPI job of several ranks, says where to resume.
  std::optional<ScopedSignal> sigint, sigterm;
  // A fault ends the run: the default signal handling is back before it says so.
  auto on_fault = [&](const std::exception& e) {
    sigint.reset();
    sigterm.reset();
    std::fprintf(stderr, "pronk optimize: %s; the run stops after %d roll-outs\npronk optimize: %s\n", e.what(),
                 optimizer->evaluations(), resume_advice(resumable).c_str());
    return 1;
  };
  const bool several_ranks = farm && farm->ranks() > 1;
  if (several_ranks) {
    prepare_sigterm_message(resumable);
    sigterm.emplace(SIGTERM, on_sigterm);
  }
  if (!opt.quiet) {
    const std::string workers = farm ? farm->describe() : std::to_string(optimize::Evaluator(opt.threads).threads()) + " threads";
    std::printf("optimizing %zu parameters of %s: %d roll-outs of %.1f s, %s, seed %.0f\n", names.size(),
                opt.preset.c_str(), optimizer->settings().evaluations, settings.rollout_seconds, workers.c_str(),
                settings.seed);
    std::fflush(stdout);
  }
  double start_cost = 0;
  try {
    start_cost = optimizer->start_cost().total;
  } catch (const parallel::FarmError& e) {
    return on_fault(e);
  }
  if (!opt.quiet) std::printf("start cost %.5g\n", start_cost);
  std::optional<HistoryWriter> history;
  try {
    history.emplace(opt.history, *optimizer, !opt.resume.empty());
  } catch (const io::IoError& e) {
    std::fprintf(stderr, "pronk optimize: %s\n", e.what());
    return 1;
  }

  g_stop = false;
  sigint.emplace(SIGINT, on_sigint);   // Ctrl-C stops between generations
  std::size_t written = 0;
  while (!optimizer->finished() && !g_stop) {
    optimize::GenerationReport r;
    try {
      r = optimizer->step();
    } catch (const parallel::FarmError& e) {
      return on_fault(e);
    }
    try {
      // A full disk or a folder gone read-only stops the run here; the last checkpoint
      // written (the previous generation's, never half a file) is where it resumes.
      history->write(optimizer->history(), written);
      written = optimizer->history().size();
      io::write_file_atomically(checkpoint, optimizer->save().dump());
    } catch (const io::IoError& e) {
      return on_fault(e);
    }
    if (several_ranks && resumable != checkpoint) prepare_sigterm_message(checkpoint);
    resumable = checkpoint;
    if (!opt.quiet) {
      std::printf("gen %4d  evals %5d/%d  best %10.5g  median %10.5g  ok %3.0f%%  sigma %.3g  %.1f evals/s  ETA %s",
                  r.generation, r.evaluations, r.budget, r.best_cost, r.median_cost, 100 * r.success_fraction, r.sigma,
                  r.evaluations_per_s, duration(r.eta_s).c_str());
      if (!settings.curriculum.empty()) std::printf("  stage %d/%zu", r.stage + 1, settings.curriculum.size());
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  sigint.reset();
  sigterm.reset();

  preset::Preset best = command::best_preset(start, opt.preset, settings, *optimizer, start_cost, PRONK_VERSION);
  // The gait is for the robot it was found on: a --robot becomes the preset's own field.
  if (!opt.robot.empty()) best.robot = command::robot_field_for(robot.source_dir(), out);
  try {
    preset::save(best, out);
  } catch (const preset::PresetError& e) {
    std::fprintf(stderr, "pronk optimize: %s\n", e.what());
    return 1;
  }
  if (!opt.quiet)
    std::printf("%s after %d roll-outs: best cost %.5g (start %.5g); wrote %s\n",
                g_stop ? "stopped by Ctrl-C" : "finished", optimizer->last_report().evaluations, optimizer->best_cost(),
                start_cost, out.c_str());
  return 0;
}

}  // namespace

void add_optimize_command(CLI::App& app) {
  auto opt = std::make_shared<OptimizeOptions>();
  auto* cmd = app.add_subcommand("optimize", "Tune a preset's free parameters with CMA-ES (headless)");
  cmd->add_option("--preset", opt->preset, "Start preset (presets/*.json)")->required();
  cmd->add_option("--free", opt->free, "Free parameter NAME or NAME=LOWER,UPPER (repeatable; replaces the preset's set)");
  cmd->add_option("--evals", opt->evals, "Roll-out budget (default: the preset's, else 1000)");
  cmd->add_option("--threads", opt->threads, "Parallel roll-outs (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--seed", opt->seed, "CMA-ES seed (default: the preset's)");
  cmd->add_option("--seconds", opt->seconds, "Seconds of gait per roll-out (default: the preset's)");
  cmd->add_option("--out", opt->out, "Where to write the best preset (default optimized.json)");
  add_robot_option(cmd, opt->robot);
  add_engine_option(cmd, opt->engine);
  cmd->add_option("--history", opt->history, "CSV of every roll-out's cost, terms and parameters");
  cmd->add_option("--checkpoint", opt->checkpoint, "Checkpoint written after each generation (default OUT.checkpoint.json)");
  cmd->add_option("--resume", opt->resume, "Continue from a checkpoint");
  cmd->add_flag("--quiet", opt->quiet, "No progress lines");
  cmd->add_flag("--list", opt->list, "List the preset's parameters (names for --free, values, ranges) and exit");
  cmd->callback([opt] { set_exit_status(run_optimize(*opt)); });
}

}  // namespace pronk::app
