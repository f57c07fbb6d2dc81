#include "crowdwalk/walking/support_schedule.hpp"

#include <string>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/walking/format.hpp"

namespace crowdwalk::walking {

SupportSchedule::SupportSchedule(Index max_samples, Index samples_per_step)
    : max_samples_(max_samples), samples_per_step_(samples_per_step) {
  if (!(max_samples >= 1)) {
    throw InvalidInput("SupportSchedule: max_samples: expected >= 1, got " + std::to_string(max_samples));
  }
  if (!(samples_per_step >= 1)) {
    throw InvalidInput("SupportSchedule: samples_per_step: expected >= 1, got " + std::to_string(samples_per_step));
  }
  // At most one interval per started period: the current one plus ⌈N/K⌉ + 1.
  intervals_.reserve(static_cast<std::size_t>(max_samples / samples_per_step + 3));
  interval_of_sample_.reserve(static_cast<std::size_t>(max_samples));
}

void SupportSchedule::build(const GaitState& gait, Index num_samples) {
  const Index K = samples_per_step_;
  if (!(num_samples >= 1 && num_samples <= max_samples_)) {
    throw InvalidInput("SupportSchedule: num_samples: expected in [1, " + std::to_string(max_samples_) + "], got " +
                       std::to_string(num_samples));
  }
  if (!(gait.phase >= 0 && gait.phase < K)) {
    throw InvalidInput("SupportSchedule: gait phase: expected in [0, " + std::to_string(K) + "), got " +
                       std::to_string(gait.phase));
  }
  if (gait.support == Support::kDouble) {
    if (!(gait.feet[0].yaw == gait.feet[1].yaw)) {
      throw InvalidInput("SupportSchedule: double support with feet of different yaw (" +
                         format_number(gait.feet[0].yaw) + ", " + format_number(gait.feet[1].yaw) +
                         ") is not supported: expected equal yaws");
    }
  }
  num_samples_ = num_samples;
  const Index last_period = (gait.phase + num_samples) / K;
  intervals_.clear();
  num_variables_ = 0;
  first_variable_interval_ = -1;

  Side next_side = gait.support == Support::kLeft ? Side::kRight : Side::kLeft;  // single support: alternate
  for (Index j = 0; j <= last_period; ++j) {
    SupportInterval s;
    s.first_sample = j == 0 ? 0 : j * K - gait.phase;
    s.last_sample = std::min(num_samples, (j + 1) * K - gait.phase - 1);
    if (j == 0) {
      s.kind = gait.support;
      if (gait.support == Support::kDouble) {
        s.feet = gait.feet;
        next_side = gait.first_support;
      } else {
        const Side side = gait.support == Support::kLeft ? Side::kLeft : Side::kRight;
        s.foot = gait.foot(side);
        next_side = other(side);
      }
    } else if (j == 1 && gait.support == Support::kDouble) {
      s.kind = support_of(next_side);
      s.foot = gait.foot(next_side);  // already on the ground: fixed
      next_side = other(next_side);
    } else {
      s.kind = support_of(next_side);
      s.variable = num_variables_++;
      s.foot = Foot{};  // yaw 0 [default]; the position is the decision variable
      if (first_variable_interval_ < 0) first_variable_interval_ = j;
      next_side = other(next_side);
    }
    intervals_.push_back(s);
  }
  if (first_variable_interval_ < 0) first_variable_interval_ = static_cast<Index>(intervals_.size());

  interval_of_sample_.resize(static_cast<std::size_t>(num_samples));
  for (Index i = 1; i <= num_samples; ++i) {
    interval_of_sample_[static_cast<std::size_t>(i - 1)] = (gait.phase + i) / K;
  }
}

}  // namespace crowdwalk::walking
