// The stable increment of the axisymmetric quads (core/elements/axisymmetric/quad.h): a Gershgorin
// bound of each element's own mass-weighted stiffness, with the bulk-viscosity damping.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "core/elements/axisymmetric/geometry.h"
#include "core/elements/axisymmetric/quad.h"

namespace stitchsim {

using axisym_geometry::BB;
using axisym_geometry::CentreGradient;
using axisym_geometry::CharacteristicLength;
using axisym_geometry::DampedIncrement;
using axisym_geometry::HourglassVector;
using axisym_geometry::kTwoPi;
using axisym_geometry::TwiceArea;

double AxisymQuadGroup::ElementOmega2(const Nodes& nodes, int e, double* bulk_length) const {
  if (full()) return ElementOmega2Full(nodes, e, bulk_length);
  double r[4], z[4];
  for (int a = 0; a < 4; ++a) {
    const int g = global_[conn_[4 * e + a]];
    r[a] = nodes.Position(g, 0);
    z[a] = nodes.Position(g, 1);
  }
  const double two_a = std::abs(TwiceArea(r, z));
  double b2[2], z2[2];
  CentreGradient(r, z, 1.0 / two_a, b2, z2);
  const double br[4] = {b2[0], b2[1], -b2[0], -b2[1]};
  const double bz[4] = {z2[0], z2[1], -z2[0], -z2[1]};
  const double rc = 0.25 * (r[0] + r[1] + r[2] + r[3]);
  const double q = 0.25 / rc;  // the hoop row of B: d_tt = sum_a q v_ra
  // G = B M_e^-1 B^T over the strain rows (rr, zz, tt, gamma_rz), M_e the element's own
  // lumped masses (their sum over elements is the nodal mass, so the element bound bounds the
  // mesh: Irons' theorem).
  const double inv_rho = 1.0 / (rho_ * density_scale_[e]);
  double w[4], grr = 0.0, gzz = 0.0, grt = 0.0, grg = 0.0, gtg = 0.0, wsum = 0.0;
  for (int a = 0; a < 4; ++a) {
    w[a] = inv_rho / node_volume_[4 * e + a];
    grr += w[a] * br[a] * br[a];
    gzz += w[a] * bz[a] * bz[a];
    grt += w[a] * br[a] * q;
    grg += w[a] * br[a] * bz[a];
    gtg += w[a] * bz[a] * q;
    wsum += w[a];
  }
  const double gtt = wsum * q * q, ggg = grr + gzz;
  // omega^2 = lambda_max(V D G), D = lambda e e^T + 2 G diag(1, 1, 1, 1/2) (e = (1, 1, 1, 0),
  // engineering shear) <= V (lambda e^T G e + 2 G rho(S G S)), S = diag(1, 1, 1, 1/sqrt 2),
  // rho bounded by Gershgorin's row sums (exact for a rectangle, where the off-diagonal terms
  // vanish but for the small hoop coupling).
  const double e_g_e = grr + gzz + gtt + 2.0 * grt;
  const double is2 = M_SQRT1_2;
  const double rho_g =
      std::max({grr + std::abs(grt) + is2 * std::abs(grg), gzz + is2 * std::abs(grg),
                gtt + std::abs(grt) + is2 * std::abs(gtg),
                0.5 * ggg + is2 * (2.0 * std::abs(grg) + std::abs(gtg))});
  const double area = 0.5 * two_a;
  const double vol = kTwoPi * rc * area;
  double omega2 = vol * (std::max(0.0, lambda_) * e_g_e + 2.0 * shear_ * rho_g);
  if (settings_.hourglass == HourglassForm::kStiffness) {
    // k gamma gamma^T per direction: its eigenvalue with M_e is k gamma^T M_e^-1 gamma.
    double gm[4];
    HourglassVector(r, z, br, bz, gm);
    double gwg = 0.0;
    for (int a = 0; a < 4; ++a) gwg += w[a] * gm[a] * gm[a];
    omega2 += settings_.hourglass_stiffness * shear_ * vol * BB(br, bz) * gwg;
  }
  if (bulk_length) *bulk_length = CharacteristicLength(r, z, area);
  return omega2;
}

// kFull: K = sum_g V_g B_g^T D B_g, so lambda_max(M^-1 K) <= sum_g lambda_max(M^-1 K_g), each
// by the one-point Gershgorin bound with the point's B and V_g.
double AxisymQuadGroup::ElementOmega2Full(const Nodes& nodes, int e, double* bulk_length) const {
  double r[4], z[4];
  for (int a = 0; a < 4; ++a) {
    const int g = global_[conn_[4 * e + a]];
    r[a] = nodes.Position(g, 0);
    z[a] = nodes.Position(g, 1);
  }
  const double inv_rho = 1.0 / (rho_ * density_scale_[e]);
  double w[4];
  for (int a = 0; a < 4; ++a) w[a] = inv_rho / node_volume_[4 * e + a];
  double omega2 = 0.0;
  for (int g = 0; g < 4; ++g) {
    double N[4], br[4], bz[4], q[4];
    const double det = axisym_geometry::ShapeAt(r, z, axisym_geometry::kGaussXi[g],
                                                axisym_geometry::kGaussEta[g], N, br, bz);
    double rg = 0.0;
    for (int a = 0; a < 4; ++a) rg += N[a] * r[a];
    for (int a = 0; a < 4; ++a) q[a] = N[a] / rg;
    const double vol = kTwoPi * rg * std::abs(det);
    omega2 += vol * axisym_geometry::PointBound(br, bz, q, w, lambda_, shear_);
  }
  if (bulk_length) *bulk_length = CharacteristicLength(r, z, 0.5 * std::abs(TwiceArea(r, z)));
  return omega2;
}

double AxisymQuadGroup::ElementIncrement(const Nodes& nodes, int e) const {
  double lb;
  const double omega = std::sqrt(ElementOmega2(nodes, e, &lb));
  const double c = wave_speed_ / std::sqrt(density_scale_[e]);
  const double le = 2.0 * c / omega;
  // The viscous hourglass form damps the hourglass mode by about hourglass_viscosity of
  // critical at this frequency: add it to the damping fraction (conservative). Full
  // integration has no hourglass control, so its settings do not apply.
  const double xi_hg = settings_.integration == AxisymIntegration::kReduced &&
                               settings_.hourglass == HourglassForm::kViscous
                           ? settings_.hourglass_viscosity
                           : 0.0;
  return DampedIncrement(le, lb, c, settings_.bulk_linear, settings_.bulk_quadratic, vol_rate_[e],
                         xi_hg);
}

double AxisymQuadGroup::CharacteristicLengthOf(const Nodes& nodes, int e) const {
  const double omega = std::sqrt(ElementOmega2(nodes, e, nullptr));
  return 2.0 * wave_speed_ / std::sqrt(density_scale_[e]) / omega;
}

StableIncrement AxisymQuadGroup::ComputeStableIncrement(const Nodes& nodes, StepPool* pool) const {
  // Pieces of settings.piece_elements: each keeps its first smallest element, and the pieces
  // are compared in order, so the element is the lowest index among equals as in one pass.
  const int ne = num_elements();
  const int size = settings_.piece_elements;
  const int np = std::max(1, (ne + size - 1) / size);
  std::vector<StableIncrement> best(np, {std::numeric_limits<double>::infinity(), -1});
  const std::function<void(int)> piece = [&](int k) {
    StableIncrement b = best[k];
    for (int e = k * size; e < std::min(ne, (k + 1) * size); ++e) {
      if (deleted_[e]) continue;
      const double dt = ElementIncrement(nodes, e);
      if (dt < b.dt) b = {dt, e};
    }
    best[k] = b;
  };
  if (pool && np > 1)
    pool->Run(np, piece);
  else
    for (int k = 0; k < np; ++k) piece(k);
  StableIncrement out = best[0];
  for (int k = 1; k < np; ++k)
    if (best[k].dt < out.dt) out = best[k];
  return out;
}

}  // namespace stitchsim
