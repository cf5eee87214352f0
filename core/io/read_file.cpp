#include "io/read_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "io/one_line.h"

namespace pronk::io {

namespace {

std::string read_capped(const std::filesystem::path& path, std::size_t max_bytes, const std::string& what,
                        bool text_only) {
  const std::string source = one_line(path.string());
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError(source + ": is a directory, expected " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(source + ": cannot be read: " + std::strerror(errno));
  // In chunks up to the cap: the file may be a pipe or a device, whose size is not known.
  std::string text;
  static constexpr std::size_t kChunk = 1 << 16;
  std::string chunk(kChunk, '\0');
  while (in.read(chunk.data(), kChunk) || in.gcount() > 0) {
    const auto n = static_cast<std::size_t>(in.gcount());
    if (text_only)
      if (const void* nul = std::memchr(chunk.data(), '\0', n))
        throw IoError(source + ": holds a NUL byte at byte " +
                      std::to_string(text.size() + static_cast<std::size_t>(static_cast<const char*>(nul) - chunk.data())) +
                      ", expected a text " + what);
    text.append(chunk.data(), n);
    if (text.size() > max_bytes)
      throw IoError(source + ": is larger than " + std::to_string(max_bytes >> 20) + " MiB, more than any " + what);
  }
  if (in.bad()) throw IoError(source + ": cannot be read");
  return text;
}

}  // namespace

std::string read_file(const std::filesystem::path& path, std::size_t max_bytes, const std::string& what) {
  return read_capped(path, max_bytes, what, false);
}

std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes, const std::string& what) {
  return read_capped(path, max_bytes, what, true);
}

}  // namespace pronk::io
