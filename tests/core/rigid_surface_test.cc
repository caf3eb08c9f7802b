#include "core/contact/rigid_surface.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stitchsim {
namespace {

using Vec = RigidSurface::Vec;

TEST(CapsuleSurface, DistanceAndNormalOnTheSideAndOnTheRoundedEnd) {
  const CapsuleSurface die("die", {0, 0, -1}, {0, 0, 1}, 0.5, {0, 0, 0}, {});
  Vec n;
  EXPECT_NEAR(die.Distance({2.0, 0.0, 0.3}, &n), 1.5, 1e-15);
  EXPECT_NEAR(n[0], 1.0, 1e-15);
  // Beyond the end: the distance to the end point (a hemisphere, no edge).
  EXPECT_NEAR(die.Distance({0.0, 3.0, 5.0}, &n), 5.0 - 0.5, 1e-15);
  EXPECT_NEAR(n[1], 0.6, 1e-15);
  EXPECT_NEAR(n[2], 0.8, 1e-15);
  EXPECT_LT(die.Distance({0.1, 0.0, 0.0}, &n), 0.0);  // inside
}

TEST(CapsuleSurface, SegmentDeepestPointSlidesAlongTheSegment) {
  const CapsuleSurface die("die", {0, 0, -1}, {0, 0, 1}, 0.5, {0, 0, 0}, {});
  double s;
  Vec n;
  // A chord across the cylinder at distance 0.6 from the axis, from x = -1 to x = 3:
  // the closest point is at x = 0, i.e. s = 1/4.
  const double d = die.SegmentDistance({-1.0, 0.6, 0.2}, {3.0, 0.6, 0.2}, &s, &n);
  EXPECT_NEAR(s, 0.25, 1e-14);
  EXPECT_NEAR(d, 0.1, 1e-14);
  EXPECT_NEAR(n[1], 1.0, 1e-14);
  // A segment parallel to the axis: every point is as close; the first end is taken.
  EXPECT_NEAR(die.SegmentDistance({0.7, 0.0, -0.5}, {0.7, 0.0, 0.5}, &s, &n), 0.2, 1e-14);
}

TEST(PlaneSurface, SignedDistanceAndMotion) {
  const PlaneSurface floor("floor", {0, 1, 0}, {0, 2, 0}, {0, -0.5, 0},
                           {AmplitudeShape::kLinear, 0.0, 1.0});
  Vec n;
  EXPECT_NEAR(floor.Distance({5.0, 3.0, 1.0}, &n), 2.0, 1e-15);
  EXPECT_NEAR(n[1], 1.0, 1e-15);
  const Vec r = floor.Offset(0.5);
  EXPECT_NEAR(r[1], -0.25, 1e-15);
  double s;
  EXPECT_NEAR(floor.SegmentDistance({0, 1.5, 0}, {1, 0.5, 0}, &s, &n), -0.5, 1e-15);
  EXPECT_EQ(s, 1.0);
}

}  // namespace
}  // namespace stitchsim
