// The sweep files shipped under scenarios/ load, expand to the number of runs their
// documentation states (doc/eval.md §10), and their base scenarios are accepted: a typo in one
// of them is caught here rather than after the first minutes of a sweep.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "crowdwalk/eval/grid.hpp"
#include "crowdwalk/eval/sim_runner.hpp"
#include "crowdwalk/eval/sweep_spec.hpp"

namespace crowdwalk::eval {
namespace {

std::filesystem::path shipped(const std::string& name) {
  return std::filesystem::path(CROWDWALK_SOURCE_DIR) / "scenarios" / name;
}

TEST(ShippedSweeps, LoadAndExpandToTheirDocumentedSize) {
  const struct {
    const char* file;
    std::size_t runs;
  } cases[] = {
      {"paper-tables.yaml", 3600},
      {"paper-fig4.yaml", 7200},
      {"d0-sensitivity.yaml", 1000},
      {"paper-tables-dmax06.yaml", 1800},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const SweepSpec spec = load_sweep(shipped(c.file));
    EXPECT_EQ(expand_grid(spec).size(), c.runs);
    EXPECT_NO_THROW((void)sweep_base_scenario(spec));
  }
}

TEST(ShippedSweeps, SmokeSweepIsSmall) {
  const SweepSpec spec = load_sweep(shipped("smoke-sweep.yaml"));
  EXPECT_GT(expand_grid(spec).size(), 0u);
  EXPECT_LE(expand_grid(spec).size(), 100u);  // the tests run it, several times
}

}  // namespace
}  // namespace crowdwalk::eval
