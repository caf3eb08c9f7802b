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
inline double DentingElasticEdge(double sigma_c, double modulus_m, double height, double radius,
                                 double delta) {
  const double uy = sigma_c * height / modulus_m;
  const double xc = 0.5 * DentingWidth(radius, delta);
  const double xy = delta > uy ? 0.5 * DentingWidth(radius, delta - uy) : 0.0;
  // integral of u over [xy, xc]: (delta - R) x + (x sqrt(R^2 - x^2) + R^2 asin(x / R)) / 2.
  auto prim = [&](double x) {
    return (delta - radius) * x + 0.5 * (x * std::sqrt(std::max(0.0, radius * radius - x * x)) +
                                         radius * radius * std::asin(std::min(1.0, x / radius)));
  };
  const double edge = 2.0 * modulus_m / height * (prim(xc) - prim(xy));
  return sigma_c * 2.0 * xy + edge - sigma_c * 2.0 * xc;
}

}  // namespace stitchsim::oracles

#endif  // STITCHSIM_VERIFICATION_ORACLES_DENTING_H_
