// ORCA against oracles that do not reuse its geometry: the half-plane's u is the shortest way out
// of VO^τ found by marching along rays with a time-to-collision test; the 2-D and 3-D programs
// against the enumeration of their candidate optima (KKT points); and the paper's behaviour: two
// agents head-on swap without overlap, N agents on a circle reach their antipodes without
// overlap in bounded time, a person avoids a robot it sees and walks through one it does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/crowd/orca.hpp"
#include "crowdwalk/crowd/reactive_crowd.hpp"

namespace crowdwalk::crowd {
namespace {

// Relative velocity w is in VO^τ when some t ∈ [0, τ] has ‖t·w − p‖ < r.
bool in_vo(const Vector2& w, const Vector2& p, double r, double tau) {
  const double w2 = w.squaredNorm();
  const double t = w2 > 0.0 ? std::clamp(w.dot(p) / w2, 0.0, tau) : 0.0;
  return (t * w - p).norm() < r;
}

// The distance from v to the nearest velocity of the other membership, by marching along 2000
// rays (step 1e-3) and bisecting the first change.
double distance_to_vo_boundary(const Vector2& v, const Vector2& p, double r, double tau, double max_distance) {
  const bool inside = in_vo(v, p, r, tau);
  double best = kInfinity;
  for (int k = 0; k < 2000; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / 2000.0;
    const Vector2 d(std::cos(angle), std::sin(angle));
    double lo = 0.0;
    for (double s = 1e-3; s <= std::min(best, max_distance); s += 1e-3) {
      if (in_vo(v + s * d, p, r, tau) != inside) {
        double hi = s;
        for (int i = 0; i < 50; ++i) {
          const double mid = 0.5 * (lo + hi);
          (in_vo(v + mid * d, p, r, tau) != inside ? hi : lo) = mid;
        }
        best = std::min(best, hi);
        break;
      }
      lo = s;
    }
  }
  return best;
}

TEST(Orca, HalfPlaneIsTheShortestWayOutOfTheTruncatedVelocityObstacle) {
  Random random(11);
  for (int trial = 0; trial < 25; ++trial) {
    const double r = random.uniform(0.3, 1.0);
    const double tau = random.uniform(0.5, 4.0);
    Vector2 p(random.uniform(-4.0, 4.0), random.uniform(-4.0, 4.0));
    if (p.norm() < r * 1.05) p *= (r * 1.5 / p.norm());  // not overlapping: the VO^τ case
    const Vector2 v(random.uniform(-2.0, 2.0), random.uniform(-2.0, 2.0));
    const Vector2 own(random.uniform(-1.0, 1.0), random.uniform(-1.0, 1.0));
    // With share 1 the plane's boundary goes through own + u: its distance from own is |u|·|n·û|.
    const HalfPlane h = orca_halfplane(p, v, r, tau, 0.1, own, 1.0);
    ASSERT_NEAR(h.normal.norm(), 1.0, 1e-12);
    const double u_along_n = h.offset - h.normal.dot(own);  // n·u
    // Marching stops a little beyond |n·u| (so a u that is too short shows as +∞, one too long
    // as a shorter distance found).
    const double expected = distance_to_vo_boundary(v, p, r, tau, std::abs(h.offset - h.normal.dot(own)) + 0.1);
    ASSERT_NEAR(std::abs(u_along_n), expected, 2e-3) << "trial " << trial;
    // u is along n (the nearest boundary point's normal): v + u is on the boundary, and
    // stepping further along n leaves (or stays out of) the VO.
    const Vector2 exit = v + u_along_n * h.normal;
    EXPECT_FALSE(in_vo(exit + 1e-6 * h.normal, p, r, tau)) << "trial " << trial;
    EXPECT_TRUE(in_vo(exit - 1e-6 * h.normal, p, r, tau)) << "trial " << trial;
    // The reciprocal share puts the boundary halfway.
    const HalfPlane half = orca_halfplane(p, v, r, tau, 0.1, own, 0.5);
    EXPECT_NEAR(half.offset - half.normal.dot(own), 0.5 * u_along_n, 1e-12);
  }
}

TEST(Orca, OverlappingAgentsArePushedApartWithinOneStep) {
  const Vector2 p(0.3, 0.0);  // B 0.3 m ahead, r = 0.5: overlapping
  const double dt = 0.1;
  const HalfPlane h = orca_halfplane(p, Vector2::Zero(), 0.5, 2.0, dt, Vector2::Zero(), 1.0);
  // The smallest relative velocity that separates them in dt: (r − ‖p‖)/dt away from B.
  EXPECT_NEAR(h.normal.x(), -1.0, 1e-12);
  EXPECT_NEAR(h.offset, (0.5 - 0.3) / dt, 1e-12);
}

// Candidate optima of min ‖v − pref‖ over the disc and the half-planes (nᵀv ≥ c − s): the
// clamped preferred velocity, projections on each line, line–line and line–circle intersections,
// the projection on the circle.
Vector2 brute_force_2d(const std::vector<HalfPlane>& planes, double shift, const Vector2& pref, double vmax,
                       bool& feasible) {
  std::vector<Vector2> candidates;
  candidates.push_back(pref.norm() > vmax ? Vector2(pref * (vmax / pref.norm())) : pref);
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const Vector2& n = planes[i].normal;
    const double c = planes[i].offset - shift;
    const Vector2 d(-n.y(), n.x());
    candidates.push_back(c * n + (pref - c * n).dot(d) * d);
    if (vmax * vmax >= c * c) {
      const double h = std::sqrt(vmax * vmax - c * c);
      candidates.push_back(c * n + h * d);
      candidates.push_back(c * n - h * d);
    }
    for (std::size_t j = i + 1; j < planes.size(); ++j) {
      Eigen::Matrix2d A;
      A << n.transpose(), planes[j].normal.transpose();
      if (std::abs(A.determinant()) < 1e-12) continue;
      candidates.push_back(A.inverse() * Vector2(c, planes[j].offset - shift));
    }
  }
  feasible = false;
  Vector2 best = Vector2::Zero();
  for (const Vector2& x : candidates) {
    bool ok = x.norm() <= vmax + 1e-9;
    for (const HalfPlane& h : planes) ok = ok && h.normal.dot(x) >= h.offset - shift - 1e-9;
    if (ok && (!feasible || (x - pref).norm() < (best - pref).norm())) {
      best = x;
      feasible = true;
    }
  }
  return best;
}

// The 3-D program's optimum value: min over the disc of maxᵢ (cᵢ − nᵢᵀv), from its candidates
// (three planes equal; two planes equal on the circle; the circle point of one plane).
double brute_force_violation(const std::vector<HalfPlane>& planes, double vmax) {
  const auto value = [&](const Vector2& v) {
    double s = -kInfinity;
    for (const HalfPlane& h : planes) s = std::max(s, h.offset - h.normal.dot(v));
    return s;
  };
  double best = kInfinity;
  const auto consider = [&](const Vector2& v) {
    if (v.norm() <= vmax + 1e-9) best = std::min(best, value(v));
  };
  const std::size_t n = planes.size();
  for (std::size_t i = 0; i < n; ++i) {
    consider(vmax * planes[i].normal);
    for (std::size_t j = i + 1; j < n; ++j) {
      // (nᵢ − nⱼ)ᵀv = cᵢ − cⱼ on the circle.
      const Vector2 m = planes[i].normal - planes[j].normal;
      const double c = planes[i].offset - planes[j].offset;
      if (m.norm() < 1e-12) continue;
      const Vector2 mn = m / m.norm();
      const double cn = c / m.norm();
      const Vector2 d(-mn.y(), mn.x());
      if (vmax * vmax >= cn * cn) {
        const double h = std::sqrt(vmax * vmax - cn * cn);
        consider(cn * mn + h * d);
        consider(cn * mn - h * d);
      }
      for (std::size_t k = j + 1; k < n; ++k) {
        Eigen::Matrix3d A;
        Eigen::Vector3d b;
        for (int row = 0; row < 3; ++row) {
          const HalfPlane& h = planes[row == 0 ? i : row == 1 ? j : k];
          A.row(row) << h.normal.x(), h.normal.y(), 1.0;  // nᵀv + s = c
          b(row) = h.offset;
        }
        if (std::abs(A.determinant()) < 1e-12) continue;
        const Eigen::Vector3d x = A.inverse() * b;
        consider(x.head<2>());
      }
    }
  }
  return best;
}

TEST(Orca, ProgramsMatchTheEnumerationOfTheirCandidateOptima) {
  Random random(5);
  int feasible_cases = 0, infeasible_cases = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int m = 1 + static_cast<int>(random.uniform() * 7);
    std::vector<HalfPlane> planes(static_cast<std::size_t>(m));
    for (HalfPlane& h : planes) {
      const double a = random.uniform(0.0, 2.0 * std::numbers::pi);
      h.normal = Vector2(std::cos(a), std::sin(a));
      h.offset = random.uniform(-1.5, 1.2);
    }
    const Vector2 pref(random.uniform(-2.5, 2.5), random.uniform(-2.5, 2.5));
    const double vmax = random.uniform(0.5, 2.0);
    bool feasible = false;
    const Vector2 expected = brute_force_2d(planes, 0.0, pref, vmax, feasible);
    const OrcaSolution s = solve_orca_program(planes, pref, vmax);
    ASSERT_EQ(s.feasible, feasible) << "trial " << trial;
    ASSERT_LE(s.velocity.norm(), vmax + 1e-9);
    if (feasible) {
      ++feasible_cases;
      ASSERT_NEAR((s.velocity - expected).norm(), 0.0, 1e-7) << "trial " << trial;
      EXPECT_EQ(s.violation, 0.0);
    } else {
      ++infeasible_cases;
      const double best = brute_force_violation(planes, vmax);
      ASSERT_NEAR(s.violation, best, 1e-7) << "trial " << trial;
      double achieved = -kInfinity;
      for (const HalfPlane& h : planes) achieved = std::max(achieved, h.offset - h.normal.dot(s.velocity));
      ASSERT_LE(achieved, best + 1e-7) << "trial " << trial;
    }
  }
  EXPECT_GT(feasible_cases, 500);
  EXPECT_GT(infeasible_cases, 200);
}

double min_pair_distance(const std::vector<Person>& people) {
  double d = kInfinity;
  for (std::size_t i = 0; i < people.size(); ++i) {
    for (std::size_t j = i + 1; j < people.size(); ++j) d = std::min(d, (people[i].position - people[j].position).norm());
  }
  return d;
}

// People with goals, each walking at `speed` toward its goal, ORCA steering, robot not seen.
ReactiveCrowd orca_crowd(const std::vector<Vector2>& starts, const std::vector<Vector2>& goals, double speed,
                         const OrcaSettings& settings) {
  Crowd crowd;
  std::vector<std::optional<Vector2>> g;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    crowd.people.push_back(Person{static_cast<Index>(k), starts[k], speed * (goals[k] - starts[k]).normalized()});
    g.emplace_back(goals[k]);
  }
  return ReactiveCrowd(crowd, std::make_unique<OrcaSteering>(settings), false, settings.radius, g);
}

// Runs until everybody is within `tolerance` of its goal; returns the time, or +∞ after t_max.
double run_to_goals(ReactiveCrowd& crowd, const std::vector<Vector2>& goals, double t_max, double tolerance,
                    double& min_distance) {
  min_distance = min_pair_distance(crowd.people());
  for (int k = 1; k * 0.1 <= t_max + 1e-9; ++k) {
    crowd.advance(0.1 * k, RobotAgent{Vector2(1e3, 1e3), Vector2::Zero(), 0.25});
    min_distance = std::min(min_distance, min_pair_distance(crowd.people()));
    bool arrived = true;
    for (std::size_t i = 0; i < goals.size(); ++i) arrived = arrived && (crowd.people()[i].position - goals[i]).norm() <= tolerance;
    if (arrived) return 0.1 * k;
  }
  return kInfinity;
}

TEST(Orca, TwoAgentsHeadOnSwapWithoutOverlap) {
  OrcaSettings settings{};
  const std::vector<Vector2> starts{{-5.0, 0.0}, {5.0, 0.0}}, goals{{5.0, 0.0}, {-5.0, 0.0}};
  ReactiveCrowd crowd = orca_crowd(starts, goals, 1.0, settings);
  double min_distance = 0.0;
  const double t = run_to_goals(crowd, goals, 30.0, 0.05, min_distance);
  EXPECT_LT(t, 15.0);  // 10 m at 1 m/s, plus the detour and the slowing within 1 m of the goal
  EXPECT_GE(min_distance, 2.0 * settings.radius - 1e-9);
  EXPECT_LT(min_distance, 2.0 * settings.radius + 0.2);  // they did have to avoid each other
  // Without the keep-right, exact symmetry: both brake on the line between them and never pass
  // (why keep_right exists), still without overlap.
  settings.keep_right = 0.0;
  ReactiveCrowd symmetric = orca_crowd(starts, goals, 1.0, settings);
  EXPECT_EQ(run_to_goals(symmetric, goals, 30.0, 0.05, min_distance), kInfinity);
  EXPECT_GE(min_distance, 2.0 * settings.radius - 1e-9);
  EXPECT_EQ(symmetric.people()[0].position.y(), 0.0);
}

TEST(Orca, AgentsOnACircleReachTheirAntipodesWithoutOverlapInBoundedTime) {
  for (const int n : {8, 20}) {
    OrcaSettings settings{};
    settings.radius = 0.3;
    std::vector<Vector2> starts, goals;
    const double R = 5.0;
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * std::numbers::pi * k / n;
      starts.emplace_back(R * std::cos(a), R * std::sin(a));
      goals.push_back(-starts.back());
    }
    ReactiveCrowd crowd = orca_crowd(starts, goals, 1.0, settings);
    double min_distance = 0.0;
    const double t = run_to_goals(crowd, goals, 90.0, 0.05, min_distance);
    EXPECT_LT(t, 60.0) << n << " agents";  // 10 m at 1 m/s, measured 14.4 s (8) and 38.7 s (20)
    EXPECT_GE(min_distance, 2.0 * settings.radius - 1e-6) << n << " agents";
    RecordProperty("circle_" + std::to_string(n) + "_time_s", std::to_string(t));
  }
}

TEST(Orca, APersonAvoidsARobotItSeesAndWalksThroughOneItDoesNot) {
  for (const bool sees : {true, false}) {
    OrcaSettings settings{};
    settings.robot_share = 1.0;  // the robot stands still: the person must do all the avoiding
    Crowd crowd;
    crowd.people.push_back(Person{0, Vector2(5.0, 0.0), Vector2(-1.0, 0.0)});
    ReactiveCrowd model(crowd, std::make_unique<OrcaSteering>(settings), sees, settings.radius);
    const RobotAgent robot{Vector2::Zero(), Vector2::Zero(), 0.25};
    double min_distance = kInfinity;
    for (int k = 1; k <= 100; ++k) {
      model.advance(0.1 * k, robot);
      min_distance = std::min(min_distance, model.people()[0].position.norm());
    }
    if (sees) {
      EXPECT_GE(min_distance, robot.radius + settings.radius - 1e-9);
      EXPECT_LT(model.people()[0].position.x(), -4.0);  // and walked on
    } else {
      EXPECT_LT(min_distance, 0.25);  // through the robot's disc (only keep_right's drift aside)
    }
  }
}

}  // namespace
}  // namespace crowdwalk::crowd
