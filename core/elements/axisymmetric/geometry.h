#ifndef STITCHSIM_CORE_ELEMENTS_AXISYMMETRIC_GEOMETRY_H_
#define STITCHSIM_CORE_ELEMENTS_AXISYMMETRIC_GEOMETRY_H_

// Geometry of one axisymmetric quad in the r-z plane, shared by its force kernels
// (core/elements/axisymmetric/quad_reduced.cc, core/elements/axisymmetric/quad_full.cc) and its
// stable-increment estimate (core/elements/axisymmetric/increment.cc). Internal to those files.
#include <algorithm>
#include <cmath>

namespace stitchsim::axisym_geometry {

inline constexpr double kTwoPi = 2.0 * M_PI;

// The Hughes-Winget increment R = (I - W/2)^-1 (I + W/2) of the in-plane spin W = [[0, w],
// [-w, 0]], w = (L_rz - L_zr) / 2, from the increment's gradient L: R = [[cs, sn], [-sn, cs]]
// with a = w / 2, cs = (1 - a^2) / (1 + a^2), sn = 2 a / (1 + a^2).
struct InPlaneRotation {
  double cs, sn;
};
inline InPlaneRotation HughesWinget(double Lrz, double Lzr) {
  const double ha = 0.25 * (Lrz - Lzr);
  const double den = 1.0 / (1.0 + ha * ha);
  return {(1.0 - ha * ha) * den, 2.0 * ha * den};
}
// sigma <- R sigma R^T for the in-plane components (s_tt is unchanged).
inline void RotateStress(const InPlaneRotation& q, double& srr, double& szz, double& srz) {
  const double c2 = q.cs * q.cs, sn2 = q.sn * q.sn, csn = q.cs * q.sn;
  const double nrr = c2 * srr + 2.0 * csn * srz + sn2 * szz;
  const double nzz = sn2 * srr - 2.0 * csn * srz + c2 * szz;
  const double nrz = csn * (szz - srr) + (c2 - sn2) * srz;
  srr = nrr;
  szz = nzz;
  srz = nrz;
}

// Twice the signed area of the quad (r[a], z[a]), nodes counter-clockwise.
inline double TwiceArea(const double* r, const double* z) {
  return (r[2] - r[0]) * (z[3] - z[1]) - (r[3] - r[1]) * (z[2] - z[0]);
}

// The uniform-strain gradient at the centre. Only b_0 and b_1 are returned: b_2 = -b_0 and
// b_3 = -b_1 for every quad.
inline void CentreGradient(const double* r, const double* z, double inv_two_area, double* br,
                           double* bz) {
  br[0] = (z[1] - z[3]) * inv_two_area;
  br[1] = (z[2] - z[0]) * inv_two_area;
  bz[0] = (r[3] - r[1]) * inv_two_area;
  bz[1] = (r[0] - r[2]) * inv_two_area;
}

// Hourglass shape vector gamma_a = h_a - (h . r) b_ra - (h . z) b_za, h = (1, -1, 1, -1).
inline void HourglassVector(const double* r, const double* z, const double* br, const double* bz,
                            double* g) {
  const double hr = r[0] - r[1] + r[2] - r[3];
  const double hz = z[0] - z[1] + z[2] - z[3];
  const double p0 = hr * br[0] + hz * bz[0];
  const double p1 = hr * br[1] + hz * bz[1];
  g[0] = 1.0 - p0;
  g[1] = -1.0 - p1;
  g[2] = 1.0 + p0;
  g[3] = -1.0 + p1;
}

// Area / longest diagonal [m].
inline double CharacteristicLength(const double* r, const double* z, double area) {
  const double d02 = (r[2] - r[0]) * (r[2] - r[0]) + (z[2] - z[0]) * (z[2] - z[0]);
  const double d13 = (r[3] - r[1]) * (r[3] - r[1]) + (z[3] - z[1]) * (z[3] - z[1]);
  return area / std::sqrt(std::max(d02, d13));
}

// Element stable increment (L_e / c) (sqrt(1 + xi^2) - xi), L_e = 2 c / omega_e, with the
// bulk-viscosity damping fraction of the highest mode xi = (L_b / L_e) (b1 - b2^2 (L_b / c)
// min(0, eps_v)) (L_b the bulk-viscosity length), taken no smaller than the usual form with
// L_b / L_e = 1, which it is whenever L_b <= L_e.
inline double DampedIncrement(double le, double lb, double c, double b1, double b2, double vol_rate,
                              double xi_extra) {
  const double t = le / c;
  const double xi =
      std::max(1.0, lb / le) * (b1 - b2 * b2 * (lb / c) * std::min(0.0, vol_rate)) + xi_extra;
  return t * (std::sqrt(1.0 + xi * xi) - xi);
}

// sum_a b_ra^2 + b_za^2 [1/m^2].
inline double BB(const double* br, const double* bz) {
  double s = 0.0;
  for (int a = 0; a < 4; ++a) s += br[a] * br[a] + bz[a] * bz[a];
  return s;
}

// The 2 x 2 Gauss points (xi, eta) = (+-1, +-1) / sqrt 3, point g next to node g (weight 1).
inline constexpr double kGauss = 0.57735026918962576451;  // 1 / sqrt 3
inline constexpr double kGaussXi[4] = {-kGauss, kGauss, kGauss, -kGauss};
inline constexpr double kGaussEta[4] = {-kGauss, -kGauss, kGauss, kGauss};

// Shape functions N_a, their gradients dN_a/dr, dN_a/dz and det J at (xi, eta) of the bilinear
// quad (r[a], z[a]); returns det J (area element: dA = det J dxi deta).
inline double ShapeAt(const double* r, const double* z, double xi, double eta, double* N,
                      double* dr, double* dz) {
  const double xa[4] = {-1.0, 1.0, 1.0, -1.0}, ea[4] = {-1.0, -1.0, 1.0, 1.0};
  double dxi[4], deta[4], r_xi = 0.0, r_eta = 0.0, z_xi = 0.0, z_eta = 0.0;
  for (int a = 0; a < 4; ++a) {
    N[a] = 0.25 * (1.0 + xa[a] * xi) * (1.0 + ea[a] * eta);
    dxi[a] = 0.25 * xa[a] * (1.0 + ea[a] * eta);
    deta[a] = 0.25 * ea[a] * (1.0 + xa[a] * xi);
    r_xi += dxi[a] * r[a];
    r_eta += deta[a] * r[a];
    z_xi += dxi[a] * z[a];
    z_eta += deta[a] * z[a];
  }
  const double det = r_xi * z_eta - r_eta * z_xi;
  for (int a = 0; a < 4; ++a) {
    dr[a] = (z_eta * dxi[a] - z_xi * deta[a]) / det;
    dz[a] = (-r_eta * dxi[a] + r_xi * deta[a]) / det;
  }
  return det;
}

// Upper bound of lambda_max(D^1/2 G D^1/2) for one integration point, G = B M^-1 B^T over the
// strain rows (rr, zz, tt, gamma_rz), B the point's rows b_r, b_z (on the r and z dofs) and q
// (the hoop row, on the r dofs), M^-1 = diag(w) per node, D isotropic (lambda, G):
// lambda e^T G e + 2 G rho(S G S), S = diag(1, 1, 1, 1/sqrt 2), rho by Gershgorin [1/(m^3 s^2)
// times 1/(kg/m^3) as w]. Multiply by the point's volume for its omega^2.
inline double PointBound(const double* br, const double* bz, const double* q, const double* w,
                         double lambda, double shear) {
  double grr = 0.0, gzz = 0.0, gtt = 0.0, grt = 0.0, grg = 0.0, gtg = 0.0;
  for (int a = 0; a < 4; ++a) {
    grr += w[a] * br[a] * br[a];
    gzz += w[a] * bz[a] * bz[a];
    gtt += w[a] * q[a] * q[a];
    grt += w[a] * br[a] * q[a];
    grg += w[a] * br[a] * bz[a];
    gtg += w[a] * bz[a] * q[a];
  }
  const double ggg = grr + gzz;
  const double e_g_e = grr + gzz + gtt + 2.0 * grt;
  const double is2 = M_SQRT1_2;
  const double rho_g =
      std::max({grr + std::abs(grt) + is2 * std::abs(grg), gzz + is2 * std::abs(grg),
                gtt + std::abs(grt) + is2 * std::abs(gtg),
                0.5 * ggg + is2 * (2.0 * std::abs(grg) + std::abs(gtg))});
  return std::max(0.0, lambda) * e_g_e + 2.0 * shear * rho_g;
}

}  // namespace stitchsim::axisym_geometry

#endif  // STITCHSIM_CORE_ELEMENTS_AXISYMMETRIC_GEOMETRY_H_
