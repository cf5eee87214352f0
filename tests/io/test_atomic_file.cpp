// io::write_file_atomically when the write cannot succeed: the old file stays whole, no
// hidden temporary is left, and the error names the file and the reason. And the
// temporaries a killed writer left behind go with the next write of the same file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "io/atomic_file.h"
#include "scratch_mount.h"

namespace pronk::test {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

int hidden_files(const fs::path& folder) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(folder)) n += e.path().filename().string().front() == '.';
  return n;
}

// The pid of a process that has ended (and been reaped).
pid_t ended_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

TEST(AtomicFile, AFullDiskKeepsTheOldFileWholeAndLeavesNoTemporary) {
  ScratchMount disk(64 * 1024);
  if (!disk.available()) GTEST_SKIP() << disk.why();
  const fs::path file = disk.path() / "gait.json";
  io::write_file_atomically(file, "old content\n");
  ASSERT_GT(disk.fill(), 0u);

  try {
    io::write_file_atomically(file, std::string(20000, 'n'));
    FAIL() << "a write onto a full disk succeeded";
  } catch (const io::IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("No space left"), std::string::npos) << what;
  }
  EXPECT_EQ(read(file), "old content\n");
  EXPECT_EQ(hidden_files(disk.path()), 0);

  disk.unfill();  // and with room again, the same write goes through
  io::write_file_atomically(file, std::string(20000, 'n'));
  EXPECT_EQ(read(file).size(), 20000u);
}

TEST(AtomicFile, AReadOnlyFolderKeepsTheOldFileAndSaysWhy) {
  ScratchMount disk(64 * 1024);
  if (!disk.available()) GTEST_SKIP() << disk.why();
  const fs::path file = disk.path() / "gait.json";
  io::write_file_atomically(file, "old content\n");
  ASSERT_TRUE(disk.set_read_only(true));

  try {
    io::write_file_atomically(file, "new content\n");
    FAIL() << "a write into a read-only folder succeeded";
  } catch (const io::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("Read-only file system"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::check_writable(disk.path() / "other.json"), io::IoError);
  EXPECT_EQ(read(file), "old content\n");
  ASSERT_TRUE(disk.set_read_only(false));
  EXPECT_EQ(hidden_files(disk.path()), 0);
}

TEST(AtomicFile, TheNextWriteRemovesWhatKilledWritersOfTheSameFileLeft) {
  const fs::path folder = fs::temp_directory_path() / ("pronk_atomic_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const pid_t gone = ended_pid();
  const fs::path dead = folder / (".gait.json.partial-" + std::to_string(gone));
  const fs::path alive = folder / (".gait.json.partial-" + std::to_string(::getppid()));
  const fs::path other_file = folder / (".other.json.partial-" + std::to_string(gone));
  for (const auto& p : {dead, alive, other_file}) std::ofstream(p) << "half";

  io::write_file_atomically(folder / "gait.json", "{}\n");
  EXPECT_FALSE(fs::exists(dead)) << "the temporary of an ended writer stayed";
  EXPECT_TRUE(fs::exists(alive)) << "a running writer's temporary was taken away";
  EXPECT_TRUE(fs::exists(other_file)) << "a temporary of another file was removed";
  EXPECT_EQ(read(folder / "gait.json"), "{}\n");
  fs::remove_all(folder);
}

}  // namespace
}  // namespace pronk::test
