#include "render/atomic_file.h"

namespace pronk::render {

void AtomicFile::commit() {
  try {
    io::AtomicFile::commit();
  } catch (const io::IoError& e) {
    throw RenderError(e.what());
  }
}

void check_writable(const std::filesystem::path& path) {
  try {
    io::check_writable(path);
  } catch (const io::IoError& e) {
    throw RenderError(e.what());
  }
}

}  // namespace pronk::render
