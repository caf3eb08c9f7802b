#include "verification/oracles/polygon_wrap.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace stitchsim::oracles {

namespace {

struct V2 {
  double x = 0.0, y = 0.0;
};

V2 Sub(V2 a, V2 b) { return {a.x - b.x, a.y - b.y}; }
double Dot(V2 a, V2 b) { return a.x * b.x + a.y * b.y; }
double Norm(V2 a) { return std::hypot(a.x, a.y); }
V2 Scale(V2 a, double s) { return {a.x * s, a.y * s}; }

// The chain's configuration for the node-0 angle theta0 and the element lengths l, at pull p.
struct Config {
  int first = -1, last = -1;
  std::vector<double> theta;  // the nodes' angles on the chain of angles
  double mismatch = 0.0;      // |pulled end - node m| - the lead-out's length
};

// Node k on the circle at its angle.
V2 At(const PolygonChain& c, const Config& g, int k) {
  return {c.radius * std::sin(g.theta[k]), c.radius * std::cos(g.theta[k])};
}

// The pulled end at pull p.
V2 PulledEnd(const PolygonChain& c, double p) {
  const double d = c.lead_out + p;
  return {c.radius * std::sin(c.alpha) + d * std::cos(c.alpha),
          c.radius * std::cos(c.alpha) - d * std::sin(c.alpha)};
}

// The feed end on the lead-in's tangent line when node j is the first contact node: the lead's
// elements 0..j-1 straight from it to node j.
V2 FeedEnd(const PolygonChain& c, const std::vector<double>& l, const Config& g, int j) {
  double lead = 0.0;
  for (int k = 0; k < j; ++k) lead += l[k];
  const V2 pj = At(c, g, j);
  const double dy = c.radius - pj.y;
  return {pj.x - std::sqrt(std::max(0.0, lead * lead - dy * dy)), c.radius};
}

// The clockwise turning at b from the direction a -> b to b -> c [rad].
double Kink(V2 a, V2 b, V2 c) {
  const V2 e1 = Sub(b, a), e2 = Sub(c, b);
  return std::atan2(-(e1.x * e2.y - e1.y * e2.x), Dot(e1, e2));
}

Config Place(const PolygonChain& c, const std::vector<double>& l, double theta0, double p) {
  const int n = static_cast<int>(l.size());  // elements; nodes 0..n
  Config g;
  g.theta.resize(n + 1);
  std::vector<double> b(n);
  for (int k = 0; k < n; ++k) b[k] = 2.0 * std::asin(0.5 * l[k] / c.radius);
  g.theta[0] = theta0;
  for (int k = 0; k < n; ++k) g.theta[k + 1] = g.theta[k] + b[k];
  for (int k = 1; k < n && g.first < 0; ++k)
    if (g.theta[k] > -0.5 * b[k - 1]) g.first = k;
  for (int k = n - 1; k >= 1 && g.last < 0; --k)
    if (g.theta[k] <= c.alpha + 0.5 * b[k]) g.last = k;
  if (g.first < 0) {  // every node before the entry: the chain must advance
    g.mismatch = 1.0;
    return g;
  }
  if (g.last < 0 || g.last < g.first) {  // every node past the exit
    g.mismatch = -1.0;
    return g;
  }
  const V2 end = PulledEnd(c, p);
  // The tangent-line criteria above leave out the leads' tilt: move the first and last contact
  // nodes until the kink at each is convex and the node beyond would not be.
  for (int it = 0; it < 4; ++it) {
    if (g.first < g.last &&
        Kink(FeedEnd(c, l, g, g.first), At(c, g, g.first), At(c, g, g.first + 1)) < 0.0)
      ++g.first;
    else if (g.first > 1 &&
             Kink(FeedEnd(c, l, g, g.first - 1), At(c, g, g.first - 1), At(c, g, g.first)) >= 0.0)
      --g.first;
    else
      break;
  }
  for (int it = 0; it < 4; ++it) {
    if (g.last > g.first && Kink(At(c, g, g.last - 1), At(c, g, g.last), end) < 0.0)
      --g.last;
    else if (g.last + 1 < n && Kink(At(c, g, g.last), At(c, g, g.last + 1), end) >= 0.0)
      ++g.last;
    else
      break;
  }
  double lead = 0.0;
  for (int k = g.last; k < n; ++k) lead += l[k];
  g.mismatch = Norm(Sub(end, At(c, g, g.last))) - lead;
  return g;
}

}  // namespace

PolygonChainState PolygonChainAt(const PolygonChain& c, double p) {
  const int n = static_cast<int>(c.rest_length.size());
  PolygonChainState out;
  std::vector<double> l(n), tension(n, c.t_in);
  double total = 0.0;
  for (double x : c.rest_length) total += x;
  Config g;
  // The stretch depends on the tensions, the tensions on the geometry: three passes (the
  // stretch is ~1e-3, each pass gains that factor).
  for (int pass = 0; pass < 3; ++pass) {
    for (int k = 0; k < n; ++k)
      l[k] = c.rest_length[k] * (c.ea > 0.0 ? 1.0 + tension[k] / c.ea : 1.0);
    // The mismatch falls as theta0 grows (the polygon advances towards the pulled end).
    double lo = -2.0 * total / c.radius - 1.0, hi = c.alpha + 1.0;
    for (int it = 0; it < 200 && hi - lo > 1e-14; ++it) {
      const double mid = 0.5 * (lo + hi);
      (Place(c, l, mid, p).mismatch > 0.0 ? lo : hi) = mid;
    }
    g = Place(c, l, 0.5 * (lo + hi), p);
    if (g.first < 0 || g.last < g.first || std::abs(g.mismatch) > 1e-9 * total) return out;
    // Directions and the tension ratio over the contact nodes.
    const auto at = [&](int k) { return At(c, g, k); };
    const V2 pj = at(g.first), feed = FeedEnd(c, l, g, g.first), end = PulledEnd(c, p);
    const V2 t_out{std::cos(c.alpha), -std::sin(c.alpha)};
    V2 e1 = Scale(Sub(pj, feed), 1.0 / Norm(Sub(pj, feed)));
    const double cos_in = e1.x;  // the lead-in's line of motion is x
    double ratio = 1.0;
    for (int k = 0; k < g.first; ++k) tension[k] = c.t_in;
    for (int k = g.first; k <= g.last; ++k) {
      const V2 pk = at(k), next = k < g.last ? at(k + 1) : end;
      const V2 e2 = Scale(Sub(next, pk), 1.0 / Norm(Sub(next, pk)));
      const V2 t{std::cos(g.theta[k]), -std::sin(g.theta[k])};
      const V2 nn{std::sin(g.theta[k]), std::cos(g.theta[k])};
      ratio *= (Dot(e1, t) + c.mu * Dot(e1, nn)) / (Dot(e2, t) + c.mu * Dot(e2, nn));
      tension[k] = c.t_in * ratio;  // element k, after node k
      e1 = e2;
    }
    for (int k = g.last; k < n; ++k) tension[k] = c.t_in * ratio;
    out.ratio = ratio;
    out.feed = feed.x;
    out.end_force_ratio = ratio * Dot(e1, t_out) / cos_in;  // e1: the lead-out's direction
  }
  out.first = g.first;
  out.last = g.last;
  out.theta0 = g.theta[0];
  out.valid = true;
  return out;
}

double PolygonChainMeanRatio(const PolygonChain& c, double p0, double p1, int points) {
  double sum = 0.0;
  for (int i = 0; i < points; ++i) {
    const PolygonChainState s = PolygonChainAt(c, p0 + (i + 0.5) * (p1 - p0) / points);
    if (!s.valid) return NAN;
    sum += s.ratio;
  }
  return sum / points;
}

}  // namespace stitchsim::oracles
