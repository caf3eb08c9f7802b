#include "verification/oracles/catenary.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.h"

namespace stitchsim::oracles {
namespace {

// The inextensible catenary by an independent equation: with a = H / w and supports level,
// L0 = 2 a sinh(l / 2a) and the middle sag is a (cosh(l / 2a) - 1). Solved by bisection
// (2 a sinh(l / 2a) falls monotonically with a towards l).
double InextensibleParameter(double span, double length) {
  double lo = 1e-3 * span, hi = 1e3 * span;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (2.0 * mid * std::sinh(0.5 * span / mid) > length ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(ElasticCatenary, MeetsBothSupports) {
  const ElasticCatenary c = SolveElasticCatenary(0.8, 0.2, 1.0, 1.0, 20.0);
  EXPECT_NEAR(c.X(0.0), 0.0, 1e-15);
  EXPECT_NEAR(c.Z(0.0), 0.0, 1e-15);
  EXPECT_NEAR(c.X(1.0), 0.8, 1e-12);
  EXPECT_NEAR(c.Z(1.0), 0.2, 1e-12);
  EXPECT_GT(c.H, 0.0);
}

TEST(ElasticCatenary, InextensibleLimitIsTheClassicalCatenary) {
  // E A = 1e12 w L0: the stretch T / EA ~ 1e-12 changes H and the sag by ~1e-12 relative.
  const double l = 1.0, L0 = 1.2, w = 2.0;
  const ElasticCatenary c = SolveElasticCatenary(l, 0.0, L0, w, 1e12 * w * L0);
  const double a = InextensibleParameter(l, L0);
  EXPECT_NEAR(c.H, w * a, 1e-9 * w * a);
  EXPECT_NEAR(c.V, 0.5 * w * L0, 1e-12);  // symmetry: each support carries half the weight
  EXPECT_NEAR(-c.Z(0.5 * L0), a * (std::cosh(0.5 * l / a) - 1.0), 1e-9 * l);
  EXPECT_NEAR(c.X(0.5 * L0), 0.5 * l, 1e-12);
}

TEST(ElasticCatenary, InextensibleLimitWithUnequalSupports) {
  // L0^2 = h^2 + (2 a sinh(l / 2a))^2 for the inextensible catenary between unequal supports.
  const double l = 1.0, h = 0.3, L0 = 1.5, w = 1.0;
  const ElasticCatenary c = SolveElasticCatenary(l, h, L0, w, 1e12);
  const double a = c.H / w;
  const double chord = 2.0 * a * std::sinh(0.5 * l / a);
  EXPECT_NEAR(std::sqrt(h * h + chord * chord), L0, 1e-9 * L0);
}

TEST(ElasticCatenary, TautStringLimit) {
  // w -> 0: a straight string between A and B with T = E A (|AB| / L0 - 1); the sag below the
  // chord is the parabola q x (l - x) / (2 H), q = w L0 / l per horizontal length, to O(sag/l).
  const double l = 1.0, h = 0.5, ea = 1e5;
  const double chord = std::hypot(l, h), L0 = chord / (1.0 + 1e-3);
  const double T = ea * (chord / L0 - 1.0);  // 100 N
  const double w = 1e-3;                     // weight 1e-3 N against T = 100 N
  const ElasticCatenary c = SolveElasticCatenary(l, h, L0, w, ea);
  EXPECT_NEAR(c.Tension(0.5 * L0), T, 1e-6 * T);
  EXPECT_NEAR(c.H, T * l / chord, 1e-6 * T);
  // The support at A pulls the cable down towards itself: V = w L0 / 2 - T h / chord.
  EXPECT_NEAR(c.V, 0.5 * w * L0 - T * h / chord, 1e-6 * T);
  const double x = c.X(0.5 * L0);
  const double sag = h * x / l - c.Z(0.5 * L0);
  const double parabola = w * L0 / l * x * (l - x) / (2.0 * c.H);
  EXPECT_GT(sag, 0.0);
  EXPECT_NEAR(sag, parabola, 1e-3 * parabola);
}

TEST(ElasticCatenary, SatisfiesTheDifferentialEquation) {
  // dp/ds = (1 + T / EA) (H, w s - V) / T, by central differences (error ~ h^2 p''' ~ 1e-10).
  const ElasticCatenary c = SolveElasticCatenary(0.8, -0.1, 1.0, 1.0, 20.0);
  const double ds = 1e-5;
  for (double s : {0.1, 0.37, 0.5, 0.83}) {
    const double t = c.Tension(s), stretch = 1.0 + t / c.ea;
    EXPECT_NEAR((c.X(s + ds) - c.X(s - ds)) / (2 * ds), stretch * c.H / t, 1e-8);
    EXPECT_NEAR((c.Z(s + ds) - c.Z(s - ds)) / (2 * ds), stretch * (c.weight * s - c.V) / t, 1e-8);
  }
}

TEST(ElasticCatenary, MomentsAboutTheLeftSupportBalance) {
  // Forces on the cable: (-H, V) at A, (H, w L0 - V) at B = (l, h), weight w ds at x(s).
  // Moment about A (x F_z - z F_x): l (w L0 - V) - h H - int_0^L0 w x(s) ds = 0.
  const double l = 0.8, h = 0.2, L0 = 1.0, w = 1.0;
  const ElasticCatenary c = SolveElasticCatenary(l, h, L0, w, 20.0);
  const int n = 2000;  // Simpson: error ~ (L0 / n)^4 x'''' ~ 1e-14
  double integral = c.X(0.0) + c.X(L0);
  for (int i = 1; i < n; ++i) integral += (i % 2 ? 4.0 : 2.0) * c.X(L0 * i / n);
  integral *= L0 / (3.0 * n);
  const double moment = l * (w * L0 - c.V) - h * c.H - w * integral;
  EXPECT_NEAR(moment, 0.0, 1e-12 * w * L0 * l);
}

TEST(ElasticCatenary, StretchedLengthIsTheRestLengthPlusTheIntegralOfStrain) {
  // Arc length of p(s) over [0, L0] = L0 + int T / EA ds (both by quadrature of the closed form).
  const ElasticCatenary c = SolveElasticCatenary(0.8, 0.2, 1.0, 1.0, 20.0);
  const int n = 20000;
  double arc = 0.0, stretch = 0.0;
  for (int i = 0; i < n; ++i) {
    const double s0 = c.length * i / n, s1 = c.length * (i + 1) / n;
    arc += std::hypot(c.X(s1) - c.X(s0), c.Z(s1) - c.Z(s0));
    stretch += c.Tension(0.5 * (s0 + s1)) / c.ea * (s1 - s0);
  }
  EXPECT_NEAR(arc, c.length + stretch, 1e-8);
  EXPECT_GT(stretch, 0.01);  // the case is truly extensible (a few per cent)
}

TEST(ElasticCatenary, RefusesBadData) {
  EXPECT_THROW(SolveElasticCatenary(0.0, 0.0, 1.0, 1.0, 1.0), Error);
  EXPECT_THROW(SolveElasticCatenary(1.0, 0.0, 1.0, 0.0, 1.0), Error);
  EXPECT_THROW(SolveElasticCatenary(1.0, 0.0, 1.0, 1.0, -1.0), Error);
  EXPECT_THROW(SolveElasticCatenary(1.0, NAN, 1.0, 1.0, 1.0), Error);
}

}  // namespace
}  // namespace stitchsim::oracles
