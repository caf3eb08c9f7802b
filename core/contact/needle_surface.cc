#include "core/contact/needle_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/error.h"

namespace stitchsim {

namespace {

// Points per chunk of the batched kernel: the chunk's scratch (a few arrays of 64 doubles)
// lives on the stack, so the kernel allocates nothing and is thread-safe.
constexpr int kChunk = 64;

std::string Mm(double v) { return ShowNumber(v * 1e3) + " mm"; }

}  // namespace

void NeedleSurface::AddLine(double r0, double y0, double r1, double y1) {
  const double len = std::hypot(r1 - r0, y1 - y0);
  if (!(len > 0.0)) return;  // a zero-length piece (a fillet of radius R, say)
  ProfilePiece p;
  p.kind = ProfilePiece::Kind::kLine;
  p.r0 = r0;
  p.y0 = y0;
  p.r1 = r1;
  p.y1 = y1;
  p.len = len;
  p.tr = (r1 - r0) / len;
  p.ty = (y1 - y0) / len;
  pieces_.push_back(p);
}

void NeedleSurface::AddArc(double cr, double cy, double radius, double r0, double y0, double r1,
                           double y1) {
  if (r0 == r1 && y0 == y1) return;
  ProfilePiece p;
  p.kind = ProfilePiece::Kind::kArc;
  p.r0 = r0;
  p.y0 = y0;
  p.r1 = r1;
  p.y1 = y1;
  p.cr = cr;
  p.cy = cy;
  p.radius = radius;
  pieces_.push_back(p);
}

NeedleSurface::NeedleSurface(std::string name, const NeedleProfile& profile,
                             const Vec& displacement, const Amplitude& amplitude)
    : RigidSurface(std::move(name), displacement, amplitude), profile_(profile) {
  const std::string where = "needle '" + this->name() + "'";
  NeedleProfile& p = profile_;
  const double R = p.radius;
  if (!(R > 0.0) || !std::isfinite(R)) throw Error(where + ": radius = " + Mm(R) + ", must be > 0");
  if (!std::isfinite(p.tip_y)) throw Error(where + ": tip_y must be finite");
  if (!(p.length > 0.0) || !std::isfinite(p.length))
    throw Error(where + ": length = " + Mm(p.length) + ", must be > 0");
  const double y_t = p.tip_y;
  const double y_top = y_t + p.length;
  // The start of the body (the top of the tip and its fillet), checked against y_top below.
  double body_start = 0.0;

  if (p.tip == NeedleProfile::Tip::kBlunt) {
    if (p.fillet == 0.0) p.fillet = R / 10.0;
    const double rho = p.fillet;
    if (!(rho > 0.0) || !(rho <= R))
      throw Error(where + ": blunt fillet = " + Mm(rho) + ", must be in (0, R] = (0, " + Mm(R) +
                  "] (0 for the default R / 10)");
    apex_y_ = base_y_ = y_t;
    AddLine(0.0, y_t, R - rho, y_t);                              // the flat face
    AddArc(R - rho, y_t + rho, rho, R - rho, y_t, R, y_t + rho);  // its rounded edge
    body_start = y_t + rho;
  } else {
    const double L = p.tip_length;
    if (!(L > 0.0) || !std::isfinite(L))
      throw Error(where + ": tip_length = " + Mm(L) + ", must be > 0 for " +
                  (p.tip == NeedleProfile::Tip::kCone ? "a cone" : "an ogive") + " tip");
    if (p.tip_radius == 0.0) p.tip_radius = R / 30.0;
    const double a = p.tip_radius;
    if (p.tip == NeedleProfile::Tip::kCone) {
      // Half-angle alpha between the cone and the axis; u = (sin, cos) its direction upwards.
      const double S = std::hypot(R, L);  // slant length of the sharp cone
      const double sa = R / S, ca = L / S;
      const double tan_a = R / L, tan_half = sa / (1.0 + ca);
      // The apex sphere touches the cone a / tan(alpha) from the sharp apex: that must lie on
      // the cone (a < S tan(alpha)).
      if (!(a > 0.0) || !(a / tan_a < S))
        throw Error(where + ": tip_radius = " + Mm(a) + ", must be in (0, " + Mm(S * tan_a) +
                    ") for this cone (its tangent point must lie on the cone; 0 for the default "
                    "R / 30)");
      if (p.fillet == 0.0) p.fillet = R;
      const double rho = p.fillet;
      // The fillet's tangent points lie rho tan(alpha / 2) from the corner on either side.
      const double rho_max = (S - a / tan_a) / tan_half;
      if (!(rho > 0.0) || !(rho <= rho_max))
        throw Error(where + ": cone fillet = " + Mm(rho) + ", must be in (0, " + Mm(rho_max) +
                    "] (its tangent point must lie on the cone above the apex sphere; 0 for the "
                    "default R)");
      // The sharp apex y_A: the sphere's centre is a / sin(alpha) above it and its lowest point
      // (the needle's) at tip_y.
      const double y_a = y_t - a * (1.0 / sa - 1.0);
      const double yc = y_a + a / sa;
      const double t1r = a * ca, t1y = y_a + a * ca * ca / sa;  // sphere-cone tangent point
      const double tau = rho * tan_half;
      const double t2r = R - tau * sa, t2y = y_a + L - tau * ca;  // cone-fillet
      const double t3y = y_a + L + tau;                           // fillet-body
      apex_y_ = y_a;
      base_y_ = y_a + L;
      AddArc(0.0, yc, a, 0.0, y_t, t1r, t1y);
      AddLine(t1r, t1y, t2r, t2y);
      AddArc(R - rho, t3y, rho, t2r, t2y, R, t3y);
      body_start = t3y;
    } else {
      if (!(L > R))
        throw Error(where + ": ogive tip_length = " + Mm(L) + ", must be > R = " + Mm(R) +
                    " (a shorter tangent ogive bulges below its apex)");
      if (!(a > 0.0) || !(a < R))
        throw Error(where + ": tip_radius = " + Mm(a) + ", must be in (0, R) = (0, " + Mm(R) +
                    ") for an ogive (0 for the default R / 30)");
      p.fillet = 0.0;
      const double rho_o = (R * R + L * L) / (2.0 * R);
      // Ogive centre (R - rho_o, y_A + L); the apex sphere (0, y_s) touches the arc from
      // inside: |centre distance| = rho_o - a.
      const double h = std::sqrt((rho_o - a) * (rho_o - a) - (rho_o - R) * (rho_o - R));
      // y_s = y_A + L - h, lowest point y_s - a = tip_y.
      const double y_a = y_t + a + h - L;
      const double ys = y_a + L - h;
      const double ocr = R - rho_o, ocy = y_a + L;
      const double k = rho_o / (rho_o - a);
      const double tr = ocr + k * (0.0 - ocr), ty = ocy + k * (ys - ocy);  // tangent point
      apex_y_ = y_a;
      base_y_ = y_a + L;
      AddArc(0.0, ys, a, 0.0, y_t, tr, ty);
      AddArc(ocr, ocy, rho_o, tr, ty, R, ocy);
      body_start = ocy;
    }
  }
  if (!(y_top >= body_start))
    throw Error(where + ": length = " + Mm(p.length) + ", must be at least the height of the " +
                "tip and its fillet, " + Mm(body_start - y_t));
  AddLine(R, body_start, R, y_top);                 // the body
  AddArc(0.0, y_top, R, R, y_top, 0.0, y_top + R);  // the cap
  y_lo_ = pieces_.front().y0;
  y_hi_ = pieces_.back().y1;
  r2_ = R * R;
  along_z_ = p.axis == NeedleProfile::Axis::kZ;
}

double NeedleSurface::ProfileRadius(double y) const {
  for (const ProfilePiece& p : pieces_) {
    if (!(y >= p.y0 && y < p.y1)) continue;
    if (p.kind == ProfilePiece::Kind::kLine)
      return p.r0 + (y - p.y0) * (p.r1 - p.r0) / (p.y1 - p.y0);
    const double dy = y - p.cy;
    return p.cr + std::sqrt(std::max(0.0, p.radius * p.radius - dy * dy));
  }
  return 0.0;
}

template <bool kNormals>
void NeedleSurface::Evaluate(const double* x, const double* y, const double* z, int count,
                             double* d, double* nx, double* ny, double* nz) const {
  const double inf = std::numeric_limits<double>::infinity();
  for (int c0 = 0; c0 < count; c0 += kChunk) {
    const int n = std::min(kChunk, count - c0);
    const double* __restrict X = x + c0;
    const double* __restrict Y = y + c0;
    const double* __restrict Z = z + c0;
    double rr[kChunk], best[kChunk], inside[kChunk], bnr[kChunk], bny[kChunk];
#pragma omp simd
    for (int i = 0; i < n; ++i) {
      rr[i] = std::sqrt(X[i] * X[i] + Z[i] * Z[i]);
      best[i] = inf;
      inside[i] = 0.0;
      bnr[i] = 0.0;
      bny[i] = -1.0;
    }
    for (const ProfilePiece& p : pieces_) {
      const double r0 = p.r0, y0 = p.y0, r1 = p.r1, y1 = p.y1;
      const bool spans = y1 > y0;  // a horizontal piece takes no part in the inside test
      if (p.kind == ProfilePiece::Kind::kLine) {
        const double tr = p.tr, ty = p.ty, len = p.len;
#pragma omp simd
        for (int i = 0; i < n; ++i) {
          const double wr = rr[i] - r0, wy = Y[i] - y0;
          const double s = std::min(len, std::max(0.0, wr * tr + wy * ty));
          const double qr = wr - s * tr, qy = wy - s * ty;
          const double d2 = qr * qr + qy * qy;
          // Inside (left of the direction of travel) when t x w > 0.
          const bool in_range = spans && Y[i] >= y0 && Y[i] < y1;
          const double left = tr * wy - ty * wr > 0.0 ? 1.0 : 0.0;
          inside[i] = in_range ? left : inside[i];
          const bool closer = d2 < best[i];
          best[i] = closer ? d2 : best[i];
          if constexpr (kNormals) {
            bnr[i] = closer ? ty : bnr[i];
            bny[i] = closer ? -tr : bny[i];
          }
        }
      } else {
        const double cr = p.cr, cy = p.cy, rho = p.radius, rho2 = rho * rho;
        const double e0r = r0 - cr, e0y = y0 - cy, e1r = r1 - cr, e1y = y1 - cy;
        const double inv_rho = 1.0 / rho;
#pragma omp simd
        for (int i = 0; i < n; ++i) {
          const double wr = rr[i] - cr, wy = Y[i] - cy;
          const double w2 = wr * wr + wy * wy;
          const double wl = std::sqrt(w2);
          // Within the arc's angular range (counter-clockwise, sweep <= 90 degrees): the nearest
          // point is the radial projection; otherwise the nearer end.
          const bool wedge = e0r * wy - e0y * wr >= 0.0 && wr * e1y - wy * e1r >= 0.0;
          const double dd = wl - rho;
          const double ar = rr[i] - r0, ay = Y[i] - y0, br = rr[i] - r1, by = Y[i] - y1;
          const double d0 = ar * ar + ay * ay, d1 = br * br + by * by;
          const double d2 = wedge ? dd * dd : std::min(d0, d1);
          // Inside: the arc lies in r >= cr, so r < cr + sqrt(rho^2 - wy^2) is wr < 0 or
          // w2 < rho^2.
          const bool in_range = spans && Y[i] >= y0 && Y[i] < y1;
          const double in = (wr < 0.0 || w2 < rho2) ? 1.0 : 0.0;
          inside[i] = in_range ? in : inside[i];
          const bool closer = d2 < best[i];
          best[i] = closer ? d2 : best[i];
          if constexpr (kNormals) {
            // The arc's normal at the closest point: w / |w| inside the wedge (the start's
            // normal for a point at the centre), the end's normal otherwise.
            const bool radial = wedge && wl > 0.0;
            const bool first = d0 <= d1;
            const double inv_wl = radial ? 1.0 / wl : 0.0;
            const double mr = radial ? wr * inv_wl : (first || wedge ? e0r : e1r) * inv_rho;
            const double my = radial ? wy * inv_wl : (first || wedge ? e0y : e1y) * inv_rho;
            bnr[i] = closer ? mr : bnr[i];
            bny[i] = closer ? my : bny[i];
          }
        }
      }
    }
#pragma omp simd
    for (int i = 0; i < n; ++i) {
      const double dist = std::sqrt(best[i]);
      d[c0 + i] = inside[i] != 0.0 ? -dist : dist;
    }
    if constexpr (kNormals) {
      for (int i = 0; i < n; ++i) {
        if (rr[i] > 0.0) {
          const double s = bnr[i] / rr[i];
          nx[c0 + i] = s * X[i];
          ny[c0 + i] = bny[i];
          nz[c0 + i] = s * Z[i];
        } else {  // on the axis: the nearest point's normal at azimuth +x (see the header)
          nx[c0 + i] = bnr[i];
          ny[c0 + i] = bny[i];
          nz[c0 + i] = 0.0;
        }
      }
    }
  }
}

double NeedleSurface::Distance(const Vec& x, Vec* n) const {
  double d;
  EvaluateWorld<true>(&x[0], &x[1], &x[2], 1, &d, &(*n)[0], &(*n)[1], &(*n)[2]);
  return d;
}

void NeedleSurface::Distances(const double* x, const double* y, const double* z, int count,
                              double* d) const {
  EvaluateWorld<false>(x, y, z, count, d, nullptr, nullptr, nullptr);
}

void NeedleSurface::DistancesAndNormals(const double* x, const double* y, const double* z,
                                        int count, double* d, double* nx, double* ny,
                                        double* nz) const {
  EvaluateWorld<true>(x, y, z, count, d, nx, ny, nz);
}

double NeedleSurface::SegmentDistance(const Vec& p, const Vec& q, double* s, Vec* n) const {
  auto f = [&](double t) {
    const double px = p[0] + t * (q[0] - p[0]), py = p[1] + t * (q[1] - p[1]),
                 pz = p[2] + t * (q[2] - p[2]);
    double d;
    EvaluateWorld<false>(&px, &py, &pz, 1, &d, nullptr, nullptr, nullptr);
    return d;
  };
  // Golden-section search of the convex f on [0, 1].
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = 0.0, b = 1.0;
  double c = b - g * (b - a), e = a + g * (b - a);
  double fc = f(c), fe = f(e);
  for (int it = 0; it < 60 && b - a > 1e-13; ++it) {
    if (fc <= fe) {
      b = e;
      e = c;
      fe = fc;
      c = b - g * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = e;
      fc = fe;
      e = a + g * (b - a);
      fe = f(e);
    }
  }
  double best_s = fc <= fe ? c : e, best = std::min(fc, fe);
  // The ends, exactly (the minimum of a convex function is often there).
  for (double t : {0.0, 1.0}) {
    const double ft = f(t);
    if (ft < best) {
      best = ft;
      best_s = t;
    }
  }
  *s = best_s;
  const Vec x{p[0] + best_s * (q[0] - p[0]), p[1] + best_s * (q[1] - p[1]),
              p[2] + best_s * (q[2] - p[2])};
  return Distance(x, n);
}

}  // namespace stitchsim
