// What the two force kernels of AxisymQuadGroup share (quad_reduced.cc: one point, quad_full.cc: 2
// x 2 points): the gather of an element's nodes, the bulk viscosity, the scatter of the nodal
// forces and (from core/elements/solid_group.h) the tile's slice of the committed history.
// Internal to core/elements/axisymmetric.
// Everything is inline: the kernels' passes call these per element and must stay vectorised.
#ifndef STITCHSIM_CORE_ELEMENTS_AXISYMMETRIC_KERNEL_H_
#define STITCHSIM_CORE_ELEMENTS_AXISYMMETRIC_KERNEL_H_

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/elements/solid_group.h"
#include "core/model/nodes.h"

namespace stitchsim::axisym_kernel {

// The arrays a gather reads: the nodes (global numbering) and the group's connectivity, local
// numbering and displacement at the last commit.
struct NodeView {
  const double* __restrict X0;
  const double* __restrict X1;
  const double* __restrict U0;
  const double* __restrict U1;
  const int* __restrict conn;    // 4 local nodes per element
  const int* __restrict glob;    // local -> global
  const double* __restrict ucr;  // u_r at the last commit, local numbering [m]
  const double* __restrict ucz;
};

// One element's nodes: the increment du since the last commit, the current position x and the
// mid-step position m = x - du / 2 [m].
struct ElementNodes {
  double dur[4], duz[4], mr[4], mz[4], xr[4], xz[4];
};

inline void GatherNodes(const NodeView& v, int e, ElementNodes& n) {
  for (int a = 0; a < 4; ++a) {
    const int l = v.conn[4 * e + a];
    const int g = v.glob[l];
    const double ur = v.U0[g], uz = v.U1[g];
    n.dur[a] = ur - v.ucr[l];
    n.duz[a] = uz - v.ucz[l];
    n.xr[a] = v.X0[g] + ur;
    n.xz[a] = v.X1[g] + uz;
    n.mr[a] = n.xr[a] - 0.5 * n.dur[a];
    n.mz[a] = n.xz[a] - 0.5 * n.duz[a];
  }
}

// The bulk viscosity of the kernels (ABAQUS's linear and quadratic terms).
struct BulkViscosity {
  double rho;         // density [kg/m^3]
  double wave_speed;  // c_d at rho [m/s]
  double b1;          // linear coefficient
  double b2sq;        // quadratic coefficient squared
};

// q_bv [Pa] of an element with mid-step 2A, longest diagonal squared diag2 and volumetric rate
// rt [1/s], with L_b = A / longest diagonal (rho c_d scales as sqrt(scale) under mass scaling,
// rho as scale: sqs = sqrt(scale)); on = 0 for an inactive element (then 0).
inline double BulkViscosityStress(const BulkViscosity& b, double on, double two_area, double diag2,
                                  double sqs, double rt) {
  const double Lb = 0.5 * on * two_area / std::sqrt(on * diag2 + (1.0 - on));
  const double rho_e = b.rho * sqs * sqs;
  const double c_e = b.wave_speed / sqs;
  return rho_e * Lb * (b.b1 * c_e * rt + b.b2sq * Lb * std::abs(rt) * std::min(0.0, rt));
}

// Where a tile's node forces go (core/elements/axisymmetric/quad.h, "Threads"): defer[j] bit a
// set for a node of element e0 + j that belongs to an earlier piece, whose force is appended to
// the deferred list (node, f_r, f_z) instead.
struct DeferredForces {
  int* __restrict node;
  double* __restrict fr;
  double* __restrict fz;
  int count;
};

// Subtracts the nodal forces of the tile's elements e0 + j (j < n) from nodes.f, or defers them
// (above), skipping the elements with flag[j] != 0 (inverted, deleted, failed now);
// forces(j, fr, fz) gives element j's f_r0..3, f_z0..3 [N].
template <class ElementForces>
inline void ScatterForces(Nodes& nodes, const NodeView v, int e0, int n,
                          const unsigned char* __restrict flag,
                          const unsigned char* __restrict defer, DeferredForces& out,
                          ElementForces&& forces) {
  double* __restrict F0 = nodes.f[0].data();
  double* __restrict F1 = nodes.f[1].data();
  for (int j = 0; j < n; ++j) {
    if (flag[j] != 0) continue;
    const int e = e0 + j;
    double fr[4], fz[4];
    forces(j, fr, fz);
    const unsigned later = defer[j];
    for (int a = 0; a < 4; ++a) {
      const int gi = v.glob[v.conn[4 * e + a]];
      if (later >> a & 1u) {
        out.node[out.count] = gi;
        out.fr[out.count] = fr[a];
        out.fz[out.count] = fz[a];
        ++out.count;
      } else {
        F0[gi] -= fr[a];
        F1[gi] -= fz[a];
      }
    }
  }
}

// The vector lanes of the kernels' energy sums (`#pragma omp simd reduction(+ : s)` over a
// tile) as GCC builds them with 512-bit vectors (kLanes doubles): lane l sums the elements
// j = l mod kLanes of the whole vectors in order from 0, lane 0 then the remaining elements in
// order, and the tile adds s = s + lane 0 + ... + lane kLanes-1 in that order. A piece keeps
// its tiles' lanes and the sums are formed after the pieces in tile order: the bits of one
// pass over the tiles (checked against the kernel's own sum by the verification suite).
#if defined(__AVX512F__)
constexpr int kLanes = 8;
#elif defined(__AVX__)
constexpr int kLanes = 4;
#else
constexpr int kLanes = 2;
#endif

inline void EnergyLanes(const double* __restrict de, int n, double* __restrict lanes) {
  double l[kLanes] = {};
  const int whole = n - n % kLanes;
  for (int j = 0; j < whole; j += kLanes)
    for (int k = 0; k < kLanes; ++k) l[k] += de[j + k];
  for (int j = whole; j < n; ++j) l[0] += de[j];
  for (int k = 0; k < kLanes; ++k) lanes[k] = l[k];
}

inline double AddLanes(double s, const double* lanes) {
  for (int k = 0; k < kLanes; ++k) s += lanes[k];
  return s;
}

// The tile's slice of a committed array (core/elements/solid_group.h).
using solid_kernel::TileSlice;

}  // namespace stitchsim::axisym_kernel

#endif  // STITCHSIM_CORE_ELEMENTS_AXISYMMETRIC_KERNEL_H_
