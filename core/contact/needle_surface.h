#ifndef STITCHSIM_CORE_CONTACT_NEEDLE_SURFACE_H_
#define STITCHSIM_CORE_CONTACT_NEEDLE_SURFACE_H_

#include <string>
#include <vector>

#include "core/contact/rigid_surface.h"

namespace stitchsim {

// The shape of a rigid needle: a profile revolved about the y axis of its frame, pointing
// down (-y). SI units. No profile has a sharp edge: every corner is rounded and the profile
// is tangent-continuous (C1) everywhere, and convex (so is the needle).
struct NeedleProfile {
  // The world axis the frame's y axis is: y (the axisymmetric models' axis) or z (3D solids
  // built about z). With kZ a point (x, y, z) is evaluated as (x, z, y) and the normal mapped
  // back: the needle is a solid of revolution, so the swap (a reflection) changes nothing else.
  enum class Axis { kY, kZ };
  Axis axis = Axis::kY;
  enum class Tip {
    kBlunt,  // a flat end face, its edge rounded by a fillet of radius `fillet`
    kCone,   // a straight cone, sharp length tip_length, apex sphere tip_radius, fillet at the
             // cone-to-body junction of radius `fillet`
    kOgive,  // a tangent ogive: an arc of radius (R^2 + L^2) / (2 R) tangent to the body at the
             // base of the tip and through the sharp apex; apex sphere tip_radius
  };
  Tip tip = Tip::kCone;
  double radius = 0.0;      // R [m], the body radius, > 0
  double tip_length = 0.0;  // L [m], cone and ogive: sharp apex to the body (the tip before
                            // rounding), > 0; unused for kBlunt
  // Fillet radius [m]. kBlunt: the face's edge, 0 < fillet <= R (R: a hemispherical end);
  // kCone: the cone-to-body junction, 0 < fillet <= the largest radius whose tangent points
  // fit on the cone and the body. 0 = the default, R / 10 (kBlunt) or R (kCone). Unused for
  // kOgive (tangent to the body already).
  double fillet = 0.0;
  // Apex sphere radius [m] (kCone, kOgive): 0 = the default R / 30 (0.05 mm for the thesis's
  // needle of radius 1.5 mm); must leave the sphere's tangent point on the cone (below the
  // fillet) or on the ogive arc (tip_radius < R).
  double tip_radius = 0.0;
  double tip_y = 0.0;   // y of the needle's lowest point (the rounded tip) in its frame [m]
  double length = 0.0;  // the body reaches up to tip_y + length [m]; must be at least the
                        // height of the tip and its fillet. Above it the needle is closed by
                        // a hemisphere of radius R (no edge; it is not meant to touch anything)
};

// One piece of the half-profile in the (r, y) plane, r >= 0, traversed from the tip (on the
// axis) up to the top of the cap (on the axis): the outside is on the right of the direction
// of travel, so the outward normal of a line is (t_y, -t_r). Every arc is convex, traversed
// counter-clockwise (outward normal (p - c) / radius), lies in r >= centre_r and sweeps at most
// 90 degrees.
struct ProfilePiece {
  enum class Kind { kLine, kArc };
  Kind kind = Kind::kLine;
  double r0 = 0.0, y0 = 0.0;  // start [m]
  double r1 = 0.0, y1 = 0.0;  // end [m], y1 >= y0
  double cr = 0.0, cy = 0.0;  // arc centre [m]
  double radius = 0.0;        // arc radius [m]
  double tr = 0.0, ty = 0.0;  // line: unit tangent
  double len = 0.0;           // line: length [m]
};

// A rigid needle revolved about its frame's y axis (the axisymmetric models' axis: their node
// x = r, y = z, z = 0). For a 3D point the radius is r = sqrt(x^2 + z^2) and the axial
// coordinate y; its signed distance is the distance in the (r, y) half-plane to the nearest
// profile piece (the nearest point of a convex solid of revolution lies in the point's own
// meridian half-plane), negative inside: inside means y_lo < y < y_hi and r < R_profile(y),
// the profile radius at that height (found without a square root: per piece, a cross product
// or a comparison of squared distances to the arc's centre). The normal is the outward in-plane
// normal of the nearest piece at its closest point (continuous across pieces: the profile is
// C1), turned to the point's azimuth, (n_r x / r, n_y, n_r z / r). On the axis (r = 0) the
// azimuth is undefined: the normal is the nearest point's at azimuth +x, (n_r, n_y, 0), the
// plane axisymmetric nodes live in (x = r). Its y component is then the distance's gradient
// along the axis, so a penalty on an axis node (u_r held) is conservative; an earlier choice,
// (0, sign n_y, 0), was not (beside a 14 degree cone its force was 4 times the energy's
// gradient, and deep inside the body it pushed where the gradient is zero, which lost 5 % of
// a needle's work once a supported axis node was inside it).
// The reference point (the frame's origin) moves by displacement * a(t), as every RigidSurface.
class NeedleSurface final : public RigidSurface {
 public:
  // Throws Error naming the needle, the value and what is allowed for R <= 0, tip_length <= 0
  // (cone, ogive), a fillet or tip radius out of range, or a length too short for the tip.
  NeedleSurface(std::string name, const NeedleProfile& profile, const Vec& displacement,
                const Amplitude& amplitude);

  double Distance(const Vec& x, Vec* n) const override;
  // The deepest point of the segment p -> q. The signed distance of a convex solid is a convex
  // function, so along a segment f(s) = d(p + s (q - p)) is convex and golden-section search
  // on [0, 1] converges to its minimum (an end when it is there): 60 iterations shrink the
  // bracket to 0.618^60 = 3e-13, so s is found to 3e-13 and, d being 1-Lipschitz, the distance
  // to 3e-13 |q - p| (to round-off when the minimum is smooth, the error then being quadratic).
  double SegmentDistance(const Vec& p, const Vec& q, double* s, Vec* n) const override;
  // The same arithmetic as Distance (one kernel), over chunks of 64 points, piece by piece so
  // that the loops vectorise; no normals. Equal to Distance to the last bit.
  void Distances(const double* x, const double* y, const double* z, int count,
                 double* d) const override;
  // Signed distances and outward unit normals of count points, the batched form of Distance
  // (not virtual: a contact that knows it holds a needle calls it once for all its touching
  // nodes instead of once per node).
  void DistancesAndNormals(const double* x, const double* y, const double* z, int count, double* d,
                           double* nx, double* ny, double* nz) const;

  // True when the point lies in the needle's bounding cylinder r < R, y_lo < y < y_hi (no
  // square root): a point outside it is outside the needle (d > 0). The broad phase of a
  // contact with many nodes.
  bool InBoundingCylinder(double x, double y, double z) const {
    const double a = along_z_ ? z : y, b = along_z_ ? y : z;
    return x * x + b * b < r2_ && a > y_lo_ && a < y_hi_;
  }

  const NeedleProfile& profile() const { return profile_; }  // with defaults filled in
  const std::vector<ProfilePiece>& pieces() const { return pieces_; }
  // Axial extent of the solid, tip to cap top [m], and the radius of its half-profile at
  // height y (0 outside the extent) [m].
  double y_low() const { return y_lo_; }
  double y_high() const { return y_hi_; }
  double ProfileRadius(double y) const;
  // y of the sharp (virtual) apex of a cone or ogive and of the base of the tip, where the
  // sharp profile meets the body [m] (kBlunt: both tip_y).
  double apex_y() const { return apex_y_; }
  double base_y() const { return base_y_; }

 private:
  template <bool kNormals>
  void Evaluate(const double* x, const double* y, const double* z, int count, double* d, double* nx,
                double* ny, double* nz) const;
  // Evaluate in the frame: y and z (and ny, nz) swapped for a needle along z.
  template <bool kNormals>
  void EvaluateWorld(const double* x, const double* y, const double* z, int count, double* d,
                     double* nx, double* ny, double* nz) const {
    if (along_z_)
      Evaluate<kNormals>(x, z, y, count, d, nx, nz, ny);
    else
      Evaluate<kNormals>(x, y, z, count, d, nx, ny, nz);
  }
  void AddLine(double r0, double y0, double r1, double y1);
  void AddArc(double cr, double cy, double radius, double r0, double y0, double r1, double y1);

  NeedleProfile profile_;
  std::vector<ProfilePiece> pieces_;
  double y_lo_ = 0.0, y_hi_ = 0.0;
  double r2_ = 0.0;  // R^2 [m^2]
  bool along_z_ = false;
  double apex_y_ = 0.0, base_y_ = 0.0;
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_CONTACT_NEEDLE_SURFACE_H_
