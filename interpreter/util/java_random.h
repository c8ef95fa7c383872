// java.util.Random's generator (a 48-bit linear congruential one), so that a program that
// seeds it (.set_random_seed(S)) draws the numbers Jason draws for the same seed.
#pragma once

#include <cstdint>

namespace teamd {

class JavaRandom {
 public:
  explicit JavaRandom(std::int64_t seed = 0) { set_seed(seed); }

  // Random.setSeed: the seed scrambled with the multiplier, 48 bits kept.
  void set_seed(std::int64_t seed) {
    state_ = (static_cast<std::uint64_t>(seed) ^ multiplier) & mask;
  }

  // Random.next(bits): the top `bits` of the next 48-bit state (1 <= bits <= 32), as the
  // signed int Java returns.
  std::int32_t next(int bits) {
    state_ = (state_ * multiplier + addend) & mask;
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(state_ >> (48 - bits)));
  }

  // Random.nextDouble: 53 random bits in [0, 1).
  double next_double() {
    const auto high = static_cast<std::uint64_t>(next(26)) << 27;
    const auto low = static_cast<std::uint64_t>(next(27));
    return static_cast<double>(high + low) * 0x1.0p-53;
  }

  // Random.nextInt(bound), bound > 0: uniform in [0, bound), with Java's rejection of the
  // values that would bias it.
  std::int32_t next_int(std::int32_t bound) {
    std::int32_t r = next(31);
    const std::int32_t m = bound - 1;
    if ((bound & m) == 0)
      return static_cast<std::int32_t>((static_cast<std::int64_t>(bound) * r) >> 31);
    for (std::int32_t u = r;; u = next(31)) {
      r = u % bound;
      // Java's test `u - r + m < 0` relies on int overflow: the same in 64 bits.
      if (static_cast<std::int64_t>(u) - r + m <= INT32_MAX) return r;
    }
  }

 private:
  static constexpr std::uint64_t multiplier = 0x5DEECE66DULL;
  static constexpr std::uint64_t addend = 0xBULL;
  static constexpr std::uint64_t mask = (std::uint64_t{1} << 48) - 1;
  std::uint64_t state_ = 0;
};

}  // namespace teamd
