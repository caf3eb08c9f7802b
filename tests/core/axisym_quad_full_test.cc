// The fully integrated (2 x 2 Gauss, CAX4-like) axisymmetric quad: patch test, constant stress
// against the one-point element, the bending mode's strain energy, objectivity, a free
// vibration's energy balance, crushable foam in uniaxial strain, deletion at one failed point,
// inversion at one point, trial evaluations and the stable-increment bound.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/elements/axisymmetric/quad.h"
#include "core/materials/crushable_foam.h"
#include "core/model/model.h"
#include "core/solver/explicit_solver.h"
#include "tests/core/axisym_test_util.h"
#include "tests/core/foam_test_util.h"

namespace stitchsim {
namespace {

using testing::Foam;
using testing::OneQuad;

constexpr double kE = 75e6, kRho = 52.0;  // the foam of testing::Foam [Pa, kg/m^3]

AxisymQuadSettings Full() {
  AxisymQuadSettings s;
  s.integration = AxisymIntegration::kFull;
  return s;
}

AxisymQuadSettings ReducedWithoutHourglass() {
  AxisymQuadSettings s;
  s.hourglass_stiffness = 0.0;
  return s;
}

// Isotropic stress increment lambda tr(d) I + 2 G d, d = [rr, zz, tt, rz] (tensor shear).
std::array<double, 4> Hooke(double E, double nu, const std::array<double, 4>& d) {
  const double G = E / (2.0 * (1.0 + nu)), lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  const double tr = d[0] + d[1] + d[2];
  return {lambda * tr + 2 * G * d[0], lambda * tr + 2 * G * d[1], lambda * tr + 2 * G * d[2],
          2 * G * d[3]};
}

// Shape functions and the Gauss points, written out here independently of the element.
constexpr double kG = 0.57735026918962576451;
constexpr double kXi[4] = {-kG, kG, kG, -kG}, kEta[4] = {-kG, -kG, kG, kG};
constexpr double kXa[4] = {-1, 1, 1, -1}, kEa[4] = {-1, -1, 1, 1};
double N(int a, double xi, double eta) { return 0.25 * (1 + kXa[a] * xi) * (1 + kEa[a] * eta); }

// det J at (xi, eta) of the quad (r[a], z[a]).
double DetJ(const double* r, const double* z, double xi, double eta) {
  double rx = 0, re = 0, zx = 0, ze = 0;
  for (int a = 0; a < 4; ++a) {
    rx += 0.25 * kXa[a] * (1 + kEa[a] * eta) * r[a];
    re += 0.25 * kEa[a] * (1 + kXa[a] * xi) * r[a];
    zx += 0.25 * kXa[a] * (1 + kEa[a] * eta) * z[a];
    ze += 0.25 * kEa[a] * (1 + kXa[a] * xi) * z[a];
  }
  return rx * ze - re * zx;
}

// The distorted 2 x 2 patch of axisym_quad_test.cc, with the given settings.
struct Patch {
  Nodes nodes;
  AxisymQuadGroup group;
  Patch(double r0, double h, double nu, AxisymQuadSettings s) : group("patch", Foam(nu), s) {
    const double dr[9] = {0, 0.1, 0, 0, 0.3, -0.15, 0, -0.1, 0};
    const double dz[9] = {0, 0.05, 0, -0.1, -0.2, 0.1, 0, 0.15, 0};
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        const int k = 3 * j + i;
        nodes.Add(r0 + h * (i + (i == 0 ? 0.0 : dr[k])), h * (j + dz[k]), 0.0);
      }
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        group.AddElement(nodes, {3 * j + i, 3 * j + i + 1, 3 * j + i + 4, 3 * j + i + 3});
  }
};

TEST(AxisymQuadFull, PatchTestGivesTheOnePointStrainAtEveryPoint) {
  // u_r = a r, u_z = c r + d z on a distorted patch touching the axis and one away from it:
  // every Gauss point has the one-point element's strain increment (hoop a / (1 + a/2)
  // included), so the same stress, and its closed form (as in axisym_quad_test.cc).
  const double a = 2e-4, c = 3e-4, d = -5e-4, nu = 0.3;
  Eigen::Matrix2d Gm;
  Gm << a, 0.0, c, d;
  const Eigen::Matrix2d L = Gm * (Eigen::Matrix2d::Identity() + 0.5 * Gm).inverse();
  const std::array<double, 4> sigma =
      Hooke(kE, nu, {L(0, 0), L(1, 1), a / (1.0 + 0.5 * a), 0.5 * (L(0, 1) + L(1, 0))});
  for (double r0 : {0.0, 0.02}) {
    Patch full(r0, 1e-3, nu, Full()), reduced(r0, 1e-3, nu, {});
    for (Patch* p : {&full, &reduced}) {
      for (std::size_t n = 0; n < p->nodes.size(); ++n) {
        p->nodes.u[0][n] = a * p->nodes.X[0][n];
        p->nodes.u[1][n] = c * p->nodes.X[0][n] + d * p->nodes.X[1][n];
      }
      p->group.AddInternalForces(p->nodes, 0.0, true);
    }
    ASSERT_EQ(full.group.num_points(), 4);
    for (int e = 0; e < 4; ++e) {
      for (int g = 0; g < 4; ++g) {
        const double* s = full.group.point_stress(e, g);
        // Round-off, as in the one-point patch test: 1e-12 of the largest stress.
        const double tol = 1e-12 * std::abs(sigma[0]);
        for (int k = 0; k < 4; ++k) {
          EXPECT_NEAR(s[k], sigma[k], tol) << "r0 " << r0 << " e " << e << " g " << g;
          EXPECT_NEAR(s[k], reduced.group.stress(e)[k], tol) << "r0 " << r0 << " e " << e;
        }
        EXPECT_EQ(s[4], 0.0);
        EXPECT_EQ(s[5], 0.0);
      }
      for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(full.group.stress(e)[k], sigma[k], 1e-12 * std::abs(sigma[0]));
    }
  }
}

// Forces of a rectangle [r0, r0 + hr] x [0, hz] in a homogeneous deformation (u_r = a r,
// u_z = c r + d z), full and one-point, at t = 0 (no bulk viscosity).
struct RectangleForces {
  Eigen::Matrix<double, 8, 1> full, reduced;
  std::array<double, 4> sigma;  // the full element's (uniform) stress
  double hr;                    // the current radial size [m]
};
RectangleForces Rectangle(double r0, double hr, double hz, double nu, double a, double c,
                          double d) {
  const std::array<double, 4> r = {r0, r0 + hr, r0 + hr, r0}, z = {0, 0, hz, hz};
  OneQuad f(r, z, Foam(nu), Full()), q(r, z, Foam(nu), ReducedWithoutHourglass());
  for (OneQuad* o : {&f, &q})
    for (int k = 0; k < 4; ++k) {
      o->nodes.u[0][k] = a * o->nodes.X[0][k];
      o->nodes.u[1][k] = c * o->nodes.X[0][k] + d * o->nodes.X[1][k];
    }
  RectangleForces out;
  out.full = f.InternalForce(0.0, true);
  out.reduced = q.InternalForce(0.0, true);
  for (int k = 0; k < 4; ++k) out.sigma[k] = f.group.stress(0)[k];
  out.hr = hr * (1.0 + a);
  return out;
}

TEST(AxisymQuadFull, ConstantStressOnARectangleGivesTheOnePointForcesButForTheRMoment) {
  // For a constant stress on a rectangle the exact integral of r B^T sigma differs from the
  // one-point rule only where dN_a/dz (which varies with r) meets r - r_c:
  //   2 pi integral (r - r_c) dN_a/dz dA = 2 pi hr^2 xa ea / 12 (xa ea = h_a, the hourglass
  //   vector), on f_ra through s_rz and on f_za through s_zz; s_rr and s_tt give the same forces
  //   (dN_a/dr depends on z only, and sum_g N_a(g) det J_g = A / 4 is the one-point hoop share).
  // The one-point element has no hourglass force here (linear field, hourglass_stiffness 0).
  const double hz = 1.3e-3, hv[4] = {1, -1, 1, -1};
  for (double r0 : {0.0, 5e-3}) {
    for (double hr : {1e-3, 0.4e-3}) {
      // (1) u_r = a r, nu = 0: s_zz = s_rz = 0, the rectangle stays one: the same forces.
      const RectangleForces p = Rectangle(r0, hr, hz, 0.0, 1e-4, 0.0, 0.0);
      const double scale = kE * 1e-4 * 2 * M_PI * (r0 + hr) * hz;  // sigma V / h
      for (int k = 0; k < 8; ++k)
        EXPECT_NEAR(p.full(k), p.reduced(k), 1e-12 * scale) << "r0 " << r0 << " k " << k;
      // (2) also u_z = d z, nu = 0.3: s_zz != 0, still a rectangle: exact difference.
      const RectangleForces s = Rectangle(r0, hr, hz, 0.3, 1e-4, 0.0, -2e-4);
      ASSERT_GT(std::abs(s.sigma[1]), 0.5 * kE * 1e-4);
      const double dz = s.sigma[1] * 2 * M_PI * s.hr * s.hr / 12.0;
      for (int a = 0; a < 4; ++a) {
        EXPECT_NEAR(s.full(2 * a), s.reduced(2 * a), 1e-12 * scale) << "r0 " << r0;
        EXPECT_NEAR(s.full(2 * a + 1) - s.reduced(2 * a + 1), dz * hv[a], 1e-12 * scale)
            << "r0 " << r0 << " a " << a;
      }
      // (3) shear u_z = c r (a parallelogram tilted by c = 1e-7): s_rz != 0; the formula holds
      // for the rectangle, so to O(c) of the force.
      const double c = 1e-7;
      const RectangleForces t = Rectangle(r0, hr, hz, 0.3, 0.0, c, 0.0);
      const double dr = t.sigma[3] * 2 * M_PI * t.hr * t.hr / 12.0;
      const double sc = std::abs(t.sigma[3]) * 2 * M_PI * (r0 + hr) * hz;
      ASSERT_GT(std::abs(dr), 1e3 * c * sc);  // the difference is well above the tolerance
      for (int a = 0; a < 4; ++a)
        EXPECT_NEAR(t.full(2 * a) - t.reduced(2 * a), dr * hv[a], 10 * c * sc) << "r0 " << r0;
    }
  }
  // An equilibrated constant stress (s_rr = s_tt, s_zz, s_rz = 0) leaves the interior node of
  // a patch of rectangles in equilibrium: the 2 x 2 rule integrates r B^T sigma exactly there.
  Nodes nodes;
  const double rs[3] = {0.0, 0.7e-3, 2.0e-3}, zs[3] = {0.0, 1.3e-3, 2.0e-3};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) nodes.Add(rs[i], zs[j], 0.0);
  AxisymQuadGroup g("rect", Foam(0.3), Full());
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i)
      g.AddElement(nodes, {3 * j + i, 3 * j + i + 1, 3 * j + i + 4, 3 * j + i + 3});
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    nodes.u[0][n] = 1e-4 * nodes.X[0][n];
    nodes.u[1][n] = -3e-4 * nodes.X[1][n];
  }
  g.AddInternalForces(nodes, 0.0, true);
  const double scale = std::abs(g.stress(0)[1]) * 2 * M_PI * 1e-3 * 1e-3;
  EXPECT_NEAR(nodes.f[0][4], 0.0, 1e-12 * scale);
  EXPECT_NEAR(nodes.f[1][4], 0.0, 1e-12 * scale);
}

TEST(AxisymQuadFull, BendingModeStoresTheTwoByTwoStrainEnergy) {
  // u_r = d h_a (and separately u_z = d h_a), h = (1, -1, 1, -1), i.e. u = d xi eta on a
  // rectangle: at (xi, eta) e_rr = 2 d eta / hr, gamma_rz = 2 d xi / hz, e_tt = d xi eta / r
  // (u_z: e_zz = 2 d xi / hz, gamma_rz = 2 d eta / hr). Strain energy by the 2 x 2 rule:
  // sum_g 2 pi r_g (hr hz / 4) W(eps_g), W = lambda tr^2 / 2 + G (e:e) + G gamma^2 / 2. One
  // committed update from rest gives E_I = V sigma : eps / 2 exactly but for the mid-step
  // geometry, O(d / h) = 1e-6. The one-point element without hourglass control sees no strain.
  const double nu = 0.3, G = kE / (2 * (1 + nu)), lambda = kE * nu / ((1 + nu) * (1 - 2 * nu));
  const double hr = 1e-3, hz = 0.8e-3, d = 1e-9, hv[4] = {1, -1, 1, -1};
  for (double r0 : {1.0, 2e-3, 0.0}) {
    for (int dir : {0, 1}) {
      const std::array<double, 4> r = {r0, r0 + hr, r0 + hr, r0}, z = {0, 0, hz, hz};
      OneQuad f(r, z, Foam(nu), Full()), q(r, z, Foam(nu), ReducedWithoutHourglass());
      for (OneQuad* o : {&f, &q})
        for (int a = 0; a < 4; ++a) o->nodes.u[dir][a] = d * hv[a];
      f.InternalForce(0.0, true);
      q.InternalForce(0.0, true);
      double expected = 0.0;
      for (int g = 0; g < 4; ++g) {
        const double xi = kXi[g], eta = kEta[g], rg = r0 + 0.5 * hr * (1 + xi);
        const double err = dir == 0 ? 2 * d * eta / hr : 0.0;
        const double ezz = dir == 1 ? 2 * d * xi / hz : 0.0;
        const double ett = dir == 0 ? d * xi * eta / rg : 0.0;
        const double gam = dir == 0 ? 2 * d * xi / hz : 2 * d * eta / hr;
        const double tr = err + ezz + ett;
        const double w =
            0.5 * lambda * tr * tr + G * (err * err + ezz * ezz + ett * ett) + 0.5 * G * gam * gam;
        expected += 2 * M_PI * rg * 0.25 * hr * hz * w;
      }
      const std::string where = "r0 " + std::to_string(r0) + " dir " + std::to_string(dir);
      EXPECT_NEAR(f.group.energies().internal, expected, 1e-5 * expected) << where;
      EXPECT_EQ(f.group.energies().artificial, 0.0) << where;
      EXPECT_LT(std::abs(q.group.energies().internal), 1e-9 * expected) << where;
      if (r0 == 1.0) {
        // Far from the axis, the plane-strain closed form of the 2 x 2 rule (xi^2 = eta^2 = 1/3):
        // E = V / 2 [(lambda + 2G) 4 d^2 / (3 h_1^2) + G 4 d^2 / (3 h_2^2)], to O(h / r).
        const double V = 2 * M_PI * (r0 + 0.5 * hr) * hr * hz;
        const double h1 = dir == 0 ? hr : hz, h2 = dir == 0 ? hz : hr;
        const double plane =
            0.5 * V *
            ((lambda + 2 * G) * 4 * d * d / (3 * h1 * h1) + G * 4 * d * d / (3 * h2 * h2));
        EXPECT_NEAR(f.group.energies().internal, plane, 2e-3 * plane) << where;
      }
    }
  }
}

TEST(AxisymQuadFull, RigidRotationRotatesThePointStressesAndStrainsOnlyTheHoop) {
  // As the one-point test: strain the element homogeneously, then rotate it rigidly by 30 deg
  // about its node-average point in three committed increments. At every Gauss point the
  // mid-step gradient is a pure rotation (deps_rr = deps_zz = deps_rz = 0, R exact), but the
  // point moves radially, so its hoop strains by du_r(g) / r_mid(g) (an r-z rotation is not
  // rigid in 3D). With nu = 0 (lambda = 0) that changes s_tt only, by E times the sum of the
  // increments: the in-plane stress is rotated exactly, its invariants kept.
  OneQuad q({0.01, 0.011, 0.0112, 0.0099}, {0.0, 0.0001, 0.001, 0.0012}, Foam(0.0), Full());
  for (int a = 0; a < 4; ++a) {
    q.nodes.u[0][a] = 1e-3 * (q.nodes.X[0][a] - 0.01) + 2e-3 * q.nodes.X[1][a];
    q.nodes.u[1][a] = 5e-4 * (q.nodes.X[0][a] - 0.01) - 3e-3 * q.nodes.X[1][a];
  }
  q.group.AddInternalForces(q.nodes, 0.0, true);
  std::array<Eigen::Matrix2d, 4> sigma0;
  std::array<double, 4> stt;
  for (int g = 0; g < 4; ++g) {
    const double* s = q.group.point_stress(0, g);
    sigma0[g] << s[0], s[3], s[3], s[1];
    stt[g] = s[2];
  }
  ASSERT_GT(std::abs(sigma0[0](0, 1)), 0.1 * std::abs(sigma0[0](0, 0)));
  double x0[4], z0[4], cr = 0.0, cz = 0.0;
  for (int a = 0; a < 4; ++a) {
    x0[a] = q.nodes.Position(a, 0);
    z0[a] = q.nodes.Position(a, 1);
    cr += 0.25 * x0[a];
    cz += 0.25 * z0[a];
  }
  const double step = 10.0 * M_PI / 180.0;
  double prev[4];
  std::copy(x0, x0 + 4, prev);
  for (int k = 1; k <= 3; ++k) {
    const double c = std::cos(k * step), sn = std::sin(k * step);
    double now[4];
    for (int a = 0; a < 4; ++a) {
      now[a] = cr + c * (x0[a] - cr) - sn * (z0[a] - cz);
      q.nodes.u[0][a] = now[a] - q.nodes.X[0][a];
      q.nodes.u[1][a] = cz + sn * (x0[a] - cr) + c * (z0[a] - cz) - q.nodes.X[1][a];
    }
    for (int g = 0; g < 4; ++g) {
      double du = 0.0, rm = 0.0;
      for (int a = 0; a < 4; ++a) {
        du += N(a, kXi[g], kEta[g]) * (now[a] - prev[a]);
        rm += N(a, kXi[g], kEta[g]) * 0.5 * (now[a] + prev[a]);
      }
      stt[g] += kE * du / rm;
    }
    std::copy(now, now + 4, prev);
    q.group.AddInternalForces(q.nodes, k * 1e-6, true);
  }
  Eigen::Matrix2d Q;
  Q << std::cos(3 * step), -std::sin(3 * step), std::sin(3 * step), std::cos(3 * step);
  double mean[4] = {0, 0, 0, 0};
  for (int g = 0; g < 4; ++g) {
    const Eigen::Matrix2d expected = Q * sigma0[g] * Q.transpose();
    const double* s = q.group.point_stress(0, g);
    // Round-off as in the one-point test: 1e-10 of the stress.
    const double tol = 1e-10 * sigma0[g].norm();
    EXPECT_NEAR(s[0], expected(0, 0), tol) << "point " << g;
    EXPECT_NEAR(s[1], expected(1, 1), tol) << "point " << g;
    EXPECT_NEAR(s[3], expected(0, 1), tol) << "point " << g;
    EXPECT_NEAR(s[2], stt[g], tol) << "point " << g;
    // The in-plane invariants: trace and the deviatoric norm.
    const Eigen::Matrix2d now{{s[0], s[3]}, {s[3], s[1]}};
    EXPECT_NEAR(now.trace(), sigma0[g].trace(), tol);
    EXPECT_NEAR(now.determinant(), sigma0[g].determinant(), tol * sigma0[g].norm());
    for (int c = 0; c < 4; ++c) mean[c] += 0.25 * s[c];
  }
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(q.group.stress(0)[c], mean[c], 1e-12 * std::abs(mean[0]));
}

TEST(AxisymQuadFull, FreeVibrationBalancesEnergyToSecondOrderInTheIncrement) {
  // A free element next to the axis started with a mixed velocity field (bending, stretch and
  // hoop), bulk viscosity on: E_I + E_VD + E_KE stays E_KE(0) up to the central difference's
  // shadow-energy error, which is O(dt^2): halving dt divides it by about 4 (>= 3.5 asserted,
  // i.e. an observed order above 1.8). No artificial energy.
  auto run = [](double safety) {
    Model m;
    const double h = 1e-3, R = 0.5e-3;
    for (auto [r, z] : {std::pair{R, 0.0}, {R + h, 0.0}, {R + 1.2 * h, h}, {R, 0.9 * h}})
      m.nodes.Add(r, z, 0);
    m.axisym.emplace_back("q", Foam(0.3), Full());
    m.axisym[0].AddElement(m.nodes, {0, 1, 2, 3});
    m.AssembleMass();
    const double vr[4] = {0.02, -0.01, 0.015, -0.02}, vz[4] = {-0.01, 0.02, 0.005, -0.01};
    for (int a = 0; a < 4; ++a) {
      m.nodes.v[0][a] = vr[a];
      m.nodes.v[1][a] = vz[a];
    }
    ExplicitSettings s;
    s.duration = 20e-6;  // a few periods of the lowest deformation mode
    s.safety_factor = safety;
    ExplicitSolver solver(m, s);
    return solver.Run();
  };
  const RunResult coarse = run(0.4), fine = run(0.2);
  ASSERT_EQ(coarse.status, RunStatus::kCompleted) << coarse.message;
  ASSERT_EQ(fine.status, RunStatus::kCompleted) << fine.message;
  EXPECT_EQ(coarse.ledger.artificial, 0.0);
  EXPECT_GT(coarse.ledger.internal, 0.0);
  EXPECT_GT(coarse.ledger.viscous, 0.0);
  EXPECT_GT(coarse.max_relative_error, 0.0);
  // omega_max dt <= 2 safety (the increment is safety times a bound of 2 / omega_max), so
  // the shadow-energy error (omega dt)^2 / 4 is at most safety^2 (measured 0.019 at 0.4).
  EXPECT_LT(coarse.max_relative_error, 0.4 * 0.4);
  EXPECT_GT(coarse.max_relative_error / fine.max_relative_error, 3.5);  // measured 4.04
  RecordProperty("max_relative_error_coarse", std::to_string(coarse.max_relative_error));
  RecordProperty("max_relative_error_fine", std::to_string(fine.max_relative_error));
}

TEST(AxisymQuadFull, CrushableFoamInUniaxialStrainOnTheAxisGivesTheOnePointReaction) {
  // One element [0, h]^2 on the axis, u_r = 0, the top driven down to 30 % strain in 60
  // committed increments of 0.1 us (rates, so bulk viscosity, included): uniform strain at
  // every point, so the same stress and compaction, and the same total reaction on the top
  // nodes (the 2 x 2 rule's extra s_zz h_a / 12 moment sums to zero over the top pair).
  const CrushableFoam foam(foam_test::Foam71(0.1));
  const double h = 1e-3;
  const std::array<double, 4> r = {0, h, h, 0}, z = {0, 0, h, h};
  OneQuad f(r, z, std::make_shared<CrushableFoam>(foam), Full());
  OneQuad q(r, z, std::make_shared<CrushableFoam>(foam), {});
  double largest = 0.0;
  for (int k = 1; k <= 60; ++k) {
    const double eps = 0.3 * k / 60.0;
    for (OneQuad* o : {&f, &q})
      for (int a = 0; a < 4; ++a) o->nodes.u[1][a] = -eps * o->nodes.X[1][a];
    const Eigen::Matrix<double, 8, 1> ff = f.InternalForce(k * 1e-7, true);
    const Eigen::Matrix<double, 8, 1> fq = q.InternalForce(k * 1e-7, true);
    const double rf = ff(5) + ff(7), rq = fq(5) + fq(7);
    largest = std::max(largest, std::abs(rq));
    // Round-off of two different sums of the same terms: 1e-10 of the reaction.
    EXPECT_NEAR(rf, rq, 1e-10 * std::abs(rq)) << "step " << k;
    for (int g = 0; g < 4; ++g)
      EXPECT_NEAR(f.group.point_state(0, g)[CrushableFoam::kEpsVolPl],
                  q.group.state(0)[CrushableFoam::kEpsVolPl], 1e-10)
          << "step " << k;
  }
  EXPECT_GT(q.group.state(0)[CrushableFoam::kEpsVolPl], 0.1);  // well into the crushing
  EXPECT_GT(largest, 1.6e6 * M_PI * h * h / 2);  // above the initial yield force, sigma_c0 pi h^2
  EXPECT_NEAR(f.group.energies().internal, q.group.energies().internal,
              1e-9 * q.group.energies().internal);
}

// Linear elastic until a point's compression -tr(eps) reaches e_fail, then failed with zero
// stress (state [0] = tr(eps), [1] = failed flag).
class BrittleElastic final : public SolidMaterial {
 public:
  explicit BrittleElastic(double e_fail) : elastic_(kE, 0.0, kRho), e_fail_(e_fail) {}
  std::string name() const override { return "brittle elastic (test)"; }
  double density() const override { return kRho; }
  double bulk_modulus() const override { return elastic_.bulk_modulus(); }
  double shear_modulus() const override { return elastic_.shear_modulus(); }
  int num_state() const override { return 2; }
  void Update(int n, const double* deps, const double* len, double* stress,
              double* state) const override {
    for (int i = 0; i < n; ++i) {
      double* z = state + 2 * i;
      double* s = stress + 6 * i;
      if (z[1] >= 1.0) continue;
      elastic_.Update(1, deps + 6 * i, len + i, s, nullptr);
      z[0] += deps[6 * i] + deps[6 * i + 1] + deps[6 * i + 2];
      if (-z[0] >= e_fail_) {
        z[1] = 1.0;
        std::fill(s, s + 6, 0.0);
      }
    }
  }
  bool Failed(const double* state) const override { return state[1] >= 1.0; }

 private:
  LinearElastic elastic_;
  double e_fail_;
};

TEST(AxisymQuadFull, AnElementIsDeletedWhenAnyOfItsPointsFails) {
  // u_z = -c z r / R on [R, R + h] x [0, h]: e_zz = -c r / R grows with r, so the outer points
  // (1, 2) reach e_fail = 1e-3 first. The element goes at the first update where they do,
  // while its inner points (and the one-point element's centre) are still intact; its energy
  // is then all eroded.
  const double R = 1e-3, h = 1e-3, e_fail = 1e-3;
  const std::array<double, 4> r = {R, R + h, R + h, R}, z = {0, 0, h, h};
  OneQuad f(r, z, std::make_shared<BrittleElastic>(e_fail), Full());
  OneQuad q(r, z, std::make_shared<BrittleElastic>(e_fail), {});
  const double r_outer = R + 0.5 * h * (1 + kG), r_centre = R + 0.5 * h;
  int deleted_at = -1;
  for (int k = 1; k <= 40 && deleted_at < 0; ++k) {
    const double c = 2.5e-5 * k;  // the outer points' compression passes e_fail at k = 23
    for (OneQuad* o : {&f, &q})
      for (int a = 0; a < 4; ++a) o->nodes.u[1][a] = -c * o->nodes.X[1][a] * o->nodes.X[0][a] / R;
    const double energy_before = f.group.energies().internal;
    f.InternalForce(k * 1e-7, true);
    q.InternalForce(k * 1e-7, true);
    // Whether a point failed, from its own state (the sum of the mid-step increments of
    // c z r / R is not exactly c r / R, and the two outer points differ slightly).
    const SolidMaterial& mat = f.group.material();
    int failed = 0;
    for (int g = 0; g < 4; ++g) failed += mat.Failed(f.group.point_state(0, g));
    EXPECT_EQ(f.group.deleted(0), failed > 0) << "step " << k;
    if (f.group.deleted(0)) {
      deleted_at = k;
      EXPECT_TRUE(mat.Failed(f.group.point_state(0, 1)) || mat.Failed(f.group.point_state(0, 2)));
      EXPECT_FALSE(mat.Failed(f.group.point_state(0, 0)));
      EXPECT_FALSE(mat.Failed(f.group.point_state(0, 3)));
      EXPECT_FALSE(q.group.deleted(0));  // the centre is below e_fail
      EXPECT_LT(c * r_centre / R, e_fail);
      EXPECT_EQ(f.group.num_deleted(), 1);
      for (int g = 0; g < 4; ++g)
        for (int cpt = 0; cpt < 6; ++cpt) EXPECT_EQ(f.group.point_stress(0, g)[cpt], 0.0);
      EXPECT_EQ(f.group.pressure(0), 0.0);
      EXPECT_EQ(f.group.mises(0), 0.0);
      const SolidEnergies en = f.group.energies();
      EXPECT_EQ(en.eroded, f.group.element_energy(0));
      EXPECT_GT(en.eroded, 0.0);
      EXPECT_NEAR(en.internal, f.group.element_energy(0), 1e-12 * en.internal);
      // At the failing update the points' new stresses never act: of the last trapezoid only
      // the half with the stresses at t_(n-1) is booked, so E_I does not drop below before.
      EXPECT_GE(en.internal, energy_before);
      // A deleted element puts no force on its nodes.
      const Eigen::Matrix<double, 8, 1> after = f.InternalForce((k + 1) * 1e-7, false);
      EXPECT_EQ(after.cwiseAbs().maxCoeff(), 0.0);
      EXPECT_EQ(f.group.ComputeStableIncrement(f.nodes).element, -1);
    }
  }
  ASSERT_GT(deleted_at, 0);
  EXPECT_GE(2.5e-5 * deleted_at * r_outer / R, 0.99 * e_fail);
}

TEST(AxisymQuadFull, AnInvertedGaussPointIsAnInversionWhileTheAreaIsPositive) {
  // Node 2 of a square pushed inwards past the diagonal 1-3 (a re-entrant corner): the area
  // stays positive, so the one-point element carries on, but det J at Gauss point 2 is
  // negative: kFull reports the inversion (and deletes the element with delete_inverted).
  const double R = 2e-3, h = 1e-3;
  const std::array<double, 4> r = {R, R + h, R + h, R}, z = {0, 0, h, h};
  const double ur2 = -0.8 * h, uz2 = -0.8 * h;  // node 2 to (R + 0.2 h, 0.2 h)
  double rn[4], zn[4];
  for (int a = 0; a < 4; ++a) {
    rn[a] = r[a] + (a == 2 ? ur2 : 0.0);
    zn[a] = z[a] + (a == 2 ? uz2 : 0.0);
  }
  ASSERT_GT((rn[2] - rn[0]) * (zn[3] - zn[1]) - (rn[3] - rn[1]) * (zn[2] - zn[0]), 0.0);
  const double det2 = DetJ(rn, zn, kXi[2], kEta[2]);
  ASSERT_LT(det2, 0.0);
  for (bool del : {false, true}) {
    AxisymQuadSettings s = Full();
    s.delete_inverted = del;
    OneQuad f(r, z, Foam(0.0), s), q(r, z, Foam(0.0), {});
    for (OneQuad* o : {&f, &q}) {
      o->nodes.u[0][2] = ur2;
      o->nodes.u[1][2] = uz2;
      o->InternalForce(1e-7, true);
    }
    EXPECT_TRUE(q.group.inversions().empty());
    ASSERT_EQ(f.group.inversions().size(), 1u);
    const InversionEvent& ev = f.group.inversions()[0];
    EXPECT_EQ(ev.element, 0);
    EXPECT_EQ(ev.deleted, del);
    EXPECT_EQ(f.group.deleted(0), del);
    EXPECT_LE(ev.area, 4.0 * det2 * (1 - 1e-12));  // 4 x the smallest point Jacobian
  }
}

TEST(AxisymQuadFull, TrialEvaluationsLeaveTheHistoryAlone) {
  const std::array<double, 4> r = {0.002, 0.003, 0.0031, 0.0018}, z = {0, 0.0001, 0.0012, 0.001};
  const CrushableFoam foam(foam_test::Foam71(0.2));
  OneQuad A(r, z, std::make_shared<CrushableFoam>(foam), Full());
  OneQuad B(r, z, std::make_shared<CrushableFoam>(foam), Full());
  auto set = [](OneQuad& q, double s) {
    for (int a = 0; a < 4; ++a) {
      q.nodes.u[0][a] = s * (1e-7 * a + 2e-8);
      q.nodes.u[1][a] = s * (-3e-7 * a * a - 4e-7 * a);
    }
  };
  for (OneQuad* o : {&A, &B}) {
    set(*o, 1.0);
    o->InternalForce(1e-7, true);
  }
  set(A, 30.0);
  const Eigen::Matrix<double, 8, 1> f1 = A.InternalForce(2e-7, false);
  const SolidEnergies e1 = A.group.AddInternalForces(A.nodes, 2e-7, false);
  const Eigen::Matrix<double, 8, 1> f2 = A.InternalForce(2e-7, false);
  EXPECT_EQ(f1, f2);
  EXPECT_GT(e1.internal, A.group.energies().internal);
  set(A, 20.0);
  set(B, 20.0);
  const Eigen::Matrix<double, 8, 1> fa = A.InternalForce(2e-7, true);
  const Eigen::Matrix<double, 8, 1> fb = B.InternalForce(2e-7, true);
  EXPECT_EQ(fa, fb);
  EXPECT_GT(B.group.state(0)[CrushableFoam::kEpsVolPl], 0.0);  // plastic: state matters
  for (int g = 0; g < 4; ++g) {
    for (int c = 0; c < 6; ++c)
      EXPECT_EQ(A.group.point_stress(0, g)[c], B.group.point_stress(0, g)[c]);
    for (int c = 0; c < A.group.num_state(); ++c)
      EXPECT_EQ(A.group.point_state(0, g)[c], B.group.point_state(0, g)[c]);
  }
  EXPECT_EQ(A.group.energies().internal, B.group.energies().internal);
  EXPECT_EQ(A.group.energies().viscous, B.group.energies().viscous);
}

TEST(AxisymQuadFull, StableIncrementBoundsTheEigenvaluesOfOneElement) {
  // As for the one-point element: dt_e without the bulk-viscosity factor against 2 / omega_max,
  // omega_max^2 the largest eigenvalue of M^-1 K (K by central differences of the force). The
  // sum of the four points' Gershgorin bounds must not be below omega_max^2 (unsafe) and not
  // far above it: the increment at least 1/2 of the limit (measured 0.61-0.87).
  struct Case {
    const char* name;
    std::array<double, 4> r, z;
  };
  const double h = 1e-3;
  const Case cases[] = {
      {"square far", {1, 1 + h, 1 + h, 1}, {0, 0, h, h}},
      {"square at r = h/2", {h / 2, 1.5 * h, 1.5 * h, h / 2}, {0, 0, h, h}},
      {"square on the axis", {0, h, h, 0}, {0, 0, h, h}},
      {"4:1 far", {1, 1 + 4 * h, 1 + 4 * h, 1}, {0, 0, h, h}},
      {"1:4 on the axis", {0, h, h, 0}, {0, 0, 4 * h, 4 * h}},
      {"4:1 on the axis", {0, 4 * h, 4 * h, 0}, {0, 0, h, h}},
      {"skewed far", {1, 1 + h, 1 + 1.5 * h, 1 + 0.5 * h}, {0, 0, h, h}},
      {"tapered far", {1, 1 + h, 1 + 0.7 * h, 1 + 0.3 * h}, {0, 0, h, h}},
      {"skewed on the axis", {0, h, 1.4 * h, 0}, {0, 0.2 * h, 1.1 * h, h}},
  };
  const double damping = std::sqrt(1.0 + 0.06 * 0.06) - 0.06;
  double lowest = 1.0, highest = 0.0;
  for (double nu : {0.0, 0.3, 0.45}) {
    for (const Case& c : cases) {
      OneQuad q(c.r, c.z, Foam(nu), Full());
      Eigen::Matrix<double, 8, 8> K = testing::FiniteDifferenceStiffness(q, 1e-12);
      K = 0.5 * (K + K.transpose()).eval();
      Eigen::Matrix<double, 8, 1> s;
      for (int k = 0; k < 8; ++k) s(k) = 1.0 / std::sqrt(q.nodes.mass[k / 2]);
      const Eigen::Matrix<double, 8, 8> A = s.asDiagonal() * K * s.asDiagonal();
      const double omega = std::sqrt(
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 8, 8>>(A).eigenvalues().maxCoeff());
      const double ratio = q.group.ElementIncrement(q.nodes, 0) / damping / (2.0 / omega);
      EXPECT_LE(ratio, 1.0 + 1e-6) << c.name << ", nu = " << nu;
      EXPECT_GE(ratio, 0.5) << c.name << ", nu = " << nu;
      lowest = std::min(lowest, ratio);
      highest = std::max(highest, ratio);
    }
  }
  RecordProperty("increment_over_limit_lowest", std::to_string(lowest));
  RecordProperty("increment_over_limit_highest", std::to_string(highest));
}

TEST(AxisymQuadFull, TheHourglassSettingsDoNotChangeItsIncrement) {
  // Full integration has no hourglass control: the viscous form's damping must not shorten its
  // increment (it did, by the viscous form's damping fraction, before).
  const std::array<double, 4> r = {1, 1.001, 1.001, 1}, z = {0, 0, 0.001, 0.001};
  AxisymQuadSettings stiff = Full(), viscous = Full();
  viscous.hourglass = HourglassForm::kViscous;
  OneQuad a(r, z, Foam(0.3), stiff), b(r, z, Foam(0.3), viscous);
  EXPECT_EQ(a.group.ElementIncrement(a.nodes, 0), b.group.ElementIncrement(b.nodes, 0));
}

}  // namespace
}  // namespace stitchsim
