// Ductile damage of the crushable foam (core/materials/ductile_damage.h through CrushableFoam):
// initiation, linear and exponential evolution, the fracture energy, deletion.
#include "core/materials/ductile_damage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/materials/crushable_foam.h"
#include "tests/core/foam_test_util.h"

namespace stitchsim::foam_test {
namespace {

// ---------------------------------------------------------------------------------------------
// Damage

CrushableFoamParameters DamagedFlatFoam(DuctileDamageParameters::Evolution ev, double d_max = 1) {
  // sigma0 = 1 MPa, eps_D = 0.5, G_f = 125 J/m^2: with L = 1 mm, u_f = 2 G_f / sigma0 = 0.25 mm
  // and u_f / L = 0.25 (numbers chosen to be exact in binary with steps of 1/1024).
  CrushableFoamParameters p = FlatFoam(1e6, 100e6);
  DuctileDamageParameters d;
  d.initiation_strain = 0.5;
  d.fracture_energy = 125.0;
  d.evolution = ev;
  d.max_degradation = d_max;
  p.damage = d;
  return p;
}

TEST(DuctileDamage, LinearStartsAtEpsDAndFailsAtEpsDPlusUfOverL) {
  // Oracle (uniaxial compression, perfectly plastic sigma0): D = 0 while PEEQ < eps_D,
  // D = L (PEEQ - eps_D) / u_f after (also inside the step that crosses eps_D), Failed exactly
  // when PEEQ >= eps_D + u_f / L = 0.75, stress (1 - D) sigma0; omega_D = PEEQ / eps_D;
  // sigma_y0 = sigma0. Steps of 0.0007 (not aligned with eps_D). Tolerance: round-off.
  const CrushableFoam m(DamagedFlatFoam(DuctileDamageParameters::Evolution::kLinear));
  Point pt(m);
  const double uf_over_l = 0.25, eps_d = 0.5;
  bool crossed_inside = false;
  for (int i = 0; i < 2000 && !m.Failed(pt.st.data()); ++i) {
    const double peeq_n = pt.st[CrushableFoam::kPeeq];
    pt.Step({-0.0007, 0, 0, 0, 0, 0});
    const double peeq = pt.st[CrushableFoam::kPeeq], dmg = pt.st[CrushableFoam::kDamage];
    EXPECT_NEAR(pt.st[CrushableFoam::kInitiation], peeq / eps_d, 1e-14);
    if (peeq < eps_d) {
      ASSERT_EQ(dmg, 0.0);
      continue;
    }
    if (peeq_n < eps_d) crossed_inside = peeq > eps_d + 1e-6;
    EXPECT_DOUBLE_EQ(pt.st[CrushableFoam::kYieldAtInitiation], 1e6);
    const double expect = std::min(1.0, (peeq - eps_d) / uf_over_l);
    ASSERT_NEAR(dmg, expect, 1e-12) << "PEEQ " << peeq;
    EXPECT_EQ(m.Failed(pt.st.data()), peeq >= eps_d + uf_over_l - 1e-12) << "PEEQ " << peeq;
    if (!m.Failed(pt.st.data())) {
      ASSERT_NEAR(-pt.s[0], (1.0 - dmg) * 1e6, 1e-6);
    }
  }
  EXPECT_TRUE(crossed_inside);
  ASSERT_TRUE(m.Failed(pt.st.data()));
  EXPECT_GE(pt.st[CrushableFoam::kPeeq], eps_d + uf_over_l - 1e-12);
  EXPECT_LT(pt.st[CrushableFoam::kPeeq], eps_d + uf_over_l + 0.0007 + 1e-12);
  // A failed point carries nothing and stays failed.
  const std::vector<double> st = pt.st;
  pt.Step({-0.01, 0.02, 0, 0.01, 0, 0});
  for (double x : pt.s) EXPECT_EQ(x, 0.0);
  EXPECT_EQ(pt.st, st);
}

// Work per unit volume integral sigma : deps (trapezoid) from the first yield to failure, minus
// the work up to initiation (elastic sigma0^2/2E and plastic sigma0 eps_D, perfectly plastic):
// what the damage dissipates.
double DamageWork(const CrushableFoam& m, double step, double length) {
  Point pt(m);
  pt.length = length;
  pt.Step({-1e6 / 100e6, 0, 0, 0, 0, 0});  // elastic, exactly to yield
  double work = 0.5 * 1e6 * 1e6 / 100e6;
  for (int i = 0; i < 100000 && !m.Failed(pt.st.data()); ++i) {
    const double s0 = pt.s[0];
    pt.Step({-step, 0, 0, 0, 0, 0});
    work += 0.5 * (s0 + pt.s[0]) * -step;
  }
  EXPECT_TRUE(m.Failed(pt.st.data()));
  return work - 0.5 * 1e6 * 1e6 / 100e6 - 1e6 * 0.5;
}

TEST(DuctileDamage, LinearDissipatesGfOverL) {
  // Oracle: past initiation the stress falls linearly from sigma_y0 to 0 over u_f / L of plastic
  // strain: the triangle 0.5 sigma_y0 u_f / L = G_f / L (= 125 / 1e-3 J/m^3). Steps of 1/1024
  // put initiation and failure on step boundaries, where the trapezoid rule is exact:
  // tolerance 1e-9 relative. With L = 2 mm the strain to failure halves, the energy per volume
  // halves (G_f / L).
  const CrushableFoam m(DamagedFlatFoam(DuctileDamageParameters::Evolution::kLinear));
  EXPECT_NEAR(DamageWork(m, 1.0 / 1024, 1e-3), 125.0 / 1e-3, 1e-9 * 125.0 / 1e-3);
  EXPECT_NEAR(DamageWork(m, 1.0 / 1024, 2e-3), 125.0 / 2e-3, 1e-9 * 125.0 / 2e-3);
}

TEST(DuctileDamage, ExponentialFollowsTheEnergyIntegral) {
  // Oracle: D = 1 - exp(-sigma0 u_pl / G_f) with u_pl = L (PEEQ - eps_D) (sigma_y = sigma0
  // constant), set to 1 at D >= 0.99, so the damage dissipates 0.99 G_f / L. Tolerance on D:
  // round-off; on the energy 1e-4 (trapezoid rule on the exponential with 1/1024 steps: error
  // ~ (step sigma0 L / G_f)^2 / 12 ~ 5e-6, plus the last step's jump from D = 0.99 to 1).
  const CrushableFoam m(DamagedFlatFoam(DuctileDamageParameters::Evolution::kExponential));
  Point pt(m);
  for (int i = 0; i < 3000 && !m.Failed(pt.st.data()); ++i) {
    pt.Step({-0.0007, 0, 0, 0, 0, 0});
    const double peeq = pt.st[CrushableFoam::kPeeq], dmg = pt.st[CrushableFoam::kDamage];
    if (peeq < 0.5) {
      ASSERT_EQ(dmg, 0.0);
      continue;
    }
    const double expect = 1.0 - std::exp(-1e6 * 1e-3 * (peeq - 0.5) / 125.0);
    ASSERT_NEAR(dmg, expect < 0.99 ? expect : 1.0, 1e-12) << "PEEQ " << peeq;
  }
  EXPECT_TRUE(m.Failed(pt.st.data()));
  EXPECT_NEAR(DamageWork(m, 1.0 / 1024, 1e-3), 0.99 * 125.0 / 1e-3, 1e-4 * 125.0 / 1e-3);
}

TEST(DuctileDamage, MaxDegradationBelowOneFailsThere) {
  // Oracle: with D_max = 0.6 the point fails when D reaches 0.6, i.e. at PEEQ = eps_D +
  // 0.6 u_f / L = 0.65 (steps of 1/1024: on a boundary), and its stress is 0 from then on.
  const CrushableFoam m(DamagedFlatFoam(DuctileDamageParameters::Evolution::kLinear, 0.6));
  Point pt(m);
  pt.Step({-0.01, 0, 0, 0, 0, 0});
  while (!m.Failed(pt.st.data())) pt.Step({-1.0 / 1024, 0, 0, 0, 0, 0});
  EXPECT_NEAR(pt.st[CrushableFoam::kPeeq], 0.65, 1.0 / 1024);
  EXPECT_DOUBLE_EQ(pt.st[CrushableFoam::kDamage], 0.6);
  for (double x : pt.s) EXPECT_EQ(x, 0.0);
}

TEST(DuctileDamage, DamagedPointKeepsItsEffectiveStress) {
  // The undamaged stress is recovered as stress / (1 - D): an elastic unloading step of a
  // damaged point changes the returned stress by (1 - D) C deps, and reloading returns to
  // (1 - D) sigma0 on the surface. Oracle: Hooke scaled by (1 - D); round-off.
  const CrushableFoam m(DamagedFlatFoam(DuctileDamageParameters::Evolution::kLinear));
  Point pt(m);
  for (int i = 0; i < 600; ++i) pt.Step({-1.0 / 1024, 0, 0, 0, 0, 0});
  const double dmg = pt.st[CrushableFoam::kDamage];
  ASSERT_GT(dmg, 0.1);
  ASSERT_LT(dmg, 0.9);
  const double s0 = pt.s[0];
  pt.Step({+1e-3, 0, 0, 0, 0, 0});  // unload: E = 100 MPa, nu = 0
  EXPECT_NEAR(pt.s[0], s0 + (1.0 - dmg) * 100e6 * 1e-3, 1e-6);
  EXPECT_EQ(pt.st[CrushableFoam::kDamage], dmg);
  pt.Step({-2e-3, 0, 0, 0, 0, 0});  // reload past the surface
  EXPECT_NEAR(-pt.s[0], (1.0 - pt.st[CrushableFoam::kDamage]) * 1e6, 1e-6);
}

}  // namespace
}  // namespace stitchsim::foam_test
