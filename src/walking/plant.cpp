#include "crowdwalk/walking/plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/walking/preview.hpp"

namespace crowdwalk::walking {

std::string_view to_string(PlantMode mode) { return mode == PlantMode::kWalking ? "walking" : "standing"; }

Plant::Plant(const RobotSettings& robot)
    : robot_(robot),
      A_(transition_matrix(robot.sampling_period)),
      B_(input_vector(robot.sampling_period)),
      omega_(robot.omega()) {
  robot_.validate();
  reset(initial_state(robot_));
}

void Plant::reset(const RobotState& state) {
  require(state.gait.current_period >= 0, "Plant::reset: gait current_period: expected >= 0 (0: nominal), got " +
                                              std::to_string(state.gait.current_period));
  const Index L = state.gait.period_samples(robot_.samples_per_step());
  require(
      state.gait.phase >= 0 && state.gait.phase < L,
      "Plant::reset: gait phase: expected in [0, " + std::to_string(L) + "), got " + std::to_string(state.gait.phase));
  for (Index r = 0; r < 3; ++r) {
    for (Index a = 0; a < 2; ++a) require_finite("Plant::reset: CoM state", state.com(r, a));
  }
  state_ = state;
  mode_ = PlantMode::kWalking;
  held_cop_ = cop();
  steps_taken_ = 0;
}

double Plant::time() const { return static_cast<double>(state_.sample) * robot_.sampling_period; }

void Plant::advance(const Vector2& jerk, const Foot& landing) {
  if (mode_ != PlantMode::kWalking) throw std::logic_error("Plant::advance: the robot is standing");
  for (Index a = 0; a < 2; ++a) state_.com.col(a) = A_ * state_.com.col(a) + B_ * jerk[a];
  ++state_.sample;
  GaitState& gait = state_.gait;
  if (++gait.phase < gait.period_samples(robot_.samples_per_step())) return;
  gait.phase = 0;
  gait.current_period = 0;  // later periods are nominal until retimed
  if (gait.support == Support::kDouble) {
    gait.support = support_of(gait.first_support);
    return;
  }
  const Side lifted = gait.support == Support::kLeft ? Side::kRight : Side::kLeft;
  gait.foot(lifted) = landing;
  gait.support = support_of(lifted);
  ++steps_taken_;
}

void Plant::retime(Side first_support, Index current_period) {
  if (mode_ != PlantMode::kWalking) throw std::logic_error("Plant::retime: the robot is standing");
  GaitState& gait = state_.gait;
  require(current_period == 0 || (current_period > gait.phase && current_period <= kMaxStepSamples),
          "Plant::retime: current_period: expected 0 (nominal) or in (phase, " + std::to_string(kMaxStepSamples) +
              "] with phase " + std::to_string(gait.phase) + ", got " + std::to_string(current_period));
  require(current_period != 0 || gait.phase < robot_.samples_per_step(),
          "Plant::retime: current_period: the nominal period has ended at phase " + std::to_string(gait.phase));
  require(gait.support == Support::kDouble || first_support == gait.first_support,
          "Plant::retime: first_support: only a double support chooses its first foot");
  gait.first_support = first_support;
  gait.current_period = current_period;
}

void Plant::advance_standing() {
  if (mode_ != PlantMode::kStanding) throw std::logic_error("Plant::advance_standing: the robot is walking");
  // e = c − p: ë = ω² e. Split e = u + s into the divergent mode u = (e + ė/ω)/2 (∝ e^{ωt}; it is
  // ξ − p, zero since p is held at the capture point) and the decaying mode s = (e − ė/ω)/2
  // (∝ e^{−ωt}). Propagating both with cosh/sinh lets the rounding left in u grow by e^{ωT} ≈ 1.42
  // per period (a standing robot then falls after ~10 s), so only s is propagated: u is removed
  // exactly each period, e(T) = s e^{−ωT}, ė(T) = −ω s e^{−ωT}. The capture point stays on p.
  const double decay = std::exp(-omega_ * robot_.sampling_period);
  for (Index a = 0; a < 2; ++a) {
    const double e = state_.com(0, a) - held_cop_[a];
    const double de = state_.com(1, a);
    const double s = 0.5 * (e - de / omega_) * decay;
    state_.com(0, a) = held_cop_[a] + s;
    state_.com(1, a) = -omega_ * s;
    state_.com(2, a) = omega_ * omega_ * s;
  }
  ++state_.sample;
}

void Plant::stand(bool double_support) {
  if (mode_ == PlantMode::kStanding) return;
  if (double_support) state_.gait.support = Support::kDouble;
  held_cop_ = capture_point();
  for (Index a = 0; a < 2; ++a) state_.com(2, a) = omega_ * omega_ * (state_.com(0, a) - held_cop_[a]);
  mode_ = PlantMode::kStanding;
}

void Plant::resume() {
  if (mode_ == PlantMode::kWalking) return;
  GaitState& gait = state_.gait;
  if (gait.support != Support::kDouble) {
    gait.first_support = gait.support == Support::kLeft ? Side::kLeft : Side::kRight;
  } else {
    const Vector2 c = state_.com_position();
    const double left = (c - gait.foot(Side::kLeft).position).norm();
    const double right = (c - gait.foot(Side::kRight).position).norm();
    if (left < right) gait.first_support = Side::kLeft;
    if (right < left) gait.first_support = Side::kRight;
  }
  gait.support = Support::kDouble;
  gait.phase = 0;
  gait.current_period = 0;
  mode_ = PlantMode::kWalking;
}

Vector2 Plant::cop() const {
  if (mode_ == PlantMode::kStanding) return held_cop_;
  const double k = robot_.com_height / robot_.gravity;
  return state_.com.row(0).transpose() - k * state_.com.row(2).transpose();
}

Vector2 capture_point(const RobotState& state, double omega) {
  return state.com.row(0).transpose() + state.com.row(1).transpose() / omega;
}

SupportPolygon support_polygon(const GaitState& gait, const Vector2& half_size) {
  switch (gait.support) {
    case Support::kLeft:
      return foot_polygon(gait.foot(Side::kLeft), half_size);
    case Support::kRight:
      return foot_polygon(gait.foot(Side::kRight), half_size);
    case Support::kDouble:
      break;
  }
  return double_support_polygon(gait.feet[0], gait.feet[1], half_size);
}

Vector2 Plant::capture_point() const { return walking::capture_point(state_, omega_); }

SupportPolygon Plant::support_polygon() const { return walking::support_polygon(state_.gait, robot_.foot_half_size()); }

Vector2 Plant::support_centre() const {
  const GaitState& gait = state_.gait;
  switch (gait.support) {
    case Support::kLeft:
      return gait.foot(Side::kLeft).position;
    case Support::kRight:
      return gait.foot(Side::kRight).position;
    case Support::kDouble:
      break;
  }
  return 0.5 * (gait.feet[0].position + gait.feet[1].position);
}

PlantCheck Plant::check() const {
  PlantCheck out;
  out.cop_violation = support_polygon().violation(cop());
  const Vector2 c = state_.com_position();
  const GaitState& gait = state_.gait;
  double distance = 0.0;
  switch (gait.support) {
    case Support::kLeft:
      distance = (c - gait.foot(Side::kLeft).position).norm();
      break;
    case Support::kRight:
      distance = (c - gait.foot(Side::kRight).position).norm();
      break;
    case Support::kDouble:
      distance = std::min((c - gait.feet[0].position).norm(), (c - gait.feet[1].position).norm());
      break;
  }
  out.leg_excess = std::max(0.0, distance - robot_.leg_length);
  return out;
}

}  // namespace crowdwalk::walking
