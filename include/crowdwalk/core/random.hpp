// Seeded, platform-independent random numbers. Every random draw in crowdwalk comes from a
// Random passed in explicitly, seeded from a recorded seed, so any run can be replayed.
// The standard library's distributions are implementation-defined; these are not.
#pragma once

#include <cstdint>
#include <random>

#include "crowdwalk/core/types.hpp"

namespace crowdwalk {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// Uniform double in [0, 1), from the top 53 bits of one 64-bit draw.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform double in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal by the Box-Muller transform (two uniforms per draw, no cached state).
  double normal();
  /// Normal with the given mean and standard deviation.
  double normal(double mean, double stddev) { return mean + stddev * normal(); }
  /// Uniform point in the closed disc of the given radius (radius 0 gives the origin).
  Vector2 uniform_in_disc(double radius);
  /// A 64-bit draw, e.g. to derive the seed of a sub-stream.
  std::uint64_t next_u64() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

/// Derives an independent seed for stream `stream` of a run with seed `seed` (SplitMix64).
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

}  // namespace crowdwalk
