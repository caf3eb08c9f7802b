#include "calibration/law_fit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/base/error.h"

namespace stitchsim::calibration {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// A curve of the law itself at parameters p, plus Gaussian noise of standard deviation noise.
ForceCurve LawCurve(NeedleLawKind kind, const NeedleLawGeometry& g, const double* p, double d_end,
                    int n, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> e(0.0, noise);
  ForceCurve c;
  c.source = "synthetic";
  for (int i = 0; i < n; ++i) {
    const double d = d_end * (i + 1) / n;
    c.displacement.push_back(d);
    c.force.push_back(LawForce(kind, g, p, d, nullptr) + (noise > 0.0 ? e(rng) : 0.0));
  }
  return c;
}

NeedleLawGeometry Blunt10() {
  NeedleLawGeometry g;
  g.thickness = 10e-3;  // push-out from d = H - sigma_c r / (2 f_shear) = 7.6 mm (p below)
  return g;
}

TEST(NeedleLaw, GradientIsTheDerivative) {
  const NeedleLawGeometry g = Blunt10();
  const double pb[3] = {0.4, 1.6, 0.5}, ps[3] = {0.5, 0.25, 1.6};
  for (NeedleLawKind kind : {NeedleLawKind::kBlunt, NeedleLawKind::kSharp}) {
    const double* p = kind == NeedleLawKind::kBlunt ? pb : ps;
    for (double d : {0.5e-3, 3e-3, 6.5e-3, 8e-3, 9.5e-3, 12e-3}) {
      double grad[3];
      LawForce(kind, g, p, d, grad);
      for (int k = 0; k < 3; ++k) {
        double q[3] = {p[0], p[1], p[2]};
        const double h = 1e-6;
        q[k] += h;
        const double fp = LawForce(kind, g, q, d, nullptr);
        q[k] -= 2 * h;
        const double fm = LawForce(kind, g, q, d, nullptr);
        EXPECT_NEAR(grad[k], (fp - fm) / (2 * h), 1e-6 * (std::abs(grad[k]) + 1.0))
            << "kind " << static_cast<int>(kind) << " d " << d << " k " << k;
      }
    }
  }
}

TEST(NeedleLawFit, ExactCurveGivesItsParametersBack) {
  const NeedleLawGeometry g = Blunt10();
  const double truth[3] = {0.4, 1.6, 0.5};
  const ForceCurve c = LawCurve(NeedleLawKind::kBlunt, g, truth, 9.8e-3, 50, 0.0, 1);
  const FitResult r =
      FitNeedleLaw(NeedleLawKind::kBlunt, g, c, DefaultLawParameters(NeedleLawKind::kBlunt));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.parameters[k].value, truth[k], 1e-7 * truth[k]);
  EXPECT_LT(r.rms, 1e-9);
  EXPECT_EQ(r.free.size(), 3u);
}

// The standard errors mean what they say: over many noisy copies of a curve, the true value
// lies within two reported standard errors in about 95 % of the fits (t distribution with
// n - p = 37 degrees of freedom: 94.7 %). 300 fits: binomial spread 1.3 %, bounds 3.5 spreads.
TEST(NeedleLawFit, StandardErrorsCoverTheTruth) {
  const NeedleLawGeometry g;  // the thesis's: R 1.5, L 6, H 30 mm
  const double truth[3] = {0.5, 0.25, 1.6};
  int inside = 0, total = 0;
  for (unsigned seed = 1; seed <= 150; ++seed) {
    const ForceCurve c = LawCurve(NeedleLawKind::kSharp, g, truth, 38e-3, 39, 1.0, seed);
    const FitResult r =
        FitNeedleLaw(NeedleLawKind::kSharp, g, c, DefaultLawParameters(NeedleLawKind::kSharp));
    ASSERT_EQ(r.free.size(), 2u);
    for (int k : r.free) {
      ++total;
      if (std::abs(r.parameters[k].value - truth[k]) < 2.0 * r.parameters[k].std_error) ++inside;
    }
  }
  const double share = static_cast<double>(inside) / total;
  EXPECT_GT(share, 0.90);
  EXPECT_LT(share, 0.99);
}

TEST(NeedleLawFit, SharpTipFrictionAndCrushingAreNotSeparable) {
  const NeedleLawGeometry g;
  const double truth[3] = {0.5, 0.25, 1.6};
  const ForceCurve c = LawCurve(NeedleLawKind::kSharp, g, truth, 38e-3, 39, 0.5, 7);
  std::vector<FitParameter> p = DefaultLawParameters(NeedleLawKind::kSharp);
  p[2].held = false;
  try {
    FitNeedleLaw(NeedleLawKind::kSharp, g, c, p);
    FAIL() << "a rank-deficient fit returned";
  } catch (const Error& e) {
    EXPECT_THAT(
        std::string(e.what()),
        AllOf(HasSubstr("rank deficient"), HasSubstr("mu_sigma_N1_MPa"), HasSubstr("sigma_c_MPa")));
  }
}

TEST(NeedleLawFit, BadParametersAreRefused) {
  const NeedleLawGeometry g;
  const double truth[3] = {0.5, 0.25, 1.6};
  const ForceCurve c = LawCurve(NeedleLawKind::kSharp, g, truth, 38e-3, 20, 0.5, 3);
  std::vector<FitParameter> p = DefaultLawParameters(NeedleLawKind::kSharp);
  p[0].start = 30.0;
  EXPECT_THAT([&] { FitNeedleLaw(NeedleLawKind::kSharp, g, c, p); },
              ::testing::ThrowsMessage<Error>(AllOf(HasSubstr("mu_sigma_N1_MPa"),
                                                    HasSubstr("start value 30"),
                                                    HasSubstr("outside its bounds [0, 20]"))));
  p = DefaultLawParameters(NeedleLawKind::kSharp);
  p[1].lower = 2.0;
  p[1].upper = 1.0;
  EXPECT_THAT([&] { FitNeedleLaw(NeedleLawKind::kSharp, g, c, p); },
              ::testing::ThrowsMessage<Error>(HasSubstr("lower bound 2 is not below")));
  p = DefaultLawParameters(NeedleLawKind::kSharp);
  for (FitParameter& q : p) q.held = true;
  EXPECT_THAT([&] { FitNeedleLaw(NeedleLawKind::kSharp, g, c, p); },
              ::testing::ThrowsMessage<Error>(HasSubstr("every parameter is held")));
  ForceCurve few = c;
  few.displacement.resize(3);
  few.force.resize(3);
  EXPECT_THAT(
      [&] {
        FitNeedleLaw(NeedleLawKind::kSharp, g, few, DefaultLawParameters(NeedleLawKind::kSharp));
      },
      ::testing::ThrowsMessage<Error>(HasSubstr("3 points for 2 fitted parameters")));
}

}  // namespace
}  // namespace stitchsim::calibration
