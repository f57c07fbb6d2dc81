// The linear inverted pendulum with piecewise-constant CoM jerk, exactly discretized, and its
// condensed preview over N samples (formulation §1, paper eq. 4).
#pragma once

#include <array>
#include <cstdint>

#include "crowdwalk/core/types.hpp"

namespace crowdwalk::walking {

/// Per-axis state x = (c, ċ, c̈) [m, m/s, m/s²]; control u = CoM jerk [m/s³], constant over T.
using AxisState = Eigen::Vector3d;

/// Quantities that are affine in the stacked jerks over the horizon.
enum class Quantity : std::uint8_t {
  kPosition,      ///< c_i
  kVelocity,      ///< ċ_i
  kAcceleration,  ///< c̈_i
  kCop,           ///< p_i = c_i − (h/g) c̈_i (4)
  kCapturePoint,  ///< ξ_i = c_i + ċ_i / ω, ω = √(g/h)
};
inline constexpr std::array<Quantity, 5> kAllQuantities{
    Quantity::kPosition, Quantity::kVelocity, Quantity::kAcceleration, Quantity::kCop, Quantity::kCapturePoint};

/// x⁺ = A x + B u with A = [[1, T, T²/2], [0, 1, T], [0, 0, 1]] (3×3).
[[nodiscard]] Eigen::Matrix3d transition_matrix(double sampling_period);
/// B = [T³/6, T²/2, T]ᵀ (3).
[[nodiscard]] Eigen::Vector3d input_vector(double sampling_period);
/// The output row of a quantity on a state: q = o·x, e.g. CoP o = (1, 0, −h/g) (3).
[[nodiscard]] Eigen::RowVector3d output_row(Quantity q, double com_height, double gravity);

/// Condensed preview, one axis, samples i = 1..N after the current state x0:
/// q_i = P_q.row(i−1)·x0 + U_q.row(i−1)·u, with u = (u_0 … u_{N−1}) the jerks applied over
/// [t_j, t_{j+1}). P_q is (N × 3), U_q is (N × N) lower-triangular Toeplitz. The matrices do not
/// depend on the state: build once per (N, T, h, g). The leading N′ rows and columns are the
/// preview of a shorter horizon N′.
class Preview {
 public:
  /// Throws crowdwalk::InvalidInput unless num_samples ≥ 1 and T, h, g > 0 (finite).
  Preview(Index num_samples, double sampling_period, double com_height, double gravity);

  [[nodiscard]] Index num_samples() const { return num_samples_; }
  [[nodiscard]] double sampling_period() const { return sampling_period_; }
  [[nodiscard]] double omega() const { return omega_; }
  /// (N × 3) free response of q.
  [[nodiscard]] const RowMatrix& P(Quantity q) const { return P_[index(q)]; }
  /// (N × N) lower-triangular Toeplitz response of q to the jerks.
  [[nodiscard]] const RowMatrix& U(Quantity q) const { return U_[index(q)]; }

 private:
  static std::size_t index(Quantity q) { return static_cast<std::size_t>(q); }
  Index num_samples_;
  double sampling_period_;
  double omega_;
  std::array<RowMatrix, 5> P_;
  std::array<RowMatrix, 5> U_;
};

}  // namespace crowdwalk::walking
