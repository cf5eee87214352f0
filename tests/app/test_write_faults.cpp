// Writing when the disk says no: pronk optimize and pronk render onto a full disk or into
// a read-only folder, and pronk optimize killed with SIGKILL at random moments. Every
// case must end with one clear error (or the kill), the files that were there before
// left whole, no half-written file under a final name, and the run resumable from its
// last checkpoint to the same end as a run never stopped.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

#include "preset/preset.h"
#include "run_command.h"
#include "scratch_mount.h"

namespace pronk::test {
namespace {

namespace fs = std::filesystem;

const std::string kPreset = std::string(PRONK_SOURCE_DIR) + "/presets/walking_trot.json";
const std::string kFree = " --free control.vmc.kp_pitch=50,800 --free control.vmc.kd_pitch=1,40 --seconds 0.5 --threads 2 ";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

bool is_json(const std::string& text) { return nlohmann::json::accept(text); }

int lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

// Files whose name starts with '.': the temporaries of unfinished atomic writes.
std::vector<std::string> hidden_files(const fs::path& folder) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().filename().string().front() == '.') out.push_back(e.path().filename().string());
  return out;
}

// The evaluation numbers of a history CSV's rows (its first field), in file order; -1 for
// a row that does not end in a newline.
std::vector<int> history_rows(const fs::path& csv) {
  std::vector<int> rows;
  std::istringstream in(read(csv));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) rows.push_back(in.eof() ? -1 : std::atoi(line.c_str()));
  return rows;
}

TEST(WriteFaults, AReadOnlyFolderIsRefusedBeforeAnyRollOutInOneLine) {
  ScratchMount disk(64 * 1024);
  if (!disk.available()) GTEST_SKIP() << disk.why();
  ASSERT_TRUE(disk.set_read_only(true));
  const std::string out = (disk.path() / "best.json").string();
  const auto r = run_pronk("optimize --preset " + kPreset + kFree + "--evals 6 --out " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("gen "), std::string::npos) << "it rolled out before refusing: " << r.out;
  ASSERT_TRUE(disk.set_read_only(false));
}

// The disk fills during the run: the generation whose history or checkpoint cannot be
// written ends it with an error that says where to resume; with room again the resumed
// run ends exactly where an uninterrupted one does.
TEST(WriteFaults, ADiskThatFillsDuringOptimizeStopsTheRunAndItResumesToTheSameEnd) {
  const fs::path ref = fs::temp_directory_path() / ("pronk_faults_ref_" + std::to_string(::getpid()));
  fs::create_directories(ref);
  const std::string budget = "--evals 24 ";
  auto r = run_pronk("optimize --preset " + kPreset + kFree + budget + "--out " + (ref / "best.json").string() +
                     " --history " + (ref / "h.csv").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto expected = preset::load(ref / "best.json");
  const std::size_t checkpoint_bytes = fs::file_size(ref / "best.json.checkpoint.json");
  fs::remove_all(ref);

  ScratchMount disk(1024 * 1024);
  if (!disk.available()) GTEST_SKIP() << disk.why();
  // Room (in tmpfs pages) for one checkpoint and the history's first page: the second
  // generation finds the disk full, as its checkpoint is written beside the old one
  // before the rename.
  disk.fill();
  const std::size_t page = 4096, room = (checkpoint_bytes + page - 1) / page * page + page;
  fs::resize_file(disk.path() / "filler", fs::file_size(disk.path() / "filler") - room);
  const std::string out = (disk.path() / "best.json").string(), history = (disk.path() / "h.csv").string();
  const std::string checkpoint = out + ".checkpoint.json";
  const std::string args = "optimize --preset " + kPreset + kFree + budget + "--out " + out + " --history " + history;
  r = run_pronk(args);
  ASSERT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  ASSERT_NE(r.err.find("--resume " + checkpoint), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "a best preset was written by a run that stopped";
  EXPECT_TRUE(hidden_files(disk.path()).empty()) << hidden_files(disk.path()).front();
  EXPECT_TRUE(is_json(read(checkpoint))) << "the checkpoint left is not whole";

  disk.unfill();
  r = run_pronk(args + " --resume " + checkpoint);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto resumed = preset::load(out);
  EXPECT_TRUE(resumed.setup() == expected.setup()) << "the resumed run ended elsewhere";
  std::vector<int> want(24);
  std::iota(want.begin(), want.end(), 1);
  EXPECT_EQ(history_rows(history), want);
}

TEST(WriteFaults, AFullDiskAtTheEndKeepsTheOldBestPresetWhole) {
  ScratchMount disk(256 * 1024);
  if (!disk.available()) GTEST_SKIP() << disk.why();
  const fs::path work = fs::temp_directory_path() / ("pronk_faults_" + std::to_string(::getpid()));
  fs::create_directories(work);
  const fs::path out = disk.path() / "best.json";
  fs::copy_file(kPreset, out);
  const std::string before = read(out);
  disk.fill();
  const auto r = run_pronk("optimize --preset " + kPreset + kFree + "--evals 6 --out " + out.string() + " --checkpoint " +
                           (work / "ck.json").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(read(out), before);
  EXPECT_TRUE(hidden_files(disk.path()).empty());
  fs::remove_all(work);
}

TEST(WriteFaults, AVideoOntoAFullDiskIsOneErrorAndLeavesTheOldVideo) {
  ScratchMount disk(512 * 1024);
  if (!disk.available()) GTEST_SKIP() << disk.why();
  const fs::path video = disk.path() / "v.mp4";
  std::ofstream(video) << "an older video";
  disk.fill();
  const auto r = run_pronk("render --preset " + kPreset + " --seconds 2 --size 320x240 --out " + video.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(video.string()), std::string::npos) << r.err;
  EXPECT_EQ(read(video), "an older video");
  EXPECT_TRUE(hidden_files(disk.path()).empty());
}

// Started and killed with SIGKILL after a random time, again and again, each start
// resuming from the checkpoint the last one left: the checkpoint and the best preset are
// always whole, and the run ends where an uninterrupted one ends, every roll-out once in
// the history.
TEST(WriteFaults, KilledAtRandomMomentsTheRunStaysWholeAndEndsAsIfNeverKilled) {
  const fs::path dir = fs::temp_directory_path() / ("pronk_kill_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string base = "optimize --preset " + kPreset + kFree + "--evals 60 --quiet ";
  const auto ref_start = std::chrono::steady_clock::now();
  auto r = run_pronk(base + "--out " + (dir / "ref.json").string() + " --checkpoint " + (dir / "ref_ck.json").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto expected = preset::load(dir / "ref.json");
  // Kills at 10-40 % of an uninterrupted run's time, however fast this machine is today:
  // each start gets some generations done, and the run is killed several times.
  const double ref_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - ref_start).count();

  const fs::path out = dir / "best.json", checkpoint = dir / "ck.json", history = dir / "h.csv";
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> wait_ms(0.1 * ref_ms, 0.4 * ref_ms);
  int kills = 0;
  for (int attempt = 0; attempt < 40 && kills < 12; ++attempt) {
    std::vector<std::string> args = {pronk_exe(), "optimize", "--preset", kPreset, "--free", "control.vmc.kp_pitch=50,800",
                                     "--free", "control.vmc.kd_pitch=1,40", "--seconds", "0.5", "--threads", "2",
                                     "--evals", "60", "--quiet", "--out", out.string(), "--checkpoint",
                                     checkpoint.string(), "--history", history.string()};
    if (fs::exists(checkpoint)) args.insert(args.end(), {"--resume", checkpoint.string()});
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      std::freopen("/dev/null", "w", stdout);
      std::freopen("/dev/null", "w", stderr);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(wait_ms(rng)));
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      ++kills;
    } else {
      ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a run ended on its own with status " << status;
      if (fs::exists(out)) break;  // finished before the next kill
    }
    if (fs::exists(checkpoint)) {
      ASSERT_TRUE(is_json(read(checkpoint))) << "kill " << kills << " left a broken checkpoint";
    }
    if (fs::exists(out)) {
      ASSERT_NO_THROW((void)preset::load(out)) << "kill " << kills << " left a broken preset";
    }
  }
  EXPECT_GE(kills, 3) << "the runs ended before they could be killed often";

  if (!fs::exists(out)) {
    r = run_pronk(base + "--out " + out.string() + " --checkpoint " + checkpoint.string() + " --history " +
                  history.string() + (fs::exists(checkpoint) ? " --resume " + checkpoint.string() : ""));
    ASSERT_EQ(r.status, 0) << r.err;
  }
  EXPECT_TRUE(preset::load(out).setup() == expected.setup()) << "after " << kills << " kills the run ended elsewhere";
  std::vector<int> want(60);
  std::iota(want.begin(), want.end(), 1);
  EXPECT_EQ(history_rows(history), want);
  EXPECT_TRUE(hidden_files(dir).empty()) << hidden_files(dir).front();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pronk::test
