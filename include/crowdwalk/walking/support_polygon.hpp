// The support polygon of a single or double support, as up to three strips
// |u_r·(p − centre)| ≤ w_r: the rectangle of one foot, or the convex hull of both feet (5).
#pragma once

#include <array>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/walking/robot_state.hpp"

namespace crowdwalk::walking {

/// { p : |u_r·(p − centre)| ≤ w_r, r < num_strips } with unit normals u_r [m].
struct SupportPolygon {
  Vector2 centre{0.0, 0.0};
  std::array<Vector2, 3> normal{};
  std::array<double, 3> half_width{};
  Index num_strips = 0;

  /// max_r (|u_r·(p − centre)| − w_r), clipped at 0: how far p lies outside the strips [m]
  /// (for a rectangle, the larger of the two axis-wise distances).
  [[nodiscard]] double violation(const Vector2& p) const;
  [[nodiscard]] bool contains(const Vector2& p, double tolerance = 0.0) const { return violation(p) <= tolerance; }
};

/// The rectangle of `foot` (half sizes along its own axes): 2 strips, normals R(yaw)e_x, R(yaw)e_y.
[[nodiscard]] SupportPolygon foot_polygon(const Foot& foot, const Vector2& half_size);

/// Convex hull of two rectangles of the same size and yaw whose centres differ by d: the
/// Minkowski sum of a rectangle and the segment [a, b] (doc/walking.md): strips along the feet's
/// axes widened by |d_x|/2, |d_y|/2 (foot frame), plus, when d is along neither axis (by more
/// than 1e-9 m), the strip normal to d of half-width hx|n_x| + hy|n_y|. Throws
/// crowdwalk::InvalidInput when the yaws differ.
[[nodiscard]] SupportPolygon double_support_polygon(const Foot& a, const Foot& b, const Vector2& half_size);

/// The planar direction at angle θ, components below 1e-15 in magnitude set to exactly 0.
[[nodiscard]] Vector2 direction(double angle);

}  // namespace crowdwalk::walking
