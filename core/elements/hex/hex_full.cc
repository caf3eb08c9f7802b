// The fully integrated (2 x 2 x 2 Gauss, C3D8-like) force kernel of HexGroup: see "Full
// integration" in core/elements/hex/hex.h. Same tile structure as the one-point kernel: a gather
// and kinematics pass per element (the eight points unrolled), one material call for the 8 x
// tile points, the energies and means, the rare events, a scatter pass that recomputes the
// current gradients.
#include <algorithm>
#include <cmath>

#include "core/elements/hex/geometry.h"
#include "core/elements/hex/hex.h"

namespace stitchsim {

namespace {

// Elements per tile (8 points each).
constexpr int kTileF = 32;

// Per-element scratch of a tile (kTileF entries each; blocks of 24 as [i][a]).
enum ElementField {
  kAct = 0,      // 1 for an element updated now, 0 for a deleted or inverted one
  kXc = 1,       // current position, 24
  kLb = 25,      // bulk-viscosity length
  kQbv = 26,     // bulk viscosity stress
  kRate = 27,    // mean eps_v
  kBvHalf = 28,  // half of the bulk-viscosity work that belongs to the force at t_n
  kDe = 29,      // internal energy increment
  kBack = 30,    // 0.5 sum_g V_g sigma_(n+1) : deps
  kDetMin = 31,  // 8 x the smallest Gauss-point det J, mid-step or now
  kNumElementFields = 32
};
// Per-point scratch (8 kTileF each, point g of tile element j at 8 j + g).
enum PointField { kPv = 0, kPw0 = 1, kNumPointFields = 2 };

inline double* Field(double* w, int field) { return w + field * kTileF; }
inline double* PointField(double* w, int field) {
  return w + kNumElementFields * kTileF + field * 8 * kTileF;
}

inline double Work(const double* s, const double* d) {
  return s[0] * d[0] + s[1] * d[1] + s[2] * d[2] + 2.0 * (s[3] * d[3] + s[4] * d[4] + s[5] * d[5]);
}

}  // namespace

SolidEnergies HexGroup::AddInternalForcesFull(Nodes& nodes, double t, bool commit) {
  const int ne = num_elements();
  const int ns = num_state_;
  if (scratch_.work.empty())
    SizeScratch(scratch_, kTileF, (kNumElementFields + 8 * kNumPointFields) * kTileF, 8 * kTileF);
  const double dt = has_committed_ && t > t_committed_ ? t - t_committed_ : 0.0;
  const double inv_dt = dt > 0.0 ? 1.0 / dt : 0.0;
  const double b1 = settings_.bulk_linear,
               b2sq = settings_.bulk_quadratic * settings_.bulk_quadratic;
  double* W = scratch_.work.data();
  double* D = scratch_.deps.data();
  unsigned char* flag = scratch_.flag.data();
  const double* X[3] = {nodes.X[0].data(), nodes.X[1].data(), nodes.X[2].data()};
  const double* U[3] = {nodes.u[0].data(), nodes.u[1].data(), nodes.u[2].data()};
  double* F[3] = {nodes.f[0].data(), nodes.f[1].data(), nodes.f[2].data()};

  PassEnergies de;
  for (int e0 = 0; e0 < ne; e0 += kTileF) {
    const int n = std::min(kTileF, ne - e0);
    double* S = solid_kernel::TileSlice(point_stress_, scratch_.stress, 48 * e0, 48 * n, commit);
    double* Z =
        ns ? solid_kernel::TileSlice(point_state_, scratch_.state, 8 * ns * e0, 8 * ns * n, commit)
           : nullptr;
    for (int j = 0; j < n; ++j) {
      const int e = e0 + j;
      for (int g = 0; g < 8; ++g) scratch_.length[8 * j + g] = char_length_[e];
      // Gather.
      double du[24], xm[24], xc[24];
      for (int a = 0; a < 8; ++a) {
        const int l = conn_[8 * e + a];
        const int gn = global_[l];
        for (int i = 0; i < 3; ++i) {
          const double u = U[i][gn], d = u - uc_[3 * l + i];
          du[8 * i + a] = d;
          xc[8 * i + a] = X[i][gn] + u;
          xm[8 * i + a] = xc[8 * i + a] - 0.5 * d;
        }
      }
      for (int k = 0; k < 24; ++k) Field(W, kXc + k)[j] = xc[k];
      // Mid-step gradients per point; the smallest det J mid-step and now.
      double L[8][9], vg[8], dmin = 1e300;
      for (int g = 0; g < 8; ++g) {
        double cg[24];
        const double det = hex_geometry::CofactorGradient(xm, xm + 8, xm + 16, g, cg);
        dmin = std::min(dmin, det);
        vg[g] = det;
        const double inv = det > 0.0 ? 1.0 / det : 0.0;
        for (int i = 0; i < 3; ++i)
          for (int k = 0; k < 3; ++k) {
            double s = 0.0;
            for (int a = 0; a < 8; ++a) s += du[8 * i + a] * cg[8 * k + a];
            L[g][3 * i + k] = s * inv;
          }
        double cc[24];
        dmin = std::min(dmin, hex_geometry::CofactorGradient(xc, xc + 8, xc + 16, g, cc));
      }
      Field(W, kDetMin)[j] = 8.0 * dmin;
      flag[j] = deleted_[e] ? 2 : (dmin > 0.0 ? 0 : 1);
      const double on = flag[j] == 0 ? 1.0 : 0.0;
      Field(W, kAct)[j] = on;
      double vsum = 0.0, vdv = 0.0;
      for (int g = 0; g < 8; ++g) {
        const int p = 8 * j + g;
        double* d = D + 6 * p;
        const double* Lg = L[g];
        d[0] = on * Lg[0];
        d[1] = on * Lg[4];
        d[2] = on * Lg[8];
        d[3] = on * 0.5 * (Lg[1] + Lg[3]);
        d[4] = on * 0.5 * (Lg[5] + Lg[7]);
        d[5] = on * 0.5 * (Lg[6] + Lg[2]);
        const double v = on * vg[g];
        PointField(W, kPv)[p] = v;
        if (on > 0.0) {
          double R[9];
          hex_geometry::HughesWinget(Lg, R);
          hex_geometry::RotateStress(R, S + 6 * p);
        }
        PointField(W, kPw0)[p] = Work(S + 6 * p, d);
        vsum += v;
        vdv += v * (d[0] + d[1] + d[2]);
      }
      // Bulk viscosity from the volume-weighted mean rate.
      const double lb = on > 0.0 ? vsum / hex_geometry::LargestFaceArea(xm, xm + 8, xm + 16) : 0.0;
      const double dvol = on > 0.0 ? vdv / vsum : 0.0;
      const double rt = dvol * inv_dt;
      const double sqs = sqrt_scale_[e];
      const double rho_e = rho_ * sqs * sqs, c_e = wave_speed_ / sqs;
      const double qv =
          on * rho_e * lb * (b1 * c_e * rt + b2sq * lb * std::abs(rt) * std::min(0.0, rt));
      de.viscous += 0.5 * (bulk_stress_[e] + qv) * vdv;
      Field(W, kBvHalf)[j] = 0.5 * qv * vdv;
      Field(W, kQbv)[j] = qv;
      Field(W, kRate)[j] = rt;
      Field(W, kLb)[j] = lb;
    }
    if (commit) {
      std::copy(Field(W, kQbv), Field(W, kQbv) + n, &bulk_stress_[e0]);
      std::copy(Field(W, kRate), Field(W, kRate) + n, &vol_rate_[e0]);
    }
    material_->Update(8 * n, D, scratch_.length.data(), S, Z);
    for (int j = 0; j < n; ++j) {
      double back = 0.0, dei = 0.0;
      for (int g = 0; g < 8; ++g) {
        const int p = 8 * j + g;
        const double v = PointField(W, kPv)[p], w1 = Work(S + 6 * p, D + 6 * p);
        back += 0.5 * v * w1;
        dei += 0.5 * v * (PointField(W, kPw0)[p] + w1);
      }
      Field(W, kBack)[j] = back;
      Field(W, kDe)[j] = dei;
      de.internal += dei;
      if (commit) {
        const int e = e0 + j;
        energy_[e] += dei;
        for (int k = 0; k < 6; ++k) {
          double m = 0.0;
          for (int g = 0; g < 8; ++g) m += S[6 * (8 * j + g) + k];
          stress_[6 * e + k] = 0.125 * m;
        }
        for (int k = 0; k < ns; ++k) {
          double m = 0.0;
          for (int g = 0; g < 8; ++g) m += Z[ns * (8 * j + g) + k];
          state_[ns * e + k] = 0.125 * m;
        }
      }
    }
    HandleTileEvents(nodes, t, commit, e0, n, Field(W, kDetMin), Field(W, kBack), nullptr,
                     Field(W, kBvHalf), Z, flag, de);
    for (int j = 0; j < n; ++j) {
      if (flag[j] != 0) continue;
      const int e = e0 + j;
      double xc[24], f[24] = {};
      for (int k = 0; k < 24; ++k) xc[k] = Field(W, kXc + k)[j];
      const double q = Field(W, kQbv)[j];
      for (int g = 0; g < 8; ++g) {
        double cg[24];
        hex_geometry::CofactorGradient(xc, xc + 8, xc + 16, g, cg);  // V_g dN/dx now
        const double* s = S + 6 * (8 * j + g);
        const double sg[3][3] = {
            {s[0] + q, s[3], s[5]}, {s[3], s[1] + q, s[4]}, {s[5], s[4], s[2] + q}};
        for (int i = 0; i < 3; ++i)
          for (int a = 0; a < 8; ++a)
            f[8 * i + a] += sg[i][0] * cg[a] + sg[i][1] * cg[8 + a] + sg[i][2] * cg[16 + a];
      }
      for (int a = 0; a < 8; ++a) {
        const int gi = global_[conn_[8 * e + a]];
        for (int i = 0; i < 3; ++i) F[i][gi] -= f[8 * i + a];
      }
    }
  }
  return FinishPass(nodes, t, commit, de);
}

}  // namespace stitchsim
