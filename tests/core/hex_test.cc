// The 8-node hexahedron (one point with hourglass control, and 2 x 2 x 2 Gauss points), one
// element or a small patch at a time: patch test, power, objectivity, hourglass, mass, stable
// increment, trial evaluations, inversion, deletion and the refusal of a bad element.
#include "core/elements/hex/hex.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "core/base/error.h"
#include "core/materials/solid_material.h"

namespace stitchsim {
namespace {

constexpr double kE = 75e6, kRho = 52.0;  // the thesis's foam as a linear elastic solid
constexpr double kXi[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
constexpr double kEta[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
constexpr double kZeta[8] = {-1, -1, -1, -1, 1, 1, 1, 1};

std::shared_ptr<const SolidMaterial> Foam(double nu = 0.0) {
  return std::make_shared<LinearElastic>(kE, nu, kRho);
}

HexSettings Settings(HexIntegration integration) {
  HexSettings s;
  s.integration = integration;
  return s;
}

const char* Label(HexIntegration i) { return i == HexIntegration::kFull ? "full" : "reduced"; }

using Vec24 = Eigen::Matrix<double, 24, 1>;
using Mat24 = Eigen::Matrix<double, 24, 24>;
using Pos = std::array<Eigen::Vector3d, 8>;

// The 8 corners of the box [0, a] x [0, b] x [0, c] in C3D8 order, each moved by d[k] (if given).
Pos Box(double a, double b, double c, const std::array<Eigen::Vector3d, 8>* d = nullptr) {
  Pos p;
  for (int k = 0; k < 8; ++k) {
    p[k] =
        Eigen::Vector3d(0.5 * a * (1 + kXi[k]), 0.5 * b * (1 + kEta[k]), 0.5 * c * (1 + kZeta[k]));
    if (d) p[k] += (*d)[k];
  }
  return p;
}

// A distorted element of size about h (every corner moved by up to 0.2 h, convex).
Pos Distorted(double h) {
  const double m[8][3] = {{0.05, -0.1, 0.0},  {0.1, 0.05, -0.08}, {-0.15, 0.1, 0.05},
                          {0.0, -0.05, 0.12}, {0.1, 0.0, -0.05},  {-0.05, 0.15, 0.1},
                          {0.2, -0.1, 0.0},   {-0.1, 0.05, 0.08}};
  std::array<Eigen::Vector3d, 8> d;
  for (int k = 0; k < 8; ++k) d[k] = h * Eigen::Vector3d(m[k][0], m[k][1], m[k][2]);
  return Box(h, 1.2 * h, 0.9 * h, &d);
}

// One hexahedron over eight fresh nodes with its lumped mass assembled.
struct OneHex {
  Nodes nodes;
  HexGroup group;
  OneHex(const Pos& x, std::shared_ptr<const SolidMaterial> material, HexSettings settings = {})
      : group("h", std::move(material), settings) {
    for (int a = 0; a < 8; ++a) nodes.Add(x[a](0), x[a](1), x[a](2));
    group.AddElement(nodes, {0, 1, 2, 3, 4, 5, 6, 7});
    group.AddLumpedMass(nodes);
    for (int a = 0; a < 8; ++a) nodes.inv_mass[a] = 1.0 / nodes.mass[a];
  }
  // Internal force f_int, 24 = (x_a, y_a, z_a) node after node.
  Vec24 InternalForce(double t, bool commit) {
    for (int d = 0; d < 3; ++d) std::fill(nodes.f[d].begin(), nodes.f[d].end(), 0.0);
    group.AddInternalForces(nodes, t, commit);
    Vec24 f;
    for (int a = 0; a < 8; ++a)
      for (int d = 0; d < 3; ++d) f(3 * a + d) = -nodes.f[d][a];
    return f;
  }
  void SetDisplacement(const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& u) {
    for (int a = 0; a < 8; ++a) {
      const Eigen::Vector3d X(nodes.X[0][a], nodes.X[1][a], nodes.X[2][a]);
      const Eigen::Vector3d v = u(X);
      for (int d = 0; d < 3; ++d) nodes.u[d][a] = v(d);
    }
  }
  Eigen::Vector3d Position(int a) const {
    return {nodes.Position(a, 0), nodes.Position(a, 1), nodes.Position(a, 2)};
  }
};

// Tangent stiffness at rest by central differences of trial evaluations at t = 0.
Mat24 FiniteDifferenceStiffness(OneHex& q, double h) {
  Mat24 K;
  for (int j = 0; j < 24; ++j) {
    double& u = q.nodes.u[j % 3][j / 3];
    const double u0 = u;
    u = u0 + h;
    const Vec24 fp = q.InternalForce(0.0, false);
    u = u0 - h;
    const Vec24 fm = q.InternalForce(0.0, false);
    u = u0;
    K.col(j) = (fp - fm) / (2.0 * h);
  }
  return K;
}

// Trilinear shape-function derivatives dN_a/dxi at (xi, eta, zeta), 8 x 3.
Eigen::Matrix<double, 8, 3> NaturalDerivatives(double xi, double eta, double zeta) {
  Eigen::Matrix<double, 8, 3> d;
  for (int a = 0; a < 8; ++a) {
    d(a, 0) = 0.125 * kXi[a] * (1 + kEta[a] * eta) * (1 + kZeta[a] * zeta);
    d(a, 1) = 0.125 * kEta[a] * (1 + kXi[a] * xi) * (1 + kZeta[a] * zeta);
    d(a, 2) = 0.125 * kZeta[a] * (1 + kXi[a] * xi) * (1 + kEta[a] * eta);
  }
  return d;
}

// Independently of the element: V and integral dN_a/dx_i dV (8 x 3) by the 3 x 3 x 3 Gauss rule
// (exact too), with Eigen's inverse of J.
struct Integrals {
  double volume = 0.0;
  Eigen::Matrix<double, 8, 3> grad = Eigen::Matrix<double, 8, 3>::Zero();
};
Integrals Integrate(const Pos& x) {
  const double p[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  Integrals out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        const Eigen::Matrix<double, 8, 3> dN = NaturalDerivatives(p[i], p[j], p[k]);
        Eigen::Matrix3d J = Eigen::Matrix3d::Zero();  // J_ik = dx_i / dxi_k
        for (int a = 0; a < 8; ++a) J += x[a] * dN.row(a);
        const double wt = w[i] * w[j] * w[k] * J.determinant();
        out.volume += wt;
        out.grad += wt * dN * J.inverse();
      }
  return out;
}

// Isotropic Hooke's law, Voigt [xx, yy, zz, xy, yz, zx] with tensor shear.
Eigen::Matrix<double, 6, 1> Hooke(double nu, const Eigen::Matrix3d& d) {
  const double G = kE / (2 * (1 + nu)), lambda = kE * nu / ((1 + nu) * (1 - 2 * nu));
  const double tr = d.trace();
  Eigen::Matrix<double, 6, 1> s;
  s << lambda * tr + 2 * G * d(0, 0), lambda * tr + 2 * G * d(1, 1), lambda * tr + 2 * G * d(2, 2),
      2 * G * d(0, 1), 2 * G * d(1, 2), 2 * G * d(2, 0);
  return s;
}

Eigen::Matrix3d Tensor(const double* s) {
  Eigen::Matrix3d m;
  m << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
  return m;
}

// A 2 x 2 x 2 patch of distorted hexahedra over [0, 2h]^3: every node but the corners of the
// cube moved (the interior node 13 most), all elements of positive Jacobian. Node (i, j, k) =
// 9 k + 3 j + i.
struct Patch {
  Nodes nodes;
  HexGroup group;
  Patch(double h, double nu, HexIntegration integration)
      : group("patch", Foam(nu), Settings(integration)) {
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          const int n = 9 * k + 3 * j + i;
          const bool corner = i != 1 && j != 1 && k != 1;
          const double s = corner ? 0.0 : (n == 13 ? 0.25 : 0.12);
          nodes.Add(h * (i + s * std::sin(1.3 * n + 0.2)), h * (j + s * std::cos(2.1 * n + 0.5)),
                    h * (k + s * std::sin(0.7 * n + 1.1)));
        }
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
          const int b = 9 * k + 3 * j + i;
          group.AddElement(nodes, {b, b + 1, b + 4, b + 3, b + 9, b + 10, b + 13, b + 12});
        }
  }
};

TEST(Hex, PatchTestLinearFieldOnADistortedMeshGivesExactStrainStressAndEquilibrium) {
  // u = G X: one update from the reference gives deps = sym(L) with the mid-step gradient
  // L = G (I + G/2)^-1 in every element and, for the full element, at every point; the constant
  // stress is then in equilibrium at the interior node 13 exactly (the integrals of N_a n over
  // the shared faces cancel).
  const double nu = 0.3, h = 1e-3;
  Eigen::Matrix3d G;
  G << 2e-4, 3e-4, -1e-4, -2e-4, -5e-4, 4e-4, 1e-4, 2.5e-4, 3e-4;
  const Eigen::Matrix3d L = G * (Eigen::Matrix3d::Identity() + 0.5 * G).inverse();
  const Eigen::Matrix<double, 6, 1> sigma = Hooke(nu, 0.5 * (L + L.transpose()));
  for (HexIntegration integ : {HexIntegration::kReduced, HexIntegration::kFull}) {
    Patch p(h, nu, integ);
    for (std::size_t n = 0; n < p.nodes.size(); ++n) {
      const Eigen::Vector3d X(p.nodes.X[0][n], p.nodes.X[1][n], p.nodes.X[2][n]);
      const Eigen::Vector3d u = G * X;
      for (int d = 0; d < 3; ++d) p.nodes.u[d][n] = u(d);
    }
    const SolidEnergies en = p.group.AddInternalForces(p.nodes, 0.0, true);
    // Round-off: strains from differences of u of 1e-7 m, exact to ~1e-16 relative; 1e-12 of
    // the largest stress leaves room for the divisions by V.
    const double tol = 1e-12 * sigma.cwiseAbs().maxCoeff();
    for (int e = 0; e < 8; ++e)
      for (int g = 0; g < p.group.num_points(); ++g)
        for (int c = 0; c < 6; ++c)
          EXPECT_NEAR(p.group.point_stress(e, g)[c], sigma(c), tol)
              << Label(integ) << " element " << e << " point " << g << " component " << c;
    // The force one element's stress puts on a node: sigma h^2.
    const double scale = sigma.cwiseAbs().maxCoeff() * h * h;
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(p.nodes.f[d][13], 0.0, 1e-12 * scale) << Label(integ) << " dof " << d;
    // A linear field has no hourglass part.
    EXPECT_LE(std::abs(en.artificial), 1e-12 * en.internal) << Label(integ);
  }
}

TEST(Hex, InternalPowerIsSigmaColonDTimesVolume) {
  // f . v = V sigma : d(v) for the one point (homogeneous deformation: no hourglass force) with
  // d = sym(sum_a v_a (x) b_a), b from the 3 x 3 x 3 rule; sum_g V_g sigma : d_g for the full
  // element (one stress at every point here), i.e. the same.
  for (HexIntegration integ : {HexIntegration::kReduced, HexIntegration::kFull}) {
    OneHex q(Distorted(1e-3), Foam(0.25), Settings(integ));
    Eigen::Matrix3d A;
    A << 2e-3, 1e-3, -5e-4, -1e-3, -4e-3, 2e-3, 3e-4, 1e-3, 1.5e-3;
    q.SetDisplacement([&](const Eigen::Vector3d& X) { return A * X; });
    q.group.AddInternalForces(q.nodes, 0.0, true);
    const Vec24 f = q.InternalForce(0.0, false);  // du = 0: the same stress
    Vec24 v;
    for (int k = 0; k < 24; ++k) v(k) = std::sin(1.7 * k + 0.3);
    Pos x;
    for (int a = 0; a < 8; ++a) x[a] = q.Position(a);
    const Integrals I = Integrate(x);
    Eigen::Matrix3d gv = Eigen::Matrix3d::Zero();  // integral of grad v over V, dv_i/dx_j
    for (int a = 0; a < 8; ++a) gv += v.segment<3>(3 * a) * I.grad.row(a);
    const Eigen::Matrix3d s = Tensor(q.group.stress(0));
    const double expected = (s.cwiseProduct(gv)).sum();
    EXPECT_NEAR(f.dot(v), expected, 1e-12 * std::abs(expected)) << Label(integ);
    EXPECT_NEAR(q.group.ElementVolume(q.nodes, 0), I.volume, 1e-14 * I.volume) << Label(integ);
  }
}

TEST(Hex, RigidRotationOfAStressedElementKeepsPressureAndMisesAndRotatesTheStress) {
  // A general homogeneous strain, then a rigid rotation by 90 degrees about an oblique axis
  // through the node average in 9 committed increments of 10 degrees: with the mid-step gradient
  // Hughes-Winget makes each increment exact (deps = 0, R = the rotation).
  for (HexIntegration integ : {HexIntegration::kReduced, HexIntegration::kFull}) {
    OneHex q(Distorted(1e-3), Foam(0.3), Settings(integ));
    Eigen::Matrix3d A;
    A << 1e-3, 2e-3, -1e-3, 5e-4, -3e-3, 1e-3, -2e-4, 8e-4, 2e-3;
    q.SetDisplacement([&](const Eigen::Vector3d& X) { return A * X; });
    q.group.AddInternalForces(q.nodes, 0.0, true);
    const double p0 = q.group.pressure(0), q0 = q.group.mises(0);
    const Eigen::Matrix3d s0 = Tensor(q.group.stress(0));
    Pos x0;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int a = 0; a < 8; ++a) {
      x0[a] = q.Position(a);
      c += 0.125 * x0[a];
    }
    const Eigen::Vector3d axis = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
    const double step = 10.0 * M_PI / 180.0;
    for (int k = 1; k <= 9; ++k) {
      const Eigen::Matrix3d Q = Eigen::AngleAxisd(k * step, axis).toRotationMatrix();
      for (int a = 0; a < 8; ++a) {
        const Eigen::Vector3d xa = c + Q * (x0[a] - c);
        for (int d = 0; d < 3; ++d) q.nodes.u[d][a] = xa(d) - q.nodes.X[d][a];
      }
      q.group.AddInternalForces(q.nodes, k * 1e-6, true);
    }
    const Eigen::Matrix3d Q = Eigen::AngleAxisd(M_PI / 2, axis).toRotationMatrix();
    const Eigen::Matrix3d expected = Q * s0 * Q.transpose();
    // Round-off: positions of 1e-3 m, strains of 1e-3: stress errors ~1e-16 / 1e-3 = 1e-13 of
    // E per increment; 1e-10 of q leaves a margin.
    const double tol = 1e-10 * q0;
    EXPECT_NEAR(q.group.pressure(0), p0, tol) << Label(integ);
    EXPECT_NEAR(q.group.mises(0), q0, tol) << Label(integ);
    EXPECT_LT((Tensor(q.group.stress(0)) - expected).cwiseAbs().maxCoeff(), tol) << Label(integ);
    EXPECT_LT(std::abs(q.group.energies().artificial), 1e-10 * q.group.energies().internal)
        << Label(integ);
  }
}

TEST(Hex, HourglassModesAreResistedAndTheirWorkIsArtificialEnergy) {
  // u_i = d h_alpha on a cube: no strain, so only the hourglass stiffness k = 0.005 G V b.b
  // resists it, with f = k (gamma . u) gamma (gamma = h for a cube), stored energy
  // 1/2 k (8 d)^2, booked as artificial.
  const double h = 1e-3, d = 1e-9;  // d / h = 1e-6: geometric changes are 1e-6
  const double hv[4][8] = {{1, 1, -1, -1, -1, -1, 1, 1},
                           {1, -1, -1, 1, -1, 1, 1, -1},
                           {1, -1, 1, -1, 1, -1, 1, -1},
                           {-1, 1, -1, 1, 1, -1, 1, -1}};
  const double G = kE / 2.0, V = h * h * h;
  const double k = 0.005 * G * V * (1.5 / (h * h));  // b.b = 3 / (2 h^2) for a cube
  for (int al = 0; al < 4; ++al)
    for (int i = 0; i < 3; ++i) {
      OneHex q(Box(h, h, h), Foam(0.0));
      for (int a = 0; a < 8; ++a) q.nodes.u[i][a] = d * hv[al][a];
      const Vec24 f = q.InternalForce(0.0, true);
      const double qh = 8.0 * d;
      double work = 0.0;
      for (int a = 0; a < 8; ++a) {
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(f(3 * a + c), c == i ? k * qh * hv[al][a] : 0.0, 1e-5 * k * qh)
              << "mode " << al << " dir " << i << " node " << a;
        work += f(3 * a + i) * d * hv[al][a];
      }
      EXPECT_GT(work, 0.0);
      const SolidEnergies e = q.group.energies();
      EXPECT_NEAR(e.artificial, 0.5 * k * qh * qh, 1e-5 * 0.5 * k * qh * qh);
      EXPECT_LT(std::abs(e.internal), 1e-5 * e.artificial);
    }
  // The 12 rigid and uniform-strain modes (3 translations, u = eps E_kl X) on a distorted
  // element give no hourglass force: zero artificial energy, and the forces are those of the
  // stress alone (translations: none at all).
  for (int m = 0; m < 12; ++m) {
    OneHex q(Distorted(h), Foam(0.2));
    Eigen::Matrix3d E = Eigen::Matrix3d::Zero();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    if (m < 3)
      t(m) = 1e-4;
    else
      E((m - 3) / 3, (m - 3) % 3) = 1e-4;
    q.SetDisplacement([&](const Eigen::Vector3d& X) { return t + E * X; });
    const Vec24 f = q.InternalForce(0.0, true);
    const SolidEnergies e = q.group.energies();
    const double scale = kE * 1e-4 * h * h;  // the force of a 1e-4 strain on a node
    EXPECT_LE(std::abs(e.artificial), 1e-12 * std::max(e.internal, scale * h * 1e-4)) << m;
    if (m < 3) {
      EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-12 * scale) << m;
    }
  }
  // The viscous form resists the mode's rate: Q = c dq / dt, its work positive and artificial.
  HexSettings vs;
  vs.hourglass = HourglassForm::kViscous;
  OneHex q(Box(h, h, h), Foam(0.0), vs);
  q.InternalForce(0.0, true);
  for (int a = 0; a < 8; ++a) q.nodes.u[0][a] = d * hv[2][a];
  const Vec24 f = q.InternalForce(1e-7, true);
  const double c_d = std::sqrt(kE / kRho);
  const double c = 0.1 / 16.0 * kRho * c_d * V * std::sqrt(2.0 * 1.5 / (h * h) / 3.0);
  EXPECT_NEAR(f(0), c * 8.0 * d / 1e-7 * hv[2][0], 1e-5 * std::abs(f(0)));
  EXPECT_GT(q.group.energies().artificial, 0.0);
}

TEST(Hex, LumpedMassIsTheConsistentRowSumAndSumsToRhoV) {
  const double h = 2e-3;
  OneHex cube(Box(h, h, h), Foam());
  for (int a = 0; a < 8; ++a)
    EXPECT_NEAR(cube.nodes.mass[a], kRho * h * h * h / 8, 1e-14 * kRho * h * h * h);
  for (HexIntegration integ : {HexIntegration::kReduced, HexIntegration::kFull}) {
    const Pos x = Distorted(h);
    OneHex q(x, Foam(), Settings(integ));
    const double V = Integrate(x).volume;
    double total = 0.0;
    for (int a = 0; a < 8; ++a) total += q.nodes.mass[a];
    EXPECT_NEAR(total, kRho * V, 1e-14 * kRho * V) << Label(integ);
    EXPECT_NEAR(q.group.element_mass(0), total, 1e-15 * total) << Label(integ);
    // The consistent row sum: rho integral N_a dV, here by the 3 x 3 x 3 rule.
    const double p[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    for (int a = 0; a < 8; ++a) {
      double m = 0.0;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k) {
            Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
            const Eigen::Matrix<double, 8, 3> dN = NaturalDerivatives(p[i], p[j], p[k]);
            for (int b = 0; b < 8; ++b) J += x[b] * dN.row(b);
            const double N =
                0.125 * (1 + kXi[a] * p[i]) * (1 + kEta[a] * p[j]) * (1 + kZeta[a] * p[k]);
            m += w[i] * w[j] * w[k] * N * J.determinant();
          }
      EXPECT_NEAR(q.nodes.mass[a], kRho * m, 1e-13 * kRho * m) << Label(integ) << " node " << a;
    }
    EXPECT_NEAR(q.group.char_length(0), std::cbrt(V), 1e-14 * std::cbrt(V));
  }
}

TEST(Hex, StableIncrementBoundsTheEigenvaluesOfOneElement) {
  // dt_e / (sqrt(1 + b1^2) - b1) against 2 / omega_max of the element alone, omega_max^2 the
  // largest eigenvalue of M^-1 K, K by central differences of the force (hourglass stiffness
  // included). Cubes, bricks, a sheared and a distorted element, nu 0 .. 0.499, both
  // integrations.
  const double h = 1e-3;
  std::array<Eigen::Vector3d, 8> shear;
  for (int k = 0; k < 8; ++k) shear[k] = Eigen::Vector3d(0.5 * h * (1 + kZeta[k]), 0, 0);
  struct Case {
    const char* name;
    Pos x;
    bool cube;
  };
  const Case cases[] = {{"cube", Box(h, h, h), true},
                        {"4:1:1 brick", Box(4 * h, h, h), false},
                        {"1:2:4 brick", Box(h, 2 * h, 4 * h), false},
                        {"sheared", Box(h, h, h, &shear), false},
                        {"distorted", Distorted(h), false}};
  const double damping = std::sqrt(1.0 + 0.06 * 0.06) - 0.06;
  double lowest[2] = {1e9, 1e9}, highest[2] = {0.0, 0.0};
  for (HexIntegration integ : {HexIntegration::kReduced, HexIntegration::kFull}) {
    for (double nu : {0.0, 0.3, 0.45, 0.499}) {
      for (const Case& c : cases) {
        OneHex q(c.x, Foam(nu), Settings(integ));
        Mat24 K = FiniteDifferenceStiffness(q, 1e-12);
        K = 0.5 * (K + K.transpose()).eval();
        Vec24 s;
        for (int k = 0; k < 24; ++k) s(k) = 1.0 / std::sqrt(q.nodes.mass[k / 3]);
        const Mat24 A = s.asDiagonal() * K * s.asDiagonal();
        const double omega =
            std::sqrt(Eigen::SelfAdjointEigenSolver<Mat24>(A).eigenvalues().maxCoeff());
        const double ratio = q.group.ElementIncrement(q.nodes, 0) / damping / (2.0 / omega);
        const int i = integ == HexIntegration::kFull ? 1 : 0;
        lowest[i] = std::min(lowest[i], ratio);
        highest[i] = std::max(highest[i], ratio);
        // The central differences of a force linear in u to 1e-9 are exact to ~1e-7.
        EXPECT_LE(ratio, 1.0 + 1e-6) << Label(integ) << " " << c.name << ", nu = " << nu;
        EXPECT_GE(ratio, 0.5) << Label(integ) << " " << c.name << ", nu = " << nu;
        if (c.cube && integ == HexIntegration::kReduced) {
          // L_e is the exact limit but for the hourglass term's 6 % of omega^2 at nu = 0 (less
          // above). (dt_e loses a little more: L_b = h exceeds L_e, so the bulk viscosity's
          // damping fraction is taken larger, as the quad does when L_b > L_e.)
          const double c_d = q.group.material().WaveSpeed(kRho);
          EXPECT_GE(q.group.CharacteristicLengthOf(q.nodes, 0) / (2.0 * c_d / omega), 0.97)
              << c.name << ", nu = " << nu;
        }
      }
    }
  }
  std::printf("dt_e / (2 / omega_max): reduced %.3f .. %.3f, full %.3f .. %.3f\n", lowest[0],
              highest[0], lowest[1], highest[1]);
}

TEST(Hex, TrialEvaluationsLeaveTheHistoryAlone) {
  for (HexIntegration integ : {HexIntegration::kReduced, HexIntegration::kFull}) {
    OneHex A(Distorted(1e-3), Foam(0.2), Settings(integ)),
        B(Distorted(1e-3), Foam(0.2), Settings(integ));
    auto set = [](OneHex& q, double s) {
      for (int a = 0; a < 8; ++a)
        for (int d = 0; d < 3; ++d) q.nodes.u[d][a] = s * 1e-6 * std::sin(3.1 * a + 1.3 * d);
    };
    set(A, 1.0);
    set(B, 1.0);
    A.InternalForce(0.0, true);
    B.InternalForce(0.0, true);
    set(A, 3.0);
    const Vec24 f1 = A.InternalForce(1e-6, false);
    const SolidEnergies e1 = A.group.AddInternalForces(A.nodes, 1e-6, false);
    const Vec24 f2 = A.InternalForce(1e-6, false);
    EXPECT_EQ(f1, f2);
    EXPECT_NE(e1.internal, A.group.energies().internal);
    set(A, 2.0);
    set(B, 2.0);
    const Vec24 fa = A.InternalForce(1e-6, true);
    const Vec24 fb = B.InternalForce(1e-6, true);
    EXPECT_EQ(fa, fb) << Label(integ);
    for (int c = 0; c < 6; ++c) EXPECT_EQ(A.group.stress(0)[c], B.group.stress(0)[c]);
    EXPECT_EQ(A.group.energies().internal, B.group.energies().internal);
    EXPECT_EQ(A.group.energies().artificial, B.group.energies().artificial);
    EXPECT_EQ(A.group.energies().viscous, B.group.energies().viscous);
  }
}

TEST(Hex, AnInvertedElementIsRecordedOrDeleted) {
  for (HexIntegration integ : {HexIntegration::kReduced, HexIntegration::kFull})
    for (bool del : {false, true}) {
      HexSettings s = Settings(integ);
      s.delete_inverted = del;
      OneHex q(Box(1e-3, 1e-3, 1e-3), Foam(0.0), s);
      for (int a = 4; a < 8; ++a) q.nodes.u[2][a] = -2e-3;  // the top through the bottom
      const Vec24 f = q.InternalForce(1e-6, true);
      ASSERT_EQ(q.group.inversions().size(), 1u) << Label(integ);
      const HexInversionEvent& ev = q.group.inversions()[0];
      EXPECT_EQ(ev.element, 0);
      EXPECT_LT(ev.volume, 0.0);
      EXPECT_NEAR(ev.x[2], -0.5e-3, 1e-15);
      EXPECT_EQ(ev.deleted, del);
      EXPECT_EQ(q.group.deleted(0), del);
      EXPECT_EQ(f.cwiseAbs().maxCoeff(), 0.0);  // an inverted element puts no force
    }
}

// Linear elasticity that fails once the accumulated |deps_zz| passes a threshold (1 state).
class FailingElastic final : public SolidMaterial {
 public:
  std::string name() const override { return "failing"; }
  double density() const override { return kRho; }
  double bulk_modulus() const override { return base_.bulk_modulus(); }
  double shear_modulus() const override { return base_.shear_modulus(); }
  int num_state() const override { return 1; }
  void Update(int n, const double* deps, const double* len, double* stress,
              double* state) const override {
    base_.Update(n, deps, len, stress, nullptr);
    for (int k = 0; k < n; ++k) state[k] += std::abs(deps[6 * k + 2]);
  }
  bool Failed(const double* state) const override { return state[0] > 1e-3; }

 private:
  LinearElastic base_{kE, 0.0, kRho};
};

TEST(Hex, AFailedMaterialPointDeletesTheElementAndKeepsItsEnergyAsEroded) {
  for (HexIntegration integ : {HexIntegration::kReduced, HexIntegration::kFull}) {
    OneHex q(Box(1e-3, 1e-3, 1e-3), std::make_shared<FailingElastic>(), Settings(integ));
    q.InternalForce(0.0, true);
    for (int a = 4; a < 8; ++a) q.nodes.u[2][a] = -0.5e-6;  // strain 5e-4: alive
    q.InternalForce(1e-6, true);
    EXPECT_FALSE(q.group.deleted(0));
    const double e_alive = q.group.energies().internal;
    EXPECT_GT(e_alive, 0.0);
    for (int a = 4; a < 8; ++a) q.nodes.u[2][a] = -1.5e-6;  // 1.5e-3: failed
    const Vec24 f = q.InternalForce(2e-6, true);
    EXPECT_TRUE(q.group.deleted(0)) << Label(integ);
    EXPECT_EQ(f.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(q.group.stress(0)[2], 0.0);
    const SolidEnergies e = q.group.energies();
    EXPECT_NEAR(e.eroded, e.internal, 1e-15 * e.internal);
    // Of the deleting step's trapezoid only the half of sigma_n did work.
    const double V = 1e-9, de = 1e-3, s_n = kE * 5e-4;
    // The mid-step volume and log strain differ from V and de by O(1e-3).
    EXPECT_NEAR(e.internal - e_alive, 0.5 * V * s_n * de, 1e-2 * 0.5 * V * s_n * de)
        << Label(integ);
    EXPECT_EQ(q.group.ComputeStableIncrement(q.nodes).element, -1);
  }
}

TEST(Hex, RefusesANonPositiveVolumeNamingGroupElementAndVolume) {
  Nodes nodes;
  const Pos x = Box(1e-3, 1e-3, 1e-3);
  for (int a = 0; a < 8; ++a) nodes.Add(x[a](0), x[a](1), x[a](2));
  HexGroup g("foam3d", Foam());
  g.AddElement(nodes, {0, 1, 2, 3, 4, 5, 6, 7});
  try {
    g.AddElement(nodes, {4, 5, 6, 7, 0, 1, 2, 3});  // upside down
    FAIL() << "an inverted element was accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'foam3d'"), std::string::npos) << m;
    EXPECT_NE(m.find("element 1"), std::string::npos) << m;
    EXPECT_NE(m.find("volume -1.000000e-09 m^3"), std::string::npos) << m;
  }
  EXPECT_EQ(g.num_elements(), 1);
  EXPECT_THROW(g.AddElement(nodes, {0, 1, 2, 3, 4, 5, 6, 8}), Error);  // node out of range
}

}  // namespace
}  // namespace stitchsim
