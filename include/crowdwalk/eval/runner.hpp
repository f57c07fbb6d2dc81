// The runner a sweep calls for each run: the closed-loop simulation behind an interface, so that
// the sweep machinery is tested with a fake and the simulation is plugged in by an adapter.
#pragma once

#include <functional>
#include <memory>

#include "crowdwalk/crowd/crowd.hpp"
#include "crowdwalk/eval/run_record.hpp"
#include "crowdwalk/eval/run_spec.hpp"

namespace crowdwalk::eval {

/// Runs one run. A sweep makes one runner per thread (never shared between threads); a runner may
/// keep buffers from one run to the next but its result must depend only on (spec, crowd).
class Runner {
 public:
  virtual ~Runner() = default;
  /// Called for every run of the sweep before the first one starts: throws crowdwalk::InvalidInput
  /// naming the setting when the run is impossible (e.g. a horizon that is not a multiple of T).
  virtual void check(const RunSpec& spec) const = 0;
  /// What runs: "sim" (the closed-loop simulation), "fake" (invented records, FakeRunner), …;
  /// recorded in the manifest, and a report refuses anything but "sim" unless asked.
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// The run on `crowd` (crowd `spec.crowd_index` of the (M, ṁˣ) set). Deterministic apart from
  /// the solver-time fields. Throws on bad input only; failures of the robot are outcomes.
  [[nodiscard]] virtual RunRecord run(const RunSpec& spec, const crowd::Crowd& crowd) = 0;
};

/// Makes a fresh runner; called once per worker thread, from the thread that starts the sweep.
using RunnerFactory = std::function<std::unique_ptr<Runner>()>;

}  // namespace crowdwalk::eval
