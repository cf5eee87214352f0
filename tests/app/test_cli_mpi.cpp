// `mpirun -np N pronk optimize|stress ...` end to end (OpenMPI): the best preset, the
// history CSV and the checkpoint of N = 1, 2, 3 ranks are byte for byte those of one
// process (but for the preset's provenance date and the checkpoint's busy_s, wall-clock
// values); the stress report too; a killed worker stops the run with its name and a
// checkpoint that resumes to the same result, with mpirun's recovery on and without it;
// and rank 0 refuses ranks that run another preset or another pronk build.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "run_command.h"

using pronk::test::run_command;

namespace fs = std::filesystem;

namespace {

// OpenMPI refuses to start as root unless told twice; CI and this machine run as root.
const bool kRootAllowed = [] {
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  return true;
}();

const std::string kPreset = std::string(PRONK_SOURCE_DIR) + "/presets/start/flying_trot_start.json";

std::string mpirun(int ranks, const std::string& extra = "") {
  return std::string(PRONK_MPIEXEC) + " --oversubscribe " + extra + " -np " + std::to_string(ranks) + " ";
}

std::string temp_dir(const std::string& name) {
  const std::string dir = "/tmp/pronk_cli_mpi_" + std::to_string(::getpid()) + "_" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// The file's JSON without one wall-clock key.
std::string json_without(const std::string& path, const std::vector<std::string>& key_path) {
  nlohmann::json j = nlohmann::json::parse(read_file(path));
  nlohmann::json* at = &j;
  for (std::size_t k = 0; k + 1 < key_path.size(); ++k) at = &at->at(key_path[k]);
  EXPECT_TRUE(at->contains(key_path.back())) << path;
  at->erase(key_path.back());
  return j.dump(1);
}

std::string optimize_args(const std::string& dir, int evals, int threads) {
  return " optimize --preset " + kPreset + " --evals " + std::to_string(evals) + " --seconds 1 --threads " +
         std::to_string(threads) + " --out " + dir + "/best.json --history " + dir + "/history.csv";
}

// Expects the run in `dir` to have written what the run in `reference` did.
void expect_same_run(const std::string& dir, const std::string& reference) {
  EXPECT_EQ(json_without(dir + "/best.json", {"provenance", "date"}),
            json_without(reference + "/best.json", {"provenance", "date"}));
  EXPECT_EQ(read_file(dir + "/history.csv"), read_file(reference + "/history.csv"));
  EXPECT_EQ(json_without(dir + "/best.json.checkpoint.json", {"busy_s"}),
            json_without(reference + "/best.json.checkpoint.json", {"busy_s"}));
}

// mpirun's child with OMPI_COMM_WORLD_RANK=rank, or 0 if none (yet).
pid_t rank_pid(pid_t mpirun_pid, int rank) {
  const std::string want = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    char state;
    int ppid = 0;
    if (std::sscanf(line.c_str() + close + 1, " %c %d", &state, &ppid) != 2 || ppid != mpirun_pid) continue;
    const std::string env = read_file((entry.path() / "environ").string());
    for (std::size_t at = 0; at < env.size();) {
      const std::size_t end = env.find('\0', at);
      if (env.compare(at, (end == std::string::npos ? env.size() : end) - at, want) == 0) return std::stoi(name);
      if (end == std::string::npos) break;
      at = end + 1;
    }
  }
  return 0;
}

struct Killed {
  int status = -1;
  std::string out, err;
  pid_t victim = 0;
};

// Starts `command` (an mpirun line), kills rank 2 with SIGKILL once rank 0 reported its
// first generation, and waits for the job to end.
Killed run_and_kill_rank2(const std::string& command, const std::string& dir) {
  Killed k;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + command + " > " + dir + "/out.txt 2> " + dir + "/err.txt").c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int raw = 0;
  bool ended = false;
  for (int i = 0; i < 1200 && !ended && read_file(dir + "/out.txt").find("gen    1") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ended = ::waitpid(pid, &raw, WNOHANG) == pid;
  }
  for (int i = 0; i < 100 && !ended && k.victim == 0; ++i) {
    k.victim = rank_pid(pid, 2);
    if (k.victim == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (k.victim > 0) ::kill(k.victim, SIGKILL);
  // The job must end by itself; if it hangs, end it (mpirun passes SIGTERM on to its
  // ranks) and say so instead of waiting for the test's timeout.
  for (int i = 0; i < 1200 && !ended; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ended = ::waitpid(pid, &raw, WNOHANG) == pid;
  }
  if (!ended) {
    ADD_FAILURE() << "the job did not end within 120 s of the kill";
    ::kill(pid, SIGTERM);
    std::this_thread::sleep_for(std::chrono::seconds(3));
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &raw, 0);
  }
  k.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  k.out = read_file(dir + "/out.txt");
  k.err = read_file(dir + "/err.txt");
  return k;
}

}  // namespace

TEST(CliMpi, OneTwoAndThreeRanksWriteWhatOneProcessWrites) {
  const std::string reference = temp_dir("reference");
  auto r = run_command(pronk::test::pronk_exe() + optimize_args(reference, 24, 2));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("roll-outs of 1.0 s, 2 threads, seed"), std::string::npos) << r.out;

  const struct {
    int ranks, threads;
    const char* says;
  } runs[] = {{1, 2, "1 rank x 2 threads"}, {2, 1, "2 ranks x 1 thread"}, {3, 1, "3 ranks x 1 thread"}};
  for (const auto& run : runs) {
    SCOPED_TRACE(run.says);
    const std::string dir = temp_dir(std::to_string(run.ranks));
    r = run_command(mpirun(run.ranks) + pronk::test::pronk_exe() + optimize_args(dir, 24, run.threads));
    ASSERT_EQ(r.status, 0) << r.err;
    // The first line says who works; only rank 0 prints.
    EXPECT_EQ(r.out.find("optimizing 17 parameters"), 0u) << r.out;
    EXPECT_NE(r.out.substr(0, r.out.find('\n')).find(run.says), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("optimizing", 1), std::string::npos) << r.out;
    expect_same_run(dir, reference);
    fs::remove_all(dir);
  }
  fs::remove_all(reference);
}

TEST(CliMpi, StressOnThreeRanksReportsWhatOneProcessReports) {
  const std::string args = " stress --preset " + std::string(PRONK_SOURCE_DIR) +
                           "/presets/walking_trot.json --seconds 2 --seeds 2 --threads 1";
  const auto alone = run_command(pronk::test::pronk_exe() + args + " --json");
  ASSERT_EQ(alone.status, 0) << alone.err;
  const auto farmed = run_command(mpirun(3) + pronk::test::pronk_exe() + args + " --json");
  ASSERT_EQ(farmed.status, 0) << farmed.err;
  EXPECT_EQ(farmed.out, alone.out);
  const auto table = run_command(mpirun(3) + pronk::test::pronk_exe() + args);
  ASSERT_EQ(table.status, 0) << table.err;
  EXPECT_NE(table.out.find("of gait on 3 ranks x 1 thread"), std::string::npos) << table.out;
}

// With --enable-recovery mpirun lets the other ranks live on: rank 0 finds the worker
// silent, stops with its name and the checkpoint to resume from.
TEST(CliMpi, AKilledWorkerStopsTheRunAndItResumesToTheSameResult) {
  const std::string reference = temp_dir("kill_reference"), dir = temp_dir("kill");
  auto r = run_command(pronk::test::pronk_exe() + optimize_args(reference, 48, 2));
  ASSERT_EQ(r.status, 0) << r.err;

  const auto k = run_and_kill_rank2("env PRONK_MPI_TIMEOUT_S=3 " + mpirun(3, "--enable-recovery") +
                                        pronk::test::pronk_exe() + optimize_args(dir, 48, 1),
                                    dir);
  ASSERT_GT(k.victim, 0) << k.out << k.err;
  // (OpenMPI 4.1's mpirun exits with 0 under --enable-recovery whatever the ranks return,
  // so the signs are the message and the preset that was not written.)
  EXPECT_NE(k.err.find("rank 2 (pid " + std::to_string(k.victim)), std::string::npos) << k.err;
  EXPECT_NE(k.err.find("sent nothing for"), std::string::npos) << k.err;
  EXPECT_NE(k.err.find("continue with --resume " + dir + "/best.json.checkpoint.json"), std::string::npos) << k.err;
  EXPECT_EQ(k.out.find("finished after"), std::string::npos) << k.out;
  EXPECT_FALSE(fs::exists(dir + "/best.json"));

  // Resumed on a farm again, of two ranks this time.
  r = run_command(mpirun(2) + pronk::test::pronk_exe() + optimize_args(dir, 48, 1) + " --resume " + dir +
                  "/best.json.checkpoint.json");
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_run(dir, reference);
  fs::remove_all(dir);
  fs::remove_all(reference);
}

// Without it, mpirun ends every rank when one dies (SIGTERM, SIGKILL a second later):
// rank 0 says so, and the checkpoint on disk resumes to the same result all the same.
TEST(CliMpi, WithoutRecoveryMpirunEndsTheJobAndTheCheckpointStillResumes) {
  const std::string reference = temp_dir("term_reference"), dir = temp_dir("term");
  auto r = run_command(pronk::test::pronk_exe() + optimize_args(reference, 48, 2));
  ASSERT_EQ(r.status, 0) << r.err;

  const auto k = run_and_kill_rank2(mpirun(3) + pronk::test::pronk_exe() + optimize_args(dir, 48, 1), dir);
  ASSERT_GT(k.victim, 0) << k.out << k.err;
  EXPECT_NE(k.status, 0);
  EXPECT_NE(k.err.find("stopped by SIGTERM"), std::string::npos) << k.err;
  EXPECT_NE(k.err.find("--resume " + dir + "/best.json.checkpoint.json"), std::string::npos) << k.err;

  r = run_command(pronk::test::pronk_exe() + optimize_args(dir, 48, 2) + " --resume " + dir + "/best.json.checkpoint.json");
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_run(dir, reference);
  fs::remove_all(dir);
  fs::remove_all(reference);
}

TEST(CliMpi, RankZeroRefusesRanksWithAnotherPresetOrBuild) {
  const std::string dir = temp_dir("refuse");
  // The same preset but for one word of its description: other text, other roll-outs.
  std::string text = read_file(kPreset);
  const auto at = text.find("\"description\": \"");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 16, "Edited. ");
  std::ofstream(dir + "/edited.json") << text;
  const std::string tail = " --evals 12 --seconds 1 --threads 1 --out " + dir + "/x.json";
  auto r = run_command(mpirun(1) + pronk::test::pronk_exe() + " optimize --preset " + kPreset + tail + " : -np 1 " +
                       pronk::test::pronk_exe() + " optimize --preset " + dir + "/edited.json" + tail);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("rank 1 (pid"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("preset text differs"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("optimizing"), std::string::npos) << r.out;

  // Another build: a copy of the executable that differs in one byte at its end.
  fs::copy_file(pronk::test::pronk_exe(), dir + "/pronk_other");
  std::ofstream(dir + "/pronk_other", std::ios::app | std::ios::binary) << 'x';
  r = run_command(mpirun(1) + pronk::test::pronk_exe() + " optimize --preset " + kPreset + tail + " : -np 1 " + dir +
                  "/pronk_other optimize --preset " + kPreset + tail);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("rank 1 (pid"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("another pronk build"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/x.json"));
  fs::remove_all(dir);
}
