// `pronk render` end to end: a 2 s video at 30 fps decodes to 60 frames of the requested
// size, the same command gives the same frames, snapshots and contact sheets are PNGs of
// the right size, and bad arguments (or an interrupt) give a message and exit status 1
// with no output file, not even a partial one, left behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "../app/run_command.h"
#include "render/image.h"
#include "render/video_writer.h"

namespace pronk::render {
namespace {

namespace fs = std::filesystem;
using pronk::test::run_pronk;

const std::string kPreset = std::string(PRONK_SOURCE_DIR) + "/presets/walking_trot.json";

class CliRender : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(PRONK_BINARY_DIR) / "test_output" /
           ("cli_render_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_))
      if (!e.is_directory()) out.push_back(e.path().filename().string());
    return out;
  }
  fs::path dir_;
};

TEST_F(CliRender, TwoSecondVideoDecodesToSixtyFramesAndRepeats) {
  // The second run draws its frames in three child processes (three OSMesa contexts taking
  // frames in turn), the first on this thread: the files must not change.
  const std::string args = "render --preset " + kPreset + " --seconds 2 --fps 30 --size 320x240 --quiet --out ";
  auto r = run_pronk(args + path("a.mp4") + " --threads 1 --snapshot " + path("a.png") + " --snapshot-time 1" +
                     " --contact-sheet " + path("a_sheet.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_pronk(args + path("b.mp4") + " --threads 3 --snapshot " + path("b.png") + " --snapshot-time 1" +
                " --contact-sheet " + path("b_sheet.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(read_png(path("a.png")) == read_png(path("b.png")));
  EXPECT_TRUE(read_png(path("a_sheet.png")) == read_png(path("b_sheet.png")));
  std::ifstream fa(path("a.mp4"), std::ios::binary), fb(path("b.mp4"), std::ios::binary);
  const std::string bytes_a((std::istreambuf_iterator<char>(fa)), {}), bytes_b((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_GT(bytes_a.size(), 1000u);
  EXPECT_TRUE(bytes_a == bytes_b) << "the video depends on the number of drawing threads";

  VideoInfo info;
  const auto a = decode_video(path("a.mp4"), &info);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  EXPECT_NEAR(info.fps, 30.0, 1e-6);
  ASSERT_EQ(a.size(), 60u);
  for (const Image& f : a) {
    ASSERT_EQ(f.width, 320);
    ASSERT_EQ(f.height, 240);
  }
  const auto b = decode_video(path("b.mp4"));
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i] == b[i]) << "frame " << i << " differs";
  // The robot walks: the first and last frames are not the same picture.
  EXPECT_FALSE(a.front() == a.back());
  // Only the finished files are left: no temporary names.
  EXPECT_EQ(files().size(), 6u);
}

TEST_F(CliRender, SnapshotAndContactSheetArePngsOfTheirSize) {
  const auto r = run_pronk("render --preset " + kPreset + " --seconds 1 --size 320x240 --quiet --snapshot " +
                           path("snap.png") + " --snapshot-time 0.5 --contact-sheet " + path("sheet.png") +
                           " --sheet-frames 6 --sheet-columns 3 --standing");
  ASSERT_EQ(r.status, 0) << r.err;
  const Image snap = read_png(path("snap.png"));
  EXPECT_EQ(snap.width, 320);
  EXPECT_EQ(snap.height, 240);
  // Six 320x240 tiles at 320 px in 3 columns and 2 rows with 4 px gaps.
  const Image sheet = read_png(path("sheet.png"));
  EXPECT_EQ(sheet.width, 3 * 320 + 4 * 4);
  EXPECT_EQ(sheet.height, 2 * 240 + 3 * 4);
}

struct BadCase {
  const char* what;
  std::string args;
  const char* message;  // a word the error must contain
};

TEST_F(CliRender, BadArgumentsExitOneWithAMessageAndLeaveNothing) {
  const std::string out = " --out " + path("v.mp4") + " --snapshot " + path("s.png");
  fs::create_directories(dir_ / "folder.png");
  const std::vector<BadCase> cases = {
      {"unknown preset", "--preset no_such_gait" + out, "no_such_gait"},
      {"preset that is not JSON", "--preset " + std::string(PRONK_SOURCE_DIR) + "/CMakeLists.txt" + out, "CMakeLists"},
      {"size not WxH", "--preset " + kPreset + " --size big" + out, "--size"},
      {"size zero", "--preset " + kPreset + " --size 0x0" + out, "--size"},
      {"size too large", "--preset " + kPreset + " --size 100000x720" + out, "--size"},
      {"odd size for video", "--preset " + kPreset + " --size 321x240" + out, "even"},
      {"folder missing", "--preset " + kPreset + " --out " + path("missing/v.mp4"), "does not exist"},
      {"not an mp4", "--preset " + kPreset + " --out " + path("v.avi"), ".mp4"},
      {"output is a folder", "--preset " + kPreset + " --snapshot " + path("folder.png"), "folder"},
      {"negative seconds", "--preset " + kPreset + " --seconds -1" + out, "--seconds"},
      {"zero fps", "--preset " + kPreset + " --fps 0" + out, "--fps"},
      {"negative threads", "--preset " + kPreset + " --threads -2" + out, "--threads"},
      {"bad camera", "--preset " + kPreset + " --camera 2,45" + out, "--camera"},
      {"nothing to write", "--preset " + kPreset, "nothing to write"},
  };
  for (const BadCase& c : cases) {
    const auto r = run_pronk("render " + c.args);
    EXPECT_EQ(r.status, 1) << c.what << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.what << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << c.what << ": one line expected: " << r.err;
    EXPECT_TRUE(files().empty()) << c.what << " left " << files().front();
  }
}

TEST_F(CliRender, UnwritableFolderIsRefused) {
  // /proc exists as a folder but takes no new files, for root as for anyone.
  const auto r = run_pronk("render --preset " + kPreset + " --seconds 1 --out /proc/pronk_render_test.mp4");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write /proc/pronk_render_test.mp4"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("/proc/pronk_render_test.mp4"));
}

TEST_F(CliRender, InterruptedRunLeavesNoPartialFile) {
  // A long render, stopped once its temporary video has started to grow.
  const std::string cmd = pronk::test::pronk_exe() + " render --preset " + kPreset +
                          " --seconds 120 --size 160x120 --quiet --out " + path("long.mp4");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + cmd + " 2>/dev/null").c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  bool started = false;
  for (int i = 0; i < 200 && !started; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (const auto& name : files()) started |= name.find(".partial") != std::string::npos;
  }
  EXPECT_TRUE(started) << "no temporary video appeared";
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_TRUE(files().empty()) << "left " << files().front();
}

}  // namespace
}  // namespace pronk::render
