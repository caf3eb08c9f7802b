#ifndef STITCHSIM_CORE_MODEL_NODES_H_
#define STITCHSIM_CORE_MODEL_NODES_H_

#include <array>
#include <cstddef>
#include <vector>

#include "core/base/memory.h"

namespace stitchsim {

// Nodal data as structure of arrays, one contiguous array per component, SI units.
// The state is the displacement u from the reference position X (not the position x = X + u):
// element strains are then computed from small differences of u without the cancellation that
// positions of order 0.1 m would cause when strains are 1e-7 (Table 5.6).
struct Nodes {
  std::array<std::vector<double>, 3> X;  // reference position [m]
  std::array<std::vector<double>, 3> u;  // displacement at t_n [m]
  std::array<std::vector<double>, 3> v;  // velocity at t_(n-1/2) between steps, v_0 at start [m/s]
  std::array<std::vector<double>, 3> f;  // net force f_ext - f_int being assembled [N]
  std::vector<double> mass;              // lumped mass, mass scaling included [kg]
  std::vector<double> inv_mass;          // 1 / mass, 0 for a massless node [1/kg]

  std::size_t size() const { return mass.size(); }

  // Makes room for n nodes in all (one allocation per array instead of growth by doubling,
  // huge pages advised for large ones: core/base/memory.h).
  void Reserve(std::size_t n) {
    for (int d = 0; d < 3; ++d)
      for (std::vector<double>* a : {&X[d], &u[d], &v[d], &f[d]}) ReserveLarge(*a, n);
    ReserveLarge(mass, n);
    ReserveLarge(inv_mass, n);
  }

  // Appends a node at reference position (x, y, z) with zero state; returns its index.
  int Add(double x, double y, double z) {
    for (int d = 0; d < 3; ++d) {
      X[d].push_back(d == 0 ? x : (d == 1 ? y : z));
      u[d].push_back(0.0);
      v[d].push_back(0.0);
      f[d].push_back(0.0);
    }
    mass.push_back(0.0);
    inv_mass.push_back(0.0);
    return static_cast<int>(mass.size()) - 1;
  }

  double Position(int node, int dof) const { return X[dof][node] + u[dof][node]; }
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_MODEL_NODES_H_
