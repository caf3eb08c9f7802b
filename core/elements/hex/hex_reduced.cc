// The one-point (C3D8R-like) force kernel of HexGroup: see core/elements/hex/hex.h. A tile of
// elements at a time: a gather pass (the nodes and the exact uniform-strain gradients at mid-step
// and now into structure-of-arrays scratch), a kinematics pass (strain, Hughes-Winget rotation,
// hourglass and bulk viscosity), the material once per tile, the energies, the rare events and a
// scatter pass.
#include <algorithm>
#include <cmath>

#include "core/elements/hex/geometry.h"
#include "core/elements/hex/hex.h"

namespace stitchsim {

namespace {

using hex_geometry::kH;

// Elements per tile: the scratch (about 170 doubles an element) stays in L2 and the material is
// called once per tile.
constexpr int kTile = 64;

// Per-element fields of a tile (kTile entries each; a block of 24 is [i][a], component i of
// node a at 8 i + a).
enum TileField {
  kAct = 0,       // 1 for an element updated now, 0 for a deleted or inverted one
  kDu = 1,        // du, 24
  kXm = 25,       // mid-step position, 24
  kXc = 49,       // current position, 24
  kBm = 73,       // V b at mid-step, 24
  kBc = 97,       // V b now, 24
  kVm = 121,      // V at mid-step
  kVc = 122,      // V now
  kLb = 123,      // bulk-viscosity length V / largest face area at mid-step
  kQ = 124,       // hourglass forces Q_i,alpha, 12 (3 alpha + i)
  kVmid = 136,    // V at mid-step, 0 when inactive
  kWork0 = 137,   // sigma_n (rotated) : deps
  kQbv = 138,     // bulk viscosity stress
  kRate = 139,    // eps_v
  kHgHalf = 140,  // half of the hourglass work that belongs to the force at t_n
  kBvHalf = 141,  // same for the bulk viscosity
  kDe = 142,      // internal energy increment
  kBack = 143,    // 0.5 V sigma_(n+1) : deps (taken back if the element is deleted now)
  kVinv = 144,    // the smaller of V at mid-step and now (for an inversion event)
  kNumFields = 145
};

inline double* Field(double* w, int field) { return w + field * kTile; }
inline const double* Field(const double* w, int field) { return w + field * kTile; }

// The constants of one pass.
struct Pass {
  double inv_dt;      // 1 / dt, 0 on the first pass [1/s]
  bool stiffness_hg;  // hourglass form
  double k_hg;        // stiffness form: hourglass_stiffness G [Pa]
  double c_hg;        // viscous form: hourglass_viscosity rho c_d / 16 [kg/(m^2 s)]
  double rho, wave_speed, b1, b2sq;
};

// Phase 1: gather the nodes, the exact V b at mid-step and now, the bulk-viscosity length, the
// hourglass forces. flag: 0 active, 1 inverted, 2 deleted (3 failed, set later).
void GatherTile(const Nodes& nodes, const int* conn, const int* glob, const double* uc,
                const unsigned char* deleted, int e0, int n, const double* H, double* W,
                unsigned char* flag) {
  const double* X[3] = {nodes.X[0].data(), nodes.X[1].data(), nodes.X[2].data()};
  const double* U[3] = {nodes.u[0].data(), nodes.u[1].data(), nodes.u[2].data()};
  for (int j = 0; j < n; ++j) {
    const int e = e0 + j;
    double xm[24], xc[24], vb[24];
    for (int a = 0; a < 8; ++a) {
      const int l = conn[8 * e + a];
      const int g = glob[l];
      for (int i = 0; i < 3; ++i) {
        const double u = U[i][g], du = u - uc[3 * l + i];
        xc[8 * i + a] = X[i][g] + u;
        xm[8 * i + a] = xc[8 * i + a] - 0.5 * du;
        Field(W, kDu + 8 * i + a)[j] = du;
      }
    }
    for (int k = 0; k < 24; ++k) {
      Field(W, kXm + k)[j] = xm[k];
      Field(W, kXc + k)[j] = xc[k];
    }
    const double vm = hex_geometry::VolumeGradient(xm, xm + 8, xm + 16, vb);
    for (int k = 0; k < 24; ++k) Field(W, kBm + k)[j] = vb[k];
    const double vc = hex_geometry::VolumeGradient(xc, xc + 8, xc + 16, vb);
    for (int k = 0; k < 24; ++k) Field(W, kBc + k)[j] = vb[k];
    Field(W, kVm)[j] = vm;
    Field(W, kVc)[j] = vc;
    Field(W, kVinv)[j] = std::min(vm, vc);
    flag[j] = deleted[j] ? 2 : (vm > 0.0 && vc > 0.0 ? 0 : 1);
    Field(W, kAct)[j] = flag[j] == 0 ? 1.0 : 0.0;
    Field(W, kLb)[j] = flag[j] == 0 ? vm / hex_geometry::LargestFaceArea(xm, xm + 8, xm + 16) : 0.0;
    for (int k = 0; k < 12; ++k) Field(W, kQ + k)[j] = H[12 * j + k];
  }
}

// Phase 2: strain increment, Hughes-Winget rotation of the stress and the hourglass forces,
// hourglass and bulk-viscosity updates. Inactive elements run with zero increments.
[[gnu::always_inline]] inline void KinematicsTile(const Pass c, int n, const double* qprev,
                                                  const double* sqs, double* S, double* D,
                                                  double* W, double& artificial, double& viscous) {
  double dE_A = artificial, dE_V = viscous;
  for (int j = 0; j < n; ++j) {
    const double on = Field(W, kAct)[j];
    const double vm = on * Field(W, kVm)[j];
    const double inv = on / (vm + (1.0 - on));
    double L[9];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        double s = 0.0;
        for (int a = 0; a < 8; ++a)
          s += Field(W, kDu + 8 * i + a)[j] * Field(W, kBm + 8 * k + a)[j];
        L[3 * i + k] = on * s * inv;
      }
    double* d = D + 6 * j;
    d[0] = L[0];
    d[1] = L[4];
    d[2] = L[8];
    d[3] = 0.5 * (L[1] + L[3]);
    d[4] = 0.5 * (L[5] + L[7]);
    d[5] = 0.5 * (L[6] + L[2]);
    Field(W, kVmid)[j] = vm;
    double R[9];
    hex_geometry::HughesWinget(L, R);
    double* s = S + 6 * j;
    hex_geometry::RotateStress(R, s);
    Field(W, kWork0)[j] =
        s[0] * d[0] + s[1] * d[1] + s[2] * d[2] + 2.0 * (s[3] * d[3] + s[4] * d[4] + s[5] * d[5]);

    // Hourglass: dq_i,alpha = h_alpha . du_i - (h_alpha . x_k) L_ik at mid-step.
    double bb = 0.0;
    for (int k = 0; k < 24; ++k) bb += Field(W, kBm + k)[j] * Field(W, kBm + k)[j];
    bb *= inv * inv;
    double hg_work = 0.0, hg_half = 0.0;
    const double kk = c.k_hg * vm * bb;
    const double cv = c.c_hg * sqs[j] * vm * std::sqrt(2.0 * bb / 3.0) * c.inv_dt;
    for (int al = 0; al < 4; ++al) {
      double hdu[3], hx[3];
      for (int i = 0; i < 3; ++i) {
        double su = 0.0, sx = 0.0;
        for (int a = 0; a < 8; ++a) {
          su += kH[al][a] * Field(W, kDu + 8 * i + a)[j];
          sx += kH[al][a] * Field(W, kXm + 8 * i + a)[j];
        }
        hdu[i] = su;
        hx[i] = sx;
      }
      double q[3], dq[3], nq[3];
      for (int i = 0; i < 3; ++i) {
        dq[i] = on * hdu[i] - (hx[0] * L[3 * i] + hx[1] * L[3 * i + 1] + hx[2] * L[3 * i + 2]);
        q[i] = 0.0;
      }
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) q[i] += R[3 * i + k] * Field(W, kQ + 3 * al + k)[j];
      for (int i = 0; i < 3; ++i) {
        nq[i] = c.stiffness_hg ? q[i] + kk * dq[i] : cv * dq[i];
        hg_work += 0.5 * (q[i] + nq[i]) * dq[i];
        hg_half += 0.5 * nq[i] * dq[i];
        Field(W, kQ + 3 * al + i)[j] = on * nq[i];
      }
    }
    dE_A += hg_work;
    Field(W, kHgHalf)[j] = hg_half;

    const double dvol = d[0] + d[1] + d[2];
    const double rt = dvol * c.inv_dt;
    const double lb = Field(W, kLb)[j];
    const double rho_e = c.rho * sqs[j] * sqs[j], c_e = c.wave_speed / sqs[j];
    const double qv =
        on * rho_e * lb * (c.b1 * c_e * rt + c.b2sq * lb * std::abs(rt) * std::min(0.0, rt));
    dE_V += 0.5 * vm * (qprev[j] + qv) * dvol;
    Field(W, kBvHalf)[j] = 0.5 * vm * qv * dvol;
    Field(W, kQbv)[j] = qv;
    Field(W, kRate)[j] = rt;
  }
  artificial = dE_A;
  viscous = dE_V;
}

// Phase 3: the internal energy of the updated stress.
[[gnu::always_inline]] inline void EnergyTile(int n, const double* S, const double* D, double* W,
                                              double& internal) {
  double dE_I = internal;
  for (int j = 0; j < n; ++j) {
    const double* s = S + 6 * j;
    const double* d = D + 6 * j;
    const double w1 =
        s[0] * d[0] + s[1] * d[1] + s[2] * d[2] + 2.0 * (s[3] * d[3] + s[4] * d[4] + s[5] * d[5]);
    const double vm = Field(W, kVmid)[j];
    Field(W, kBack)[j] = 0.5 * vm * w1;
    const double dei = 0.5 * vm * (Field(W, kWork0)[j] + w1);
    Field(W, kDe)[j] = dei;
    dE_I += dei;
  }
  internal = dE_I;
}

// Phase 4, element j's nodal forces f_ia = (sigma_ik + q_bv delta_ik) (V b_ka) + Q_i,alpha
// gamma_alpha,a with the current V b and gamma.
inline void NodalForces(const double* W, const double* S, int j, double* f) {
  const double* s = S + 6 * j;
  const double q = Field(W, kQbv)[j];
  const double sg[3][3] = {{s[0] + q, s[3], s[5]}, {s[3], s[1] + q, s[4]}, {s[5], s[4], s[2] + q}};
  const double vc = Field(W, kVc)[j];
  double vb[24], x[24];
  for (int k = 0; k < 24; ++k) {
    vb[k] = Field(W, kBc + k)[j];
    x[k] = Field(W, kXc + k)[j];
  }
  for (int i = 0; i < 3; ++i)
    for (int a = 0; a < 8; ++a)
      f[8 * i + a] = sg[i][0] * vb[a] + sg[i][1] * vb[8 + a] + sg[i][2] * vb[16 + a];
  for (int al = 0; al < 4; ++al) {
    double hx[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < 8; ++a) hx[i] += kH[al][a] * x[8 * i + a];
    const double Q[3] = {Field(W, kQ + 3 * al)[j], Field(W, kQ + 3 * al + 1)[j],
                         Field(W, kQ + 3 * al + 2)[j]};
    if (Q[0] == 0.0 && Q[1] == 0.0 && Q[2] == 0.0) continue;
    for (int a = 0; a < 8; ++a) {
      const double gamma =
          kH[al][a] - (hx[0] * vb[a] + hx[1] * vb[8 + a] + hx[2] * vb[16 + a]) / vc;
      for (int i = 0; i < 3; ++i) f[8 * i + a] += Q[i] * gamma;
    }
  }
}

}  // namespace

SolidEnergies HexGroup::AddInternalForcesReduced(Nodes& nodes, double t, bool commit) {
  const int ne = num_elements();
  const int ns = num_state_;
  if (scratch_.work.empty()) SizeScratch(scratch_, kTile, kNumFields * kTile, kTile);
  const double dt = has_committed_ && t > t_committed_ ? t - t_committed_ : 0.0;
  Pass c;
  c.inv_dt = dt > 0.0 ? 1.0 / dt : 0.0;
  c.stiffness_hg = settings_.hourglass == HourglassForm::kStiffness;
  c.k_hg = settings_.hourglass_stiffness * shear_;
  c.c_hg = settings_.hourglass_viscosity * rho_ * wave_speed_ / 16.0;
  c.rho = rho_;
  c.wave_speed = wave_speed_;
  c.b1 = settings_.bulk_linear;
  c.b2sq = settings_.bulk_quadratic * settings_.bulk_quadratic;
  double* W = scratch_.work.data();
  unsigned char* flag = scratch_.flag.data();
  double* F[3] = {nodes.f[0].data(), nodes.f[1].data(), nodes.f[2].data()};

  PassEnergies de;
  for (int e0 = 0; e0 < ne; e0 += kTile) {
    const int n = std::min(kTile, ne - e0);
    double* S = solid_kernel::TileSlice(stress_, scratch_.stress, 6 * e0, 6 * n, commit);
    double* Z =
        ns ? solid_kernel::TileSlice(state_, scratch_.state, ns * e0, ns * n, commit) : nullptr;
    double* H = solid_kernel::TileSlice(hourglass_, scratch_.hg, 12 * e0, 12 * n, commit);
    GatherTile(nodes, conn_.data(), global_.data(), uc_.data(), &deleted_[e0], e0, n, H, W, flag);
    KinematicsTile(c, n, &bulk_stress_[e0], &sqrt_scale_[e0], S, scratch_.deps.data(), W,
                   de.artificial, de.viscous);
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < 12; ++k) H[12 * j + k] = Field(W, kQ + k)[j];
    if (commit) {
      std::copy(Field(W, kQbv), Field(W, kQbv) + n, &bulk_stress_[e0]);
      std::copy(Field(W, kRate), Field(W, kRate) + n, &vol_rate_[e0]);
    }
    material_->Update(n, scratch_.deps.data(), &char_length_[e0], S, Z);
    EnergyTile(n, S, scratch_.deps.data(), W, de.internal);
    if (commit)
      for (int j = 0; j < n; ++j) energy_[e0 + j] += Field(W, kDe)[j];
    HandleTileEvents(nodes, t, commit, e0, n, Field(W, kVinv), Field(W, kBack), Field(W, kHgHalf),
                     Field(W, kBvHalf), Z, flag, de);
    for (int j = 0; j < n; ++j) {
      if (flag[j] != 0) continue;
      double f[24];
      NodalForces(W, S, j, f);
      const int e = e0 + j;
      for (int a = 0; a < 8; ++a) {
        const int gi = global_[conn_[8 * e + a]];
        for (int i = 0; i < 3; ++i) F[i][gi] -= f[8 * i + a];
      }
    }
  }
  return FinishPass(nodes, t, commit, de);
}

}  // namespace stitchsim
