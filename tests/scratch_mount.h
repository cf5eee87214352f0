#pragma once
// ScratchMount: a small tmpfs of its own for tests of writes that fail, mounted on a
// fresh folder and unmounted when the test ends. It can turn read-only (a root user
// writes through chmod 0555, so a read-only folder needs a read-only file system) and be
// filled to the last byte (a full disk). Mounting needs CAP_SYS_ADMIN, which CI's root
// has; elsewhere available() is false and why() says so, and the test skips.
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace pronk::test {

class ScratchMount {
 public:
  explicit ScratchMount(std::size_t bytes) : options_("size=" + std::to_string(bytes)) {
    static int count = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("pronk_mount_" + std::to_string(::getpid()) + "_" + std::to_string(count++));
    std::filesystem::create_directories(path_);
    if (::mount("tmpfs", path_.c_str(), "tmpfs", 0, options_.c_str()) == 0) {
      mounted_ = true;
    } else {
      why_ = std::string("cannot mount a tmpfs for the test (") + std::strerror(errno) + "; needs root)";
    }
  }
  ~ScratchMount() {
    if (mounted_) ::umount2(path_.c_str(), MNT_DETACH);
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchMount(const ScratchMount&) = delete;
  ScratchMount& operator=(const ScratchMount&) = delete;

  bool available() const { return mounted_; }
  const std::string& why() const { return why_; }
  const std::filesystem::path& path() const { return path_; }

  bool set_read_only(bool read_only) {
    const unsigned long flags = MS_REMOUNT | (read_only ? MS_RDONLY : 0);
    return ::mount("tmpfs", path_.c_str(), "tmpfs", flags, options_.c_str()) == 0;
  }
  // Writes a filler file until the file system has no byte left; returns the bytes taken.
  std::size_t fill() {
    std::FILE* f = std::fopen((path_ / "filler").c_str(), "ab");
    if (!f) return 0;
    std::setvbuf(f, nullptr, _IONBF, 0);
    const std::vector<char> block(4096, 'x');
    std::size_t total = 0;
    for (std::size_t n; (n = std::fwrite(block.data(), 1, block.size(), f)) > 0;) {
      total += n;
      if (n < block.size()) break;
    }
    for (std::size_t n; (n = std::fwrite(block.data(), 1, 1, f)) > 0;) total += n;  // the last bytes
    std::fclose(f);
    return total;
  }
  void unfill() {
    std::error_code ec;
    std::filesystem::remove(path_ / "filler", ec);
  }

 private:
  std::filesystem::path path_;
  std::string options_, why_;
  bool mounted_ = false;
};

}  // namespace pronk::test
