#ifndef STITCHSIM_CORE_CONTACT_RIGID_SURFACE_H_
#define STITCHSIM_CORE_CONTACT_RIGID_SURFACE_H_

#include <array>
#include <string>

#include "core/model/amplitude.h"

namespace stitchsim {

// An analytical rigid surface bounding a solid, with a reference point that moves by the
// prescribed translation r(t) = displacement * a(t). Queries take points in the surface's own
// frame (the current point minus r(t)). Distances are signed: > 0 outside the solid.
// The interface is what contact needs from any surface (the needle's revolved profile will
// implement it too): a signed distance with the outward normal of the closest surface point,
// and the deepest point of a segment.
class RigidSurface {
 public:
  using Vec = std::array<double, 3>;

  RigidSurface(std::string name, const Vec& displacement, const Amplitude& amplitude)
      : name_(std::move(name)), displacement_(displacement), amplitude_(amplitude) {}
  virtual ~RigidSurface() = default;

  // Signed distance of x to the surface [m]; n = outward unit normal at the closest point.
  virtual double Distance(const Vec& x, Vec* n) const = 0;

  // The point p + s (q - p), s in [0, 1], of the segment with the smallest signed distance:
  // returns that distance [m], s and the outward normal there.
  virtual double SegmentDistance(const Vec& p, const Vec& q, double* s, Vec* n) const = 0;

  // Signed distances d[i] of the points (x[i], y[i], z[i]), i < count, without normals: the
  // contact's broad phase, one call per chain (the plane and the capsule override it with a
  // loop that vectorises).
  virtual void Distances(const double* x, const double* y, const double* z, int count,
                         double* d) const;

  // Translation of the reference point at time t [m].
  Vec Offset(double t) const {
    const double a = amplitude_.Value(t);
    return {displacement_[0] * a, displacement_[1] * a, displacement_[2] * a};
  }

  const std::string& name() const { return name_; }

 private:
  std::string name_;
  Vec displacement_;
  Amplitude amplitude_;
};

// The plane through `point` with unit `normal` pointing to the free side.
class PlaneSurface : public RigidSurface {
 public:
  PlaneSurface(std::string name, const Vec& point, const Vec& normal, const Vec& displacement,
               const Amplitude& amplitude);
  double Distance(const Vec& x, Vec* n) const override;
  // A segment's deepest point is an end (s = 0 or 1; s = 0 when parallel): a yarn lying on a
  // plane touches it along its length, which node contact represents, not one point.
  double SegmentDistance(const Vec& p, const Vec& q, double* s, Vec* n) const override;
  void Distances(const double* x, const double* y, const double* z, int count,
                 double* d) const override;

 private:
  Vec point_, normal_;
};

// The die: all points within `radius` of the segment a -> b (a cylinder with hemispherical
// ends, so no edge anywhere; a == b gives a sphere).
class CapsuleSurface : public RigidSurface {
 public:
  CapsuleSurface(std::string name, const Vec& a, const Vec& b, double radius,
                 const Vec& displacement, const Amplitude& amplitude);
  double Distance(const Vec& x, Vec* n) const override;
  // Closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9).
  double SegmentDistance(const Vec& p, const Vec& q, double* s, Vec* n) const override;
  void Distances(const double* x, const double* y, const double* z, int count,
                 double* d) const override;
  double radius() const { return radius_; }

 private:
  Vec a_, b_;
  double radius_;
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_CONTACT_RIGID_SURFACE_H_
