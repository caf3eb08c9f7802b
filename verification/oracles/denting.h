#ifndef STITCHSIM_VERIFICATION_ORACLES_DENTING_H_
#define STITCHSIM_VERIFICATION_ORACLES_DENTING_H_

#include <algorithm>
#include <cmath>

namespace stitchsim::oracles {

// A long rigid cylinder of radius R (or a taut yarn of that radius) pressed by delta into the
// flat top of a crushable-foam block whose plastic Poisson's ratio is 0 (thesis Section 5.2.4,
// Figure 5.6). Such a foam crushes in uniaxial strain under the contact, with no lateral flow,
// so in the column model every column under the cylinder crushes on its own at the foam's
// plateau stress sigma_c until densification, and the force per unit length is the plateau
// stress times the chord of the circle at depth delta (the contact width):
//   w = 2 sqrt(2 R delta - delta^2),   F / L = sigma_c w.
// Valid while the crushed columns stay on the plateau (strain well below densification) and the
// elastic strain sigma_c / M is small against delta / H; it does not include the columns at the
// contact's edges that are still elastic (DentingElasticEdge) nor the hardening over the plateau.
inline double DentingWidth(double radius, double delta) {
  return 2.0 * std::sqrt(std::max(0.0, 2.0 * radius * delta - delta * delta));
}
inline double DentingForcePerLength(double sigma_c, double radius, double delta) {
  return sigma_c * DentingWidth(radius, delta);
}

// The columns at the edges of the contact in the same column (Winkler) model: a column at x
// is shortened by u(x) = delta - R + sqrt(R^2 - x^2) over the block's height H; it carries
// M u / H (M the constrained modulus E (1 - nu) / ((1 + nu) (1 - 2 nu))) until u reaches
// u_y = sigma_c H / M, then sigma_c. Returns F / L of that model minus sigma_c w [N/m]
// (negative: the edges carry less than the plateau), the size of the elastic edge's part of the
// oracle's error (the columns' shear coupling, which this model leaves out too, spreads the
// edge over about H, not less).
// The column model's geometry at depth delta: u_y = sigma_c H / M, the contact's half width
// x_c and the plastic columns' x_y (0 while delta <= u_y), and the integral of the column's
// shortening u(x) = delta - R + sqrt(R^2 - x^2) from 0 to x,
// (delta - R) x + (x sqrt(R^2 - x^2) + R^2 asin(x / R)) / 2.
struct DentingColumns {
  double radius, delta, uy, xc, xy;
  DentingColumns(double sigma_c, double modulus_m, double height, double r, double d)
      : radius(r),
        delta(d),
        uy(sigma_c * height / modulus_m),
        xc(0.5 * DentingWidth(r, d)),
        xy(d > uy ? 0.5 * DentingWidth(r, d - uy) : 0.0) {}
  double U(double x) const {
    return delta - radius + std::sqrt(std::max(0.0, radius * radius - x * x));
  }
  double IntegralOfU(double x) const {
    return (delta - radius) * x + 0.5 * (x * std::sqrt(std::max(0.0, radius * radius - x * x)) +
                                         radius * radius * std::asin(std::min(1.0, x / radius)));
  }
};

inline double DentingElasticEdge(double sigma_c, double modulus_m, double height, double radius,
                                 double delta) {
  const DentingColumns c(sigma_c, modulus_m, height, radius, delta);
  const double edge = 2.0 * modulus_m / height * (c.IntegralOfU(c.xc) - c.IntegralOfU(c.xy));
  return sigma_c * 2.0 * c.xy + edge - sigma_c * 2.0 * c.xc;
}

// The work per unit length of the indentation to depth delta, the force law integrated over
// the depth [J/m = N]: sigma_c times the area of the circular segment below the foam's top,
// R^2 acos((R - delta) / R) - (R - delta) sqrt(2 R delta - delta^2). A simulation's work is
// smooth in the mesh where its force jumps as each node enters the contact.
inline double DentingWorkPerLength(double sigma_c, double radius, double delta) {
  const double d = std::clamp(delta, 0.0, 2.0 * radius);
  return sigma_c * (radius * radius * std::acos((radius - d) / radius) -
                    (radius - d) * std::sqrt(std::max(0.0, 2.0 * radius * d - d * d)));
}

// The column model's work per unit length at depth delta [N], DentingForcePerLength plus
// DentingElasticEdge integrated over the depth: the columns' stored and dissipated energy,
// psi(u) = M u^2 / (2 H) below u_y and sigma_c (u - u_y / 2) above, summed over the contact.
// The plastic part in closed form (the integral of u as in DentingElasticEdge), the elastic
// edge by 8-point Gauss-Legendre on [x_y, x_c], where u^2 is smooth (x_c < R): its error is
// of order (x_c - x_y)^16 times u's 16th derivative, below round-off.
inline double DentingColumnWork(double sigma_c, double modulus_m, double height, double radius,
                                double delta) {
  const DentingColumns c(sigma_c, modulus_m, height, radius, delta);
  const double plastic = sigma_c * (c.IntegralOfU(c.xy) - c.IntegralOfU(0.0) - 0.5 * c.uy * c.xy);
  // Gauss-Legendre nodes and weights on [-1, 1], 8 points.
  static constexpr double kX[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                   0.9602898564975363};
  static constexpr double kW[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                   0.1012285362903763};
  const double mid = 0.5 * (c.xc + c.xy), half = 0.5 * (c.xc - c.xy);
  double elastic = 0.0;
  for (int i = 0; i < 4; ++i)
    for (double sign : {-1.0, 1.0}) {
      const double v = c.U(mid + sign * half * kX[i]);
      elastic += kW[i] * v * v;
    }
  elastic *= half * modulus_m / (2.0 * height);
  return 2.0 * (plastic + elastic);
}

}  // namespace stitchsim::oracles

#endif  // STITCHSIM_VERIFICATION_ORACLES_DENTING_H_
