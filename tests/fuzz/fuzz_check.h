#pragma once
// What every fuzz target shares: a failed expectation is a crash (libFuzzer keeps the
// input), and an error message must be one printable line a person can read.
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace pronk::fuzz {

[[noreturn]] inline void fail(const char* what, std::string_view detail = {}) {
  std::fprintf(stderr, "fuzz expectation failed: %s: %.*s\n", what, static_cast<int>(detail.size()), detail.data());
  std::abort();
}

inline void check(bool ok, const char* what, std::string_view detail = {}) {
  if (!ok) fail(what, detail);
}

// Whether `s` is UTF-8 (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF),
// written out here rather than taken from the code under test.
inline bool is_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const unsigned c = static_cast<unsigned char>(s[i]);
    const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    unsigned cp = n == 1 ? c : n == 2 ? c & 0x1f : n == 3 ? c & 0x0f : c & 0x07;
    for (std::size_t k = 1; k < n; ++k) {
      const unsigned b = static_cast<unsigned char>(s[i + k]);
      if ((b & 0xc0) != 0x80) return false;
      cp = (cp << 6) | (b & 0x3f);
    }
    const unsigned min[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < min[n] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
    i += n;
  }
  return true;
}

// One line (no control characters, no newline, UTF-8), starting with the source's name,
// and short enough to read: the contract of every reader's error messages.
inline void check_message(std::string_view message, std::string_view source) {
  check(message.starts_with(source), "error message does not start with the source", message);
  check(message.size() <= 400, "error message longer than 400 characters", message.substr(0, 400));
  for (const char c : message)
    check(static_cast<unsigned char>(c) >= 0x20 && c != 0x7f, "error message has a control character", message);
  check(is_utf8(message), "error message is not UTF-8", message);
}

}  // namespace pronk::fuzz
