// The paper's crowd model (§III-B): people walk at constant velocity and never react.
#pragma once

#include "crowdwalk/crowd/crowd.hpp"
#include "crowdwalk/crowd/crowd_model.hpp"

namespace crowdwalk::crowd {

/// m_k(t) = m_k + t·ṁ_k, computed from t itself (not accumulated), so that a run is bit for bit
/// the one of Crowd::state_at(t). The robot is ignored.
class ConstantVelocityModel final : public CrowdModel {
 public:
  explicit ConstantVelocityModel(Crowd crowd);

  [[nodiscard]] std::string_view name() const override { return "constant-velocity"; }
  void reset() override;
  void advance(double t, const RobotAgent& robot) override;

 private:
  Crowd crowd_;
};

}  // namespace crowdwalk::crowd
