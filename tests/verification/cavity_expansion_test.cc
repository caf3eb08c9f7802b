#include "verification/oracles/cavity_expansion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/base/error.h"
#include "core/materials/crushable_foam.h"
#include "tests/core/foam_test_util.h"
#include "verification/oracles/foam_uniaxial.h"

namespace stitchsim::oracles {
namespace {

using foam_test::FlatFoam;
using foam_test::Foam71;

CavityExpansionSpec Spec(double a0, int elements, int increments) {
  CavityExpansionSpec s;
  s.initial_radius = a0;
  s.final_radius = 1.5e-3;
  s.outer_radius = 7.5e-3;
  s.elements = elements;
  s.increments = increments;
  return s;
}

TEST(CavityExpansion, SmallExpansionIsLamesThickCylinder) {
  // Plane strain, u = A r + B / r with u(b) = 0 and u(a) = delta: B = delta a b^2 / (b^2 - a^2),
  // A = -B / b^2; p = -sigma_r(a) = 2 (lambda + G) B / b^2 + 2 G B / a^2.
  for (double nu : {0.0, 0.3}) {
    CrushableFoamParameters foam = Foam71(nu);
    CavityExpansionSpec s = Spec(1e-3, 400, 1);
    const double delta = 1e-9;  // hoop strain 1e-6 at the cavity
    s.final_radius = s.initial_radius + delta;
    const CavityExpansionResult r = ExpandCavity(foam, s);
    const double a = s.initial_radius, b = s.outer_radius, e = foam.youngs_modulus;
    const double g = e / (2 * (1 + nu)), lam = e * nu / ((1 + nu) * (1 - 2 * nu));
    const double big_b = delta * a * b * b / (b * b - a * a);
    const double p = 2 * (lam + g) * big_b / (b * b) + 2 * g * big_b / (a * a);
    // Lame's solution is the small-strain limit: the oracle's large-strain terms (log strain,
    // current geometry) differ from it by O(strain) = 1e-6 (measured 9.6e-7 for nu = 0, the
    // same with 100 to 1600 elements: the discrete reaction carries no discretisation error
    // here); round-off of the 1e-6 strains ~1e-10.
    EXPECT_NEAR(r.pressure.back() / p, 1.0, 2e-6) << "nu " << nu;
    EXPECT_EQ(r.plastic_radius, 0.0);
  }
}

TEST(CavityExpansion, SmallExpansionWithWallShearIsTheElasticAntiplaneSolution) {
  // With the wall traction c p (downward) the axial equilibrium gives tau(r) = c p a / r and,
  // elastic, dw/dr = tau / G: the wall moves w(a) = -(c p a / G) ln(b / a) (u(b) = w(b) = 0);
  // the radial problem is Lame's (the shear changes it only at second order in the strains).
  CrushableFoamParameters foam = Foam71(0.0);
  CavityExpansionSpec s = Spec(1e-3, 400, 1);
  s.final_radius = s.initial_radius + 1e-9;
  const double c = 0.3;
  s.wall_shear_ratio = [c](double) { return c; };
  s.body_shear_ratio = c;
  const CavityExpansionResult r = ExpandCavity(foam, s);
  const double a = s.initial_radius, b = s.outer_radius, g = foam.youngs_modulus / 2;
  const double p = r.pressure.back();
  EXPECT_NEAR(r.wall_axial_displacement / (-(c * p * a / g) * std::log(b / a)), 1.0, 1e-5);
  // tau at the first element's centre against c p a / r there.
  EXPECT_NEAR(r.tau_rz[0] / (c * p * a / r.centre[0]), 1.0, 1e-5);
}

TEST(CavityExpansion, WallShearRatioOfASlantedWallWithFriction) {
  // The normal pressure p on a wall of slope tan(phi) has the radial part p cos(phi) and the
  // axial part p sin(phi); friction mu p along the wall adds -mu p sin(phi) and mu p cos(phi).
  const double phi = 0.2, mu = 0.3;
  const double radial = std::cos(phi) - mu * std::sin(phi);
  const double axial = std::sin(phi) + mu * std::cos(phi);
  EXPECT_NEAR(WallShearRatio(std::tan(phi), mu), axial / radial, 1e-14);
  EXPECT_DOUBLE_EQ(WallShearRatio(0.0, mu), mu);
  EXPECT_THROW(WallShearRatio(4.0, 0.3), Error);
}

TEST(CavityExpansion, PointIntegrationFollowsTheUniaxialCurve) {
  // Axial compression with no lateral strain, nu = 0: the stress is uniaxial (plastic Poisson's
  // ratio 0) and follows sigma_c(eps_vol_pl) with eps_vol_pl the plastic axial strain.
  const CrushableFoamParameters foam = Foam71();
  double s[4] = {0, 0, 0, 0}, ev = 0.0;
  const int n = 400;
  const double total = 1.2;  // log strain
  for (int i = 0; i < n; ++i) {
    const double d[4] = {-total / n, 0.0, 0.0, 0.0};
    CavityFoamUpdate(foam, d, 0.0, s, &ev);
  }
  const double e = 1.0 - std::exp(-total);
  EXPECT_NEAR(-s[0] / FoamUniaxialStress(foam, e), 1.0, 1e-9);
  EXPECT_NEAR(s[1], 0.0, 1e-6);
  EXPECT_NEAR(s[2], 0.0, 1e-6);
  EXPECT_NEAR(ev, total - (-s[0]) / foam.youngs_modulus, 1e-9);
}

TEST(CavityExpansion, PointIntegrationAgreesWithTheCoresReturnMapping) {
  // The strain path of a cavity wall (hoop stretch, radial compression, eps_z = 0) with and
  // without the shear and spin of the needle's friction, in steps small enough that the
  // core's backward Euler with its Hughes-Winget rotation (first order in the step on a turning
  // path) and this forward integration of the Jaumann rate should agree to about the step:
  // 1e-4 of strain.
  const CrushableFoamParameters foam = Foam71();
  const CrushableFoam core(foam);
  for (double shear : {0.0, 1.0e-4}) {
    double s[4] = {0, 0, 0, 0}, ev = 0.0;
    double cs[6] = {0, 0, 0, 0, 0, 0};
    std::vector<double> st(core.num_state());
    core.InitState(st.data());
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const double x = static_cast<double>(i) / n;
      // dv_z/dr dt = 2 shear: strain shear, spin -shear (W_rz = -(dv_z/dr) dt / 2).
      const double d[4] = {-2.0e-4 * (1.0 + x), 1.0e-4 * (1.0 - 0.5 * x), 0.0, shear};
      CavityFoamUpdate(foam, d, -shear, s, &ev);
      // The core: stress rotated by Hughes-Winget R = (I - W/2)^-1 (I + W/2), then updated
      // (core order: rr, zz, tt, rz).
      const double w = -shear, c = (1.0 - 0.25 * w * w) / (1.0 + 0.25 * w * w),
                   sn = w / (1.0 + 0.25 * w * w);
      // R = [[c, sn], [-sn, c]] in (r, z): sigma' = R sigma R^T.
      const double rr = cs[0], zz = cs[1], rz = cs[3];
      cs[0] = c * c * rr + 2.0 * c * sn * rz + sn * sn * zz;
      cs[1] = sn * sn * rr - 2.0 * c * sn * rz + c * c * zz;
      cs[3] = -c * sn * rr + (c * c - sn * sn) * rz + c * sn * zz;
      const double d6[6] = {d[0], d[2], d[1], d[3], 0, 0};
      core.Update(1, d6, nullptr, cs, st.data());
    }
    EXPECT_NEAR(cs[0] / s[0], 1.0, 1e-3) << "shear " << shear;
    EXPECT_NEAR(cs[2] / s[1], 1.0, 1e-3) << "shear " << shear;
    EXPECT_NEAR(cs[1] - s[2], 0.0, 1e-3 * std::abs(s[0])) << "shear " << shear;
    EXPECT_NEAR(cs[3] - s[3], 0.0, 1e-3 * std::abs(s[0])) << "shear " << shear;
    EXPECT_NEAR(st[CrushableFoam::kEpsVolPl] / ev, 1.0, 1e-3) << "shear " << shear;
    if (shear > 0.0) {
      EXPECT_GT(std::abs(s[3]), 0.05 * std::abs(s[0]));  // the shear bites
    }
  }
}

TEST(CavityExpansion, ASpinAloneRotatesTheStressWithoutChangingItsInvariants) {
  const CrushableFoamParameters foam = Foam71();
  double s[4] = {-1.0e6, 0.2e6, 0.3e6, 0.4e6}, ev = 0.0;
  const double p0 = -(s[0] + s[1] + s[2]) / 3, zero[4] = {0, 0, 0, 0};
  for (int i = 0; i < 100; ++i) CavityFoamUpdate(foam, zero, 0.01, s, &ev);
  EXPECT_NEAR(-(s[0] + s[1] + s[2]) / 3, p0, 1e-6);
  // The in-plane stress rotated by 1 rad (100 x 0.01): its invariants (trace and determinant)
  // kept to RK4's error.
  EXPECT_NEAR(s[0] + s[2], -0.7e6, 1e-3);
  EXPECT_NEAR(s[0] * s[2] - s[3] * s[3], -1.0e6 * 0.3e6 - 0.4e6 * 0.4e6, 1e3);
  EXPECT_NEAR(s[1], 0.2e6, 1e-6);
}

TEST(CavityExpansion, ConvergesInElementsAndIncrementsAndItsWorkBalances) {
  const CrushableFoamParameters foam = Foam71();
  const CavityExpansionResult c = ExpandCavity(foam, Spec(0.375e-3, 50, 25));
  const CavityExpansionResult f = ExpandCavity(foam, Spec(0.375e-3, 100, 50));
  const CavityExpansionResult ff = ExpandCavity(foam, Spec(0.375e-3, 200, 100));
  const double sc0 = foam.hardening.sigma_c.front();
  std::printf(
      "p(R)/sigma_c0: %.6f %.6f %.6f; W(R): %.6f %.6f %.6f N; element work %.6f N; "
      "plastic radius %.3f mm; wall eps_vol_pl %.3f, lambda_r %.4f; Newton <= %d\n",
      c.pressure.back() / sc0, f.pressure.back() / sc0, ff.pressure.back() / sc0, c.work.back(),
      f.work.back(), ff.work.back(), ff.element_work, ff.plastic_radius * 1e3, ff.eps_vol_pl[0],
      ff.stretch_r[0], ff.max_newton_iterations);
  // Elements and increments halved together: the work converges at an order between the
  // increments' 1 and the elements' 2 (measured 1.31 here, 2.06 with 100 to 400 elements and 50
  // to 200 increments, where the element error dominates); the wall pressure, a local value,
  // scatters by about 2e-4 of itself with the increments (measured at 200
  // elements: 1.12458, 1.12452, 1.12429, 1.12432 sigma_c0 with 50 to 400 increments; the reaction
  // of the first node follows the path of one strongly compacted element), so it is asserted to
  // 5e-4.
  const double order =
      std::log2((f.work.back() - c.work.back()) / (ff.work.back() - f.work.back()));
  EXPECT_GT(order, 0.9);
  EXPECT_LT(order, 2.5);
  EXPECT_NEAR(ff.pressure.back() / f.pressure.back(), 1.0, 5e-4);
  // The external work (trapezoid of p over a) and the elements' stress work differ by the
  // increments' trapezoidal error (measured 2e-4 to 5e-4 of W).
  EXPECT_NEAR(ff.element_work / ff.work.back(), 1.0, 1e-3);
}

TEST(CavityExpansion, TheDefaultSubstepIsAsGoodAsAFiveTimesSmallerOne) {
  // RK4: the substep's error is fifth order; 5e-3 against 1e-3 of strain moved p(R) and W(R)
  // by 1e-6 and 2e-6 of themselves on 400 elements (the case's oracle), here on 100.
  const CrushableFoamParameters foam = Foam71();
  CavityExpansionSpec s = Spec(0.375e-3, 100, 50);
  const CavityExpansionResult coarse = ExpandCavity(foam, s);
  s.substep_strain = 1e-3;
  const CavityExpansionResult fine = ExpandCavity(foam, s);
  EXPECT_NEAR(coarse.pressure.back() / fine.pressure.back(), 1.0, 1e-5);
  EXPECT_NEAR(coarse.work.back() / fine.work.back(), 1.0, 1e-5);
}

TEST(CavityExpansion, RefusesBadInput) {
  const CrushableFoamParameters foam = Foam71();
  EXPECT_THROW(ExpandCavity(foam, Spec(0.0, 100, 10)), Error);
  EXPECT_THROW(ExpandCavity(foam, Spec(2e-3, 100, 10)), Error);
  EXPECT_THROW(ExpandCavity(foam, Spec(1e-3, 2, 10)), Error);
}

}  // namespace
}  // namespace stitchsim::oracles
