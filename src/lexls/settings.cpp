#include "crowdwalk/lexls/settings.hpp"

#include <cmath>
#include <string>

#include "crowdwalk/core/error.hpp"

namespace crowdwalk::lexls {

void Settings::validate() const {
  const auto positive = [](const char* name, double value) {
    require(std::isfinite(value) && value > 0.0,
            std::string("lexls::Settings::") + name + ": expected a finite number > 0, got " + format_double(value));
  };
  positive("feasibility_tolerance", feasibility_tolerance);
  positive("dual_tolerance", dual_tolerance);
  positive("rank_tolerance", rank_tolerance);
  require(std::isfinite(step_regularization) && step_regularization >= 0.0 && step_regularization < 1e-3,
          "lexls::Settings::step_regularization: expected a number in [0, 1e-3), got " +
              format_double(step_regularization));
  require(iteration_limit_per_row >= 1, "lexls::Settings::iteration_limit_per_row: expected >= 1, got " +
                                            std::to_string(iteration_limit_per_row));
  require(degenerate_steps_before_bland >= 1, "lexls::Settings::degenerate_steps_before_bland: expected >= 1, got " +
                                                  std::to_string(degenerate_steps_before_bland));
  require(refactorization_period >= 1, "lexls::Settings::refactorization_period: expected >= 1, got " +
                                           std::to_string(refactorization_period));
  require(warm_start_rounds >= 1, "lexls::Settings::warm_start_rounds: expected >= 1, got " +
                                      std::to_string(warm_start_rounds));
  require(dual_probe_after >= 0, "lexls::Settings::dual_probe_after: expected >= 0, got " +
                                     std::to_string(dual_probe_after));
}

}  // namespace crowdwalk::lexls
