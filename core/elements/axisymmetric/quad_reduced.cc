// The one-point (CAX4R-like) force kernel of AxisymQuadGroup: see
// core/elements/axisymmetric/quad.h. A tile of elements at a time: a gather pass, vectorised passes
// over structure-of-arrays scratch, the material once per tile, the rare events and a scatter pass
// (the stages it shares with the fully integrated kernel, quad_full.cc, are in kernel.h and
// quad.cc).
#include <algorithm>
#include <cmath>

#include "core/elements/axisymmetric/geometry.h"
#include "core/elements/axisymmetric/quad.h"

namespace stitchsim {

namespace {

// Elements per tile: the scratch of a tile (about 60 doubles an element) stays in L1/L2 and
// the material is called once per tile.
constexpr int kTile = 128;

using axisym_kernel::NodeView;

// The per-element scratch of a tile, structure of arrays (kTile entries each), so that the
// arithmetic passes vectorise; "~" marks values not yet divided by 2A.
enum TileField {
  // Phase 1 (gather), mid-step configuration.
  kAct,         // 1 for an element updated now, 0 for a deleted or inverted one
  kTwoAreaMid,  // 2A
  kRcMid,       // r_c
  kLrr,         // ~ d(du_r)/dr
  kLrz,         // ~ d(du_r)/dz
  kLzr,         // ~ d(du_z)/dr
  kLzz,         // ~ d(du_z)/dz
  kSdr,         // sum_a du_ra
  kHdr,         // h . du_r
  kHdz,         // h . du_z
  kHrMid,       // h . r
  kHzMid,       // h . z
  kBDotBMid,    // ~~ b.b (times (2A)^2)
  kDiag2Mid,    // longest diagonal squared
  // Phase 1, current configuration.
  kTwoAreaNow,  // 2A
  kRcNow,       // r_c
  kBr0,         // ~ b_r0 (b_r2 = -b_r0)
  kBr1,         // ~ b_r1 (b_r3 = -b_r1)
  kBz0,         // ~ b_z0
  kBz1,         // ~ b_z1
  kHrNow,       // h . r
  kHzNow,       // h . z
  // Phase 2 (update) results.
  kVmid,    // V at mid-step
  kWork0,   // sigma_n (rotated) : deps
  kQbv,     // bulk viscosity stress
  kRate,    // eps_v
  kHgHalf,  // half of the hourglass work that belongs to the force at t_n
  kBvHalf,  // same for the bulk viscosity
  // Phase 3 (forces) coefficients.
  kDe,    // internal energy increment
  kBack,  // 0.5 V sigma_(n+1) : deps (taken back if the element is deleted now)
  kPr,    // pi r_c (s_rr + q_bv) (V b_a = pi r_c ~b_a)
  kPz,    // pi r_c (s_zz + q_bv)
  kPrz,   // pi r_c s_rz
  kHoop,  // (s_tt + q_bv) pi 2A / 4
  kGr,    // (h . r) / 2A
  kGz,    // (h . z) / 2A
  // Stress [rr, zz, tt, rz], strain increment and hourglass force, transposed for phases 2-3.
  kS0,
  kS1,
  kS2,
  kS3,
  kD0,
  kD1,
  kD2,
  kD3,
  kQ0,
  kQ1,
  kNumFields
};

const double* Field(const double* w, int field) { return w + field * kTile; }
double* Field(double* w, int field) { return w + field * kTile; }

// The constants of one pass of the one-point kernel.
struct OnePointPass {
  double inv_dt;      // 1 / dt, 0 on the first pass [1/s]
  bool stiffness_hg;  // hourglass form
  double k_hg;        // stiffness form: hourglass_stiffness G [Pa]
  double c_hg;        // viscous form: hourglass_viscosity rho c_d / 4 [kg/(m^2 s)]
  axisym_kernel::BulkViscosity bulk;
};

// Phase 1: gather the nodes; everything that needs no division. flag: 0 active, 1 inverted,
// 2 deleted (3 failed, set later).
[[gnu::always_inline]] inline void GatherTile(const NodeView v, const unsigned char* deleted,
                                              int e0, int n, const double* S, const double* H,
                                              double* W, unsigned char* __restrict flag) {
  double* __restrict act = Field(W, kAct);
  double* __restrict two_area_mid = Field(W, kTwoAreaMid);
  double* __restrict rc_mid = Field(W, kRcMid);
  double* __restrict lrr = Field(W, kLrr);
  double* __restrict lrz = Field(W, kLrz);
  double* __restrict lzr = Field(W, kLzr);
  double* __restrict lzz = Field(W, kLzz);
  double* __restrict sdr = Field(W, kSdr);
  double* __restrict hdr = Field(W, kHdr);
  double* __restrict hdz = Field(W, kHdz);
  double* __restrict hr_mid = Field(W, kHrMid);
  double* __restrict hz_mid = Field(W, kHzMid);
  double* __restrict bb_mid = Field(W, kBDotBMid);
  double* __restrict diag2_mid = Field(W, kDiag2Mid);
  double* __restrict two_area_now = Field(W, kTwoAreaNow);
  double* __restrict rc_now = Field(W, kRcNow);
  double* __restrict br0 = Field(W, kBr0);
  double* __restrict br1 = Field(W, kBr1);
  double* __restrict bz0 = Field(W, kBz0);
  double* __restrict bz1 = Field(W, kBz1);
  double* __restrict hr_now = Field(W, kHrNow);
  double* __restrict hz_now = Field(W, kHzNow);
  double* __restrict s0 = Field(W, kS0);
  double* __restrict s1 = Field(W, kS1);
  double* __restrict s2 = Field(W, kS2);
  double* __restrict s3 = Field(W, kS3);
  double* __restrict q0 = Field(W, kQ0);
  double* __restrict q1 = Field(W, kQ1);
  for (int j = 0; j < n; ++j) {
    axisym_kernel::ElementNodes x;
    axisym_kernel::GatherNodes(v, e0 + j, x);
    const double *dur = x.dur, *duz = x.duz, *mr = x.mr, *mz = x.mz, *xr = x.xr, *xz = x.xz;
    const double b0 = mz[1] - mz[3], b1r = mz[2] - mz[0];  // ~b_r0, ~b_r1
    const double c0 = mr[3] - mr[1], c1 = mr[0] - mr[2];   // ~b_z0, ~b_z1
    const double two_am = c1 * b0 - c0 * b1r;
    const double r02 = dur[0] - dur[2], r13 = dur[1] - dur[3];
    const double z02 = duz[0] - duz[2], z13 = duz[1] - duz[3];
    two_area_mid[j] = two_am;
    rc_mid[j] = 0.25 * (mr[0] + mr[1] + mr[2] + mr[3]);
    lrr[j] = b0 * r02 + b1r * r13;
    lrz[j] = c0 * r02 + c1 * r13;
    lzr[j] = b0 * z02 + b1r * z13;
    lzz[j] = c0 * z02 + c1 * z13;
    sdr[j] = dur[0] + dur[1] + dur[2] + dur[3];
    hdr[j] = dur[0] - dur[1] + dur[2] - dur[3];
    hdz[j] = duz[0] - duz[1] + duz[2] - duz[3];
    hr_mid[j] = mr[0] - mr[1] + mr[2] - mr[3];
    hz_mid[j] = mz[0] - mz[1] + mz[2] - mz[3];
    const double d02 = c1 * c1 + b1r * b1r, d13 = c0 * c0 + b0 * b0;
    bb_mid[j] = 2.0 * (d02 + d13);
    diag2_mid[j] = std::max(d02, d13);
    br0[j] = xz[1] - xz[3];
    br1[j] = xz[2] - xz[0];
    bz0[j] = xr[3] - xr[1];
    bz1[j] = xr[0] - xr[2];
    two_area_now[j] = bz1[j] * br0[j] - bz0[j] * br1[j];
    rc_now[j] = 0.25 * (xr[0] + xr[1] + xr[2] + xr[3]);
    hr_now[j] = xr[0] - xr[1] + xr[2] - xr[3];
    hz_now[j] = xz[0] - xz[1] + xz[2] - xz[3];
    flag[j] = deleted[j] ? 2 : (two_am > 0.0 && two_area_now[j] > 0.0 ? 0 : 1);
    act[j] = flag[j] == 0 ? 1.0 : 0.0;
    s0[j] = S[6 * j];
    s1[j] = S[6 * j + 1];
    s2[j] = S[6 * j + 2];
    s3[j] = S[6 * j + 3];
    q0[j] = H[2 * j];
    q1[j] = H[2 * j + 1];
  }
}

// Phase 2: strain increment, Hughes-Winget rotation of the stress and the hourglass force,
// hourglass and bulk-viscosity updates. Inactive elements run with zero increments.
[[gnu::always_inline]] inline void KinematicsTile(const OnePointPass c, int n,
                                                  const double* __restrict qprev,
                                                  const double* __restrict sqs, double* W,
                                                  double& artificial, double& viscous) {
  const double* __restrict act = Field(W, kAct);
  const double* __restrict two_area_mid = Field(W, kTwoAreaMid);
  const double* __restrict rc_mid = Field(W, kRcMid);
  const double* __restrict lrr = Field(W, kLrr);
  const double* __restrict lrz = Field(W, kLrz);
  const double* __restrict lzr = Field(W, kLzr);
  const double* __restrict lzz = Field(W, kLzz);
  const double* __restrict sdr = Field(W, kSdr);
  const double* __restrict hdr = Field(W, kHdr);
  const double* __restrict hdz = Field(W, kHdz);
  const double* __restrict hr_mid = Field(W, kHrMid);
  const double* __restrict hz_mid = Field(W, kHzMid);
  const double* __restrict bb_mid = Field(W, kBDotBMid);
  const double* __restrict diag2_mid = Field(W, kDiag2Mid);
  double* __restrict vmid = Field(W, kVmid);
  double* __restrict work0 = Field(W, kWork0);
  double* __restrict qbv = Field(W, kQbv);
  double* __restrict rate = Field(W, kRate);
  double* __restrict hg_half = Field(W, kHgHalf);
  double* __restrict bv_half = Field(W, kBvHalf);
  double* __restrict s0 = Field(W, kS0);
  double* __restrict s1 = Field(W, kS1);
  double* __restrict s2 = Field(W, kS2);
  double* __restrict s3 = Field(W, kS3);
  double* __restrict d0 = Field(W, kD0);
  double* __restrict d1 = Field(W, kD1);
  double* __restrict d2 = Field(W, kD2);
  double* __restrict d3 = Field(W, kD3);
  double* __restrict q0 = Field(W, kQ0);
  double* __restrict q1 = Field(W, kQ1);
  double dE_A = artificial, dE_V = viscous;
#pragma omp simd reduction(+ : dE_A, dE_V)
  for (int j = 0; j < n; ++j) {
    const double on = act[j];
    const double inv = on / (on * two_area_mid[j] + (1.0 - on));  // 1/2A, 0 when inactive
    const double Lrr = lrr[j] * inv, Lrz = lrz[j] * inv;
    const double Lzr = lzr[j] * inv, Lzz = lzz[j] * inv;
    const double rc = on * rc_mid[j] + (1.0 - on);
    const double dtt = 0.25 * on * sdr[j] / rc;
    const double drz = 0.5 * (Lrz + Lzr);
    d0[j] = Lrr;
    d1[j] = Lzz;
    d2[j] = dtt;
    d3[j] = drz;
    const double v = M_PI * on * rc_mid[j] * two_area_mid[j];
    vmid[j] = v;
    const axisym_geometry::InPlaneRotation rot = axisym_geometry::HughesWinget(Lrz, Lzr);
    const double cs = rot.cs, sn = rot.sn;
    double nrr = s0[j], nzz = s1[j], nrz = s3[j];
    axisym_geometry::RotateStress(rot, nrr, nzz, nrz);
    s0[j] = nrr;
    s1[j] = nzz;
    s3[j] = nrz;
    work0[j] = nrr * Lrr + nzz * Lzz + s2[j] * dtt + 2.0 * nrz * drz;

    // Hourglass: dq_i = gamma_a du_ia = h . du_i - (h . r) L_ir - (h . z) L_iz.
    const double dqr = on * hdr[j] - hr_mid[j] * Lrr - hz_mid[j] * Lrz;
    const double dqz = on * hdz[j] - hr_mid[j] * Lzr - hz_mid[j] * Lzz;
    const double bb = bb_mid[j] * inv * inv;
    const double qr = cs * q0[j] + sn * q1[j], qz = -sn * q0[j] + cs * q1[j];
    double nr, nz;
    if (c.stiffness_hg) {
      const double k = c.k_hg * v * bb;
      nr = qr + k * dqr;
      nz = qz + k * dqz;
    } else {
      const double cv = c.c_hg * sqs[j] * v * std::sqrt(0.5 * bb) * c.inv_dt;
      nr = cv * dqr;
      nz = cv * dqz;
    }
    dE_A += 0.5 * ((qr + nr) * dqr + (qz + nz) * dqz);
    hg_half[j] = 0.5 * (nr * dqr + nz * dqz);
    q0[j] = nr;
    q1[j] = nz;

    const double dvol = Lrr + Lzz + dtt;
    const double rt = dvol * c.inv_dt;
    const double qv =
        axisym_kernel::BulkViscosityStress(c.bulk, on, two_area_mid[j], diag2_mid[j], sqs[j], rt);
    dE_V += 0.5 * v * (qprev[j] + qv) * dvol;
    bv_half[j] = 0.5 * v * qv * dvol;
    qbv[j] = qv;
    rate[j] = rt;
  }
  artificial = dE_A;
  viscous = dE_V;
}

// The material, once for the tile: the rotated stress, the strain increment and the hourglass
// force out of the scratch, the updated stress back into it.
[[gnu::always_inline]] inline void MaterialTile(const SolidMaterial& material, int n,
                                                const double* length, double* S, double* Z,
                                                double* D, double* H, double* W) {
  double* __restrict s0 = Field(W, kS0);
  double* __restrict s1 = Field(W, kS1);
  double* __restrict s2 = Field(W, kS2);
  double* __restrict s3 = Field(W, kS3);
  const double* __restrict d0 = Field(W, kD0);
  const double* __restrict d1 = Field(W, kD1);
  const double* __restrict d2 = Field(W, kD2);
  const double* __restrict d3 = Field(W, kD3);
  const double* __restrict q0 = Field(W, kQ0);
  const double* __restrict q1 = Field(W, kQ1);
  for (int j = 0; j < n; ++j) {
    S[6 * j] = s0[j];
    S[6 * j + 1] = s1[j];
    S[6 * j + 3] = s3[j];
    double* d = D + 6 * j;
    d[0] = d0[j];
    d[1] = d1[j];
    d[2] = d2[j];
    d[3] = d3[j];
    d[4] = d[5] = 0.0;
    H[2 * j] = q0[j];
    H[2 * j + 1] = q1[j];
  }
  material.Update(n, D, length, S, Z);
  for (int j = 0; j < n; ++j) {
    s0[j] = S[6 * j];
    s1[j] = S[6 * j + 1];
    s2[j] = S[6 * j + 2];
    s3[j] = S[6 * j + 3];
  }
}

// Phase 3: energy and the force coefficients at the current configuration.
[[gnu::always_inline]] inline void CoefficientsTile(int n, double* W, double& internal) {
  const double* __restrict act = Field(W, kAct);
  const double* __restrict two_area_now = Field(W, kTwoAreaNow);
  const double* __restrict rc_now = Field(W, kRcNow);
  const double* __restrict hr_now = Field(W, kHrNow);
  const double* __restrict hz_now = Field(W, kHzNow);
  const double* __restrict vmid = Field(W, kVmid);
  const double* __restrict work0 = Field(W, kWork0);
  const double* __restrict qbv = Field(W, kQbv);
  const double* __restrict s0 = Field(W, kS0);
  const double* __restrict s1 = Field(W, kS1);
  const double* __restrict s2 = Field(W, kS2);
  const double* __restrict s3 = Field(W, kS3);
  const double* __restrict d0 = Field(W, kD0);
  const double* __restrict d1 = Field(W, kD1);
  const double* __restrict d2 = Field(W, kD2);
  const double* __restrict d3 = Field(W, kD3);
  double* __restrict de = Field(W, kDe);
  double* __restrict back = Field(W, kBack);
  double* __restrict pr = Field(W, kPr);
  double* __restrict pz = Field(W, kPz);
  double* __restrict prz = Field(W, kPrz);
  double* __restrict hoop = Field(W, kHoop);
  double* __restrict gr = Field(W, kGr);
  double* __restrict gz = Field(W, kGz);
  double dE_I = internal;
#pragma omp simd reduction(+ : dE_I)
  for (int j = 0; j < n; ++j) {
    const double on = act[j];
    const double w1 = s0[j] * d0[j] + s1[j] * d1[j] + s2[j] * d2[j] + 2.0 * s3[j] * d3[j];
    back[j] = 0.5 * vmid[j] * w1;
    const double dei = 0.5 * vmid[j] * (work0[j] + w1);
    de[j] = dei;
    dE_I += dei;
    const double inv = on / (on * two_area_now[j] + (1.0 - on));
    const double p = M_PI * on * rc_now[j];
    pr[j] = p * (s0[j] + qbv[j]);
    pz[j] = p * (s1[j] + qbv[j]);
    prz[j] = p * s3[j];
    hoop[j] = (s2[j] + qbv[j]) * (0.25 * M_PI * on * two_area_now[j]);
    gr[j] = hr_now[j] * inv;
    gz[j] = hz_now[j] * inv;
  }
  internal = dE_I;
}

// Phase 4, element j's nodal forces f_ra = pi r_c (s_rr ~b_ra + s_rz ~b_za) + hoop + Q_r gamma_a,
// f_za likewise, gamma_a = h_a - g_r ~b_ra - g_z ~b_za.
[[gnu::always_inline]] inline void NodalForces(const double* W, int j, double* f_r, double* f_z) {
  const double bra[2] = {Field(W, kBr0)[j], Field(W, kBr1)[j]};
  const double bza[2] = {Field(W, kBz0)[j], Field(W, kBz1)[j]};
  const double pr = Field(W, kPr)[j], pz = Field(W, kPz)[j], prz = Field(W, kPrz)[j];
  const double gr = Field(W, kGr)[j], gz = Field(W, kGz)[j], hoop = Field(W, kHoop)[j];
  const double qr = Field(W, kQ0)[j], qz = Field(W, kQ1)[j];
  const double p0 = gr * bra[0] + gz * bza[0];
  const double p1 = gr * bra[1] + gz * bza[1];
  const double fr0 = pr * bra[0] + prz * bza[0];
  const double fr1 = pr * bra[1] + prz * bza[1];
  const double fz0 = prz * bra[0] + pz * bza[0];
  const double fz1 = prz * bra[1] + pz * bza[1];
  const double g[4] = {1.0 - p0, -1.0 - p1, 1.0 + p0, -1.0 + p1};
  const double fr[4] = {fr0, fr1, -fr0, -fr1}, fz[4] = {fz0, fz1, -fz0, -fz1};
  for (int a = 0; a < 4; ++a) {
    f_r[a] = fr[a] + hoop + qr * g[a];
    f_z[a] = fz[a] + qz * g[a];
  }
}

}  // namespace

SolidEnergies AxisymQuadGroup::AddInternalForces(Nodes& nodes, double t, bool commit,
                                                 StepPool* pool) {
  if (full()) return AddInternalForcesFull(nodes, t, commit, pool);
  const int ns = num_state_;
  PreparePieces(kTile, kNumFields * kTile, kTile);
  const double dt = has_committed_ && t > t_committed_ ? t - t_committed_ : 0.0;
  OnePointPass c;
  c.inv_dt = dt > 0.0 ? 1.0 / dt : 0.0;
  c.stiffness_hg = settings_.hourglass == HourglassForm::kStiffness;
  c.k_hg = settings_.hourglass_stiffness * shear_;
  c.c_hg = 0.25 * settings_.hourglass_viscosity * rho_ * wave_speed_;
  c.bulk = {rho_, wave_speed_, settings_.bulk_linear,
            settings_.bulk_quadratic * settings_.bulk_quadratic};
  const NodeView v = ViewNodes(nodes);

  // One piece: its tiles in order, each tile's energy sums kept in its slot of tile_sums_.
  const std::function<void(int)> piece = [&](int k) {
    Piece& p = pieces_[k];
    double* W = p.work.data();
    unsigned char* flag = p.flag.data();
    const TileEventInputs events{
        Field(W, kRcNow),  1.0, Field(W, kTwoAreaNow), 0.5, Field(W, kBack), Field(W, kHgHalf),
        Field(W, kBvHalf), 1};
    axisym_kernel::DeferredForces deferred{p.deferred_node.data(), p.deferred_r.data(),
                                           p.deferred_z.data(), 0};
    p.events.clear();
    for (int e0 = p.begin; e0 < p.end; e0 += kTile) {
      const int n = std::min(kTile, p.end - e0);
      double* sums = &tile_sums_[static_cast<std::size_t>(kTileSums) * (e0 / kTile)];
      using axisym_kernel::TileSlice;
      double* S = TileSlice(stress_, p.stress, 6 * e0, 6 * n, commit);
      double* Z = ns ? TileSlice(state_, p.state, ns * e0, ns * n, commit) : nullptr;
      double* H = TileSlice(hourglass_, p.hg, 2 * e0, 2 * n, commit);
      GatherTile(v, &deleted_[e0], e0, n, S, H, W, flag);
      double artificial = 0.0, viscous = 0.0;
      KinematicsTile(c, n, &bulk_stress_[e0], &sqrt_scale_[e0], W, artificial, viscous);
      sums[0] = artificial;
      sums[1] = viscous;
      if (commit) {
        std::copy(Field(W, kQbv), Field(W, kQbv) + n, &bulk_stress_[e0]);
        std::copy(Field(W, kRate), Field(W, kRate) + n, &vol_rate_[e0]);
      }
      MaterialTile(*material_, n, &char_length_[e0], S, Z, p.deps.data(), H, W);
      double internal = 0.0;
      CoefficientsTile(n, W, internal);
      axisym_kernel::EnergyLanes(Field(W, kDe), n, sums + 2);
      if (commit)
        for (int j = 0; j < n; ++j) energy_[e0 + j] += Field(W, kDe)[j];
      DetectTileEvents(nodes, t, commit, e0, n, events, Z, flag, p.events);
      axisym_kernel::ScatterForces(
          nodes, v, e0, n, flag, &defer_[e0], deferred,
          [W](int j, double* f_r, double* f_z) { NodalForces(W, j, f_r, f_z); });
    }
    p.num_deferred = deferred.count;
  };
  RunPieces(pool, piece);
  PassEnergies de;
  FinishPieces(nodes, commit, kTile, de);
  return FinishPass(nodes, t, commit, de, pool);
}

}  // namespace stitchsim
