#include "crowdwalk/sim/run_metrics.hpp"

namespace crowdwalk::sim {

bool RunMetrics::same_outcome(const RunMetrics& other) const {
  const auto without_timing = [](RunMetrics m) {
    std::size_t i = 0;
    m.visit([&](const char*, auto& field) {
      if (fields()[i++].kind == FieldKind::kTiming) field = std::decay_t<decltype(field)>{};
    });
    return m;
  };
  return without_timing(*this) == without_timing(other);
}

}  // namespace crowdwalk::sim
