#include "crowdwalk/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace crowdwalk {
namespace {

TEST(Error, RequireSizeSaysExpectedAndGot) {
  try {
    require_size("x", 3, 5);
    FAIL() << "no throw";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "x: expected 5, got 3");
  }
  EXPECT_NO_THROW(require_size("x", 4, 4));
}

TEST(Error, RequireAllFiniteNamesTheEntry) {
  Eigen::VectorXd v(3);
  v << 1.0, NAN, 2.0;
  try {
    require_all_finite("lower", v);
    FAIL() << "no throw";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "lower[1]: expected a finite number, got nan");
  }
}

TEST(Error, FormatDoubleRoundTrips) {
  const double value = 0.1 + 0.2;
  EXPECT_EQ(std::stod(format_double(value)), value);
}

}  // namespace
}  // namespace crowdwalk
