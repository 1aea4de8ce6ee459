// The value part of a scalar (src/hexapod/core/scalar_value.hpp): a double is itself, a Jet its
// value.
#include "hexapod/core/scalar_value.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

namespace hexapod::scalar_value_test {
namespace {

TEST(ScalarValue, DoubleFloatAndJet) {
  EXPECT_EQ(value_of(2.5), 2.5);
  EXPECT_EQ(value_of(2.5f), 2.5);
  ceres::Jet<double, 3> x(1.25, 1);
  EXPECT_EQ(value_of(x), 1.25);
  EXPECT_EQ(value_of(x * x + 1.0), 1.25 * 1.25 + 1.0);
}

}  // namespace
}  // namespace hexapod::scalar_value_test
