#include "core/model/chain_path.h"

#include <cmath>

#include "core/base/error.h"

namespace stitchsim {

namespace {

double Dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 Sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// One piece resolved: a line from p to `to`, or an arc about center + h k with radial vector r.
struct Piece {
  PathSegment::Kind kind;
  Vec3 p, to;        // line
  Vec3 base, r, kr;  // arc: point(phi) = base + cos(phi) r + sin(phi) kr + (phi/angle) adv
  Vec3 adv{0.0, 0.0, 0.0};
  double angle = 0.0;
  double length = 0.0;
  Vec3 k{0.0, 0.0, 0.0};     // arc: unit axis
  Vec3 At(double s) const {  // s = distance from the piece's start
    if (kind == PathSegment::Kind::kLine) {
      const double f = s / length;
      return {p[0] + f * (to[0] - p[0]), p[1] + f * (to[1] - p[1]), p[2] + f * (to[2] - p[2])};
    }
    const double f = s / length, phi = angle * f, c = std::cos(phi), sn = std::sin(phi);
    return {base[0] + c * r[0] + sn * kr[0] + f * adv[0],
            base[1] + c * r[1] + sn * kr[1] + f * adv[1],
            base[2] + c * r[2] + sn * kr[2] + f * adv[2]};
  }
};

std::vector<Piece> Resolve(const ChainSpec& chain, const std::string& source) {
  std::vector<Piece> pieces;
  const std::string where = source + ": chain '" + chain.name + "'";
  if (chain.path.empty()) {
    Piece line{PathSegment::Kind::kLine, chain.start, chain.end, {}, {}, {}, {}, 0.0, 0.0};
    const Vec3 d = Sub(chain.end, chain.start);
    line.length = std::sqrt(Dot(d, d));
    if (!(line.length > 0.0)) throw Error(where + ": start and end coincide (zero length)");
    pieces.push_back(line);
    return pieces;
  }
  Vec3 p = chain.start;
  for (std::size_t k = 0; k < chain.path.size(); ++k) {
    const PathSegment& seg = chain.path[k];
    Piece pc{seg.kind, p, seg.to, {}, {}, {}, {}, seg.angle, 0.0};
    if (seg.kind == PathSegment::Kind::kLine) {
      const Vec3 d = Sub(seg.to, p);
      pc.length = std::sqrt(Dot(d, d));
      if (!(pc.length > 0.0))
        throw Error(where + ": path piece " + std::to_string(k + 1) + " is a zero-length line");
      p = seg.to;
    } else {
      const double kl = std::sqrt(Dot(seg.axis, seg.axis));
      if (!(kl > 0.0) || !(seg.angle > 0.0))
        throw Error(where + ": path piece " + std::to_string(k + 1) +
                    ": an arc needs a non-zero axis and an angle > 0");
      const Vec3 kv{seg.axis[0] / kl, seg.axis[1] / kl, seg.axis[2] / kl};
      const Vec3 pc0 = Sub(p, seg.center);
      const double h = Dot(pc0, kv);
      pc.base = {seg.center[0] + h * kv[0], seg.center[1] + h * kv[1], seg.center[2] + h * kv[2]};
      pc.r = Sub(p, pc.base);
      const double radius = std::sqrt(Dot(pc.r, pc.r));
      if (!(radius > 0.0))
        throw Error(where + ": path piece " + std::to_string(k + 1) +
                    ": the arc starts on its axis (zero radius)");
      pc.kr = Cross(kv, pc.r);
      pc.k = kv;
      pc.adv = {seg.advance * kv[0], seg.advance * kv[1], seg.advance * kv[2]};
      pc.length = std::hypot(radius * seg.angle, seg.advance);  // a helix has constant speed
      p = pc.At(pc.length);
    }
    pieces.push_back(pc);
  }
  return pieces;
}

Vec3 Unit(const Vec3& v) {
  const double l = std::sqrt(Dot(v, v));
  return {v[0] / l, v[1] / l, v[2] / l};
}

}  // namespace

std::vector<PathPiece> PathPieces(const ChainSpec& chain, const std::string& source) {
  std::vector<PathPiece> out;
  for (const Piece& p : Resolve(chain, source)) {
    PathPiece q;
    q.kind = p.kind;
    q.start = p.At(0.0);
    q.end = p.At(p.length);
    if (p.kind == PathSegment::Kind::kLine) {
      q.tangent_start = q.tangent_end = Unit(Sub(p.to, p.p));
    } else {
      // d/dphi of base + cos(phi) r + sin(phi) kr + (phi / angle) adv.
      const double c = std::cos(p.angle), sn = std::sin(p.angle);
      const Vec3 a{p.adv[0] / p.angle, p.adv[1] / p.angle, p.adv[2] / p.angle};
      q.tangent_start = Unit({p.kr[0] + a[0], p.kr[1] + a[1], p.kr[2] + a[2]});
      q.tangent_end = Unit({-sn * p.r[0] + c * p.kr[0] + a[0], -sn * p.r[1] + c * p.kr[1] + a[1],
                            -sn * p.r[2] + c * p.kr[2] + a[2]});
      q.axis = p.k;
      q.advance = Dot(p.adv, p.k);
    }
    out.push_back(q);
  }
  return out;
}

double PathLength(const ChainSpec& chain) {
  double total = 0.0;
  for (const Piece& p : Resolve(chain, "")) total += p.length;
  return total;
}

std::vector<Vec3> PathPoints(const ChainSpec& chain, const std::string& source) {
  const std::vector<Piece> pieces = Resolve(chain, source);
  double total = 0.0;
  for (const Piece& p : pieces) total += p.length;
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(chain.elements) + 1);
  std::size_t k = 0;
  double before = 0.0;  // path length before piece k
  for (int i = 0; i <= chain.elements; ++i) {
    const double s = total * i / chain.elements;
    while (k + 1 < pieces.size() && s > before + pieces[k].length) before += pieces[k++].length;
    points.push_back(i == chain.elements ? pieces.back().At(pieces.back().length)
                                         : pieces[k].At(std::min(s - before, pieces[k].length)));
  }
  return points;
}

}  // namespace stitchsim
