#pragma once
// How deeply the arrays and objects of a JSON text nest, counted without parsing it.
// nlohmann parses any depth, but copying or comparing a value recurses once per level:
// 200000 '[' overflow the stack. Readers refuse deep texts before parsing them.
#include <cstddef>
#include <string_view>

namespace pronk::io {

// The deepest nesting of [ and { outside strings (0 for a bare number or string).
std::size_t json_nesting_depth(std::string_view text);

// Deeper than any file pronk writes (a preset nests 4 levels, a checkpoint 5).
inline constexpr std::size_t kMaxJsonDepth = 64;

}  // namespace pronk::io
