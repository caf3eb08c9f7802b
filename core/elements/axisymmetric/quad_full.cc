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

double* Field(double* w, int field) { return w + field * kTileF; }
double* PointField(double* w, int field) {
  return w + kNumElementFields * kTileF + field * 4 * kTileF;
}

// V_g = 2 pi r_g det J_g = (2 pi / 64) (4 r_g) (16 det J_g); V_g dN_a/dr = (2 pi / 64)
// (4 r_g) Dr_a (below); V_g N_a / r_g = (2 pi / 16) (16 det J_g) N_a.
constexpr double kV = 2.0 * M_PI / 64.0, kH = 2.0 * M_PI / 16.0;

// Phase 1: gather the nodes into the bilinear coefficients; the point stresses. flag: 0 active,
// 1 inverted, 2 deleted (3 failed, set later).
[[gnu::always_inline]] inline void GatherTile(const axisym_kernel::NodeView v,
                                              const unsigned char* deleted,
                                              const double* char_length, int n, int e0,
                                              const double* S, double* W, double* __restrict len,
                                              unsigned char* __restrict flag) {
  double* __restrict act = Field(W, kAct);
  double* __restrict sur = Field(W, kSur);
  double* __restrict aur = Field(W, kAur);
  double* __restrict bur = Field(W, kBur);
  double* __restrict hur = Field(W, kHur);
  double* __restrict auz = Field(W, kAuz);
  double* __restrict buz = Field(W, kBuz);
  double* __restrict huz = Field(W, kHuz);
  double* __restrict smr = Field(W, kSmr);
  double* __restrict amr = Field(W, kAmr);
  double* __restrict bmr = Field(W, kBmr);
  double* __restrict hmr = Field(W, kHmr);
  double* __restrict amz = Field(W, kAmz);
  double* __restrict bmz = Field(W, kBmz);
  double* __restrict hmz = Field(W, kHmz);
  double* __restrict scr = Field(W, kScr);
  double* __restrict acr = Field(W, kAcr);
  double* __restrict bcr = Field(W, kBcr);
  double* __restrict hcr = Field(W, kHcr);
  double* __restrict acz = Field(W, kAcz);
  double* __restrict bcz = Field(W, kBcz);
  double* __restrict hcz = Field(W, kHcz);
  double* __restrict two_area_mid = Field(W, kTwoAreaMid);
  double* __restrict diag2_mid = Field(W, kDiag2Mid);
  double* __restrict detmin = Field(W, kDetMin);
  double* __restrict ps0 = PointField(W, kPs0);
  double* __restrict ps1 = PointField(W, kPs1);
  double* __restrict ps2 = PointField(W, kPs2);
  double* __restrict ps3 = PointField(W, kPs3);
  for (int j = 0; j < n; ++j) {
    const int e = e0 + j;
    axisym_kernel::ElementNodes x;
    axisym_kernel::GatherNodes(v, e, x);
    const double *mr = x.mr, *mz = x.mz;
    auto sabh = [](const double* f, double* s, double* a, double* b, double* h) {
      if (s) *s = f[0] + f[1] + f[2] + f[3];
      *a = -f[0] + f[1] + f[2] - f[3];
      *b = -f[0] - f[1] + f[2] + f[3];
      *h = f[0] - f[1] + f[2] - f[3];
    };
    sabh(x.dur, &sur[j], &aur[j], &bur[j], &hur[j]);
    sabh(x.duz, nullptr, &auz[j], &buz[j], &huz[j]);
    sabh(mr, &smr[j], &amr[j], &bmr[j], &hmr[j]);
    sabh(mz, nullptr, &amz[j], &bmz[j], &hmz[j]);
    sabh(x.xr, &scr[j], &acr[j], &bcr[j], &hcr[j]);
    sabh(x.xz, nullptr, &acz[j], &bcz[j], &hcz[j]);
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
    flag[j] = deleted[j] ? 2 : (detmin[j] > 0.0 ? 0 : 1);
    act[j] = flag[j] == 0 ? 1.0 : 0.0;
    for (int g = 0; g < 4; ++g) {
      const double* s = S + 6 * (4 * j + g);
      const int k = g * kTileF + j;
      ps0[k] = s[0];
      ps1[k] = s[1];
      ps2[k] = s[2];
      ps3[k] = s[3];
      len[4 * j + g] = char_length[j];
    }
  }
}

// Phase 2: at each point the mid-step gradient, the strain increment and the Hughes-Winget
// rotation of the stress; per element the bulk viscosity from the mean volumetric rate.
// Inactive elements run with zero increments.
[[gnu::always_inline]] inline void KinematicsTile(const axisym_kernel::BulkViscosity bulk,
                                                  double inv_dt, int n,
                                                  const double* __restrict qprev,
                                                  const double* __restrict sqs, double* W,
                                                  double& viscous) {
  const double* __restrict act = Field(W, kAct);
  const double* __restrict sur = Field(W, kSur);
  const double* __restrict aur = Field(W, kAur);
  const double* __restrict bur = Field(W, kBur);
  const double* __restrict hur = Field(W, kHur);
  const double* __restrict auz = Field(W, kAuz);
  const double* __restrict buz = Field(W, kBuz);
  const double* __restrict huz = Field(W, kHuz);
  const double* __restrict smr = Field(W, kSmr);
  const double* __restrict amr = Field(W, kAmr);
  const double* __restrict bmr = Field(W, kBmr);
  const double* __restrict hmr = Field(W, kHmr);
  const double* __restrict amz = Field(W, kAmz);
  const double* __restrict bmz = Field(W, kBmz);
  const double* __restrict hmz = Field(W, kHmz);
  const double* __restrict two_area_mid = Field(W, kTwoAreaMid);
  const double* __restrict diag2_mid = Field(W, kDiag2Mid);
  double* __restrict qbv = Field(W, kQbv);
  double* __restrict rate = Field(W, kRate);
  double* __restrict bv_half = Field(W, kBvHalf);
  double* __restrict pv = PointField(W, kPv);
  double* __restrict pw0 = PointField(W, kPw0);
  double* __restrict ps0 = PointField(W, kPs0);
  double* __restrict ps1 = PointField(W, kPs1);
  const double* __restrict ps2 = PointField(W, kPs2);
  double* __restrict ps3 = PointField(W, kPs3);
  double* __restrict pd0 = PointField(W, kPd0);
  double* __restrict pd1 = PointField(W, kPd1);
  double* __restrict pd2 = PointField(W, kPd2);
  double* __restrict pd3 = PointField(W, kPd3);
  double dE_V = viscous;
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
    const double qv =
        axisym_kernel::BulkViscosityStress(bulk, on, two_area_mid[j], diag2_mid[j], sqs[j], rt);
    dE_V += 0.5 * (qprev[j] + qv) * vdv;
    bv_half[j] = 0.5 * qv * vdv;
    qbv[j] = qv;
    rate[j] = rt;
  }
  viscous = dE_V;
}

// The material, once for the 4 n points of the tile.
[[gnu::always_inline]] inline void MaterialTile(const SolidMaterial& material, int n,
                                                const double* len, double* S, double* Z, double* D,
                                                double* W) {
  double* __restrict ps0 = PointField(W, kPs0);
  double* __restrict ps1 = PointField(W, kPs1);
  double* __restrict ps2 = PointField(W, kPs2);
  double* __restrict ps3 = PointField(W, kPs3);
  const double* __restrict pd0 = PointField(W, kPd0);
  const double* __restrict pd1 = PointField(W, kPd1);
  const double* __restrict pd2 = PointField(W, kPd2);
  const double* __restrict pd3 = PointField(W, kPd3);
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
  material.Update(4 * n, D, len, S, Z);
  for (int j = 0; j < n; ++j)
    for (int g = 0; g < 4; ++g) {
      const int k = g * kTileF + j;
      const double* s = S + 6 * (4 * j + g);
      ps0[k] = s[0];
      ps1[k] = s[1];
      ps2[k] = s[2];
      ps3[k] = s[3];
    }
}

// Phase 3: energy and the nodal forces at the current configuration, from
// V_g dN_a/dr = kV (4 r_g) Dr_a, V_g dN_a/dz = kV (4 r_g) Dz_a with Dr_a = ze ta - zx sa,
// Dz_a = rx sa - re ta, ta = xa (1 + ea eta), sa = ea (1 + xa xi) (no division by det J).
[[gnu::always_inline]] inline void ForcesTile(int n, double* W, double* const fr[4],
                                              double* const fz[4], double& internal) {
  const double* __restrict act = Field(W, kAct);
  const double* __restrict scr = Field(W, kScr);
  const double* __restrict acr = Field(W, kAcr);
  const double* __restrict bcr = Field(W, kBcr);
  const double* __restrict hcr = Field(W, kHcr);
  const double* __restrict acz = Field(W, kAcz);
  const double* __restrict bcz = Field(W, kBcz);
  const double* __restrict hcz = Field(W, kHcz);
  const double* __restrict qbv = Field(W, kQbv);
  double* __restrict de = Field(W, kDe);
  double* __restrict back = Field(W, kBack);
  const double* __restrict pv = PointField(W, kPv);
  const double* __restrict pw0 = PointField(W, kPw0);
  const double* __restrict ps0 = PointField(W, kPs0);
  const double* __restrict ps1 = PointField(W, kPs1);
  const double* __restrict ps2 = PointField(W, kPs2);
  const double* __restrict ps3 = PointField(W, kPs3);
  const double* __restrict pd0 = PointField(W, kPd0);
  const double* __restrict pd1 = PointField(W, kPd1);
  const double* __restrict pd2 = PointField(W, kPd2);
  const double* __restrict pd3 = PointField(W, kPd3);
  double dE_I = internal;
#pragma omp simd reduction(+ : dE_I)
  for (int j = 0; j < n; ++j) {
    const double on = act[j];
    double dei = 0.0, bk = 0.0;
    double f_r[4] = {0.0, 0.0, 0.0, 0.0}, f_z[4] = {0.0, 0.0, 0.0, 0.0};
    for (int g = 0; g < 4; ++g) {
      const double xi = kGaussXi[g], eta = kGaussEta[g];
      const int k = g * kTileF + j;
      const double w1 = ps0[k] * pd0[k] + ps1[k] * pd1[k] + ps2[k] * pd2[k] + 2.0 * ps3[k] * pd3[k];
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
  internal = dE_I;
}

// The element outputs: the averages of the four points' stress and state.
[[gnu::always_inline]] inline void AveragePoints(int n, int ns, const double* S, const double* Z,
                                                 double* stress, double* state) {
  for (int j = 0; j < n; ++j) {
    const double* s = S + 24 * j;
    for (int c = 0; c < 6; ++c)
      stress[6 * j + c] = 0.25 * (s[c] + s[6 + c] + s[12 + c] + s[18 + c]);
    if (!ns) continue;
    const double* z = Z + 4 * ns * j;
    for (int c = 0; c < ns; ++c)
      state[ns * j + c] = 0.25 * (z[c] + z[ns + c] + z[2 * ns + c] + z[3 * ns + c]);
  }
}

}  // namespace

SolidEnergies AxisymQuadGroup::AddInternalForcesFull(Nodes& nodes, double t, bool commit,
                                                     StepPool* pool) {
  constexpr int kP = 4 * kTileF;  // points per tile
  const int ns = num_state_;
  PreparePieces(kTileF, kNumElementFields * kTileF + kNumPointFields * kP, kP);
  const double dt = has_committed_ && t > t_committed_ ? t - t_committed_ : 0.0;
  const double inv_dt = dt > 0.0 ? 1.0 / dt : 0.0;
  const axisym_kernel::BulkViscosity bulk{rho_, wave_speed_, settings_.bulk_linear,
                                          settings_.bulk_quadratic * settings_.bulk_quadratic};
  const axisym_kernel::NodeView v = ViewNodes(nodes);

  // One piece: its tiles in order, each tile's energy sums kept in its slot of tile_sums_.
  const std::function<void(int)> piece = [&](int k) {
    Piece& p = pieces_[k];
    double* W = p.work.data();
    unsigned char* flag = p.flag.data();
    double* const fr[4] = {Field(W, kFr0), Field(W, kFr1), Field(W, kFr2), Field(W, kFr3)};
    double* const fz[4] = {Field(W, kFz0), Field(W, kFz1), Field(W, kFz2), Field(W, kFz3)};
    const TileEventInputs events{Field(W, kScr),  0.25,    Field(W, kDetMin), 0.25,
                                 Field(W, kBack), nullptr, Field(W, kBvHalf), 4};
    axisym_kernel::DeferredForces deferred{p.deferred_node.data(), p.deferred_r.data(),
                                           p.deferred_z.data(), 0};
    p.events.clear();
    for (int e0 = p.begin; e0 < p.end; e0 += kTileF) {
      const int n = std::min(kTileF, p.end - e0);
      double* sums = &tile_sums_[static_cast<std::size_t>(kTileSums) * (e0 / kTileF)];
      using axisym_kernel::TileSlice;
      double* S = TileSlice(point_stress_, p.stress, 24 * e0, 24 * n, commit);
      double* Z = ns ? TileSlice(point_state_, p.state, 4 * ns * e0, 4 * ns * n, commit) : nullptr;
      GatherTile(v, &deleted_[e0], &char_length_[e0], n, e0, S, W, p.length.data(), flag);
      double viscous = 0.0;
      KinematicsTile(bulk, inv_dt, n, &bulk_stress_[e0], &sqrt_scale_[e0], W, viscous);
      sums[0] = 0.0;
      sums[1] = viscous;
      if (commit) {
        std::copy(Field(W, kQbv), Field(W, kQbv) + n, &bulk_stress_[e0]);
        std::copy(Field(W, kRate), Field(W, kRate) + n, &vol_rate_[e0]);
      }
      MaterialTile(*material_, n, p.length.data(), S, Z, p.deps.data(), W);
      double internal = 0.0;
      ForcesTile(n, W, fr, fz, internal);
      axisym_kernel::EnergyLanes(Field(W, kDe), n, sums + 2);
      if (commit)
        for (int j = 0; j < n; ++j) energy_[e0 + j] += Field(W, kDe)[j];
      DetectTileEvents(nodes, t, commit, e0, n, events, Z, flag, p.events);
      if (commit) AveragePoints(n, ns, S, Z, &stress_[6 * e0], ns ? &state_[ns * e0] : nullptr);
      axisym_kernel::ScatterForces(nodes, v, e0, n, flag, &defer_[e0], deferred,
                                   [&fr, &fz](int j, double* f_r, double* f_z) {
                                     for (int a = 0; a < 4; ++a) {
                                       f_r[a] = fr[a][j];
                                       f_z[a] = fz[a][j];
                                     }
                                   });
    }
    p.num_deferred = deferred.count;
  };
  RunPieces(pool, piece);
  PassEnergies de;
  FinishPieces(nodes, commit, kTileF, de);
  return FinishPass(nodes, t, commit, de, pool);
}

}  // namespace stitchsim
