#include "crowdwalk/walking/preview.hpp"

#include <cmath>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/walking/format.hpp"

namespace crowdwalk::walking {

Eigen::Matrix3d transition_matrix(double T) {
  Eigen::Matrix3d A;
  A << 1.0, T, 0.5 * T * T, 0.0, 1.0, T, 0.0, 0.0, 1.0;
  return A;
}

Eigen::Vector3d input_vector(double T) { return {T * T * T / 6.0, 0.5 * T * T, T}; }

Eigen::RowVector3d output_row(Quantity q, double com_height, double gravity) {
  switch (q) {
    case Quantity::kPosition:
      return {1.0, 0.0, 0.0};
    case Quantity::kVelocity:
      return {0.0, 1.0, 0.0};
    case Quantity::kAcceleration:
      return {0.0, 0.0, 1.0};
    case Quantity::kCop:
      return {1.0, 0.0, -com_height / gravity};
    case Quantity::kCapturePoint:
      return {1.0, std::sqrt(com_height / gravity), 0.0};
  }
  return {0.0, 0.0, 0.0};
}

Preview::Preview(Index num_samples, double sampling_period, double com_height, double gravity)
    : num_samples_(num_samples), sampling_period_(sampling_period) {
  require(num_samples >= 1, "Preview: num_samples: expected >= 1, got " + std::to_string(num_samples));
  const auto positive = [](const char* name, double v) {
    require(std::isfinite(v) && v > 0.0,
            std::string("Preview: ") + name + ": expected a number > 0, got " + format_number(v));
  };
  positive("sampling_period", sampling_period);
  positive("com_height", com_height);
  positive("gravity", gravity);
  omega_ = std::sqrt(gravity / com_height);

  // State after i samples: x_i = Aⁱ x0 + Σ_{j<i} A^{i−1−j} B u_j. With k = i−1−j:
  //   Aᵏ = [[1, kT, k²T²/2], [0, 1, kT], [0, 0, 1]],
  //   AᵏB = [T³(1 + 3k + 3k²)/6, T²(1 + 2k)/2, T]  (closed forms, see doc/walking.md).
  const double T = sampling_period;
  const Index N = num_samples;
  RowMatrix state_free(3 * N, 3);  // rows 3(i−1)..3(i−1)+2: Aⁱ
  RowMatrix state_forced(3 * N, N);
  state_forced.setZero();
  for (Index i = 1; i <= N; ++i) {
    const double t = static_cast<double>(i) * T;
    state_free.block<3, 3>(3 * (i - 1), 0) << 1.0, t, 0.5 * t * t, 0.0, 1.0, t, 0.0, 0.0, 1.0;
    for (Index j = 0; j < i; ++j) {
      const auto k = static_cast<double>(i - 1 - j);
      state_forced(3 * (i - 1) + 0, j) = T * T * T * (1.0 + 3.0 * k + 3.0 * k * k) / 6.0;
      state_forced(3 * (i - 1) + 1, j) = T * T * (1.0 + 2.0 * k) / 2.0;
      state_forced(3 * (i - 1) + 2, j) = T;
    }
  }
  for (const Quantity q : kAllQuantities) {
    const Eigen::RowVector3d o = output_row(q, com_height, gravity);
    RowMatrix& P = P_[index(q)];
    RowMatrix& U = U_[index(q)];
    P.resize(N, 3);
    U.resize(N, N);
    for (Index i = 0; i < N; ++i) {
      P.row(i) = o * state_free.block<3, 3>(3 * i, 0);
      U.row(i) = o * state_forced.block(3 * i, 0, 3, N);
    }
  }
}

}  // namespace crowdwalk::walking
