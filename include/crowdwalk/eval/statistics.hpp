// The statistics of the evaluation's reports: Wilson score intervals for rates, the exact
// McNemar test for paired comparisons of strategies on the same crowds, medians and quantiles.
#pragma once

#include <cstdint>
#include <span>

#include "crowdwalk/core/types.hpp"

namespace crowdwalk::eval {

/// z of a two-sided 95 % interval: Φ⁻¹(0.975).
inline constexpr double kZ95 = 1.959963984540054;

/// A proportion k/n with its confidence interval [lower, upper] ⊂ [0, 1].
struct RateInterval {
  Index successes = 0;
  Index trials = 0;
  double rate = 0.0;  ///< k/n (0 when n = 0)
  double lower = 0.0;
  double upper = 1.0;  ///< n = 0 gives [0, 1]
};

/// The Wilson score interval (Wilson 1927, Newcombe 1998 method 3, no continuity correction):
/// centre (p̂ + z²/2n)/(1 + z²/n), half-width z/(1 + z²/n)·√(p̂(1 − p̂)/n + z²/4n²).
/// Throws crowdwalk::InvalidInput unless 0 ≤ k ≤ n and z > 0.
[[nodiscard]] RateInterval wilson_interval(Index successes, Index trials, double z = kZ95);

/// Two-sided exact McNemar p-value for the discordant counts b (A fails, B does not) and c (B
/// fails, A does not): min(1, 2·P[X ≤ min(b, c)]), X ~ Binomial(b + c, 1/2); 1 when b + c = 0.
/// Throws crowdwalk::InvalidInput for negative counts.
[[nodiscard]] double mcnemar_exact_p(Index b, Index c);

/// The median of `values` (mean of the two middle values for an even count); NaN when empty.
/// Sorts a copy.
[[nodiscard]] double median(std::span<const double> values);
/// The q-quantile (0 ≤ q ≤ 1) with linear interpolation between order statistics (type 7 of
/// Hyndman & Fan, numpy's default); NaN when empty.
[[nodiscard]] double quantile(std::span<const double> values, double q);

}  // namespace crowdwalk::eval
