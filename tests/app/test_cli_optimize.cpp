// pronk optimize end to end: progress, output preset with provenance, history, a
// checkpoint to resume from, Ctrl-C keeping the best, and bad input.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "preset/preset.h"
#include "run_command.h"

using pronk::test::run_pronk;

namespace {

std::string temp_dir() {
  const std::string dir = "/tmp/pronk_cli_opt_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  return dir;
}

const std::string kPreset = std::string(PRONK_SOURCE_DIR) + "/presets/walking_trot.json";
const std::string kFree = " --free control.vmc.kp_pitch=50,800 --free control.vmc.kd_pitch=1,40 --seconds 0.5 ";

size_t lines_of(const std::string& path) {
  std::ifstream in(path);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

}  // namespace

TEST(CliOptimize, WritesTheBestPresetHistoryAndCheckpoint) {
  const std::string dir = temp_dir();
  auto r = run_pronk("optimize --preset " + kPreset + kFree + "--evals 12 --threads 2 --out " + dir +
                     "/best.json --history " + dir + "/h.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("gen    1  evals     6/12"), std::string::npos) << r.out;
  const auto best = pronk::preset::load(dir + "/best.json");
  ASSERT_TRUE(best.provenance.has_value());
  EXPECT_EQ(best.provenance->start_preset, kPreset);
  EXPECT_EQ(best.provenance->evaluations, 12);
  EXPECT_LE(best.provenance->best_cost, best.provenance->start_cost + 1e-12);
  EXPECT_EQ(best.optimization.free.size(), 2u);
  EXPECT_EQ(lines_of(dir + "/h.csv"), 1u + 12u);
  ASSERT_TRUE(std::filesystem::exists(dir + "/best.json.checkpoint.json"));

  std::filesystem::remove_all(dir);
}

TEST(CliOptimize, CtrlCStopsCleanlyKeepsTheBestAndTheRunResumes) {
  const std::string dir = temp_dir();
  const std::string cmd = pronk::test::pronk_exe() + " optimize --preset " + kPreset + kFree + "--evals 30 --threads 1 --out " +
                          dir + "/best.json --history " + dir + "/h.csv > " + dir + "/log.txt 2>&1";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait for the first generation's progress line, then interrupt.
  bool progressed = false;
  for (int i = 0; i < 300 && !progressed; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::ifstream in(dir + "/log.txt");
    const std::string log((std::istreambuf_iterator<char>(in)), {});
    progressed = log.find("gen    1") != std::string::npos;
  }
  ASSERT_TRUE(progressed);
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  std::ifstream in(dir + "/log.txt");
  const std::string log((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(log.find("stopped by Ctrl-C"), std::string::npos) << log;
  const auto stopped = pronk::preset::load(dir + "/best.json");
  ASSERT_TRUE(stopped.provenance.has_value());
  const int done = stopped.provenance->evaluations;
  EXPECT_LT(done, 30);
  EXPECT_EQ(lines_of(dir + "/h.csv"), 1u + static_cast<size_t>(done));

  // The checkpoint continues the interrupted run to its budget; the history grows by the
  // new roll-outs only.
  const auto r = run_pronk("optimize --preset " + kPreset + kFree + "--evals 30 --out " + dir + "/best2.json --history " +
                           dir + "/h.csv --resume " + dir + "/best.json.checkpoint.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("finished after 30 roll-outs"), std::string::npos) << r.out;
  EXPECT_EQ(lines_of(dir + "/h.csv"), 1u + 30u);
  std::filesystem::remove_all(dir);
}

// A run killed between writing a generation's history rows and its checkpoint leaves
// rows the checkpoint does not know of (and maybe half a row): resuming drops them.
TEST(CliOptimize, AResumeDropsHistoryRowsPastItsCheckpoint) {
  const std::string dir = temp_dir();
  const std::string args = "optimize --preset " + kPreset + kFree + "--evals 12 --threads 2 --out " + dir +
                           "/best.json --history " + dir + "/h.csv";
  auto r = run_pronk(args);
  ASSERT_EQ(r.status, 0) << r.err;
  std::string whole;
  {
    std::ifstream in(dir + "/h.csv");
    whole.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir + "/h.csv", std::ios::app) << "13,3,0,1.5,0,0,0\n14,3,0,1.4,0,0,0\n15,3,0,1.";
  r = run_pronk(args + " --resume " + dir + "/best.json.checkpoint.json");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(dir + "/h.csv");
  const std::string after((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(after, whole);
  std::filesystem::remove_all(dir);
}

TEST(CliOptimize, BadInputIsOneClearError) {
  auto r = run_pronk("optimize --preset " + kPreset + " --free gait.no_such_thing --evals 4");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("gait.no_such_thing is not a parameter"), std::string::npos) << r.err;
  r = run_pronk("optimize --preset " + kPreset + " --free gait.duty_fore=0.2,1.7 --evals 4 --out /tmp/x.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("gait.duty_fore"), std::string::npos) << r.err;
  r = run_pronk("optimize --preset " + kPreset + " --evals 4");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no free parameters"), std::string::npos) << r.err;
  r = run_pronk("optimize --preset /no/such/preset.json --free gait.duty_fore");
  EXPECT_EQ(r.status, 1);
  r = run_pronk("optimize --preset " + kPreset + " --free gait.duty_fore --out /no/such/dir/x.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
}

// The names the error messages point to: every parameter, the free ones with their search
// bounds and the tied ones with their leader; --free changes the set shown.
TEST(CliOptimize, ListShowsEveryParameterTheFreeOnesAndTheTies) {
  const std::string flying_trot = std::string(PRONK_SOURCE_DIR) + "/presets/flying_trot.json";
  auto r = run_pronk("optimize --preset " + flying_trot + " --list");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("gait.duty_fore "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("free in [0.3, 0.42]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("= gait.cycle_fore_s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(", 18 free\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("gen "), std::string::npos) << "it optimized";
  r = run_pronk("optimize --preset " + kPreset + " --list --free control.vmc.kp_pitch=50,800");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("free in [50, 800]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(", 1 free\n"), std::string::npos) << r.out;
}
