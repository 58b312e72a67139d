#pragma once
// Internal deterministic random numbers. std::mt19937_64's sequence is fixed by the C++ standard;
// the normal deviates are our own Box-Muller so outputs do not depend on the standard library's
// distribution implementation (byte-identical outputs across toolchains).
#include <cmath>
#include <cstdint>
#include <random>

namespace bbx::sim::detail {

/// SplitMix64 finaliser: decorrelates seeds / counters.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Stream ids, so each noise source has its own sequence.
enum class Stream : std::uint64_t { gyro = 1, accel = 2, mag = 3, gyro_walk = 4, accel_walk = 5,
                                    gps = 6, motion = 7, vibration = 8 };

inline double unit_open(std::uint64_t bits) {  // (0, 1)
  return (static_cast<double>(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

class Rng {
 public:
  Rng(std::uint64_t seed, Stream stream)
      : engine_(mix64(seed ^ mix64(static_cast<std::uint64_t>(stream)))) {}
  double uniform() { return unit_open(engine_()); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    constexpr double two_pi = 6.283185307179586476925286766559;
    spare_ = r * std::sin(two_pi * u2);
    has_spare_ = true;
    return r * std::cos(two_pi * u2);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// Counter-based standard normal: the same (seed, stream, counter) always gives the same value,
/// independent of call order (used where the rig's read pattern must not change the noise).
inline double normal_at(std::uint64_t seed, Stream stream, std::uint64_t counter) {
  const std::uint64_t base = mix64(seed ^ mix64(static_cast<std::uint64_t>(stream)) ^ mix64(counter * 2 + 1));
  const double u1 = unit_open(mix64(base));
  const double u2 = unit_open(mix64(base + 0x632BE59BD9B4E019ull));
  constexpr double two_pi = 6.283185307179586476925286766559;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(two_pi * u2);
}

}  // namespace bbx::sim::detail
