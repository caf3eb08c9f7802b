// The axisymmetric one-point quad, one element or a small patch at a time: patch test,
// objectivity, rigid motion, hourglass, mass, stable increment, power, trial evaluations and
// the refusal of a bad element. Runs through the solver are in axisym_run_test.cc.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "core/base/error.h"
#include "core/elements/axisymmetric/quad.h"
#include "tests/core/axisym_test_util.h"

namespace stitchsim {
namespace {

using testing::Foam;
using testing::OneQuad;

// Isotropic stress increment lambda tr(d) I + 2 G d for Young's modulus E and nu.
std::array<double, 4> Hooke(double E, double nu, const std::array<double, 4>& d) {
  const double G = E / (2.0 * (1.0 + nu)), lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  const double tr = d[0] + d[1] + d[2];
  return {lambda * tr + 2 * G * d[0], lambda * tr + 2 * G * d[1], lambda * tr + 2 * G * d[2],
          2 * G * d[3]};
}

// A 2 x 2 patch of distorted quads over [r0, r0 + 2h] x [0, 2h] (interior and edge nodes moved,
// all elements convex). Node (i, j) = 3 j + i.
struct Patch {
  Nodes nodes;
  AxisymQuadGroup group;
  Patch(double r0, double h, double nu) : group("patch", Foam(nu)) {
    const double dr[9] = {0, 0.1, 0, 0, 0.3, -0.15, 0, -0.1, 0};
    const double dz[9] = {0, 0.05, 0, -0.1, -0.2, 0.1, 0, 0.15, 0};
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        const int k = 3 * j + i;
        // Nodes on r = r0 stay there (the axis, when r0 = 0).
        nodes.Add(r0 + h * (i + (i == 0 ? 0.0 : dr[k])), h * (j + dz[k]), 0.0);
      }
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        group.AddElement(nodes, {3 * j + i, 3 * j + i + 1, 3 * j + i + 4, 3 * j + i + 3});
  }
};

TEST(AxisymQuad, PatchTestLinearFieldGivesExactConstantStrainAndStress) {
  // u_r = a r, u_z = c r + d z: constant strain, hoop a, on a distorted patch touching the axis
  // and on one away from it. One update from the reference: deps = sym(L) with the mid-step
  // gradient L = G (I + G/2)^-1 (G the displacement gradient) and the hoop increment
  // a / (1 + a/2) (r_mid = r (1 + a/2) at every node).
  const double a = 2e-4, c = 3e-4, d = -5e-4, E = 75e6, nu = 0.3;
  Eigen::Matrix2d Gm;
  Gm << a, 0.0, c, d;
  const Eigen::Matrix2d L = Gm * (Eigen::Matrix2d::Identity() + 0.5 * Gm).inverse();
  const std::array<double, 4> deps = {L(0, 0), L(1, 1), a / (1.0 + 0.5 * a),
                                      0.5 * (L(0, 1) + L(1, 0))};
  const std::array<double, 4> sigma = Hooke(E, nu, deps);
  for (double r0 : {0.0, 0.02}) {
    Patch p(r0, 1e-3, nu);
    for (std::size_t n = 0; n < p.nodes.size(); ++n) {
      p.nodes.u[0][n] = a * p.nodes.X[0][n];
      p.nodes.u[1][n] = c * p.nodes.X[0][n] + d * p.nodes.X[1][n];
    }
    p.group.AddInternalForces(p.nodes, 0.0, true);
    for (int e = 0; e < 4; ++e) {
      const double* s = p.group.stress(e);
      // Round-off: the strains come from differences of u of 1e-7 m, exact to ~1e-16
      // relative; 1e-12 of the largest stress leaves room for the 2 A and r_c divisions.
      const double tol = 1e-12 * std::abs(sigma[0]);
      EXPECT_NEAR(s[0], sigma[0], tol) << "r0 " << r0 << " element " << e;
      EXPECT_NEAR(s[1], sigma[1], tol) << "r0 " << r0 << " element " << e;
      EXPECT_NEAR(s[2], sigma[2], tol) << "r0 " << r0 << " element " << e;
      EXPECT_NEAR(s[3], sigma[3], tol) << "r0 " << r0 << " element " << e;
      EXPECT_EQ(s[4], 0.0);
      EXPECT_EQ(s[5], 0.0);
    }
  }
}

TEST(AxisymQuad, ConstantStressOnRectanglesIsInEquilibriumAtInteriorNodes) {
  // sigma_rr = sigma_tt, sigma_zz constant, sigma_rz = 0 satisfies the axisymmetric equilibrium
  // equations; on rectangles (of unequal sizes) the one-point forces at the interior node then
  // cancel exactly: the centre rule integrates d(N_a r)/dr and N_a r dz exactly there.
  Nodes nodes;
  const double rs[3] = {0.0, 0.7e-3, 2.0e-3}, zs[3] = {0.0, 1.3e-3, 2.0e-3};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) nodes.Add(rs[i], zs[j], 0.0);
  AxisymQuadGroup g("rect", Foam(0.3));
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i)
      g.AddElement(nodes, {3 * j + i, 3 * j + i + 1, 3 * j + i + 4, 3 * j + i + 3});
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    nodes.u[0][n] = 1e-4 * nodes.X[0][n];
    nodes.u[1][n] = -3e-4 * nodes.X[1][n];
  }
  g.AddInternalForces(nodes, 0.0, true);
  // Scale: the force one element's stress puts on a node, sigma V / h.
  const double scale = std::abs(g.stress(0)[1]) * 2 * M_PI * 1e-3 * 1e-3;
  EXPECT_NEAR(nodes.f[0][4], 0.0, 1e-12 * scale);
  EXPECT_NEAR(nodes.f[1][4], 0.0, 1e-12 * scale);
}

TEST(AxisymQuad, InternalPowerIsSigmaColonDTimesVolume) {
  // f . v = V sigma : d(v) + (hourglass power, zero here) at the current configuration, for any
  // v, with d computed independently from the isoparametric Jacobian at the centre.
  OneQuad q({0.01, 0.0112, 0.0118, 0.0097}, {0.0, 0.0003, 0.0011, 0.0009}, Foam(0.25));
  for (int a = 0; a < 4; ++a) {  // a homogeneous deformation, so no hourglass force
    q.nodes.u[0][a] = 2e-3 * q.nodes.X[0][a] + 1e-3 * q.nodes.X[1][a];
    q.nodes.u[1][a] = -1e-3 * q.nodes.X[0][a] - 4e-3 * q.nodes.X[1][a];
  }
  q.group.AddInternalForces(q.nodes, 0.0, true);
  const Eigen::Matrix<double, 8, 1> f = q.InternalForce(0.0, false);  // du = 0: same stress
  const double v[8] = {0.3, -1.2, 0.7, 0.4, -0.5, 0.9, 1.1, -0.2};    // (v_r, v_z) per node
  const double xi_a[4] = {-1, 1, 1, -1}, eta_a[4] = {-1, -1, 1, 1};
  Eigen::Matrix2d J = Eigen::Matrix2d::Zero();  // d(r, z)/d(xi, eta) at the centre
  double rc = 0.0, vr_mean = 0.0;
  for (int a = 0; a < 4; ++a) {
    const double r = q.nodes.Position(a, 0), z = q.nodes.Position(a, 1);
    J(0, 0) += 0.25 * xi_a[a] * r;
    J(0, 1) += 0.25 * eta_a[a] * r;
    J(1, 0) += 0.25 * xi_a[a] * z;
    J(1, 1) += 0.25 * eta_a[a] * z;
    rc += 0.25 * r;
    vr_mean += 0.25 * v[2 * a];
  }
  Eigen::Matrix2d grad_v = Eigen::Matrix2d::Zero();  // dv_i/dx_j
  for (int a = 0; a < 4; ++a) {
    const Eigen::Vector2d dN =
        J.transpose().inverse() * Eigen::Vector2d(0.25 * xi_a[a], 0.25 * eta_a[a]);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) grad_v(i, j) += v[2 * a + i] * dN(j);
  }
  const double* s = q.group.stress(0);
  const double V = 2 * M_PI * rc * 4.0 * J.determinant();
  const double expected = V * (s[0] * grad_v(0, 0) + s[1] * grad_v(1, 1) + s[2] * vr_mean / rc +
                               s[3] * (grad_v(0, 1) + grad_v(1, 0)));
  double power = 0.0;
  for (int k = 0; k < 8; ++k) power += f(k) * v[k];
  // Both sides are sums of a few terms of size |expected|: round-off ~1e-15 relative.
  EXPECT_NEAR(power, expected, 1e-12 * std::abs(expected));
}

TEST(AxisymQuad, RigidRotationOfAStressedElementKeepsPressureAndMisesAndRotatesTheStress) {
  // Strain the element (a general homogeneous deformation), then rotate it rigidly by 30 deg
  // about its node-average point in three committed increments of 10 deg. Hughes-Winget with
  // the mid-step gradient makes each increment exact: deps = 0, R = the rotation (about the
  // node-average point the mean of du_r is 0, so no hoop strain either).
  OneQuad q({0.01, 0.011, 0.0112, 0.0099}, {0.0, 0.0001, 0.001, 0.0012}, Foam(0.3));
  for (int a = 0; a < 4; ++a) {
    q.nodes.u[0][a] = 1e-3 * (q.nodes.X[0][a] - 0.01) + 2e-3 * q.nodes.X[1][a];
    q.nodes.u[1][a] = 5e-4 * (q.nodes.X[0][a] - 0.01) - 3e-3 * q.nodes.X[1][a];
  }
  q.group.AddInternalForces(q.nodes, 0.0, true);
  const double p0 = q.group.pressure(0), q0 = q.group.mises(0);
  const double* s = q.group.stress(0);
  Eigen::Matrix2d sigma0;
  sigma0 << s[0], s[3], s[3], s[1];
  const double stt0 = s[2];
  ASSERT_GT(std::abs(s[3]), 0.1 * std::abs(s[0]));  // a shear component, so the sense shows
  double x0[4], z0[4], cr = 0.0, cz = 0.0;
  for (int a = 0; a < 4; ++a) {
    x0[a] = q.nodes.Position(a, 0);
    z0[a] = q.nodes.Position(a, 1);
    cr += 0.25 * x0[a];
    cz += 0.25 * z0[a];
  }
  const double step = 10.0 * M_PI / 180.0;
  for (int k = 1; k <= 3; ++k) {
    const double c = std::cos(k * step), sn = std::sin(k * step);
    for (int a = 0; a < 4; ++a) {
      q.nodes.u[0][a] = cr + c * (x0[a] - cr) - sn * (z0[a] - cz) - q.nodes.X[0][a];
      q.nodes.u[1][a] = cz + sn * (x0[a] - cr) + c * (z0[a] - cz) - q.nodes.X[1][a];
    }
    q.group.AddInternalForces(q.nodes, k * 1e-6, true);
  }
  Eigen::Matrix2d Q;
  Q << std::cos(3 * step), -std::sin(3 * step), std::sin(3 * step), std::cos(3 * step);
  const Eigen::Matrix2d expected = Q * sigma0 * Q.transpose();
  // Round-off: positions of 1e-2 m against element sizes of 1e-3 m and strains of 1e-3 give
  // stress errors of ~1e-16 * 10 / 1e-3 = 1e-12 relative; 1e-10 leaves a margin.
  const double tol = 1e-10 * q0;
  EXPECT_NEAR(q.group.pressure(0), p0, tol);
  EXPECT_NEAR(q.group.mises(0), q0, tol);
  EXPECT_NEAR(s[0], expected(0, 0), tol);
  EXPECT_NEAR(s[1], expected(1, 1), tol);
  EXPECT_NEAR(s[3], expected(0, 1), tol);
  EXPECT_NEAR(s[2], stt0, tol);
}

TEST(AxisymQuad, RigidTranslationInZGivesNoForceButOneInRIsAHoopStrain) {
  OneQuad q({0.01, 0.011, 0.011, 0.01}, {0.0, 0.0, 0.001, 0.001}, Foam(0.0));
  for (int k = 1; k <= 3; ++k) {
    for (int a = 0; a < 4; ++a) q.nodes.u[1][a] = 1e-3 * k;  // 1 mm a step
    const Eigen::Matrix<double, 8, 1> f = q.InternalForce(1e-6 * k, true);
    // b sums to zero exactly (b_2 = -b_0, b_3 = -b_1), so only the hourglass sum carries
    // round-off: against the force of a 1e-3 strain, E 1e-3 V / h ~ 5e2 N, 1e-12 of it.
    const double scale = 75e6 * 1e-3 * 2 * M_PI * 0.0105 * 1e-6 / 1e-3;
    EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-12 * scale) << "step " << k;
  }
  EXPECT_LT(std::abs(q.group.stress(0)[1]), 1e-20);
  // A radial "translation" is not rigid in 3D: it stretches the hoop by du / r_mid.
  OneQuad s({0.01, 0.011, 0.011, 0.01}, {0.0, 0.0, 0.001, 0.001}, Foam(0.0));
  for (int a = 0; a < 4; ++a) s.nodes.u[0][a] = 1e-6;
  s.InternalForce(0.0, true);
  EXPECT_NEAR(s.group.stress(0)[2], 75e6 * 1e-6 / (0.0105 + 0.5e-6), 1e-12 * 75e6 * 1e-4);
}

TEST(AxisymQuad, HourglassModeIsResistedAndItsWorkIsArtificialEnergy) {
  // u_r = d h_a, h = (1, -1, 1, -1), on a square far from the axis: no strain, so only the
  // hourglass stiffness k = 0.005 G V b.b resists it, with f_ra = k (gamma . u) gamma_a.
  const double h = 1e-3, R = 1.0, d = 1e-9;  // d / h = 1e-6: geometric changes are 1e-6
  OneQuad q({R, R + h, R + h, R}, {0.0, 0.0, h, h}, Foam(0.0));
  const double hv[4] = {1, -1, 1, -1};
  for (int a = 0; a < 4; ++a) q.nodes.u[0][a] = d * hv[a];
  const Eigen::Matrix<double, 8, 1> f = q.InternalForce(0.0, true);
  const double G = 75e6 / 2.0, V = 2 * M_PI * (R + 0.5 * h) * h * h;
  const double k = 0.005 * G * V * (2.0 / (h * h));  // b.b = 2 / h^2 for a square
  const double q_hg = 4.0 * d;                       // gamma = h for a rectangle
  double work = 0.0;
  for (int a = 0; a < 4; ++a) {
    // Tolerance 1e-5: gamma and b are those of the deformed square, different by O(d / h).
    EXPECT_NEAR(f(2 * a), k * q_hg * hv[a], 1e-5 * k * q_hg) << "node " << a;
    EXPECT_NEAR(f(2 * a + 1), 0.0, 1e-5 * k * q_hg) << "node " << a;
    work += f(2 * a) * d * hv[a];
  }
  EXPECT_GT(work, 0.0);  // the force opposes the mode
  const SolidEnergies e = q.group.energies();
  EXPECT_NEAR(e.artificial, 0.5 * k * q_hg * q_hg, 1e-5 * 0.5 * k * q_hg * q_hg);
  EXPECT_NEAR(e.artificial, 0.5 * work, 1e-5 * work);
  EXPECT_LT(std::abs(e.internal), 1e-5 * e.artificial);
}

TEST(AxisymQuad, LumpedMassIsTheConsistentRowSumAndGivesAxisNodesMass) {
  // A square [0, h]^2 on the axis: m = rho 2 pi integral N_a r dA = rho pi h^3 / 6 at the axis
  // nodes and rho pi h^3 / 3 at the outer ones (area-weighted lumping would give the axis 0).
  const double h = 2e-3, rho = 52.0;
  OneQuad q({0.0, h, h, 0.0}, {0.0, 0.0, h, h}, Foam(0.0));
  const double axis = rho * M_PI * h * h * h / 6.0;
  EXPECT_NEAR(q.nodes.mass[0], axis, 1e-14 * axis);
  EXPECT_NEAR(q.nodes.mass[3], axis, 1e-14 * axis);
  EXPECT_NEAR(q.nodes.mass[1], 2.0 * axis, 1e-14 * axis);
  EXPECT_NEAR(q.nodes.mass[2], 2.0 * axis, 1e-14 * axis);
  // A general quad: the sum is rho 2 pi integral r dA, by the polygon moment formula
  // integral r dA = (1/6) sum (r_i + r_i+1)(r_i z_i+1 - r_i+1 z_i).
  const std::array<double, 4> r = {0.001, 0.004, 0.0035, 0.0005}, z = {0.0, 0.001, 0.003, 0.002};
  OneQuad g(r, z, Foam(0.0));
  double moment = 0.0;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    moment += (r[i] + r[j]) * (r[i] * z[j] - r[j] * z[i]) / 6.0;
  }
  const double total = g.nodes.mass[0] + g.nodes.mass[1] + g.nodes.mass[2] + g.nodes.mass[3];
  EXPECT_NEAR(total, rho * 2 * M_PI * moment, 1e-14 * total);
  EXPECT_NEAR(g.group.element_mass(0), total, 1e-15 * total);
}

TEST(AxisymQuad, StableIncrementBoundsTheEigenvaluesOfOneElement) {
  // dt_e (without the bulk-viscosity factor sqrt(1 + b1^2) - b1) against 2 / omega_max of the
  // element alone, omega_max^2 the largest eigenvalue of M^-1 K, K by central differences of
  // the force (hourglass stiffness included) and Eigen. Squares, rectangles, a skewed and a
  // tapered quad, far from the axis, next to it and touching it, nu from 0 to 0.499.
  struct Case {
    const char* name;
    std::array<double, 4> r, z;
    bool exact;  // a square far from the axis: the bound is the limit
  };
  const double h = 1e-3;
  const Case cases[] = {
      {"square far", {1, 1 + h, 1 + h, 1}, {0, 0, h, h}, true},
      {"square at r = h/2", {h / 2, 1.5 * h, 1.5 * h, h / 2}, {0, 0, h, h}, false},
      {"square on the axis", {0, h, h, 0}, {0, 0, h, h}, false},
      {"4:1 far", {1, 1 + 4 * h, 1 + 4 * h, 1}, {0, 0, h, h}, false},
      {"1:4 on the axis", {0, h, h, 0}, {0, 0, 4 * h, 4 * h}, false},
      {"4:1 on the axis", {0, 4 * h, 4 * h, 0}, {0, 0, h, h}, false},
      {"skewed far", {1, 1 + h, 1 + 1.5 * h, 1 + 0.5 * h}, {0, 0, h, h}, false},
      {"tapered far", {1, 1 + h, 1 + 0.7 * h, 1 + 0.3 * h}, {0, 0, h, h}, false},
  };
  const double damping = std::sqrt(1.0 + 0.06 * 0.06) - 0.06;
  for (double nu : {0.0, 0.3, 0.45, 0.499}) {
    for (const Case& c : cases) {
      OneQuad q(c.r, c.z, Foam(nu));
      Eigen::Matrix<double, 8, 8> K = testing::FiniteDifferenceStiffness(q, 1e-12);
      K = 0.5 * (K + K.transpose()).eval();
      Eigen::Matrix<double, 8, 1> s;
      for (int k = 0; k < 8; ++k) s(k) = 1.0 / std::sqrt(q.nodes.mass[k / 2]);
      const Eigen::Matrix<double, 8, 8> A = s.asDiagonal() * K * s.asDiagonal();
      const double omega = std::sqrt(
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 8, 8>>(A).eigenvalues().maxCoeff());
      const double ratio = q.group.ElementIncrement(q.nodes, 0) / damping / (2.0 / omega);
      // The central differences of a force linear in u to 1e-9 are exact to ~1e-7.
      EXPECT_LE(ratio, 1.0 + 1e-6) << c.name << ", nu = " << nu;
      // Tight too: the bound never costs more than a third of the increment here.
      EXPECT_GE(ratio, 0.66) << c.name << ", nu = " << nu;
      // For the square it is the exact limit, but for the hourglass term (< 1 %) that the
      // triangle inequality adds although the hourglass mode is not the top mode.
      if (c.exact) {
        EXPECT_GE(ratio, 0.985) << c.name << ", nu = " << nu;
      }
      if (c.exact && nu == 0.0) {
        // The candidates of the brief, for the record: area / longest diagonal is 1/sqrt 2 of
        // the limit at nu = 0; 2 area / longest diagonal is sqrt 2 above it (unstable).
        const double c_d = std::sqrt(75e6 / 52.0);
        EXPECT_NEAR(h / std::sqrt(2.0) / c_d / (2.0 / omega), M_SQRT1_2, 1e-3);
      }
    }
  }
}

TEST(AxisymQuad, AreaOverLongestDiagonalWouldBeUnsafeNextToTheAxis) {
  // Why L_e is not area / longest diagonal: for a 1:4 element on the axis at nu = 0.45 the
  // lighter axis nodes (mass ~ r) and the hoop stiffness put omega_max 15 % above 2 c_d / L.
  const double h = 1e-3;
  OneQuad q({0, h, h, 0}, {0, 0, 4 * h, 4 * h}, Foam(0.45));
  Eigen::Matrix<double, 8, 8> K = testing::FiniteDifferenceStiffness(q, 1e-12);
  K = 0.5 * (K + K.transpose()).eval();
  Eigen::Matrix<double, 8, 1> s;
  for (int k = 0; k < 8; ++k) s(k) = 1.0 / std::sqrt(q.nodes.mass[k / 2]);
  const double omega = std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 8, 8>>(
                                     s.asDiagonal() * K * s.asDiagonal())
                                     .eigenvalues()
                                     .maxCoeff());
  const double c_d = q.group.material().WaveSpeed(52.0);
  const double area_over_diagonal = 4 * h * h / std::hypot(h, 4 * h);
  EXPECT_GT(area_over_diagonal / c_d, 1.1 * 2.0 / omega);
}

TEST(AxisymQuad, TrialEvaluationsLeaveTheHistoryAlone) {
  // Element A: commit u1, two trials at u2 (identical results), commit u3. Element B: commit
  // u1, commit u3. Their stresses, hourglass and energies must be bitwise equal.
  const std::array<double, 4> r = {0.002, 0.003, 0.0031, 0.0018}, z = {0, 0.0001, 0.0012, 0.001};
  OneQuad A(r, z, Foam(0.2)), B(r, z, Foam(0.2));
  auto set = [](OneQuad& q, double s) {
    for (int a = 0; a < 4; ++a) {
      q.nodes.u[0][a] = s * (1e-4 * a + 2e-5);
      q.nodes.u[1][a] = s * (-3e-5 * a * a + 1e-5);
    }
  };
  set(A, 1.0);
  set(B, 1.0);
  A.InternalForce(0.0, true);
  B.InternalForce(0.0, true);
  set(A, 3.0);
  const Eigen::Matrix<double, 8, 1> f1 = A.InternalForce(1e-6, false);
  const SolidEnergies e1 = A.group.AddInternalForces(A.nodes, 1e-6, false);
  const Eigen::Matrix<double, 8, 1> f2 = A.InternalForce(1e-6, false);
  EXPECT_EQ(f1, f2);
  EXPECT_GT(e1.internal, A.group.energies().internal);  // the trial reports its increment
  set(A, 2.0);
  set(B, 2.0);
  const Eigen::Matrix<double, 8, 1> fa = A.InternalForce(1e-6, true);
  const Eigen::Matrix<double, 8, 1> fb = B.InternalForce(1e-6, true);
  EXPECT_EQ(fa, fb);
  for (int c = 0; c < 6; ++c) EXPECT_EQ(A.group.stress(0)[c], B.group.stress(0)[c]);
  EXPECT_EQ(A.group.energies().internal, B.group.energies().internal);
  EXPECT_EQ(A.group.energies().artificial, B.group.energies().artificial);
  EXPECT_EQ(A.group.energies().viscous, B.group.energies().viscous);
}

TEST(AxisymQuad, PressureAndMisesOutputs) {
  // Hydrostatic compression u = -a x: p = -3 K deps (deps = -a / (1 - a/2) each), q = 0.
  const double a = 1e-3, E = 75e6, nu = 0.25, K = E / (3 * (1 - 2 * nu));
  OneQuad q({0.01, 0.011, 0.011, 0.01}, {0.0, 0.0, 0.001, 0.001}, Foam(nu));
  for (int k = 0; k < 4; ++k) {
    q.nodes.u[0][k] = -a * q.nodes.X[0][k];
    q.nodes.u[1][k] = -a * q.nodes.X[1][k];
  }
  q.InternalForce(0.0, true);
  const double deps = -a / (1 - a / 2);
  EXPECT_NEAR(q.group.pressure(0), -3 * K * deps, 1e-10 * K * a);
  EXPECT_NEAR(q.group.mises(0), 0.0, 1e-10 * K * a);
  // Simple shear u_z = a r (u_r = a z would stretch the hoop by u_r / r): q = sqrt(3)
  // |sigma_rz| (the mid-step gradient of a simple shear is exactly a).
  OneQuad s({0.01, 0.011, 0.011, 0.01}, {0.0, 0.0, 0.001, 0.001}, Foam(nu));
  for (int k = 0; k < 4; ++k) s.nodes.u[1][k] = a * s.nodes.X[0][k];
  s.InternalForce(0.0, true);
  EXPECT_NEAR(s.group.stress(0)[3], E / (2 * (1 + nu)) * a, 1e-10 * E * a);
  EXPECT_NEAR(s.group.mises(0), std::sqrt(3.0) * std::abs(s.group.stress(0)[3]), 1e-10 * E * a);
  EXPECT_NEAR(s.group.pressure(0), 0.0, 1e-10 * E * a);
}

TEST(AxisymQuad, RefusesANonPositiveAreaNamingGroupElementAndArea) {
  Nodes nodes;
  for (auto [r, z] : {std::pair{0.0, 0.0}, {1e-3, 0.0}, {1e-3, 1e-3}, {0.0, 1e-3}})
    nodes.Add(r, z, 0.0);
  AxisymQuadGroup g("foam", Foam());
  g.AddElement(nodes, {0, 1, 2, 3});
  try {
    g.AddElement(nodes, {0, 3, 2, 1});  // clockwise
    FAIL() << "a clockwise element was accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'foam'"), std::string::npos) << m;
    EXPECT_NE(m.find("element 1"), std::string::npos) << m;
    EXPECT_NE(m.find("area -1.000000e-06 m^2"), std::string::npos) << m;
  }
  EXPECT_EQ(g.num_elements(), 1);
  nodes.Add(-1e-4, 0.0, 0.0);
  EXPECT_THROW(g.AddElement(nodes, {4, 1, 2, 3}), Error);  // r < 0
}

}  // namespace
}  // namespace stitchsim
