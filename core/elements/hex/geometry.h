#ifndef STITCHSIM_CORE_ELEMENTS_HEX_GEOMETRY_H_
#define STITCHSIM_CORE_ELEMENTS_HEX_GEOMETRY_H_

// Geometry of one trilinear hexahedron, shared by the force kernels of HexGroup
// (core/elements/hex/hex_reduced.cc, hex_full.cc), its set-up and its stable increment
// (core/elements/hex/hex.cc). Internal to core/elements/hex. Everything is inline: the kernels
// call these per element inside their passes over a tile.
#include <algorithm>
#include <cmath>

namespace stitchsim::hex_geometry {

// Isoparametric node signs (ABAQUS C3D8 / VTK_HEXAHEDRON order).
inline constexpr double kXi[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
inline constexpr double kEta[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
inline constexpr double kZeta[8] = {-1, -1, -1, -1, 1, 1, 1, 1};

// The hourglass base vectors: the nodal values of eta zeta, zeta xi, xi eta, xi eta zeta.
inline constexpr double kH[4][8] = {
    {1, 1, -1, -1, -1, -1, 1, 1},
    {1, -1, -1, 1, -1, 1, 1, -1},
    {1, -1, 1, -1, 1, -1, 1, -1},
    {-1, 1, -1, 1, 1, -1, 1, -1},
};

// The faces, each counter-clockwise seen from outside.
inline constexpr int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                     {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

inline constexpr double kGauss = 0.57735026918962576451;  // 1 / sqrt 3

// At the Gauss point g (0..7, next to node g: (xi, eta, zeta) = signs of node g / sqrt 3) or,
// with scale = 0, at the centre: the natural derivatives dN_a/dxi_k, k = 0..2, 8 each.
inline void NaturalDerivatives(int g, double scale, double* dxi, double* deta, double* dzeta) {
  const double xi = scale * kXi[g], eta = scale * kEta[g], zeta = scale * kZeta[g];
  for (int a = 0; a < 8; ++a) {
    const double px = 1.0 + kXi[a] * xi, pe = 1.0 + kEta[a] * eta, pz = 1.0 + kZeta[a] * zeta;
    dxi[a] = 0.125 * kXi[a] * pe * pz;
    deta[a] = 0.125 * kEta[a] * px * pz;
    dzeta[a] = 0.125 * kZeta[a] * px * pe;
  }
}

// At Gauss point g: det J times dN_a/dx_i, i.e. cof(J)_ik dN_a/dxi_k (no division), into
// cg[8 i + a]; returns det J. x, y, z: the 8 node coordinates.
inline double CofactorGradient(const double* x, const double* y, const double* z, int g,
                               double* cg) {
  double dxi[8], deta[8], dzeta[8];
  NaturalDerivatives(g, kGauss, dxi, deta, dzeta);
  // J_ik = d x_i / d xi_k.
  double J[3][3] = {};
  for (int a = 0; a < 8; ++a) {
    J[0][0] += x[a] * dxi[a];
    J[0][1] += x[a] * deta[a];
    J[0][2] += x[a] * dzeta[a];
    J[1][0] += y[a] * dxi[a];
    J[1][1] += y[a] * deta[a];
    J[1][2] += y[a] * dzeta[a];
    J[2][0] += z[a] * dxi[a];
    J[2][1] += z[a] * deta[a];
    J[2][2] += z[a] * dzeta[a];
  }
  // C_ik = d det J / d J_ik, so that dN/dx_i det J = C_ik dN/dxi_k (J^-T det J = C).
  double C[3][3];
  C[0][0] = J[1][1] * J[2][2] - J[1][2] * J[2][1];
  C[0][1] = J[1][2] * J[2][0] - J[1][0] * J[2][2];
  C[0][2] = J[1][0] * J[2][1] - J[1][1] * J[2][0];
  C[1][0] = J[0][2] * J[2][1] - J[0][1] * J[2][2];
  C[1][1] = J[0][0] * J[2][2] - J[0][2] * J[2][0];
  C[1][2] = J[0][1] * J[2][0] - J[0][0] * J[2][1];
  C[2][0] = J[0][1] * J[1][2] - J[0][2] * J[1][1];
  C[2][1] = J[0][2] * J[1][0] - J[0][0] * J[1][2];
  C[2][2] = J[0][0] * J[1][1] - J[0][1] * J[1][0];
  const double det = J[0][0] * C[0][0] + J[0][1] * C[0][1] + J[0][2] * C[0][2];
  for (int i = 0; i < 3; ++i)
    for (int a = 0; a < 8; ++a)
      cg[8 * i + a] = C[i][0] * dxi[a] + C[i][1] * deta[a] + C[i][2] * dzeta[a];
  return det;
}

// V b_ia = integral dN_a/dx_i dV into vb[8 i + a], exactly, from the divergence theorem: it is
// the integral of N_a n_i dA over the element's faces. A face with nodes p_k at (s_k, t_k) =
// (-1, -1), (1, -1), (1, 1), (-1, 1) has x_s = A + t B, x_t = C + s B (A = sum s_k p_k / 4, C =
// sum t_k p_k / 4, B = sum s_k t_k p_k / 4), so n dA = (A x C + s A x B + t B x C) ds dt and the
// integral of N_k n dA is A x C + (s_k / 3) A x B + (t_k / 3) B x C. Returns V = (1/3) sum_a
// x_a . (V b_a) (V is homogeneous of degree 3 in the positions).
inline double VolumeGradient(const double* x, const double* y, const double* z, double* vb) {
  for (int k = 0; k < 24; ++k) vb[k] = 0.0;
  constexpr double kS[4] = {-1, 1, 1, -1}, kT[4] = {-1, -1, 1, 1};
  for (const auto& f : kFaces) {
    double A[3] = {0, 0, 0}, B[3] = {0, 0, 0}, C[3] = {0, 0, 0};
    for (int k = 0; k < 4; ++k) {
      const double p[3] = {x[f[k]], y[f[k]], z[f[k]]};
      for (int i = 0; i < 3; ++i) {
        A[i] += 0.25 * kS[k] * p[i];
        C[i] += 0.25 * kT[k] * p[i];
        B[i] += 0.25 * kS[k] * kT[k] * p[i];
      }
    }
    const double ac[3] = {A[1] * C[2] - A[2] * C[1], A[2] * C[0] - A[0] * C[2],
                          A[0] * C[1] - A[1] * C[0]};
    const double ab[3] = {A[1] * B[2] - A[2] * B[1], A[2] * B[0] - A[0] * B[2],
                          A[0] * B[1] - A[1] * B[0]};
    const double bc[3] = {B[1] * C[2] - B[2] * C[1], B[2] * C[0] - B[0] * C[2],
                          B[0] * C[1] - B[1] * C[0]};
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i)
        vb[8 * i + f[k]] += ac[i] + (kS[k] / 3.0) * ab[i] + (kT[k] / 3.0) * bc[i];
  }
  double vol = 0.0;
  for (int a = 0; a < 8; ++a) vol += x[a] * vb[a] + y[a] * vb[8 + a] + z[a] * vb[16 + a];
  return vol / 3.0;
}

// The smallest det J over the 2 x 2 x 2 Gauss points [m^3].
inline double SmallestGaussDet(const double* x, const double* y, const double* z) {
  double dmin = 1e300;
  for (int g = 0; g < 8; ++g) {
    double cg[24];
    dmin = std::min(dmin, CofactorGradient(x, y, z, g, cg));
  }
  return dmin;
}

// integral N_a dV by 2 x 2 x 2 Gauss (exact) into m[a]; returns the volume.
inline double NodeVolumes(const double* x, const double* y, const double* z, double* m) {
  for (int a = 0; a < 8; ++a) m[a] = 0.0;
  double vol = 0.0;
  for (int g = 0; g < 8; ++g) {
    double cg[24];
    const double det = CofactorGradient(x, y, z, g, cg);
    for (int a = 0; a < 8; ++a) {
      const double N = 0.125 * (1.0 + kXi[a] * kGauss * kXi[g]) *
                       (1.0 + kEta[a] * kGauss * kEta[g]) * (1.0 + kZeta[a] * kGauss * kZeta[g]);
      m[a] += N * det;
    }
    vol += det;
  }
  return vol;
}

// The largest face area, 0.5 |d1 x d2| of each face's diagonals [m^2].
inline double LargestFaceArea(const double* x, const double* y, const double* z) {
  double best = 0.0;
  for (const auto& f : kFaces) {
    const double ax = x[f[2]] - x[f[0]], ay = y[f[2]] - y[f[0]], az = z[f[2]] - z[f[0]];
    const double bx = x[f[3]] - x[f[1]], by = y[f[3]] - y[f[1]], bz = z[f[3]] - z[f[1]];
    const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    best = std::max(best, cx * cx + cy * cy + cz * cz);
  }
  return 0.5 * std::sqrt(best);
}

// The Hughes-Winget increment R = (I - W/2)^-1 (I + W/2) of the spin W = skew(L) of the
// increment's gradient L (L[3 i + j] = d du_i / dx_j), row-major into R[9]: with Om = W / 2 and
// w its axial vector, R = I + 2 / (1 + |w|^2) (Om + Om^2).
inline void HughesWinget(const double* L, double* R) {
  // Om_ij = (L_ij - L_ji) / 4; Om = [[0, -c, b], [c, 0, -a], [-b, a, 0]] with w = (a, b, c).
  const double a = 0.25 * (L[7] - L[5]);  // Om_21
  const double b = 0.25 * (L[2] - L[6]);  // Om_02
  const double c = 0.25 * (L[3] - L[1]);  // Om_10
  const double f = 2.0 / (1.0 + a * a + b * b + c * c);
  // Om^2 = w w^T - |w|^2 I.
  const double w2 = a * a + b * b + c * c;
  R[0] = 1.0 + f * (a * a - w2);
  R[1] = f * (-c + a * b);
  R[2] = f * (b + a * c);
  R[3] = f * (c + a * b);
  R[4] = 1.0 + f * (b * b - w2);
  R[5] = f * (-a + b * c);
  R[6] = f * (-b + a * c);
  R[7] = f * (a + b * c);
  R[8] = 1.0 + f * (c * c - w2);
}

// s <- R s R^T for a symmetric s in Voigt order [xx, yy, zz, xy, yz, zx].
inline void RotateStress(const double* R, double* s) {
  const double S[3][3] = {{s[0], s[3], s[5]}, {s[3], s[1], s[4]}, {s[5], s[4], s[2]}};
  double T[3][3];  // R S
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      T[i][j] = R[3 * i] * S[0][j] + R[3 * i + 1] * S[1][j] + R[3 * i + 2] * S[2][j];
  auto rsr = [&](int i, int j) {
    return T[i][0] * R[3 * j] + T[i][1] * R[3 * j + 1] + T[i][2] * R[3 * j + 2];
  };
  s[0] = rsr(0, 0);
  s[1] = rsr(1, 1);
  s[2] = rsr(2, 2);
  s[3] = rsr(0, 1);
  s[4] = rsr(1, 2);
  s[5] = rsr(2, 0);
}

// Upper bound of lambda_max(D^1/2 G D^1/2) for one integration point with gradients b[8 i + a]
// (dN_a/dx_i, or b_ia of the one point), G = B M^-1 B^T over the strain rows (xx, yy, zz,
// gamma_xy, gamma_yz, gamma_zx), M^-1 = diag(w) per node, D isotropic (lambda, G):
// lambda e^T G e + 2 G rho(S G S), S = diag(1, 1, 1, 1/sqrt 2 x 3), rho by Gershgorin.
// Multiply by the point's volume for its omega^2.
inline double PointBound(const double* b, const double* w, double lambda, double shear) {
  double sxx = 0, syy = 0, szz = 0, sxy = 0, syz = 0, szx = 0;
  for (int a = 0; a < 8; ++a) {
    const double bx = b[a], by = b[8 + a], bz = b[16 + a];
    sxx += w[a] * bx * bx;
    syy += w[a] * by * by;
    szz += w[a] * bz * bz;
    sxy += w[a] * bx * by;
    syz += w[a] * by * bz;
    szx += w[a] * bz * bx;
  }
  const double axy = std::abs(sxy), ayz = std::abs(syz), azx = std::abs(szx);
  const double is2 = M_SQRT1_2;
  const double rho_g =
      std::max({sxx + is2 * (axy + azx), syy + is2 * (axy + ayz), szz + is2 * (azx + ayz),
                0.5 * (sxx + syy) + 2.0 * is2 * axy + 0.5 * (azx + ayz),
                0.5 * (syy + szz) + 2.0 * is2 * ayz + 0.5 * (azx + axy),
                0.5 * (szz + sxx) + 2.0 * is2 * azx + 0.5 * (ayz + axy)});
  return std::max(0.0, lambda) * (sxx + syy + szz) + 2.0 * shear * rho_g;
}

// Element stable increment with the bulk-viscosity damping (as the quad's DampedIncrement).
inline double DampedIncrement(double le, double lb, double c, double b1, double b2, double vol_rate,
                              double xi_extra) {
  const double t = le / c;
  const double xi =
      std::max(1.0, lb / le) * (b1 - b2 * b2 * (lb / c) * std::min(0.0, vol_rate)) + xi_extra;
  return t * (std::sqrt(1.0 + xi * xi) - xi);
}

}  // namespace stitchsim::hex_geometry

#endif  // STITCHSIM_CORE_ELEMENTS_HEX_GEOMETRY_H_
