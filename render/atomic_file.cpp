#include "render/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include "render/render_error.h"

namespace pronk::render {

namespace fs = std::filesystem;

static fs::path folder_of(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

AtomicFile::AtomicFile(fs::path final_path) : final_(std::move(final_path)) {
  // A leading dot hides the half-written file; the pid keeps two writers apart.
  temp_ = folder_of(final_) / ("." + final_.filename().string() + ".partial-" + std::to_string(::getpid()));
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
  if (ec) throw RenderError("could not move the finished file onto " + final_.string() + ": " + ec.message());
  committed_ = true;
}

void check_writable(const fs::path& path) {
  if (path.empty()) throw RenderError("an output path is empty");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw RenderError("output path " + path.string() + " is a folder, expected a file");
  const fs::path folder = folder_of(path);
  if (!fs::is_directory(folder, ec))
    throw RenderError("cannot write " + path.string() + ": folder " + folder.string() + " does not exist");
  AtomicFile probe(path);
  std::FILE* f = std::fopen(probe.temp_path().c_str(), "wb");
  if (!f) throw RenderError("cannot write " + path.string() + ": " + std::strerror(errno));
  std::fclose(f);
}

}  // namespace pronk::render
