#include "calibration/minimize_1d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/base/error.h"

namespace stitchsim::calibration {
namespace {

// A parabola: the parabolic steps find its vertex exactly once three points are known, so
// Brent's method needs few evaluations beyond the golden-section start.
TEST(MinimizeOnInterval, FindsTheVertexOfAParabolaInAFewEvaluations) {
  int calls = 0;
  auto f = [&](double x) {
    ++calls;
    return 3.0 * (x - 0.7) * (x - 0.7) + 1.0;
  };
  const IntervalMinimum m = MinimizeOnInterval(f, -1.0, 3.0, 1.2, 1e-3, 50);
  EXPECT_TRUE(m.converged);
  EXPECT_NEAR(m.x, 0.7, 2e-3);  // located to within 2 tolerance
  EXPECT_NEAR(m.value, 1.0, 3.0 * 4e-6);
  EXPECT_EQ(m.evaluations, calls);
  EXPECT_LE(m.evaluations, 12);
  EXPECT_LE(m.width, 4e-3 + 1e-12);
}

// A minimum on a bound (a monotone function): the search ends within the tolerance of it.
TEST(MinimizeOnInterval, FindsAMinimumOnTheBound) {
  const IntervalMinimum lo =
      MinimizeOnInterval([](double x) { return x; }, 0.3, 2.5, 1.3, 0.01, 50);
  EXPECT_TRUE(lo.converged);
  EXPECT_GE(lo.x, 0.3);
  EXPECT_LE(lo.x, 0.3 + 0.02);
  const IntervalMinimum hi =
      MinimizeOnInterval([](double x) { return -x; }, 0.3, 2.5, 0.3, 0.01, 50);
  EXPECT_TRUE(hi.converged);
  EXPECT_LE(hi.x, 2.5);
  EXPECT_GE(hi.x, 2.5 - 0.02);
}

// Golden-section steps for what a parabola cannot fit: a kink, with a flat part beside it and a
// piecewise-constant jitter on top (as the deletion residual), and points that cannot be
// evaluated (+infinity). The answer is never worse than the start and lies at the kink to within
// the jitter's width.
TEST(MinimizeOnInterval, HandlesAKinkJitterAndFailedPoints) {
  auto f = [](double x) {
    if (x > 2.8) return std::numeric_limits<double>::infinity();
    const double jitter = 0.01 * std::floor(std::fmod(std::abs(x) * 37.0, 3.0));
    return std::max(0.0, 1.5 - x) * 0.1 + 5.0 * std::max(0.0, x - 1.5) + jitter;
  };
  const IntervalMinimum m = MinimizeOnInterval(f, -1.0, 3.0, 2.9, 0.01, 60);
  EXPECT_TRUE(std::isfinite(m.value));
  EXPECT_LE(m.value, f(1.5) + 0.03);  // within the jitter of the true minimum
  EXPECT_NEAR(m.x, 1.5, 0.35);        // the flat side costs 0.1 per unit: 0.3 is jitter-deep
}

// The cap: an answer after max_evaluations calls, marked not converged, no worse than the start.
TEST(MinimizeOnInterval, StopsAtTheEvaluationCapUnconverged) {
  int calls = 0;
  auto f = [&](double x) {
    ++calls;
    return std::cos(7.0 * x) + 0.1 * x;
  };
  const IntervalMinimum m = MinimizeOnInterval(f, 0.0, 10.0, 5.0, 1e-9, 4);
  EXPECT_EQ(calls, 4);
  EXPECT_EQ(m.evaluations, 4);
  EXPECT_FALSE(m.converged);
  EXPECT_LE(m.value, f(5.0));
  EXPECT_GT(m.width, 1e-6);
}

TEST(MinimizeOnInterval, RefusesBadInput) {
  auto f = [](double x) { return x * x; };
  EXPECT_THROW(MinimizeOnInterval(f, 1.0, 1.0, 1.0, 0.1, 10), Error);
  EXPECT_THROW(MinimizeOnInterval(f, 0.0, 1.0, 1.5, 0.1, 10), Error);
  EXPECT_THROW(MinimizeOnInterval(f, 0.0, 1.0, 0.5, 0.0, 10), Error);
  EXPECT_THROW(MinimizeOnInterval(f, 0.0, 1.0, 0.5, 0.1, 0), Error);
}

}  // namespace
}  // namespace stitchsim::calibration
