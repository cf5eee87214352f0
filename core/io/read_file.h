#pragma once
// Reading a whole file of outside data (a checkpoint, a history) with a size cap, so a
// wrong path (a folder, /dev/zero, a video) gives one line instead of filling the memory.
#include <cstddef>
#include <filesystem>
#include <string>

#include "io/atomic_file.h"

namespace pronk::io {

// The file's bytes. Throws IoError "<path>: <why>" if it is a folder, cannot be read, or
// holds more than `max_bytes` (then `what` says what the file should have been).
std::string read_file(const std::filesystem::path& path, std::size_t max_bytes, const std::string& what);

// The same for a text format whose cap is large (the history CSV's 4 GiB): a NUL byte
// ends the reading at once ("<path>: holds a NUL byte at byte N, expected a text <what>"),
// so /dev/zero or a video is refused in a moment instead of after gigabytes.
std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes, const std::string& what);

}  // namespace pronk::io
