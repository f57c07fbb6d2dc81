// A deterministic stand-in for the simulation: the record is a function of the run's settings
// and its crowd, shaped like the paper's results (failures rise with ṁˣ and the errors, the
// anticipation time is min(H, R/(ṁˣ + ċˣ_ref))). For tests of the sweep machinery and dry runs
// (`crowdwalk sweep --runner fake`); it does not simulate anything.
#pragma once

#include "crowdwalk/eval/runner.hpp"

namespace crowdwalk::eval {

class FakeRunner final : public Runner {
 public:
  /// `delay_ms` > 0 sleeps that long in every run (to test interruption and progress).
  explicit FakeRunner(double delay_ms = 0.0) : delay_ms_(delay_ms) {}

  /// Accepts every run of a validated sweep.
  void check(const RunSpec& spec) const override;
  /// "fake".
  [[nodiscard]] std::string_view name() const override { return "fake"; }
  /// Throws crowdwalk::InvalidInput when the crowd does not have spec.crowd_size people.
  [[nodiscard]] RunRecord run(const RunSpec& spec, const crowd::Crowd& crowd) override;

 private:
  double delay_ms_ = 0.0;
};

}  // namespace crowdwalk::eval
