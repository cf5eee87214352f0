#include "io/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace pronk::io {

namespace fs = std::filesystem;

namespace {
fs::path folder_of(const fs::path& path) { return path.has_parent_path() ? path.parent_path() : fs::path("."); }

// A writer killed (kill -9, power cut) between creating its temporary and the rename
// leaves the temporary behind: the final file is whole, but the hidden leftovers would
// pile up. Each write of `final_path` removes those of writers no longer running.
void remove_leftovers(const fs::path& final_path, const std::string& prefix) {
  std::error_code ec;
  for (fs::directory_iterator it(folder_of(final_path), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    char* rest = nullptr;
    const long pid = std::strtol(name.c_str() + prefix.size(), &rest, 10);
    if (*rest != '\0' || pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == -1 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove(it->path(), ignored);
    }
  }
}
}  // namespace

AtomicFile::AtomicFile(fs::path final_path) : final_(std::move(final_path)) {
  // A leading dot hides the half-written file; the pid keeps two writers apart.
  // Built by appending: GCC 12 warns falsely (-Wrestrict) about "." + std::string here.
  std::string prefix = ".";
  prefix += final_.filename().string();
  prefix += ".partial-";
  remove_leftovers(final_, prefix);
  temp_ = folder_of(final_) / (prefix + std::to_string(::getpid()));
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicFile::commit() {
  std::error_code ec;
  fs::rename(temp_, final_, ec);
  if (ec) throw IoError(final_.string() + " cannot be written: " + ec.message());
  committed_ = true;
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  AtomicFile out(path);
  std::FILE* f = std::fopen(out.temp_path().c_str(), "wb");
  if (!f) throw IoError(path.string() + " cannot be written: " + std::strerror(errno));
  const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0 &&
                       ::fsync(::fileno(f)) == 0;
  const int write_errno = errno;
  if (std::fclose(f) != 0 || !written) throw IoError(path.string() + " cannot be written: " + std::strerror(write_errno));
  out.commit();
}

void check_writable(const fs::path& path) {
  if (path.empty()) throw IoError("an output path is empty");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw IoError("output path " + path.string() + " is a folder, expected a file");
  const fs::path folder = folder_of(path);
  if (!fs::is_directory(folder, ec))
    throw IoError("cannot write " + path.string() + ": folder " + folder.string() + " does not exist");
  AtomicFile probe(path);
  std::FILE* f = std::fopen(probe.temp_path().c_str(), "wb");
  if (!f) throw IoError("cannot write " + path.string() + ": " + std::strerror(errno));
  std::fclose(f);
}

}  // namespace pronk::io
