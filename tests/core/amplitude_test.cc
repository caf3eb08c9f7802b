#include "core/model/amplitude.h"

#include <gtest/gtest.h>

namespace stitchsim {
namespace {

TEST(Amplitude, SmoothStepHasZeroSlopeAtBothEndsAndHalfAtMidpoint) {
  const Amplitude a{AmplitudeShape::kSmoothStep, 1.0, 3.0};
  EXPECT_EQ(a.Value(0.5), 0.0);
  EXPECT_EQ(a.Value(3.5), 1.0);
  EXPECT_DOUBLE_EQ(a.Value(2.0), 0.5);  // xi = 1/2: (1/8)(10 - 7.5 + 1.5) = 1/2
  const double h = 1e-6;
  EXPECT_NEAR((a.Value(1.0 + h) - a.Value(1.0)) / h, 0.0, 1e-9);  // a'(xi) = 30 xi^2 (1-xi)^2
  EXPECT_NEAR((a.Value(3.0) - a.Value(3.0 - h)) / h, 0.0, 1e-9);
  EXPECT_NEAR((a.Value(2.0 + h) - a.Value(2.0 - h)) / (2 * h), 30.0 / 16.0 / 2.0, 1e-6);
}

TEST(Amplitude, LinearAndConstant) {
  const Amplitude lin{AmplitudeShape::kLinear, 0.0, 4.0};
  EXPECT_DOUBLE_EQ(lin.Value(1.0), 0.25);
  const Amplitude c{};
  EXPECT_EQ(c.Value(-1.0), 1.0);
  EXPECT_EQ(c.Value(10.0), 1.0);
}

}  // namespace
}  // namespace stitchsim
