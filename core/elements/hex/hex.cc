// HexGroup (core/elements/hex/hex.h): set-up, the stable increment and the stages the two force
// kernels share (hex_reduced.cc, hex_full.cc); the bookkeeping is SolidGroup's
// (core/elements/solid_group.h).
#include "core/elements/hex/hex.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/base/error.h"
#include "core/elements/hex/geometry.h"

namespace stitchsim {

using hex_geometry::kH;

HexGroup::HexGroup(std::string name, std::shared_ptr<const SolidMaterial> material,
                   HexSettings settings)
    : SolidGroup("hex", std::move(name), std::move(material), settings,
                 settings.integration == HexIntegration::kFull ? 8 : 1, 12) {}

int HexGroup::AddElement(const Nodes& nodes, const std::array<int, 8>& n) {
  const int e = num_elements();
  const std::string where = "hex group '" + name_ + "', element " + std::to_string(e);
  double x[8], y[8], z[8];
  for (int a = 0; a < 8; ++a) {
    if (n[a] < 0 || n[a] >= static_cast<int>(nodes.size()))
      throw Error(where + ": node " + std::to_string(n[a]) + " out of range");
    x[a] = nodes.X[0][n[a]];
    y[a] = nodes.X[1][n[a]];
    z[a] = nodes.X[2][n[a]];
  }
  double vb[24];
  const double vol = hex_geometry::VolumeGradient(x, y, z, vb);
  const double det_min = hex_geometry::SmallestGaussDet(x, y, z);
  if (!(vol > 0.0) || !(det_min > 0.0)) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  " (nodes %d %d %d %d %d %d %d %d): volume %.6e m^3 (smallest Gauss-point "
                  "det J %.6e m^3) is not positive; give the nodes in the ABAQUS C3D8 order "
                  "(0-1-2-3 counter-clockwise seen from the side of 4-5-6-7) and check that "
                  "the element is not folded",
                  n[0], n[1], n[2], n[3], n[4], n[5], n[6], n[7], vol, det_min);
    throw Error(where + buf);
  }
  double m[8];
  hex_geometry::NodeVolumes(x, y, z, m);
  AppendElement(n, m, std::cbrt(vol));
  uc_.resize(3 * global_.size(), 0.0);
  return e;
}

void HexGroup::ElementPositions(const Nodes& nodes, int e, double* x, double* y, double* z) const {
  for (int a = 0; a < 8; ++a) {
    const int g = global_[conn_[8 * e + a]];
    x[a] = nodes.Position(g, 0);
    y[a] = nodes.Position(g, 1);
    z[a] = nodes.Position(g, 2);
  }
}

double HexGroup::ElementVolume(const Nodes& nodes, int e) const {
  double x[8], y[8], z[8], vb[24];
  ElementPositions(nodes, e, x, y, z);
  return hex_geometry::VolumeGradient(x, y, z, vb);
}

void HexGroup::HandleTileEvents(const Nodes& nodes, double t, bool commit, int e0, int n,
                                const double* volume, const double* back, const double* hg_back,
                                const double* bv_back, const double* state, unsigned char* flag,
                                PassEnergies& de) {
  std::vector<TileEvent>& events = scratch_.events;
  events.clear();
  DetectTileEvents(t, commit, e0, n, {back, hg_back, bv_back, num_points()}, state, flag, events,
                   [&](int j, HexInversionEvent& ev) {
                     const int e = e0 + j;
                     for (int a = 0; a < 8; ++a)
                       for (int d = 0; d < 3; ++d)
                         ev.x[d] += 0.125 * nodes.Position(global_[conn_[8 * e + a]], d);
                     ev.volume = volume[j];
                   });
  std::size_t next = 0;
  ReplayEvents(events, &next, e0 + n, commit, de);
}

SolidEnergies HexGroup::FinishPass(const Nodes& nodes, double t, bool commit,
                                   const PassEnergies& de) {
  if (commit)
    for (std::size_t l = 0; l < global_.size(); ++l)
      for (int d = 0; d < 3; ++d) uc_[3 * l + d] = nodes.u[d][global_[l]];
  return EndPass(t, commit, de);
}

SolidEnergies HexGroup::AddInternalForces(Nodes& nodes, double t, bool commit) {
  return full() ? AddInternalForcesFull(nodes, t, commit)
                : AddInternalForcesReduced(nodes, t, commit);
}

// ---------------------------------------------------------------------------------------------
// Stable increment.

double HexGroup::ElementOmega2(const Nodes& nodes, int e, double* bulk_length) const {
  double x[8], y[8], z[8];
  ElementPositions(nodes, e, x, y, z);
  // M_e^-1 of the element's own lumped masses (their sum over elements is the nodal mass, so
  // the element bound bounds the mesh).
  const double inv_rho = 1.0 / (rho_ * density_scale_[e]);
  double w[8];
  for (int a = 0; a < 8; ++a) w[a] = inv_rho / node_volume_[8 * e + a];
  double omega2 = 0.0, vol = 0.0;
  if (full()) {
    // K = sum_g V_g B_g^T D B_g: lambda_max(M^-1 K) <= sum_g lambda_max(M^-1 K_g) (Weyl).
    for (int g = 0; g < 8; ++g) {
      double cg[24];
      const double det = std::abs(hex_geometry::CofactorGradient(x, y, z, g, cg));
      for (double& c : cg) c /= det;
      omega2 += det * hex_geometry::PointBound(cg, w, lambda_, shear_);
      vol += det;
    }
  } else {
    double b[24];
    vol = std::abs(hex_geometry::VolumeGradient(x, y, z, b));
    for (double& c : b) c /= vol;
    omega2 = vol * hex_geometry::PointBound(b, w, lambda_, shear_);
    if (settings_.hourglass == HourglassForm::kStiffness) {
      // k sum_alpha gamma_alpha gamma_alpha^T per direction: lambda_max with M_e is that of the
      // 4 x 4 Gram matrix Gamma = gamma^T M_e^-1 gamma, bounded by Gershgorin.
      double gm[4][8], bb = 0.0;
      for (double c : b) bb += c * c;
      for (int al = 0; al < 4; ++al) {
        double hx = 0.0, hy = 0.0, hz = 0.0;
        for (int a = 0; a < 8; ++a) {
          hx += kH[al][a] * x[a];
          hy += kH[al][a] * y[a];
          hz += kH[al][a] * z[a];
        }
        for (int a = 0; a < 8; ++a)
          gm[al][a] = kH[al][a] - hx * b[a] - hy * b[8 + a] - hz * b[16 + a];
      }
      double rho_gamma = 0.0;
      for (int al = 0; al < 4; ++al) {
        double row = 0.0;
        for (int be = 0; be < 4; ++be) {
          double s = 0.0;
          for (int a = 0; a < 8; ++a) s += w[a] * gm[al][a] * gm[be][a];
          row += std::abs(s);
        }
        rho_gamma = std::max(rho_gamma, row);
      }
      omega2 += settings_.hourglass_stiffness * shear_ * vol * bb * rho_gamma;
    }
  }
  if (bulk_length) *bulk_length = vol / hex_geometry::LargestFaceArea(x, y, z);
  return omega2;
}

double HexGroup::ElementIncrement(const Nodes& nodes, int e) const {
  double lb;
  const double omega = std::sqrt(ElementOmega2(nodes, e, &lb));
  const double c = wave_speed_ / std::sqrt(density_scale_[e]);
  const double le = 2.0 * c / omega;
  const double xi_hg = !full() && settings_.hourglass == HourglassForm::kViscous
                           ? settings_.hourglass_viscosity
                           : 0.0;
  return hex_geometry::DampedIncrement(le, lb, c, settings_.bulk_linear, settings_.bulk_quadratic,
                                       vol_rate_[e], xi_hg);
}

double HexGroup::CharacteristicLengthOf(const Nodes& nodes, int e) const {
  const double omega = std::sqrt(ElementOmega2(nodes, e, nullptr));
  return 2.0 * wave_speed_ / std::sqrt(density_scale_[e]) / omega;
}

StableIncrement HexGroup::ComputeStableIncrement(const Nodes& nodes) const {
  StableIncrement best{std::numeric_limits<double>::infinity(), -1};
  for (int e = 0; e < num_elements(); ++e) {
    if (deleted_[e]) continue;
    const double dt = ElementIncrement(nodes, e);
    if (dt < best.dt) best = {dt, e};
  }
  return best;
}

template class SolidGroup<8, HexSettings, HexInversionEvent>;

}  // namespace stitchsim
