#pragma once
// Writing files so that nothing is lost: the content goes to a hidden temporary file in
// the same folder (so the rename stays on one file system), is flushed to disk, and is
// renamed onto the final path. A reader never sees half a file, and a failed or
// interrupted write leaves the old file as it was and no temporary behind.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pronk::io {

// A write that failed; the message names the file and the reason.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
  ~AtomicFile();   // removes the temporary unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& final_path() const { return final_; }
  // Renames the temporary onto the final path. Throws IoError if that fails.
  void commit();

 private:
  std::filesystem::path final_, temp_;
  bool committed_ = false;
};

// Writes `content` to `path` atomically (temporary, fsync, rename). Throws IoError.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Throws IoError with a clear message if `path` cannot be created: its folder is missing
// or not writable, or the path is a folder. Creates and removes a probe file.
void check_writable(const std::filesystem::path& path);

}  // namespace pronk::io
