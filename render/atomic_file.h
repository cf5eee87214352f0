#pragma once
// Output files of the renderer (PNGs, videos) are written atomically with io::AtomicFile:
// under a hidden temporary name in the same folder, renamed onto the final path by
// commit(), removed if never committed. Here its failures are RenderErrors, which is what
// pronk render reports.
#include <filesystem>

#include "io/atomic_file.h"
#include "render/render_error.h"

namespace pronk::render {

class AtomicFile : public io::AtomicFile {
 public:
  using io::AtomicFile::AtomicFile;
  // Renames the temporary file onto the final path; throws RenderError if that fails.
  void commit();
};

// Throws RenderError with a clear message if `path` cannot be created: its folder is
// missing or not writable, or the path is a folder.
void check_writable(const std::filesystem::path& path);

}  // namespace pronk::render
