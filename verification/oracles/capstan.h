#ifndef STITCHSIM_VERIFICATION_ORACLES_CAPSTAN_H_
#define STITCHSIM_VERIFICATION_ORACLES_CAPSTAN_H_

#include <cmath>

namespace stitchsim::oracles {

// The capstan (Euler-Eytelwein) relation for a flexible yarn sliding over a fixed rigid
// surface with Coulomb friction mu, wrapped by the angle alpha (thesis Eq. 4.5):
//   T_high / T_low = exp(mu alpha),  and along the wrap T(theta) = T_low exp(mu theta),
// theta measured from the low-tension side. Valid for a yarn without bending stiffness that
// slides everywhere on the wrap (a monotonic pull), with negligible inertia (quasi-static).
inline double CapstanRatio(double mu, double alpha) { return std::exp(mu * alpha); }

// A helical wrap at helix angle psi to the circumferential direction (a geodesic of the
// cylinder, so the yarn does not slip sideways): its curvature cos^2(psi)/r is all normal to
// the surface and ds = r dtheta / cos(psi), so dT/dtheta = mu T cos(psi) and
//   T_high / T_low = exp(mu alpha cos(psi)),  alpha the angle turned about the axis.
inline double CapstanRatioHelix(double mu, double alpha, double psi) {
  return std::exp(mu * alpha * std::cos(psi));
}

// A polygon sliding over a convex edge of radius r touched at its vertices (the node-sphere
// contact, nodes at distance r from the edge's axis, chords of length a): each vertex turns the
// yarn by the kink beta = 2 asin(a / (2 r)), and a vertex with the contact force along its
// bisector and friction mu times it transmits (1 + mu tan(beta/2)) / (1 - mu tan(beta/2)) (the
// balance of the two chord tensions). Over the wrap alpha, alpha / beta kinks on average:
//   T_high / T_low = [(1 + mu tan(beta/2)) / (1 - mu tan(beta/2))]^(alpha / beta),
// which exceeds exp(mu alpha) by mu (1 + mu^2) alpha beta^2 / 12 relative (second order in
// a / r). With the kink count varying with the sliding phase, the wrap splits into whole and
// partial kinks; the per-kink log-ratio mu b + c3 b^3 + ... (c3 = mu (1 + mu^2) / 12) then sums to
// mu alpha + c3 sum(b_i^3), which differs from the formula's c3 alpha beta^2 by at most c3 beta^3:
// the formula's phase-averaging error bound (PolygonCapstanPhaseBound).
inline double PolygonKink(double a, double r) { return 2.0 * std::asin(0.5 * a / r); }
inline double PolygonCapstanRatio(double mu, double alpha, double beta) {
  const double x = mu * std::tan(0.5 * beta);
  return std::pow((1.0 + x) / (1.0 - x), alpha / beta);
}
inline double PolygonCapstanPhaseBound(double mu, double beta) {
  return mu * (1.0 + mu * mu) / 12.0 * beta * beta * beta;
}

// A chord polygon over a convex surface touched by segment (capsule) contact at each chord's
// midpoint only (the die: nodes on the circle r_p = r_c / cos(b / 2), so each chord is tangent to
// the contact circle r_c at its midpoint, kink b = a / r_p at each node, a the nodes' spacing in
// arc length). The midpoint's contact force f_k (along the chord's normal n_k, friction mu f_k
// along the chord, against the sliding) goes half to each of the chord's nodes, so node k,
// between chords k - 1 and k (unit directions turned by b), balances
//   along the node's tangent:  (T_k - T_(k-1)) c + f_k (s - mu c) / 2 - f_(k-1) (s + mu c) / 2 = 0
//   along its normal:         -(T_k + T_(k-1)) s + f_k (c + mu s) / 2 + f_(k-1) (c - mu s) / 2 = 0
// (c = cos(b/2), s = sin(b/2)). A progression T_k, f_k ~ lambda^k solves both when
//   lambda^2 - 2 mu sin(b) lambda - 1 = 0,  lambda = mu sin b + sqrt(1 + mu^2 sin^2 b),
// that is ln lambda = asinh(mu sin b) per node (the other root, -1 / lambda, is a mode of
// alternating contact forces, set by the wrap's ends). Over alpha / b nodes:
//   T_high / T_low = exp((alpha / b) asinh(mu sin b)),
// below exp(mu alpha) by mu (1 + mu^2) alpha b^2 / 6 relative (SegmentCapstanConstant times
// b^2): second order in a / r, with the opposite sign of and twice the polygon capstan's node
// contact excess above. The wrap's two ends (where the leads join the polygon) are not in it.
inline double SegmentCapstanRatio(double mu, double alpha, double b) {
  return std::exp(alpha / b * std::asinh(mu * std::sin(b)));
}
// The relative error constant C of T_high / T_low against exp(mu alpha): the ratio is
// exp(mu alpha) (1 + C b^2 + O(b^4)) with C = -mu (1 + mu^2) alpha / 6. On a helix at angle psi
// (a geodesic: the chords kink in the plane of the surface normal, by b = a cos^2(psi) / r_p)
// the turning is alpha cos(psi), so the constant is this one of alpha cos(psi).
inline double SegmentCapstanConstant(double mu, double alpha) {
  return -mu * (1.0 + mu * mu) * alpha / 6.0;
}

inline double CapstanTension(double t_low, double mu, double theta) {
  return t_low * std::exp(mu * theta);
}

}  // namespace stitchsim::oracles

#endif  // STITCHSIM_VERIFICATION_ORACLES_CAPSTAN_H_
