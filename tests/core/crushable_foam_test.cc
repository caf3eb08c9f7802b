// The crushable foam material point (core/materials/crushable_foam.h): yield surface, returns,
// flow, step-size independence, input validation.
#include "core/materials/crushable_foam.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/materials/foam_curve.h"
#include "tests/core/foam_test_util.h"

namespace stitchsim::foam_test {
namespace {

// ---------------------------------------------------------------------------------------------
// Yield surface

TEST(CrushableFoam, AlphaForKOneKtPointOneIsThreeOverSqrt2p6) {
  // Oracle: alpha = 3k / sqrt((3kt + k)(3 - k)) = 3 / sqrt(1.3 * 2) = 3 / sqrt(2.6) (THEORY.md,
  // quoted); tolerance: a few roundings of the same expression.
  const CrushableFoam m(Foam71());
  EXPECT_NEAR(m.alpha(), 3.0 / std::sqrt(2.6), 4e-16 * m.alpha());
  EXPECT_NEAR(m.alpha(), 1.8605, 1e-4);
  EXPECT_DOUBLE_EQ(m.pc0(), 1.6e6);  // pc0 = sigma_c0 / k
  EXPECT_DOUBLE_EQ(m.pt(), 0.16e6);  // pt = kt pc0
}

TEST(CrushableFoam, PcFormulaPutsTheUniaxialPointOnTheEllipse) {
  // Oracle: the uniaxial compression state sigma = diag(-sigma_c, 0, 0) (p = sigma_c/3,
  // q = sigma_c) has F = 0 for pc = PcOfSigmaC(sigma_c), for any sigma_c and any (k, kt), and
  // PcOfSigmaC(sigma_c0) = pc0 (the definition of alpha). Tolerance: round-off of F/B.
  for (const auto& [k, kt] :
       std::vector<std::pair<double, double>>{{1.0, 0.1}, {0.5, 0.0}, {2.5, 1.0}, {1.7, 0.05}}) {
    CrushableFoamParameters p = Foam71();
    p.k = k;
    p.kt = kt;
    const CrushableFoam m(p);
    EXPECT_NEAR(m.PcOfSigmaC(1.6e6), 1.6e6 / k, 1e-14 * 1.6e6 / k) << "k " << k;
    for (double sc : {0.3e6, 1.6e6, 3.2e6, 50e6}) {
      const double s[6] = {-sc, 0, 0, 0, 0, 0};
      EXPECT_NEAR(m.NormalizedYield(s, m.PcOfSigmaC(sc)), 0.0, 1e-14)
          << "k " << k << " kt " << kt << " sigma_c " << sc;
      // And the hydrostatic points p = pc and p = -pt are on it too.
      const double pc = m.PcOfSigmaC(sc);
      const double h1[6] = {-pc, -pc, -pc, 0, 0, 0}, h2[6] = {m.pt(), m.pt(), m.pt(), 0, 0, 0};
      EXPECT_NEAR(m.NormalizedYield(h1, pc), 0.0, 1e-14);
      EXPECT_NEAR(m.NormalizedYield(h2, pc), 0.0, 1e-14);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Stress paths

TEST(CrushableFoam, UniaxialCompressionReproducesTheInputCurveTo80Percent) {
  // nu = 0 and plastic Poisson's ratio 0: straining along xx only keeps the lateral stresses 0,
  // so this IS uniaxial stress (checked), and the lateral plastic strains stay 0 (checked).
  // Oracle 1: sigma_xx = -sigma_c(eps_vol_pl) and PEEQ = eps_vol_pl = axial plastic strain at
  // every step, to round-off (1e-10 relative; the return is exact on this path).
  const CrushableFoamParameters par = Foam71();
  const CrushableFoam m(par);
  Point pt(m);
  const double e_max = 0.80, true_max = std::log(1.0 / (1.0 - e_max));
  const int n = 4000;
  const double de = -true_max / n;
  double eps_pl_axial = 0.0;
  double worst_lateral = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double s0[6] = {pt.s[0], pt.s[1], pt.s[2], pt.s[3], pt.s[4], pt.s[5]};
    pt.Step({de, 0, 0, 0, 0, 0});
    double ds[6], del[6];
    for (int k = 0; k < 6; ++k) ds[k] = pt.s[k] - s0[k];
    Compliance(par.youngs_modulus, 0.0, ds, del);
    eps_pl_axial += de - del[0];
    worst_lateral = std::max({worst_lateral, std::fabs(del[1]), std::fabs(del[2])});
    ASSERT_LE(std::fabs(pt.s[1]) + std::fabs(pt.s[2]), 1e-9 * std::fabs(pt.s[0])) << i;
    const double ev = pt.st[CrushableFoam::kEpsVolPl];
    if (ev > 0.0) {
      ASSERT_NEAR(-pt.s[0], par.hardening.Evaluate(ev), 1e-10 * -pt.s[0]) << i;
      ASSERT_NEAR(pt.st[CrushableFoam::kPeeq], ev, 1e-10 * ev) << i;
      ASSERT_NEAR(-eps_pl_axial, ev, 1e-9 * ev) << i;
    }
  }
  EXPECT_LT(worst_lateral, 1e-15);  // lateral plastic strain increments (= -lateral elastic)

  // Oracle 2, in the engineering plane: the model law s(e) the table was built from. The
  // table's Eq. 6.3 subtracts the constant sigma_c0/E, the material the actual sigma/E, so the
  // response lags the input by (sigma - sigma_c0)/E of strain; where the curve steepens this is
  // visible. Reference response: the root of sigma = sigma_c(ln(1/(1-e)) - sigma/E) (bisection
  // on the table). Checks: the response equals that root (1e-9); it is within 0.5 % of s(e) up
  // to e = 0.75; at 0.80 it lies below s(e) by the Eq. 6.3 lag (here 1.1 %, not a solver error).
  const FoamCurveLaw law = Law71();
  const double b = FoamDensificationCoefficient(law);
  Point q(m);
  double e_done = 0.0;
  for (double e : {0.10, 0.30, 0.50, 0.60, 0.70, 0.75, 0.80}) {
    const int steps = 400;
    const double d = -(std::log(1.0 / (1.0 - e)) - std::log(1.0 / (1.0 - e_done))) / steps;
    for (int i = 0; i < steps; ++i) q.Step({d, 0, 0, 0, 0, 0});
    e_done = e;
    const double total = std::log(1.0 / (1.0 - e));
    double lo = 0.0, hi = 100e6;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (mid < par.hardening.Evaluate(total - mid / law.youngs_modulus) ? lo : hi) = mid;
    }
    const double response = -q.s[0], law_s = FoamEngineeringStress(law, b, e);
    EXPECT_NEAR(response, lo, 1e-9 * lo) << "e " << e;
    if (e <= 0.75) {
      EXPECT_NEAR(response / law_s, 1.0, 5e-3) << "e " << e;
    }
    if (e == 0.80) {
      EXPECT_LT(response, law_s);
      EXPECT_NEAR(response / law_s, 1.0 - 0.0113, 1e-3);
    }
  }
}

TEST(CrushableFoam, HydrostaticCompressionYieldsAtPc0) {
  // Oracle: pc0 = sigma_c0 / k. Elastic steps (no compaction) never exceed pc0; the first
  // compacting step lands at p = pc(eps_vol_pl) within pc0 + (slope of one step's compaction);
  // from then on p = pc(eps_vol_pl) to round-off. nu = 0.3 (not the radial special case).
  const CrushableFoamParameters par = Foam71(0.3);
  const CrushableFoam m(par);
  Point pt(m);
  const double d = -2e-5;
  bool yielded = false;
  for (int i = 0; i < 3000; ++i) {
    pt.Step({d, d, d, 0, 0, 0});
    const double ev = pt.st[CrushableFoam::kEpsVolPl];
    EXPECT_NEAR(pt.q(), 0.0, 1e-9 * pt.p());
    if (ev == 0.0) {
      ASSERT_FALSE(yielded);
      ASSERT_LE(pt.p(), m.pc0() * (1 + 1e-14));
      continue;
    }
    if (!yielded) {
      EXPECT_GE(pt.p(), m.pc0() * (1 - 1e-14));
      EXPECT_LE(pt.p(), m.pc0() * (1 + 1e-4));
      // The elastic range: p reached pc0 after pc0 / (3 K |d|) steps.
      EXPECT_EQ(i, static_cast<int>(std::ceil(m.pc0() / (3.0 * m.bulk_modulus() * -d))) - 1);
      yielded = true;
    }
    ASSERT_NEAR(pt.p(), m.PcOfSigmaC(par.hardening.Evaluate(ev)), 1e-11 * pt.p());
  }
  EXPECT_TRUE(yielded);
}

TEST(CrushableFoam, HydrostaticTensionYieldsAtPtAndStaysPerfectlyPlastic) {
  // Oracle: the tension apex p = -pt = -kt pc0 is fixed (pt does not harden, pc does not
  // soften below pc0): after yield p = -pt to round-off for every further step, large ones
  // included, q = 0, and the foam dilates (eps_vol_pl < 0) while PEEQ grows. Also after a
  // hydrostatic pre-compaction (pc > pc0) the apex stays at -pt.
  for (bool precompact : {false, true}) {
    const CrushableFoam m(Foam71(0.2));
    Point pt(m);
    if (precompact) {
      for (int i = 0; i < 50; ++i) pt.Step({-0.01, -0.01, -0.01, 0, 0, 0});
      ASSERT_GT(pt.st[CrushableFoam::kPc], 1.3 * m.pc0());
    }
    const double ev0 = pt.st[CrushableFoam::kEpsVolPl];
    int plastic = 0;
    for (int i = 0; i < 200; ++i) {
      const double d = i < 100 ? 1e-4 : 0.02;
      const double peeq = pt.st[CrushableFoam::kPeeq];
      pt.Step({d, d, d, 0, 0, 0});
      if (pt.st[CrushableFoam::kPeeq] == peeq) continue;
      ++plastic;
      ASSERT_NEAR(pt.p(), -m.pt(), 1e-10 * m.pt()) << i;  // |F|/B < 1e-12 of the return
      ASSERT_NEAR(pt.q(), 0.0, 1e-9 * m.pt());
      ASSERT_LT(pt.st[CrushableFoam::kEpsVolPl], ev0);
      ASSERT_NEAR(pt.Yield(), 0.0, 1e-12);
    }
    EXPECT_GE(plastic, 100);
  }
}

TEST(CrushableFoam, PureShearYieldsAtAlphaSqrtPcPt) {
  // Oracle: at p = 0 the ellipse has q^2 = alpha^2 pc pt (phi = q^2 + alpha^2 (p - pc)(p + pt)).
  // Pure shear keeps p = 0 (no volumetric flow at p = 0: eps_vol_pl and pc stay), so it is
  // perfectly plastic at that q. Tolerance: round-off.
  const CrushableFoam m(Foam71(0.25));
  Point pt(m);
  const double qy = m.alpha() * std::sqrt(m.pc0() * m.pt());
  int plastic = 0;
  for (int i = 0; i < 400; ++i) {
    pt.Step({0, 0, 0, i < 200 ? 1e-4 : 3e-3, 0, 0});
    if (pt.st[CrushableFoam::kPeeq] == 0.0) {
      ASSERT_LE(pt.q(), qy * (1 + 1e-14));
      continue;
    }
    ++plastic;
    ASSERT_NEAR(pt.q(), qy, 1e-12 * qy) << i;
    ASSERT_NEAR(pt.p(), 0.0, 1e-9 * qy);
    ASSERT_EQ(pt.st[CrushableFoam::kEpsVolPl], 0.0);
  }
  EXPECT_GT(plastic, 300);
}

TEST(CrushableFoam, ElasticIncrementMatchesHooke) {
  // Oracle: inside the surface the update is sigma + lambda tr(deps) I + 2 G deps, the same as
  // LinearElastic; the state is unchanged. Tolerance: two orderings of the same sums.
  for (double nu : {0.0, 0.3}) {
    const CrushableFoamParameters par = Foam71(nu);
    const CrushableFoam m(par);
    const LinearElastic hooke(par.youngs_modulus, nu, par.density);
    Point pt(m);
    double ref[6] = {-0.3e6, -0.1e6, 0.05e6, 0.08e6, -0.04e6, 0.02e6};
    std::copy(ref, ref + 6, pt.s);
    const std::vector<double> st0 = pt.st;
    ASSERT_LT(pt.Yield(), -0.1);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1e-5, 1e-5);
    for (int i = 0; i < 100; ++i) {
      double d[6];
      for (double& x : d) x = u(rng);
      pt.Step(d);
      double len = 1e-3;
      hooke.Update(1, d, &len, ref, nullptr);
      for (int k = 0; k < 6; ++k) ASSERT_NEAR(pt.s[k], ref[k], 1e-9) << "component " << k;
      ASSERT_EQ(pt.st, st0);
    }
  }
}

TEST(CrushableFoam, ReturnLandsOnTheSurfaceForRandomLargeIncrements) {
  // Random paths, strain increments from 1e-6 to 0.1 per step in random directions, with pure
  // shear, hydrostatic tension and compression steps mixed in; nu = 0 (radial return) and
  // 0.3, kt = 0.1 and kt = 0 (apex at the origin). Oracle: after every plastic step
  // |F|/B < 1e-10 and pc = pc(sigma_c(eps_vol_pl)); after an elastic one F <= 0; the stress stays
  // finite; PEEQ never decreases.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double nu : {0.0, 0.3}) {
    for (double kt : {0.1, 0.0}) {
      CrushableFoamParameters par = Foam71(nu);
      par.kt = kt;
      const CrushableFoam m(par);
      for (double mag : {1e-6, 1e-4, 1e-2, 0.1}) {
        Point pt(m);
        int plastic = 0;
        for (int i = 0; i < 300; ++i) {
          double d[6];
          for (double& x : d) x = mag * u(rng);
          for (int k = 0; k < 3; ++k) d[k] -= 0.5 * mag;  // compaction bias: mostly plastic
          // Every 50 steps, back onto the surface: compacting steps of 1e-3 until one is plastic.
          if (i % 50 == 0) {
            const double peeq0 = pt.st[CrushableFoam::kPeeq];
            for (int j = 0; j < 1000 && pt.st[CrushableFoam::kPeeq] == peeq0; ++j) {
              double e[6];
              for (double& x : e) x = 1e-3 * u(rng);
              for (int k = 0; k < 3; ++k) e[k] -= 1e-3;
              pt.Step(e);
            }
          }
          switch (i % 7) {
            case 4:  // pure shear
              d[0] = d[1] = d[2] = 0.0;
              break;
            case 5:  // hydrostatic tension
              d[0] = d[1] = d[2] = std::fabs(d[0]);
              d[3] = d[4] = d[5] = 0.0;
              break;
            case 6:  // compaction
              d[0] = d[1] = d[2] = -std::fabs(d[0]);
              break;
          }
          const double peeq = pt.st[CrushableFoam::kPeeq];
          pt.Step(d);
          for (double x : pt.s) ASSERT_TRUE(std::isfinite(x));
          ASSERT_GE(pt.st[CrushableFoam::kPeeq], peeq);
          const double ev = pt.st[CrushableFoam::kEpsVolPl];
          if (pt.st[CrushableFoam::kPeeq] > peeq) {
            ++plastic;
            ASSERT_NEAR(pt.Yield(), 0.0, 1e-10)
                << "nu " << nu << " kt " << kt << " mag " << mag << " step " << i;
            ASSERT_NEAR(pt.st[CrushableFoam::kPc], m.PcOfSigmaC(par.hardening.Evaluate(ev)),
                        1e-12 * pt.st[CrushableFoam::kPc]);
          } else {
            ASSERT_LE(pt.Yield(), 1e-12);
          }
        }
        EXPECT_GT(plastic, 60) << "nu " << nu << " kt " << kt << " mag " << mag;
      }
    }
  }
}

TEST(CrushableFoam, ManyPointsInOneCallMatchOneByOne) {
  // Update runs points in blocks of 16 through a vectorised return, handing the points it cannot
  // finish (segment change, large step, damage, failure) to the general one. Oracle: 37 points
  // (a partial block) updated together equal the same points updated one call each, with and
  // without damage (4 and 8 state values), nu = 0 and 0.3, over paths that compact, shear,
  // dilate, initiate damage and fail. Tolerance: 1e-9 of the stress scale (the two may round
  // differently and take the other path at the tolerance edge, both ending on the surface).
  for (bool damage : {false, true}) {
    for (double nu : {0.0, 0.3}) {
      CrushableFoamParameters par = Foam71(nu);
      if (damage) {
        DuctileDamageParameters d;
        d.initiation_strain = 0.05;
        d.fracture_energy = 200.0;
        par.damage = d;
      }
      const CrushableFoam m(par);
      const int n = 37, ns = m.num_state();
      std::vector<double> sa(6 * n, 0.0), sb(6 * n, 0.0), sta(ns * n), stb(ns * n), len(n);
      for (int i = 0; i < n; ++i) {
        m.InitState(&sta[ns * i]);
        m.InitState(&stb[ns * i]);
        len[i] = 1e-3 * (1 + i % 3);
      }
      std::mt19937 rng(17);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      int failed = 0;
      for (int step = 0; step < 300; ++step) {
        std::vector<double> d(6 * n);
        for (int i = 0; i < n; ++i) {
          const double mag = (i % 4 == 0) ? 2e-2 : 2e-4;
          for (int k = 0; k < 6; ++k) d[6 * i + k] = mag * (u(rng) - (k < 3 ? 0.3 : 0.0));
        }
        m.Update(n, d.data(), len.data(), sa.data(), sta.data());
        for (int i = 0; i < n; ++i) m.Update(1, &d[6 * i], &len[i], &sb[6 * i], &stb[ns * i]);
        for (int i = 0; i < 6 * n; ++i) ASSERT_NEAR(sa[i], sb[i], 1e-9 * 1e6) << step << " " << i;
        for (int i = 0; i < ns * n; ++i)
          ASSERT_NEAR(sta[i], stb[i], 1e-9 * std::max(1.0, std::fabs(stb[i]))) << step << " " << i;
      }
      for (int i = 0; i < n; ++i) failed += m.Failed(&sta[ns * i]);
      if (damage) {
        EXPECT_GT(failed, 0);
      }
    }
  }
}

TEST(CrushableFoam, PlasticFlowFollowsThePotentialGradient) {
  // Oracle: backward Euler puts deps_pl = deps - C^-1 dsigma along dG/dsigma at t_(n+1),
  // proportional to 1.5 s - 1.5 p I (G = sqrt(q^2 + 4.5 p^2)), in compaction, shear and
  // tension states. Tolerance: the angle between the two directions, round-off of the
  // difference C^-1 dsigma (1e-7, increments of 1e-3 over stresses of ~1 MPa).
  const double nu = 0.25;
  const CrushableFoamParameters par = Foam71(nu);
  const CrushableFoam m(par);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Point pt(m);
    for (int i = 0; i < 5; ++i) {  // some plastic history
      double d[6];
      for (double& x : d) x = 0.01 * u(rng);
      pt.Step(d);
    }
    double d[6];
    for (double& x : d) x = 1e-3 * u(rng);
    const double s0[6] = {pt.s[0], pt.s[1], pt.s[2], pt.s[3], pt.s[4], pt.s[5]};
    const double peeq = pt.st[CrushableFoam::kPeeq];
    pt.Step(d);
    if (pt.st[CrushableFoam::kPeeq] == peeq) continue;
    double ds[6], de[6], dp[6], g[6];
    for (int k = 0; k < 6; ++k) ds[k] = pt.s[k] - s0[k];
    Compliance(par.youngs_modulus, nu, ds, de);
    const double p = pt.p();
    for (int k = 0; k < 6; ++k) {
      dp[k] = d[k] - de[k];
      g[k] = 1.5 * (pt.s[k] + (k < 3 ? p : 0.0)) - (k < 3 ? 1.5 * p : 0.0);
    }
    auto norm = [](const double* a) {
      return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2] +
                       2.0 * (a[3] * a[3] + a[4] * a[4] + a[5] * a[5]));
    };
    const double na = norm(dp), nb = norm(g);
    for (int k = 0; k < 6; ++k) ASSERT_NEAR(dp[k] / na, g[k] / nb, 1e-7) << trial << " " << k;
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(CrushableFoam, SameUniaxialPathInTenHundredThousandSteps) {
  // Radial path (uniaxial stress, nu = 0): the flow direction is fixed and the end state obeys
  // sigma = sigma_c(eps_pl), eps = sigma/E + eps_pl whatever the steps, so the backward-Euler
  // error is zero: 10, 100 and 1000 steps to 60 % engineering strain agree to round-off (1e-10).
  // Non-radial path (uniaxial strain, the same deps along xx but nu = 0.3, so the lateral
  // stresses and the ratio q/p change along it): the backward-Euler error is first order. We
  // estimate it against 10^4 steps: about 4e-4 of the stress at 10 steps, 8e-5 at 100, 9e-6 at
  // 1000; expected: below 1e-3 at 10 steps, decreasing, and falling 5x to 20x from 100 to 1000
  // steps (first order; 10 -> 100 is still pre-asymptotic, 4.8x).
  auto run = [](double nu, int steps, double* out) {
    const CrushableFoam m(Foam71(nu));
    Point pt(m);
    const double total = std::log(1.0 / (1.0 - 0.6));
    for (int i = 0; i < steps; ++i) pt.Step({-total / steps, 0, 0, 0, 0, 0});
    std::copy(pt.s, pt.s + 6, out);
  };
  double a[6], b[6], c[6];
  run(0.0, 10, a);
  run(0.0, 100, b);
  run(0.0, 1000, c);
  EXPECT_NEAR(a[0], c[0], 1e-10 * std::fabs(c[0]));
  EXPECT_NEAR(b[0], c[0], 1e-10 * std::fabs(c[0]));

  double ref[6], e[3];
  run(0.3, 10000, ref);
  const int ns[3] = {10, 100, 1000};
  for (int j = 0; j < 3; ++j) {
    double s[6];
    run(0.3, ns[j], s);
    e[j] = std::hypot(s[0] - ref[0], s[1] - ref[1]) / std::fabs(ref[0]);
  }
  EXPECT_LT(e[0], 1e-3);
  EXPECT_GT(e[0], e[1]);
  EXPECT_GT(e[1] / e[2], 5.0);
  EXPECT_LT(e[1] / e[2], 20.0);
}

TEST(CrushableFoam, HardeningCurveExtrapolatesLinearlyBeyondTheTable) {
  // Oracle: beyond the last point sigma_c continues with the last slope (never flat); below 0
  // it stays at sigma_c0. Checked on the curve and through the material (hydrostatic
  // compaction past the table end: p = pc(extrapolated sigma_c)).
  CrushableFoamParameters par = FlatFoam();
  par.hardening.eps_vol_pl = {0.0, 0.1, 0.2};
  par.hardening.sigma_c = {1e6, 1.5e6, 3e6};
  EXPECT_DOUBLE_EQ(par.hardening.Evaluate(0.5), 3e6 + 15e6 * 0.3);
  EXPECT_DOUBLE_EQ(par.hardening.Evaluate(-0.5), 1e6);
  EXPECT_DOUBLE_EQ(par.hardening.Evaluate(0.15), 2.25e6);
  const CrushableFoam m(par);
  Point pt(m);
  for (int i = 0; i < 100; ++i) pt.Step({-0.005, -0.005, -0.005, 0, 0, 0});
  const double ev = pt.st[CrushableFoam::kEpsVolPl];
  ASSERT_GT(ev, 0.3);
  EXPECT_NEAR(pt.p(), m.PcOfSigmaC(3e6 + 15e6 * (ev - 0.2)), 1e-11 * pt.p());
}

TEST(CrushableFoam, WithoutDamageTheLengthsAreNotRead) {
  // char_length matters for damage only: a foam without damage accepts nullptr (elastic and
  // plastic points, fast and general paths) and has 4 state values, Failed never.
  const CrushableFoam m(Foam71());
  EXPECT_EQ(m.num_state(), 4);
  std::vector<double> s(6 * 20, 0.0), st(4 * 20);
  for (int i = 0; i < 20; ++i) m.InitState(&st[4 * i]);
  std::vector<double> d(6 * 20);
  for (int step = 0; step < 50; ++step) {
    for (int i = 0; i < 20; ++i) d[6 * i] = -(i % 2 ? 1e-3 : 0.05);
    m.Update(20, d.data(), nullptr, s.data(), st.data());
  }
  for (int i = 0; i < 20; ++i) {
    EXPECT_GT(st[4 * i + CrushableFoam::kPeeq], 0.0);
    EXPECT_FALSE(m.Failed(&st[4 * i]));
  }
}

// ---------------------------------------------------------------------------------------------
// Input validation

void ExpectError(const CrushableFoamParameters& p, std::initializer_list<std::string> parts) {
  try {
    const CrushableFoam m(p);
    ADD_FAILURE() << "no error for " << *parts.begin();
  } catch (const Error& e) {
    const std::string msg = e.what();
    for (const std::string& s : parts) EXPECT_NE(msg.find(s), std::string::npos) << msg;
  }
}

TEST(CrushableFoam, RejectsBadParametersNamingTheValue) {
  CrushableFoamParameters p = Foam71();
  auto with = [&](auto change) {
    CrushableFoamParameters q = p;
    change(q);
    return q;
  };
  ExpectError(with([](auto& q) { q.youngs_modulus = -5e6; }), {"Young's modulus", "-5e+06", "> 0"});
  ExpectError(with([](auto& q) { q.youngs_modulus = 0; }), {"Young's modulus", "= 0 Pa"});
  ExpectError(with([](auto& q) { q.poisson_ratio = 0.5; }), {"Poisson", "0.5", "[0, 0.5)"});
  ExpectError(with([](auto& q) { q.poisson_ratio = -0.1; }), {"Poisson", "-0.1"});
  ExpectError(with([](auto& q) { q.density = 0; }), {"density", "= 0", "> 0"});
  ExpectError(with([](auto& q) { q.k = 3.0; }), {"k = sigma_c0/pc0 = 3", "(0, 3)"});
  ExpectError(with([](auto& q) { q.k = 0.0; }), {"k = sigma_c0/pc0 = 0", "(0, 3)"});
  ExpectError(with([](auto& q) { q.kt = -0.1; }), {"kt = pt/pc0 = -0.1", ">= 0"});
  ExpectError(with([](auto& q) {
                q.hardening.eps_vol_pl = {0.0};
                q.hardening.sigma_c = {1e6};
              }),
              {"1 point", "at least 2"});
  ExpectError(with([](auto& q) { q.hardening.sigma_c.pop_back(); }), {"35 strains but 34"});
  ExpectError(with([](auto& q) { q.hardening.eps_vol_pl[0] = 0.01; }),
              {"eps_vol_pl[0] = 0.01", "must be 0"});
  ExpectError(with([](auto& q) { q.hardening.eps_vol_pl[5] = q.hardening.eps_vol_pl[4]; }),
              {"eps_vol_pl[5] = 0.0901224", "eps_vol_pl[4] = 0.0901224", "strictly increasing"});
  ExpectError(with([](auto& q) { q.hardening.sigma_c[7] = 1.5e6; }),
              {"sigma_c[7] = 1.5e+06", "sigma_c[6] = 1.60009e+06", "must not decrease"});
  ExpectError(with([](auto& q) { q.hardening.sigma_c[0] = -1.0; }), {"sigma_c[0] = -1", "> 0"});
  DuctileDamageParameters d;
  d.initiation_strain = 1.1;
  d.fracture_energy = 1.0;
  ExpectError(with([&](auto& q) {
                q.damage = d;
                q.damage->initiation_strain = 0;
              }),
              {"eps_D = 0", "> 0"});
  ExpectError(with([&](auto& q) {
                q.damage = d;
                q.damage->fracture_energy = -2;
              }),
              {"G_f = -2 J/m^2", "> 0"});
  ExpectError(with([&](auto& q) {
                q.damage = d;
                q.damage->max_degradation = 1.5;
              }),
              {"D_max = 1.5", "(0, 1]"});
  p.damage = d;
  EXPECT_NO_THROW(CrushableFoam{p});
}

}  // namespace
}  // namespace stitchsim::foam_test
