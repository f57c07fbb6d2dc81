// Optimal Reciprocal Collision Avoidance (van den Berg, Guy, Lin, Manocha, "Reciprocal n-body
// collision avoidance", ISRR 2009, Springer 2011): the velocity obstacle truncated at the time
// horizon τ, the ORCA half-plane with the reciprocal share u/2, the 2-D program that picks the
// velocity closest to the preferred one, and the 3-D program when it is infeasible.
// Equations and choices: doc/crowd.md §10.
#pragma once

#include <vector>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/crowd/collision.hpp"
#include "crowdwalk/crowd/neighbour_grid.hpp"
#include "crowdwalk/crowd/steering.hpp"

namespace crowdwalk::crowd {

struct OrcaSettings {
  /// Neighbours farther than this [m] (centre to centre) are ignored.
  double neighbour_distance = 5.0;
  /// At most this many nearest neighbours enter a person's program.
  Index max_neighbours = 10;
  /// τ [s]: velocities that collide within τ are forbidden (the truncation of VO^τ).
  double time_horizon = 2.0;
  /// r [m] of a person (the robot's is d0/2).
  double radius = 0.25;
  /// v_max [m/s]: the velocity disc of the program.
  double max_speed = 2.0;
  /// A person's share of the avoidance of the robot [default 0.5: ORCA's reciprocal u/2, as if
  /// the robot avoided too]; 1: the person avoids the robot alone. Recorded people always get 1.
  double robot_share = 0.5;
  /// [rad] Each preferred velocity is turned clockwise by this angle (a slight keep-right) [default
  /// 0.02]: ORCA has no rule for exact symmetry, and two people exactly head-on brake along the
  /// line between them and stop face to face (doc/crowd.md §10); 0 gives the paper's ORCA.
  double keep_right = 0.02;

  template <class F>
  void visit(F&& f) {
    visit_fields(*this, f);
  }
  template <class F>
  void visit(F&& f) const {
    visit_fields(*this, f);
  }
  template <class S, class F>
  static void visit_fields(S& s, F& f) {
    f("neighbour_distance", s.neighbour_distance);
    f("max_neighbours", s.max_neighbours);
    f("time_horizon", s.time_horizon);
    f("radius", s.radius);
    f("max_speed", s.max_speed);
    f("robot_share", s.robot_share);
    f("keep_right", s.keep_right);
  }
  /// Throws crowdwalk::InvalidInput "<context>.<field>: expected …, got …".
  void validate(const std::string& context = "orca") const;
  bool operator==(const OrcaSettings&) const = default;
};

/// ORCA^τ_{A|B} (§IV of the paper) as the half-plane {v : normalᵀ v ≥ offset} of A's velocities.
/// p = p_B − p_A [m], v = v_A − v_B [m/s], r = r_A + r_B [m], own velocity v_A, share ∈ (0, 1]
/// (½ between two ORCA agents). u is the smallest change of v that leaves VO^τ_{A|B}
/// (the disc D(p/τ, r/τ) swept toward the origin: a truncated cone), n the outward normal of
/// VO^τ at v + u, and ORCA = {v′ : (v′ − (v_A + share·u))·n ≥ 0}. When the discs already overlap
/// (‖p‖ < r), the VO of one step dt [s] is used instead (the disc D(p/dt, r/dt)), which pushes
/// them apart within the step.
[[nodiscard]] HalfPlane orca_halfplane(const Vector2& relative_position, const Vector2& relative_velocity,
                                       double combined_radius, double time_horizon, double dt,
                                       const Vector2& own_velocity, double share);

/// The velocity program of one agent: the v with ‖v‖ ≤ max_speed closest to `preferred` that
/// satisfies every half-plane (the 2-D program, solved incrementally, exact). When there is none
/// (`feasible` false), the 3-D program: the v of the disc that minimises the largest violation
/// s = maxᵢ (offsetᵢ − normalᵢᵀ v), found by bisection on s to 1e-9 m/s with the 2-D program as
/// its feasibility test, then, at that s, the one closest to `preferred`.
struct OrcaSolution {
  Vector2 velocity = Vector2::Zero();
  bool feasible = true;
  double violation = 0.0;  ///< s [m/s], 0 when feasible
};
[[nodiscard]] OrcaSolution solve_orca_program(const std::vector<HalfPlane>& planes, const Vector2& preferred,
                                              double max_speed);

/// ORCA as a steering rule: each reactive agent's program over its nearest neighbours (a
/// NeighbourGrid), its preferred velocity turned by −keep_right, share ½ with reactive neighbours, robot_share with the robot, 1 with recorded
/// people.
class OrcaSteering final : public Steering {
 public:
  explicit OrcaSteering(const OrcaSettings& settings);
  [[nodiscard]] std::string_view name() const override { return "orca"; }
  void steer(const std::vector<Agent>& agents, double dt, std::vector<Vector2>& velocities) override;
  [[nodiscard]] const OrcaSettings& settings() const { return settings_; }
  /// Programs that were infeasible in the last steer() (3-D program used).
  [[nodiscard]] Index infeasible_programs() const { return infeasible_; }

 private:
  OrcaSettings settings_;
  NeighbourGrid grid_;
  std::vector<Vector2> positions_;
  std::vector<std::pair<double, Index>> neighbours_;
  std::vector<HalfPlane> planes_;
  double cos_ = 1.0, sin_ = 0.0;
  Index infeasible_ = 0;
};

}  // namespace crowdwalk::crowd
