#ifndef STITCHSIM_TESTS_CORE_AXISYM_TEST_UTIL_H_
#define STITCHSIM_TESTS_CORE_AXISYM_TEST_UTIL_H_

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "core/elements/axisymmetric/quad.h"
#include "core/materials/solid_material.h"
#include "core/model/nodes.h"

namespace stitchsim::testing {

// The foam of the thesis's needle scenes as a linear elastic solid: E = 75 MPa, rho = 52 kg/m^3.
inline std::shared_ptr<const SolidMaterial> Foam(double nu = 0.0) {
  return std::make_shared<LinearElastic>(75e6, nu, 52.0);
}

// One quad over four fresh nodes (r[a], z[a]), with its lumped mass assembled.
struct OneQuad {
  Nodes nodes;
  AxisymQuadGroup group;
  OneQuad(const std::array<double, 4>& r, const std::array<double, 4>& z,
          std::shared_ptr<const SolidMaterial> material, AxisymQuadSettings settings = {})
      : group("q", std::move(material), settings) {
    for (int a = 0; a < 4; ++a) nodes.Add(r[a], z[a], 0.0);
    group.AddElement(nodes, {0, 1, 2, 3});
    group.AddLumpedMass(nodes);
    for (int a = 0; a < 4; ++a) nodes.inv_mass[a] = 1.0 / nodes.mass[a];
  }
  void ClearForces() {
    for (int d = 0; d < 3; ++d) std::fill(nodes.f[d].begin(), nodes.f[d].end(), 0.0);
  }
  // Internal force f_int (minus what AddInternalForces adds to nodes.f), 8 = (r_a, z_a).
  Eigen::Matrix<double, 8, 1> InternalForce(double t, bool commit) {
    ClearForces();
    group.AddInternalForces(nodes, t, commit);
    Eigen::Matrix<double, 8, 1> f;
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 2; ++d) f(2 * a + d) = -nodes.f[d][a];
    return f;
  }
};

// Tangent stiffness of the element at rest by central differences of the force (trial
// evaluations at t = 0, so no rate terms): K_ij = d f_i / d u_j, 8 x 8.
inline Eigen::Matrix<double, 8, 8> FiniteDifferenceStiffness(OneQuad& q, double h) {
  Eigen::Matrix<double, 8, 8> K;
  for (int j = 0; j < 8; ++j) {
    double& u = q.nodes.u[j % 2][j / 2];
    const double u0 = u;
    u = u0 + h;
    const Eigen::Matrix<double, 8, 1> fp = q.InternalForce(0.0, false);
    u = u0 - h;
    const Eigen::Matrix<double, 8, 1> fm = q.InternalForce(0.0, false);
    u = u0;
    K.col(j) = (fp - fm) / (2.0 * h);
  }
  return K;
}

}  // namespace stitchsim::testing

#endif  // STITCHSIM_TESTS_CORE_AXISYM_TEST_UTIL_H_
