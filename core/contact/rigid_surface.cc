#include "core/contact/rigid_surface.h"

#include <algorithm>
#include <cmath>

#include "core/base/error.h"

namespace stitchsim {

namespace {

using Vec = RigidSurface::Vec;

double Dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec Sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec Axpy(const Vec& a, double s, const Vec& d) {
  return {a[0] + s * d[0], a[1] + s * d[1], a[2] + s * d[2]};
}
double Clamp01(double x) { return std::min(1.0, std::max(0.0, x)); }

// Distance of the points c1, c2 minus the radius, and the unit normal from c2 to c1. When the
// points coincide (a point on the axis) any normal is as good: take one normal to the axis.
double CapsuleGap(const Vec& c1, const Vec& c2, const Vec& axis, double radius, Vec* n) {
  const Vec d = Sub(c1, c2);
  const double len = std::sqrt(Dot(d, d));
  if (len > 0.0) {
    *n = {d[0] / len, d[1] / len, d[2] / len};
  } else {
    const Vec e = std::abs(axis[0]) < 0.9 ? Vec{1.0, 0.0, 0.0} : Vec{0.0, 1.0, 0.0};
    const double ax2 = Dot(axis, axis);
    Vec m = ax2 > 0.0 ? Axpy(e, -Dot(e, axis) / ax2, axis) : e;
    const double ml = std::sqrt(Dot(m, m));
    *n = {m[0] / ml, m[1] / ml, m[2] / ml};
  }
  return len - radius;
}

}  // namespace

void RigidSurface::Distances(const double* x, const double* y, const double* z, int count,
                             double* d) const {
  Vec n;
  for (int i = 0; i < count; ++i) d[i] = Distance({x[i], y[i], z[i]}, &n);
}

void PlaneSurface::Distances(const double* x, const double* y, const double* z, int count,
                             double* d) const {
  const double nx = normal_[0], ny = normal_[1], nz = normal_[2];
  const double c = Dot(point_, normal_);
#pragma omp simd
  for (int i = 0; i < count; ++i) d[i] = x[i] * nx + y[i] * ny + z[i] * nz - c;
}

PlaneSurface::PlaneSurface(std::string name, const Vec& point, const Vec& normal,
                           const Vec& displacement, const Amplitude& amplitude)
    : RigidSurface(std::move(name), displacement, amplitude), point_(point) {
  const double len = std::sqrt(Dot(normal, normal));
  if (!(len > 0.0)) throw Error("plane '" + this->name() + "': normal must be non-zero");
  normal_ = {normal[0] / len, normal[1] / len, normal[2] / len};
}

double PlaneSurface::Distance(const Vec& x, Vec* n) const {
  *n = normal_;
  return Dot(Sub(x, point_), normal_);
}

double PlaneSurface::SegmentDistance(const Vec& p, const Vec& q, double* s, Vec* n) const {
  *n = normal_;
  const double dp = Dot(Sub(p, point_), normal_), dq = Dot(Sub(q, point_), normal_);
  *s = dp <= dq ? 0.0 : 1.0;
  return std::min(dp, dq);
}

CapsuleSurface::CapsuleSurface(std::string name, const Vec& a, const Vec& b, double radius,
                               const Vec& displacement, const Amplitude& amplitude)
    : RigidSurface(std::move(name), displacement, amplitude), a_(a), b_(b), radius_(radius) {
  if (!(radius > 0.0)) throw Error("cylinder '" + this->name() + "': radius must be > 0");
}

double CapsuleSurface::Distance(const Vec& x, Vec* n) const {
  const Vec ab = Sub(b_, a_);
  const double l2 = Dot(ab, ab);
  const double t = l2 > 0.0 ? Clamp01(Dot(Sub(x, a_), ab) / l2) : 0.0;
  return CapsuleGap(x, Axpy(a_, t, ab), ab, radius_, n);
}

void CapsuleSurface::Distances(const double* x, const double* y, const double* z, int count,
                               double* d) const {
  const double ax = a_[0], ay = a_[1], az = a_[2];
  const double ex = b_[0] - ax, ey = b_[1] - ay, ez = b_[2] - az;
  const double l2 = ex * ex + ey * ey + ez * ez;
  const double inv = l2 > 0.0 ? 1.0 / l2 : 0.0;
  const double r = radius_;
#pragma omp simd
  for (int i = 0; i < count; ++i) {
    const double px = x[i] - ax, py = y[i] - ay, pz = z[i] - az;
    const double t = std::min(1.0, std::max(0.0, (px * ex + py * ey + pz * ez) * inv));
    const double qx = px - t * ex, qy = py - t * ey, qz = pz - t * ez;
    d[i] = std::sqrt(qx * qx + qy * qy + qz * qz) - r;
  }
}

double CapsuleSurface::SegmentDistance(const Vec& p, const Vec& q, double* s, Vec* n) const {
  const Vec d1 = Sub(q, p), d2 = Sub(b_, a_), r = Sub(p, a_);
  const double a = Dot(d1, d1), e = Dot(d2, d2), f = Dot(d2, r);
  const double tiny = 1e-30;
  double sc = 0.0, tc = 0.0;
  if (a <= tiny && e <= tiny) {
    sc = tc = 0.0;
  } else if (a <= tiny) {
    tc = Clamp01(f / e);
  } else {
    const double c = Dot(d1, r);
    if (e <= tiny) {
      sc = Clamp01(-c / a);
    } else {
      const double b = Dot(d1, d2);
      const double denom = a * e - b * b;
      sc = denom > 1e-14 * a * e ? Clamp01((b * f - c * e) / denom) : 0.0;
      tc = (b * sc + f) / e;
      if (tc < 0.0) {
        tc = 0.0;
        sc = Clamp01(-c / a);
      } else if (tc > 1.0) {
        tc = 1.0;
        sc = Clamp01((b - c) / a);
      }
    }
  }
  *s = sc;
  return CapsuleGap(Axpy(p, sc, d1), Axpy(a_, tc, d2), d2, radius_, n);
}

}  // namespace stitchsim
