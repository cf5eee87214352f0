#pragma once
// For the farm's own sources only: keeps oneTBB out of the public headers.
#include <tbb/global_control.h>

#include <cstddef>
#include <optional>

namespace pronk::parallel {

// Lets oneTBB run `threads` threads at once (its default pool has one less than the
// machine's cores) for as long as the returned object lives; nothing below the default.
inline std::optional<tbb::global_control> allow_parallelism(int threads) {
  const auto wanted = static_cast<std::size_t>(threads);
  if (wanted <= tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)) return std::nullopt;
  return std::optional<tbb::global_control>(std::in_place, tbb::global_control::max_allowed_parallelism, wanted);
}

}  // namespace pronk::parallel
