#ifndef STITCHSIM_VERIFICATION_ORACLES_POLYGON_WRAP_H_
#define STITCHSIM_VERIFICATION_ORACLES_POLYGON_WRAP_H_

#include <vector>

namespace stitchsim::oracles {

// The quasi-static tension ratio of a chain of straight elements (the node-sphere contact's
// yarn: a polygon) pulled over a convex edge, its contact nodes on the circle of radius r about
// the edge's axis, between two straight leads of finite length. Computed independently of the
// solver, from the geometry and Coulomb's law alone.
//
// Set-up (the locking case's): the circle's two tangent lines meet at the wrap angle alpha;
// angles theta are measured about the axis from the lead-in's tangent point, clockwise, the
// lead-out's tangent point at theta = alpha. The feed end (node 0) slides along the lead-in's
// tangent line, the pulled end (node N) moves along the lead-out's, from lead_out beyond its
// tangent point by the pull p. Element k has the stress-free length L0_k and stretches as
// T / (E A) (T_in before the edge, the tension at each contact node after it).
//
// Kinematics: the contact nodes j..m lie on the circle, node k+1 at theta_k + b_k, b_k =
// 2 asin(l_k / 2r) (l_k the element's length); the contact nodes are those whose kink is
// convex with the leads as they are (first found with tangent leads: past the entry
// -b_(k-1)/2 and before the exit alpha + b_k/2, where the kink with a tangent lead vanishes;
// then moved by one node while the first or last kink is concave or the next one would be
// convex). The leads are straight from the feed end to node j and from node m to the pulled
// end, each of its elements' total length; the lead-out's length fixes the polygon's angle
// for each p (solved by bisection), and the lead-in's the feed end. A lead runs from its end
// to the first (last) contact node, not along the tangent, so it tilts towards the edge by
// about r (1 - cos theta_j) / lead length: a turning at the end, without friction, which lowers
// the ratio below the polygon capstan of capstan.h by about mu r beta^2 / 24 (1 / lead_in +
// 1 / lead_out) on average (beta = b for equal elements).
//
// Statics: at each contact node the contact force is along the radius (the node sphere's
// normal), with friction mu times it against the sliding; with the unit element directions e1
// (in) and e2 (out), the surface tangent t and the outward normal n there, the balance of the
// two tensions and the contact force gives
//   T2 / T1 = (e1.t + mu e1.n) / (e2.t + mu e2.n),
// which at a symmetric node is (1 + mu tan(b/2)) / (1 - mu tan(b/2)) (PolygonCapstanRatio).
// T_out / T_in is the product over the contact nodes.
struct PolygonChain {
  double mu = 0.0;                  // Coulomb friction
  double alpha = 0.0;               // wrap angle [rad], in (0, pi)
  double radius = 0.0;              // r [m]
  double ea = 0.0;                  // E A [N]; 0 = inextensible
  double t_in = 0.0;                // the lead-in's tension [N] (with ea: the stretch)
  std::vector<double> rest_length;  // L0_k [m], node k to k + 1, each < 2 r
  double lead_out = 0.0;            // the pulled end beyond the lead-out's tangent point at p = 0
};

struct PolygonChainState {
  double ratio = 0.0;   // T_out / T_in
  int first = 0;        // j, the first contact node
  int last = 0;         // m, the last
  double theta0 = 0.0;  // the angle of node 0 on the circle's chain of angles [rad]
  double feed = 0.0;    // the feed end's position along the lead-in [m] (towards the edge)
  // The ends' forces along their lines of motion, pulled over fed: the ratio times
  // cos(tilt_out) / cos(tilt_in) (what the power balance relates to the ends' speeds).
  double end_force_ratio = 0.0;
  bool valid = false;  // false when no configuration meets the lead-out's length
};

// The configuration and T_out / T_in at pull p [m].
PolygonChainState PolygonChainAt(const PolygonChain& c, double p);

// The mean of T_out / T_in over the pull p in [p0, p1] at a constant pull speed (a time mean):
// midpoint rule with `points` pulls. NaN when a configuration is not found.
double PolygonChainMeanRatio(const PolygonChain& c, double p0, double p1, int points = 4000);

}  // namespace stitchsim::oracles

#endif  // STITCHSIM_VERIFICATION_ORACLES_POLYGON_WRAP_H_
