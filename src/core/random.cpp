#include "crowdwalk/core/random.hpp"

#include <cmath>
#include <numbers>

namespace crowdwalk {

double Random::normal() {
  // Box-Muller with u1 in (0, 1] so that log(u1) is finite.
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

Vector2 Random::uniform_in_disc(double radius) {
  // Area-uniform: r = R sqrt(u).
  const double r = radius * std::sqrt(uniform());
  const double angle = 2.0 * std::numbers::pi * uniform();
  return {r * std::cos(angle), r * std::sin(angle)};
}

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace crowdwalk
