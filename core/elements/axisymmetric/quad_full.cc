// The fully integrated (2 x 2 Gauss, CAX4-like) force kernel of AxisymQuadGroup: see "Full
// integration" in core/elements/axisymmetric/quad.h. Same tile structure as the one-point kernel: a
// gather pass, vectorised passes over structure-of-arrays scratch (over the elements of a tile, the
// four points unrolled), one material call for the 4 x tile points, a scatter pass.
#include <algorithm>
#include <cmath>

#include "core/elements/axisymmetric/geometry.h"
#include "core/elements/axisymmetric/quad.h"

namespace stitchsim {

namespace {

using axisym_geometry::kGauss;
using axisym_geometry::kGaussEta;
using axisym_geometry::kGaussXi;

// Elements per tile (4 points each): the scratch (about 130 doubles an element) stays in L2.
constexpr int kTileF = 64;

// The node signs of the bilinear shape functions N_a = (1 + xa xi)(1 + ea eta) / 4.
constexpr double kXa[4] = {-1.0, 1.0, 1.0, -1.0}, kEa[4] = {-1.0, -1.0, 1.0, 1.0};

// Per-element fields of a tile (kTileF each). A bilinear field with nodal values f_a is
// (S + xi A + eta B + xi eta H) / 4 with S = f0 + f1 + f2 + f3, A = -f0 + f1 + f2 - f3,
// B = -f0 - f1 + f2 + f3, H = f0 - f1 + f2 - f3; its xi and eta derivatives are (A + eta H) / 4
// and (B + xi H) / 4.
enum ElementField {
  kAct,  // 1 for an element updated now, 0 for a deleted or inverted one
  kSur,  // du_r: S, A, B, H
  kAur,
  kBur,
  kHur,
  kAuz,  // du_z: A, B, H
  kBuz,
  kHuz,
  kSmr,  // mid-step r: S, A, B, H
  kAmr,
  kBmr,
  kHmr,
  kAmz,  // mid-step z: A, B, H
  kBmz,
  kHmz,
  kScr,  // current r: S, A, B, H
  kAcr,
  kBcr,
  kHcr,
  kAcz,  // current z: A, B, H
  kBcz,
  kHcz,
  kTwoAreaMid,  // mid-step 2A
  kDiag2Mid,    // mid-step longest diagonal squared
  kDetMin,      // 16 x the smallest point Jacobian, mid-step or current
  kQbv,         // bulk viscosity stress
  kRate,        // mean eps_v
  kBvHalf,      // half of the bulk-viscosity work that belongs to the force at t_n
  kDe,          // internal energy increment
  kBack,        // 0.5 sum_g V_g sigma_(n+1) : deps (taken back if the element is deleted now)
  kFr0,         // nodal forces f_r0..3, f_z0..3
  kFr1,
  kFr2,
  kFr3,
  kFz0,
  kFz1,
  kFz2,
  kFz3,
  kNumElementFields
};

// Per-point fields (4 kTileF each; point g of tile element j at g kTileF + j, so that the
// passes over j are unit-stride).
enum PointField { kPv, kPw0, kPs0, kPs1, kPs2, kPs3, kPd0, kPd1, kPd2, kPd3, kNumPointFields };

}  // namespace

SolidEnergies AxisymQuadGroup::AddInternalForcesFull(Nodes& nodes, double t, bool commit) {
  constexpr int kP = 4 * kTileF;  // points per tile
  const int ne = num_elements();
  const int ns = num_state_;
  if (t_deps_.empty()) {
    t_deps_.resize(6 * kP);
    t_work_.resize(kNumElementFields * kTileF + kNumPointFields * kP);
    t_stress_.resize(6 * kP);
    t_state_.resize(std::max(1, ns) * kP);
    t_flag_.resize(kTileF);
    t_length_.resize(kP);
  }
  const double dt = has_committed_ && t > t_committed_ ? t - t_committed_ : 0.0;
  const double inv_dt = dt > 0.0 ? 1.0 / dt : 0.0;
  const double b1 = settings_.bulk_linear;
  const double b2sq = settings_.bulk_quadratic * settings_.bulk_quadratic;
  const bool check_failure = settings_.element_deletion && ns > 0;
  // V_g = 2 pi r_g det J_g = (2 pi / 64) (4 r_g) (16 det J_g); V_g dN_a/dr = (2 pi / 64)
  // (4 r_g) Dr_a (below); V_g N_a / r_g = (2 pi / 16) (16 det J_g) N_a.
  constexpr double kV = 2.0 * M_PI / 64.0, kH = 2.0 * M_PI / 16.0;

  const double* __restrict X0 = nodes.X[0].data();
  const double* __restrict X1 = nodes.X[1].data();
  const double* __restrict U0 = nodes.u[0].data();
  const double* __restrict U1 = nodes.u[1].data();
  double* __restrict F0 = nodes.f[0].data();
  double* __restrict F1 = nodes.f[1].data();
  const int* __restrict conn = conn_.data();
  const int* __restrict glob = global_.data();
  const double* __restrict ucr = uc_r_.data();
  const double* __restrict ucz = uc_z_.data();
  double* __restrict W = t_work_.data();
  auto E = [W](int field) { return W + field * kTileF; };
  double* __restrict Pbase = W + kNumElementFields * kTileF;
  auto P = [Pbase](int field) { return Pbase + field * kP; };
  double* __restrict act = E(kAct);
  double* __restrict sur = E(kSur);
  double* __restrict aur = E(kAur);
  double* __restrict bur = E(kBur);
  double* __restrict hur = E(kHur);
  double* __restrict auz = E(kAuz);
  double* __restrict buz = E(kBuz);
  double* __restrict huz = E(kHuz);
  double* __restrict smr = E(kSmr);
  double* __restrict amr = E(kAmr);
  double* __restrict bmr = E(kBmr);
  double* __restrict hmr = E(kHmr);
  double* __restrict amz = E(kAmz);
  double* __restrict bmz = E(kBmz);
  double* __restrict hmz = E(kHmz);
  double* __restrict scr = E(kScr);
  double* __restrict acr = E(kAcr);
  double* __restrict bcr = E(kBcr);
  double* __restrict hcr = E(kHcr);
  double* __restrict acz = E(kAcz);
  double* __restrict bcz = E(kBcz);
  double* __restrict hcz = E(kHcz);
  double* __restrict two_area_mid = E(kTwoAreaMid);
  double* __restrict diag2_mid = E(kDiag2Mid);
  double* __restrict detmin = E(kDetMin);
  double* __restrict qbv = E(kQbv);
  double* __restrict rate = E(kRate);
  double* __restrict bv_half = E(kBvHalf);
  double* __restrict de = E(kDe);
  double* __restrict back = E(kBack);
  double* __restrict fr[4] = {E(kFr0), E(kFr1), E(kFr2), E(kFr3)};
  double* __restrict fz[4] = {E(kFz0), E(kFz1), E(kFz2), E(kFz3)};
  double* __restrict pv = P(kPv);
  double* __restrict pw0 = P(kPw0);
  double* __restrict ps0 = P(kPs0);
  double* __restrict ps1 = P(kPs1);
  double* __restrict ps2 = P(kPs2);
  double* __restrict ps3 = P(kPs3);
  double* __restrict pd0 = P(kPd0);
  double* __restrict pd1 = P(kPd1);
  double* __restrict pd2 = P(kPd2);
  double* __restrict pd3 = P(kPd3);
  unsigned char* __restrict flag = t_flag_.data();  // 0 active, 1 inverted, 2 deleted, 3 failed
  double* __restrict D = t_deps_.data();
  double* __restrict len = t_length_.data();

  double dE_I = 0.0, dE_V = 0.0;
  for (int e0 = 0; e0 < ne; e0 += kTileF) {
    const int n = std::min(kTileF, ne - e0);
    const int np = 4 * n;
    double* __restrict S = commit ? &point_stress_[24 * e0] : t_stress_.data();
    double* Z = ns ? (commit ? &point_state_[4 * ns * e0] : t_state_.data()) : nullptr;
    if (!commit) {
      std::copy(&point_stress_[24 * e0], &point_stress_[24 * e0] + 6 * np, S);
      if (ns) std::copy(&point_state_[4 * ns * e0], &point_state_[4 * ns * e0] + ns * np, Z);
    }
    const double* __restrict qprev = &bulk_stress_[e0];
    const double* __restrict sqs = &sqrt_scale_[e0];

    // Phase 1: gather the nodes into the bilinear coefficients; the point stresses.
    for (int j = 0; j < n; ++j) {
      const int e = e0 + j;
      double dur[4], duz[4], mr[4], mz[4], xr[4], xz[4];
      for (int a = 0; a < 4; ++a) {
        const int l = conn[4 * e + a];
        const int g = glob[l];
        const double ur = U0[g], uz = U1[g];
        dur[a] = ur - ucr[l];
        duz[a] = uz - ucz[l];
        xr[a] = X0[g] + ur;
        xz[a] = X1[g] + uz;
        mr[a] = xr[a] - 0.5 * dur[a];
        mz[a] = xz[a] - 0.5 * duz[a];
      }
      auto sabh = [](const double* f, double* s, double* a, double* b, double* h) {
        if (s) *s = f[0] + f[1] + f[2] + f[3];
        *a = -f[0] + f[1] + f[2] - f[3];
        *b = -f[0] - f[1] + f[2] + f[3];
        *h = f[0] - f[1] + f[2] - f[3];
      };
      sabh(dur, &sur[j], &aur[j], &bur[j], &hur[j]);
      sabh(duz, nullptr, &auz[j], &buz[j], &huz[j]);
      sabh(mr, &smr[j], &amr[j], &bmr[j], &hmr[j]);
      sabh(mz, nullptr, &amz[j], &bmz[j], &hmz[j]);
      sabh(xr, &scr[j], &acr[j], &bcr[j], &hcr[j]);
      sabh(xz, nullptr, &acz[j], &bcz[j], &hcz[j]);
      two_area_mid[j] = axisym_geometry::TwiceArea(mr, mz);
      const double d02 = (mr[2] - mr[0]) * (mr[2] - mr[0]) + (mz[2] - mz[0]) * (mz[2] - mz[0]);
      const double d13 = (mr[3] - mr[1]) * (mr[3] - mr[1]) + (mz[3] - mz[1]) * (mz[3] - mz[1]);
      diag2_mid[j] = std::max(d02, d13);
      // 16 det J = c0 + xi c1 + eta c2 (linear for a bilinear quad): its smallest point value.
      auto min_det = [](double ar, double br, double hr, double az, double bz, double hz) {
        const double c0 = ar * bz - br * az, c1 = ar * hz - hr * az, c2 = hr * bz - br * hz;
        return c0 - kGauss * (std::abs(c1) + std::abs(c2));
      };
      detmin[j] = std::min(min_det(amr[j], bmr[j], hmr[j], amz[j], bmz[j], hmz[j]),
                           min_det(acr[j], bcr[j], hcr[j], acz[j], bcz[j], hcz[j]));
      flag[j] = deleted_[e] ? 2 : (detmin[j] > 0.0 ? 0 : 1);
      act[j] = flag[j] == 0 ? 1.0 : 0.0;
      for (int g = 0; g < 4; ++g) {
        const double* s = S + 6 * (4 * j + g);
        const int k = g * kTileF + j;
        ps0[k] = s[0];
        ps1[k] = s[1];
        ps2[k] = s[2];
        ps3[k] = s[3];
        len[4 * j + g] = char_length_[e];
      }
    }

    // Phase 2: at each point the mid-step gradient, the strain increment and the Hughes-Winget
    // rotation of the stress; per element the bulk viscosity from the mean volumetric rate.
    // Inactive elements run with zero increments.
#pragma omp simd reduction(+ : dE_V)
    for (int j = 0; j < n; ++j) {
      const double on = act[j];
      double vsum = 0.0, vdv = 0.0;
      for (int g = 0; g < 4; ++g) {
        const double xi = kGaussXi[g], eta = kGaussEta[g];
        const int k = g * kTileF + j;
        const double rx = amr[j] + eta * hmr[j], re = bmr[j] + xi * hmr[j];
        const double zx = amz[j] + eta * hmz[j], ze = bmz[j] + xi * hmz[j];
        const double det = rx * ze - re * zx;  // 16 det J
        const double inv = on / (on * det + (1.0 - on));
        const double urx = aur[j] + eta * hur[j], ure = bur[j] + xi * hur[j];
        const double uzx = auz[j] + eta * huz[j], uze = buz[j] + xi * huz[j];
        const double Lrr = (ze * urx - zx * ure) * inv, Lrz = (rx * ure - re * urx) * inv;
        const double Lzr = (ze * uzx - zx * uze) * inv, Lzz = (rx * uze - re * uzx) * inv;
        const double rg = smr[j] + xi * amr[j] + eta * bmr[j] + xi * eta * hmr[j];  // 4 r_g
        const double ug = sur[j] + xi * aur[j] + eta * bur[j] + xi * eta * hur[j];  // 4 du_r
        const double dtt = on * ug / (on * rg + (1.0 - on));
        const double drz = 0.5 * (Lrz + Lzr);
        pd0[k] = Lrr;
        pd1[k] = Lzz;
        pd2[k] = dtt;
        pd3[k] = drz;
        const double v = kV * on * rg * det;
        pv[k] = v;
        double nrr = ps0[k], nzz = ps1[k], nrz = ps3[k];
        axisym_geometry::RotateStress(axisym_geometry::HughesWinget(Lrz, Lzr), nrr, nzz, nrz);
        ps0[k] = nrr;
        ps1[k] = nzz;
        ps3[k] = nrz;
        pw0[k] = nrr * Lrr + nzz * Lzz + ps2[k] * dtt + 2.0 * nrz * drz;
        vsum += v;
        vdv += v * (Lrr + Lzz + dtt);
      }
      const double dvol = vdv * on / (on * vsum + (1.0 - on));
      const double rt = dvol * inv_dt;
      const double Lb = 0.5 * on * two_area_mid[j] / std::sqrt(on * diag2_mid[j] + (1.0 - on));
      const double rho_e = rho_ * sqs[j] * sqs[j];
      const double c_e = wave_speed_ / sqs[j];
      const double qv = rho_e * Lb * (b1 * c_e * rt + b2sq * Lb * std::abs(rt) * std::min(0.0, rt));
      dE_V += 0.5 * (qprev[j] + qv) * vdv;
      bv_half[j] = 0.5 * qv * vdv;
      qbv[j] = qv;
      rate[j] = rt;
    }
    if (commit) {
      std::copy(qbv, qbv + n, &bulk_stress_[e0]);
      std::copy(rate, rate + n, &vol_rate_[e0]);
    }

    // The material, once for the 4 n points of the tile.
    for (int j = 0; j < n; ++j)
      for (int g = 0; g < 4; ++g) {
        const int k = g * kTileF + j, i = 4 * j + g;
        double* s = S + 6 * i;
        s[0] = ps0[k];
        s[1] = ps1[k];
        s[3] = ps3[k];
        double* d = D + 6 * i;
        d[0] = pd0[k];
        d[1] = pd1[k];
        d[2] = pd2[k];
        d[3] = pd3[k];
        d[4] = d[5] = 0.0;
      }
    material_->Update(np, D, len, S, Z);
    for (int j = 0; j < n; ++j)
      for (int g = 0; g < 4; ++g) {
        const int k = g * kTileF + j;
        const double* s = S + 6 * (4 * j + g);
        ps0[k] = s[0];
        ps1[k] = s[1];
        ps2[k] = s[2];
        ps3[k] = s[3];
      }

      // Phase 3: energy and the nodal forces at the current configuration, from
      // V_g dN_a/dr = kV (4 r_g) Dr_a, V_g dN_a/dz = kV (4 r_g) Dz_a with Dr_a = ze ta - zx sa,
      // Dz_a = rx sa - re ta, ta = xa (1 + ea eta), sa = ea (1 + xa xi) (no division by det J).
#pragma omp simd reduction(+ : dE_I)
    for (int j = 0; j < n; ++j) {
      const double on = act[j];
      double dei = 0.0, bk = 0.0;
      double f_r[4] = {0.0, 0.0, 0.0, 0.0}, f_z[4] = {0.0, 0.0, 0.0, 0.0};
      for (int g = 0; g < 4; ++g) {
        const double xi = kGaussXi[g], eta = kGaussEta[g];
        const int k = g * kTileF + j;
        const double w1 =
            ps0[k] * pd0[k] + ps1[k] * pd1[k] + ps2[k] * pd2[k] + 2.0 * ps3[k] * pd3[k];
        dei += 0.5 * pv[k] * (pw0[k] + w1);
        bk += 0.5 * pv[k] * w1;
        const double rx = acr[j] + eta * hcr[j], re = bcr[j] + xi * hcr[j];
        const double zx = acz[j] + eta * hcz[j], ze = bcz[j] + xi * hcz[j];
        const double rg = scr[j] + xi * acr[j] + eta * bcr[j] + xi * eta * hcr[j];
        const double c = kV * on * rg;
        const double pr = c * (ps0[k] + qbv[j]), pz = c * (ps1[k] + qbv[j]), prz = c * ps3[k];
        const double hoop = kH * on * (rx * ze - re * zx) * (ps2[k] + qbv[j]);
        for (int a = 0; a < 4; ++a) {
          const double ta = kXa[a] * (1.0 + kEa[a] * eta), sa = kEa[a] * (1.0 + kXa[a] * xi);
          const double na = 0.25 * (1.0 + kXa[a] * xi) * (1.0 + kEa[a] * eta);
          const double dr = ze * ta - zx * sa, dz = rx * sa - re * ta;
          f_r[a] += pr * dr + prz * dz + hoop * na;
          f_z[a] += prz * dr + pz * dz;
        }
      }
      de[j] = dei;
      back[j] = bk;
      dE_I += dei;
      for (int a = 0; a < 4; ++a) {
        fr[a][j] = f_r[a];
        fz[a][j] = f_z[a];
      }
    }
    if (commit)
      for (int j = 0; j < n; ++j) energy_[e0 + j] += de[j];

    // Rare events: inverted elements, failed material points (any of the four).
    for (int j = 0; j < n; ++j) {
      const int e = e0 + j;
      if (flag[j] == 1 && commit) {
        InversionEvent ev;
        ev.element = e;
        ev.time = t;
        ev.r = 0.25 * scr[j];
        double z = 0.0;
        for (int a = 0; a < 4; ++a) z += 0.25 * nodes.Position(glob[conn[4 * e + a]], 1);
        ev.z = z;
        ev.area = 0.25 * detmin[j];  // 4 det J
        ev.deleted = settings_.delete_inverted;
        inversions_.push_back(ev);
        if (ev.deleted) Delete(e);
      } else if (flag[j] == 0 && check_failure) {
        bool failed = false;
        for (int g = 0; g < 4; ++g) failed = failed || material_->Failed(Z + ns * (4 * j + g));
        if (!failed) continue;
        // As in the one-point kernel: the forces at t_n are never applied, so the half of each
        // point's trapezoid that belongs to them is taken back.
        dE_I -= back[j];
        dE_V -= bv_half[j];
        flag[j] = 3;
        if (commit) {
          energy_[e] -= back[j];
          Delete(e);
        }
      }
    }

    // The element outputs: the point averages.
    if (commit) {
      for (int j = 0; j < n; ++j) {
        const int e = e0 + j;
        const double* s = S + 24 * j;
        for (int c = 0; c < 6; ++c)
          stress_[6 * e + c] = 0.25 * (s[c] + s[6 + c] + s[12 + c] + s[18 + c]);
        if (!ns) continue;
        const double* z = Z + 4 * ns * j;
        for (int c = 0; c < ns; ++c)
          state_[ns * e + c] = 0.25 * (z[c] + z[ns + c] + z[2 * ns + c] + z[3 * ns + c]);
      }
    }

    // Phase 4: scatter.
    for (int j = 0; j < n; ++j) {
      if (flag[j] != 0) continue;
      const int e = e0 + j;
      for (int a = 0; a < 4; ++a) {
        const int gi = glob[conn[4 * e + a]];
        F0[gi] -= fr[a][j];
        F1[gi] -= fz[a][j];
      }
    }
  }

  if (commit) {
    for (std::size_t l = 0; l < global_.size(); ++l) {
      uc_r_[l] = U0[global_[l]];
      uc_z_[l] = U1[global_[l]];
    }
    t_committed_ = t;
    has_committed_ = true;
    energies_.internal += dE_I;
    energies_.viscous += dE_V;
    return energies_;
  }
  SolidEnergies out = energies_;
  out.internal += dE_I;
  out.viscous += dE_V;
  return out;
}

}  // namespace stitchsim
