#pragma once
// AtomicFile: the temporary name an output file is written under, in the same folder as
// the final path, renamed onto it by commit(). Destroying an uncommitted AtomicFile
// removes the temporary file, so a failed or interrupted write leaves nothing behind.
#include <filesystem>

namespace pronk::render {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& final_path() const { return final_; }
  // Renames the temporary file onto the final path; throws RenderError if that fails.
  void commit();

 private:
  std::filesystem::path final_, temp_;
  bool committed_ = false;
};

// Throws RenderError with a clear message if `path` cannot be created: its folder is
// missing or not writable, or the path is a folder. Creates and removes a probe file.
void check_writable(const std::filesystem::path& path);

}  // namespace pronk::render
