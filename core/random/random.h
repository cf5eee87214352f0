#pragma once
// A seeded random source whose output depends only on the seed, not on the standard
// library: std::normal_distribution is implementation-defined, so a CMA-ES run would
// differ between libstdc++ and libc++. xoshiro256** (Blackman & Vigna) seeded through
// splitmix64, and Marsaglia's polar method for normal deviates (it needs only +, *, /,
// sqrt and log). The whole state is four words plus the cached second deviate, so a
// checkpoint can store it and a restored run draws the same numbers.
#include <array>
#include <cstdint>

namespace pronk::random {

class Random {
 public:
  struct State {
    std::array<std::uint64_t, 4> words{};
    bool has_spare = false;
    double spare = 0.0;
    bool operator==(const State&) const = default;
  };

  explicit Random(std::uint64_t seed = 0);

  std::uint64_t next_u64();
  double uniform();   // in [0, 1), 53 random bits
  double normal();    // standard normal N(0, 1)

  const State& state() const { return state_; }
  void set_state(const State& s) { state_ = s; }

 private:
  State state_;
};

}  // namespace pronk::random
