#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "verification/oracles/bar_wave.h"
#include "verification/oracles/capstan.h"
#include "verification/oracles/denting.h"
#include "verification/oracles/foam_uniaxial.h"
#include "verification/oracles/needle.h"
#include "verification/oracles/polygon_wrap.h"
#include "verification/oracles/standing_wave.h"

namespace stitchsim::oracles {
namespace {

TEST(Denting, WidthIsTheChordAndTheForceThePlateauTimesIt) {
  EXPECT_DOUBLE_EQ(DentingWidth(1e-3, 1e-3), 2e-3);  // half the cylinder in: the diameter
  EXPECT_NEAR(DentingWidth(0.4e-3, 0.02e-3), 2 * std::sqrt(0.016e-6 - 0.0004e-6), 1e-18);
  EXPECT_DOUBLE_EQ(DentingForcePerLength(1.6e6, 1e-3, 1e-3), 1.6e6 * 2e-3);
}

TEST(Denting, ElasticEdgeIsTheWinklerColumnsSummedAndVanishesWithStiffColumns) {
  const double sc = 1.6e6, m = 150e6, h = 5e-3, r = 0.4e-3, delta = 0.1e-3;
  // The column model summed directly (midpoint rule over 2e5 columns).
  const double xc = 0.5 * DentingWidth(r, delta);
  const int n = 200000;
  double f = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = -xc + (i + 0.5) * 2 * xc / n;
    const double u = delta - r + std::sqrt(r * r - x * x);
    f += std::min(sc, m * u / h) * 2 * xc / n;
  }
  const double edge = DentingElasticEdge(sc, m, h, r, delta);
  EXPECT_LT(edge, 0.0);
  EXPECT_NEAR(DentingForcePerLength(sc, r, delta) + edge, f, 1e-6 * f);
  EXPECT_LT(std::abs(DentingElasticEdge(sc, 1e3 * m, h, r, delta)), 1e-2 * std::abs(edge));
}

TEST(Denting, WorkIsTheForceIntegratedOverTheDepth) {
  const double sc = 1.6e6, m = 105e6, h = 2e-3, r = 80e-3, delta = 0.3e-3;
  // Both forms against Simpson's rule over the depth of their forces (1e4 intervals; the
  // column force has a kink where delta = u_y, at a node of the rule).
  const double uy = sc * h / m;
  auto simpson = [&](auto f, double a, double b) {
    const int n = 10000;
    double s = f(a) + f(b);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + (b - a) * i / n);
    return s * (b - a) / (3.0 * n);
  };
  auto plateau = [&](double d) { return DentingForcePerLength(sc, r, d); };
  auto column = [&](double d) { return plateau(d) + DentingElasticEdge(sc, m, h, r, d); };
  const double w = simpson(plateau, 0.0, delta);
  EXPECT_NEAR(DentingWorkPerLength(sc, r, delta), w, 1e-6 * w);
  const double wc = simpson(column, 0.0, uy) + simpson(column, uy, delta);
  EXPECT_NEAR(DentingColumnWork(sc, m, h, r, delta), wc, 1e-6 * wc);
  // The columns' energy summed directly (midpoint rule over 2e5 columns).
  const double xc = 0.5 * DentingWidth(r, delta);
  double e = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = (i + 0.5) * xc / 200000;
    const double u = delta - r + std::sqrt(r * r - x * x);
    e += (u > uy ? sc * (u - 0.5 * uy) : 0.5 * m * u * u / h) * 2 * xc / 200000;
  }
  EXPECT_NEAR(DentingColumnWork(sc, m, h, r, delta), e, 1e-7 * e);
  EXPECT_LT(DentingColumnWork(sc, m, h, r, delta), DentingWorkPerLength(sc, r, delta));
}

TEST(StandingWave, StringFormulaGivesTheThesisTheoreticalValueAtStrain1e7) {
  // Table 5.6, strain 1e-7: T = E A eps, printed 50.32 Hz (the stretch is negligible here).
  const double T = 73e9 * 0.785e-6 * 1e-7;
  EXPECT_NEAR(StringFrequency(4, 0.1, T, 1153 * 0.785e-6), 50.32, 0.005);
}

TEST(StandingWave, ChainWithOneBeadMatchesTheHandDerivation) {
  // N = 2: one mass mu a between two springs of stiffness T / a: omega^2 = 2 T / (mu a^2).
  const double T = 2.0, mu = 0.01, L = 0.3, a = L / 2;
  EXPECT_NEAR(ChainFrequency(1, 2, L, T, mu), std::sqrt(2 * T / (mu * a * a)) / (2 * M_PI), 1e-12);
}

TEST(StandingWave, ChainTendsToTheStringWithSecondOrderError) {
  const double T = 1.0, mu = 1e-3, L = 1.0;
  for (int n = 1; n <= 5; ++n) {
    const double f = StringFrequency(n, L, T, mu);
    const double e1 = 1 - ChainFrequency(n, 1000, L, T, mu) / f;
    const double e2 = 1 - ChainFrequency(n, 2000, L, T, mu) / f;
    EXPECT_NEAR(std::log2(e1 / e2), 2.0, 1e-4);
    EXPECT_NEAR(e1, ChainDispersionLeading(n, 1000), 1e-4 * e1);
  }
}

TEST(BarWave, SpeedAndArrival) {
  EXPECT_NEAR(BarWaveSpeed(73e9, 1153), 7956.9, 0.1);  // sqrt(6.3313e7)
  EXPECT_DOUBLE_EQ(ArrivalTime(0.1, 1000.0), 1e-4);
}

}  // namespace
}  // namespace stitchsim::oracles

namespace stitchsim {
namespace {

TEST(PolygonCapstan, OneKinkIsTheBalanceOfAVertex) {
  // A vertex turning the yarn by beta, contact force N along the bisector, friction mu N
  // against the sliding: along the bisector's normal (T2 - T1) cos(beta/2) = mu N, along the
  // bisector N = (T1 + T2) sin(beta/2); solved for T2 with T1 = 1 by fixed-point iteration.
  const double mu = 0.3, beta = 0.9;
  double t2 = 1.0;
  for (int i = 0; i < 200; ++i) t2 = 1.0 + mu * (1.0 + t2) * std::tan(0.5 * beta);
  EXPECT_NEAR(oracles::PolygonCapstanRatio(mu, beta, beta), t2, 1e-13);
}

TEST(PolygonCapstan, TendsToTheCapstanAtSecondOrderWithTheStatedCoefficient) {
  const double mu = 0.3, alpha = M_PI / 2;
  for (double beta : {0.1, 0.05, 0.025}) {
    const double excess =
        oracles::PolygonCapstanRatio(mu, alpha, beta) / oracles::CapstanRatio(mu, alpha) - 1.0;
    const double leading = mu * (1.0 + mu * mu) * alpha * beta * beta / 12.0;
    // The next term is O(beta^4): relative to the leading one O(beta^2).
    EXPECT_NEAR(excess / leading, 1.0, beta * beta) << beta;
  }
  EXPECT_NEAR(oracles::PolygonKink(0.2, 0.6), 2.0 * std::asin(1.0 / 6.0), 1e-15);
}

TEST(SegmentCapstan, OneNodeIsTheBalanceOfTwoHalfMidpointForces) {
  // Node k between chords k - 1 and k (kink b), each chord's midpoint force f (normal) and
  // mu f (friction, against the sliding) half on the node: given T_(k-1) = 1 and f_(k-1) on
  // the progression (f = q T), solve the node's two balances for T_k and f_k (Cramer); the
  // progression's step T_k / T_(k-1) must be the oracle's per-node ratio and f_k = q T_k.
  const double mu = 0.4, b = 0.7, c = std::cos(0.5 * b), s = std::sin(0.5 * b);
  const double lambda = oracles::SegmentCapstanRatio(mu, b, b);
  // f / T on the progression, from the tangential balance with T_k = lambda, f_k = lambda q.
  const double q = 2.0 * c * (lambda - 1.0) / ((s + mu * c) - lambda * (s - mu * c));
  // Unknowns (T_k, f_k):  c T_k + (s - mu c) / 2 f_k = c + (s + mu c) / 2 q
  //                      -s T_k + (c + mu s) / 2 f_k = s - (c - mu s) / 2 q
  const double a11 = c, a12 = 0.5 * (s - mu * c), a21 = -s, a22 = 0.5 * (c + mu * s);
  const double r1 = c + 0.5 * (s + mu * c) * q, r2 = s - 0.5 * (c - mu * s) * q;
  const double det = a11 * a22 - a12 * a21;
  const double tk = (r1 * a22 - a12 * r2) / det, fk = (a11 * r2 - a21 * r1) / det;
  EXPECT_NEAR(tk, lambda, 1e-13);
  EXPECT_NEAR(fk, lambda * q, 1e-13);
  EXPECT_GT(q, 0.0);  // the contact pushes
}

TEST(SegmentCapstan, TendsToTheCapstanAtSecondOrderWithTheStatedConstant) {
  const double mu = 0.3, alpha = M_PI / 2;
  for (double b : {0.1, 0.05, 0.025}) {
    const double error =
        oracles::SegmentCapstanRatio(mu, alpha, b) / oracles::CapstanRatio(mu, alpha) - 1.0;
    const double leading = oracles::SegmentCapstanConstant(mu, alpha) * b * b;
    EXPECT_LT(leading, 0.0);
    EXPECT_NEAR(error / leading, 1.0, b * b) << b;
  }
  EXPECT_DOUBLE_EQ(oracles::SegmentCapstanRatio(0.0, alpha, 0.1), 1.0);
}

// A chain of n equal elements of length a over the circle of radius r with leads of l_in and
// l_out (the lead-in's length at zero pull), inextensible.
oracles::PolygonChain Chain(double mu, double a, double r, double l_in, double l_out) {
  oracles::PolygonChain c;
  c.mu = mu;
  c.alpha = M_PI / 2;
  c.radius = r;
  c.lead_out = l_out;
  c.t_in = 1.0;
  const int n = static_cast<int>(std::ceil((l_in + r * c.alpha + l_out) / a));
  c.rest_length.assign(n, a);
  return c;
}

// Frictionless and inextensible, the power balance F_pull v_pull = F_feed v_feed holds at every
// instant (the ends' forces along their lines of motion; their ratio moves with the phase, as
// the path over the edge does), so its mean over a pull is the feed end's travel over the
// pull's.
TEST(PolygonChain, FrictionlessRatioIsTheFeedSpeedOverThePullSpeed) {
  const oracles::PolygonChain c = Chain(0.0, 0.2e-3, 0.6e-3, 3e-3, 2e-3);
  const double p1 = 0.8e-3;
  const oracles::PolygonChainState s0 = oracles::PolygonChainAt(c, 0.0);
  const oracles::PolygonChainState s1 = oracles::PolygonChainAt(c, p1);
  ASSERT_TRUE(s0.valid && s1.valid);
  EXPECT_LT(s0.first, s0.last);
  const double travel = (s1.feed - s0.feed) / p1;
  // The midpoint rule with 20000 pulls over 4 kinks: the ratio jumps by up to ~1e-3 where a node
  // enters or leaves (8 times), each costing at most its jump times one interval.
  const auto mean = [&](int n) {
    double m = 0.0;
    for (int i = 0; i < n; ++i) m += oracles::PolygonChainAt(c, (i + 0.5) * p1 / n).end_force_ratio;
    return m / n;
  };
  // The midpoint rule is second order here (the ratio is continuous: a node enters and leaves
  // with a zero kink): the error with 20000 pulls is that with 5000 over 16 (measured 2.4e-9
  // and 5.7e-11); 3 times that, plus round-off.
  const double coarse = std::abs(mean(5000) - travel);
  EXPECT_NEAR(mean(20000), travel, 3.0 * coarse / 16.0 + 1e-12);
  EXPECT_GT(std::abs(travel - 1.0), 10.0 * coarse);  // the identity is not 1 = 1
  EXPECT_GT(std::abs(oracles::PolygonChainAt(c, 0.13e-3).ratio - 1.0), 1e-5);  // moves
}

TEST(PolygonChain, LongLeadsGiveThePolygonCapstanAndShortOnesTilt) {
  const double mu = 0.3, r = 0.6e-3, alpha = M_PI / 2;
  for (double a : {0.1e-3, 0.2e-3}) {
    const double beta = oracles::PolygonKink(a, r);
    const double formula = oracles::PolygonCapstanRatio(mu, alpha, beta);
    const auto tilt = [&](double l_in, double l_out, double p1) {
      return mu * r * beta * beta / 24.0 * (1.0 / (l_in - 0.5 * p1) + 1.0 / (l_out + 0.5 * p1));
    };
    // Leads of 20 mm: over whole kinks of the pull, with the tilt taken out, the time mean is
    // the formula's phase average, which it meets to within its phase bound (the bound is of
    // the partial kinks' cubes; the mean is much closer).
    const double p1 = 4.0 * a;
    const oracles::PolygonChain far = Chain(mu, a, r, 20e-3, 20e-3);
    const double mean_far = oracles::PolygonChainMeanRatio(far, 0.0, p1, 1000);
    EXPECT_NEAR(mean_far * std::exp(tilt(20e-3, 20e-3, p1)) / formula - 1.0, 0.0,
                0.05 * oracles::PolygonCapstanPhaseBound(mu, beta))
        << a;
    // Leads of 2-3 mm: lower by the tilt's mu r beta^2 / 24 (1 / l_in + 1 / l_out) in the log,
    // to within a tenth of that (the O(beta^3) terms).
    const oracles::PolygonChain near = Chain(mu, a, r, 3e-3, 2e-3);
    const double mean_near = oracles::PolygonChainMeanRatio(near, 0.0, p1, 1000);
    const double shift = tilt(3e-3, 2e-3, p1) - tilt(20e-3, 20e-3, p1);
    EXPECT_NEAR(std::log(mean_near / mean_far), -shift, 0.1 * shift) << a;
  }
}

TEST(PolygonChain, ShortElementsTendToTheCapstan) {
  // beta = 0.01: the excess mu (1 + mu^2) alpha beta^2 / 12 is 4.3e-6, the tilt of 10 mm
  // leads 1.5e-7.
  const oracles::PolygonChain c = Chain(0.3, 0.006e-3, 0.6e-3, 10e-3, 10e-3);
  const double mean = oracles::PolygonChainMeanRatio(c, 0.0, 2 * 0.006e-3, 200);
  EXPECT_NEAR(mean / oracles::CapstanRatio(0.3, M_PI / 2) - 1.0, 4.3e-6, 1e-6);
}

}  // namespace
}  // namespace stitchsim

namespace stitchsim {
namespace {

TEST(NeedleLaw, BluntFaceCarriesTheCrushUntilTheColumnShearsOut) {
  // Rohacell-like numbers: r = 1.5 mm, H = 30 mm, sigma_c = 1.6 MPa, f_shear = 0.8 MPa.
  oracles::BluntNeedleLaw b{1.5e-3, 30e-3, 0.3, 0.2e6, 1.6e6, 0.8e6};
  const double crush = 1.6e6 * M_PI * 1.5e-3 * 1.5e-3;
  EXPECT_DOUBLE_EQ(b.Face(10e-3), crush);
  // Push-out where the shear capacity 2 pi r (H - d) f_shear equals the crush force.
  const double d_fail = b.PushOutDepth();
  EXPECT_NEAR(0.8e6 * 2.0 * M_PI * 1.5e-3 * (30e-3 - d_fail), crush, 1e-12 * crush);
  EXPECT_LT(b.Face(d_fail + 1e-4), crush);
  EXPECT_DOUBLE_EQ(b.Face(30e-3), 0.0);
  // Friction grows linearly and stays at its full-thickness value after the exit.
  EXPECT_NEAR(b.Friction(20e-3), 2.0 * b.Friction(10e-3), 1e-15);
  EXPECT_DOUBLE_EQ(b.Total(40e-3), b.Friction(30e-3));
}

// Axial force of a pressure p on the cone's side and of the friction mu p there, integrated
// over zeta in [z1, z2] numerically (midpoint rule): per unit axial length the side has the area
// 2 pi r / cos(theta), so the axial parts are p 2 pi r tan(theta) and mu p 2 pi r.
void ConeIntegrals(double R, double L, double z1, double z2, double* crush_per_p,
                   double* friction_per_mu_p) {
  constexpr int kN = 200000;
  *crush_per_p = *friction_per_mu_p = 0.0;
  const double h = (z2 - z1) / kN;
  for (int i = 0; i < kN; ++i) {
    const double r = R * (z1 + (i + 0.5) * h) / L;
    *crush_per_p += 2.0 * M_PI * r * (R / L) * h;
    *friction_per_mu_p += 2.0 * M_PI * r * h;
  }
}

TEST(NeedleLaw, SharpTipTermsAreTheIntegralsOverTheWettedCone) {
  // Section 6.3.4: R = 1.5 mm, tip 6 mm, H = 30 mm.
  const oracles::SharpNeedleLaw s{1.5e-3, 6e-3, 30e-3, 0.3, 0.5e6, 0.1e6, 1.6e6};
  for (double d : {2e-3, 6e-3, 15e-3, 33e-3}) {
    const double z1 = std::max(0.0, d - 30e-3), z2 = std::min(6e-3, d);
    double crush, fric;
    ConeIntegrals(1.5e-3, 6e-3, z1, z2, &crush, &fric);
    // Midpoint rule on a linear-in-zeta integrand of r: exact up to round-off (1e-9).
    EXPECT_NEAR(s.Crushing(d), 1.6e6 * crush, 1e-9 * s.Crushing(d)) << d;
    EXPECT_NEAR(s.TipFriction(d), 0.3 * 0.5e6 * fric, 1e-9 * s.TipFriction(d)) << d;
  }
  // Crushing is constant, sigma_c pi R^2, while the whole tip is inside.
  const double full = 1.6e6 * M_PI * 1.5e-3 * 1.5e-3;
  EXPECT_NEAR(s.Crushing(6e-3), full, 1e-12 * full);
  EXPECT_NEAR(s.Crushing(29e-3), full, 1e-12 * full);
  EXPECT_LT(s.Crushing(33e-3), full);
  EXPECT_NEAR(s.Crushing(36e-3), 0.0, 1e-12 * full);  // the tip just out (round-off of d - H)
  // Once the tip has left, only the body's friction over the full thickness remains.
  EXPECT_NEAR(s.Total(40e-3), 0.3 * 0.1e6 * 2.0 * M_PI * 1.5e-3 * 30e-3, 1e-15);
  // Continuous where the pieces meet (the tip fully in; the apex at the bottom).
  for (double d : {6e-3, 30e-3, 36e-3})
    EXPECT_NEAR(s.Total(d - 1e-9), s.Total(d + 1e-9), 1e-5 * s.Total(d)) << d;
}

}  // namespace
}  // namespace stitchsim

namespace stitchsim {
namespace {

// The uniaxial foam oracle inverts eps = eps_pl + sigma_c(eps_pl) / E: the stress it returns,
// put back through the table, gives the log strain it was asked for; elastic below yield.
TEST(FoamUniaxialOracle, InvertsTheTableAndIsElasticBelowYield) {
  CrushableFoamParameters p;
  p.youngs_modulus = 70e6;
  p.hardening.eps_vol_pl = {0.0, 0.5, 1.5};
  p.hardening.sigma_c = {1.0e6, 1.2e6, 3.0e6};
  const double e_yield = 1.0 - std::exp(-1.0e6 / 70e6);
  EXPECT_NEAR(oracles::FoamUniaxialStress(p, 0.5 * e_yield), 70e6 * -std::log(1.0 - 0.5 * e_yield),
              1e-6);
  for (double e : {0.1, 0.4, 0.7}) {
    const double s = oracles::FoamUniaxialStress(p, e);
    // eps_pl from the table's (piecewise linear, increasing) inverse of sigma_c.
    const double x = s <= 1.2e6 ? 0.5 * (s - 1.0e6) / 0.2e6 : 0.5 + (s - 1.2e6) / 1.8e6;
    EXPECT_NEAR(x + s / 70e6, -std::log(1.0 - e), 1e-9) << "e " << e;
  }
}

}  // namespace
}  // namespace stitchsim
