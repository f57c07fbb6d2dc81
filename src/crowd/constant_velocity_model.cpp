#include "crowdwalk/crowd/constant_velocity_model.hpp"

#include <utility>

namespace crowdwalk::crowd {

ConstantVelocityModel::ConstantVelocityModel(Crowd crowd) : crowd_(std::move(crowd)) {
  people_.reserve(crowd_.people.size());
  reset();
}

void ConstantVelocityModel::reset() {
  time_ = 0.0;
  crowd_.state_at(0.0, people_);
}

void ConstantVelocityModel::advance(double t, const RobotAgent& /*robot*/) {
  time_ = t;
  crowd_.state_at(t, people_);
}

}  // namespace crowdwalk::crowd
