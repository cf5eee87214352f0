#pragma once
// Error messages that quote outside data (a preset's unknown key, the bytes a JSON parser
// stopped at, a URDF link's name) must stay one readable line: a key can hold a newline,
// an escape sequence or bytes that are not UTF-8, and a fuzzer finds all of them.
#include <cstddef>
#include <string>
#include <string_view>

namespace pronk::io {

// `message` with every control character (newline, tab, ESC, DEL) and every byte that is
// not part of valid UTF-8 written as \xNN, cut after about `max_chars` bytes with "...".
std::string one_line(std::string_view message, std::size_t max_chars = 300);

}  // namespace pronk::io
