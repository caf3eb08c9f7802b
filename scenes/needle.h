#ifndef STITCHSIM_SCENES_NEEDLE_H_
#define STITCHSIM_SCENES_NEEDLE_H_

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/contact/needle_surface.h"
#include "core/contact/solid.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/model/model.h"

// The discrete model of the needle case (verification/cases/needle.cc, whose header states the
// scene and the reasons for its choices), shared by that case and by its implicit twin
// (verification/cases/implicit_needle.cc), so that both solve the same model.
namespace stitchsim::scenes::needle {

constexpr double kMu = 0.3;
constexpr double kRadius = 1.5e-3;        // needle radius [m]
constexpr double kTipLength = 6e-3;       // cone: sharp apex to the body [m]
constexpr double kBluntFillet = 0.15e-3;  // the blunt face's edge [m] (R / 10)
constexpr double kSpeed = 5.0;            // [m/s], the thesis's
constexpr double kRampTime = 20e-6;       // kSpeedRamp start at kSpeed [s]
constexpr double kGap = 60e-6;            // leading point above the foam at t = 0 [m]
constexpr double kMassScaling = 2.0;      // density factor: 75 -> 150 kg/m^3

struct NeedleSetup {
  NeedleProfile profile;
  AxisymMeshSpec mesh;
  double d_end = 0.0;  // penetration of the leading point at the end [m]
  // The foam's element settings (integration, hourglass control); delete_inverted is set by
  // Build from the foam (true when it has damage).
  AxisymQuadSettings element;
  double mass_scaling = kMassScaling;  // the foam's density factor
};

// The case's disc "disc": radius 7.5 mm, elements_r radially graded 4 towards the axis, nz
// axially graded grading_z towards the top.
AxisymMeshSpec Disc(double height, int nz, double grading_z, int elements_r = 30);

// The case's blunt needle (fillet R / 10, body 20 mm) into the 30 x 40 disc of height 8 mm
// graded 2, to d = 4.2 mm.
NeedleSetup Blunt();

// Makes the contact of the foam nodes (node_set) with the needle; the default is a plain
// SolidNodeContact (needle.cc wraps it to split its forces node by node).
using ContactFactory = std::function<std::unique_ptr<ForceContributor>(
    const Model&, const std::string& node_set, std::shared_ptr<const NeedleSurface>,
    const SolidNodeContact::Settings&)>;

struct Scene {
  std::shared_ptr<const NeedleSurface> needle;
  double top = 0.0;        // z of the disc's top [m]
  double lead_y = 0.0;     // the leading point (blunt face or sharp apex) at t = 0 [m]
  double start = 0.0;      // distance covered by the kSpeedRamp start, 0.5 speed t_s [m]
  double ramp_time = 0.0;  // t_s [s]
  double duration = 0.0;   // to setup.d_end [s]
  // Penetration d of the leading point below the top at time t [m].
  double Penetration(double t) const { return top - lead_y - needle->Offset(t)[1]; }
  // The time at which d reaches d (after the start: d(t) = top - lead_y + start (2 t / t_s - 1)).
  double TimeAt(double d) const { return 0.5 * ((d + lead_y - top) / start + 1.0) * ramp_time; }
};

// Builds the needle case's model into the empty m: the foam with its density x mass_scaling
// (elements deleted inverted when it has damage), outer surface fixed, bottom supported, the
// needle kGap above the top driven down at `speed` after a kSpeedRamp start over
// kRampTime kSpeed / speed (the start covers the same 50 um at every speed, so the path in d is
// the same), contact on every foam node with friction kMu, and the mass assembled.
Scene Build(const CrushableFoamParameters& foam, const NeedleSetup& setup, double speed, Model& m,
            const ContactFactory& contact = {});

// The contact of the foam nodes with the needle, wrapped so that its forces can be split node by
// node: the change of a node's force across the inner AddForces is its contact force, and the
// needle's normal at the node (the same position and offset the contact used) splits it into a
// normal and a tangential part. Body nodes: those whose nearest profile piece is the body
// cylinder (normal exactly radial, n_y = 0). Forces are reported as forces on the needle.
class SplitContact final : public ForceContributor {
 public:
  struct Split {
    double body_normal = 0.0;      // sum of f_n over body nodes [N]
    double body_friction_y = 0.0;  // their axial friction on the needle [N]
    double tip_friction_y = 0.0;   // axial friction of every other node (tip, face, fillet) [N]
    int body_nodes = 0, body_sliding = 0;  // sliding: |f_t| = mu f_n, pulling the needle up
  };
  // One body node in contact at the last AddForces: its axial position, normal force and axial
  // friction.
  struct BodyNode {
    double y = 0.0;    // current axial position [m]
    double f_n = 0.0;  // normal force [N]
    double f_t = 0.0;  // axial friction on the needle [N] (positive: pulling it up)
  };

  SplitContact(const Model& m, const std::string& set, std::shared_ptr<const NeedleSurface> s,
               const SolidNodeContact::Settings& cs);

  double AddForces(double t, Model& m) override;
  double DissipatedEnergy() const override { return inner_.DissipatedEnergy(); }
  double ViscousEnergy() const override { return inner_.ViscousEnergy(); }
  double ExternalWork() const override { return inner_.ExternalWork(); }
  double StableIncrement(const Model& m) const override { return inner_.StableIncrement(m); }
  void set_pool(StepPool* pool) override { inner_.set_pool(pool); }
  std::string name() const override { return inner_.name(); }
  std::vector<std::string> HistoryNames() const override { return inner_.HistoryNames(); }
  std::vector<double> HistoryValues() const override { return inner_.HistoryValues(); }

  const Split& split() const { return split_; }
  // The body nodes of the last AddForces, in increasing y.
  const std::vector<BodyNode>& body_nodes() const { return body_; }

 private:
  SolidNodeContact inner_;
  std::shared_ptr<const NeedleSurface> needle_;
  double mu_;
  std::vector<double> f0_;
  Split split_;
  std::vector<BodyNode> body_;
};

// The mean normal pressure on a needle body of radius R between y_lo and y_hi [Pa]: the normal
// forces of the body nodes in [y_lo, y_hi] over 2 pi R times the sum of their tributary lengths
// (half the distance to each neighbour along the body), so that a uniform pressure is returned
// whatever the band's edges. 0 if no node lies in the band.
double BodyPressure(const std::vector<SplitContact::BodyNode>& nodes, double radius, double y_lo,
                    double y_hi);
// The same mean of the body nodes' axial friction: the friction traction on the body between
// y_lo and y_hi [Pa] (mu times BodyPressure where every node there slides).
double BodyFrictionTraction(const std::vector<SplitContact::BodyNode>& nodes, double radius,
                            double y_lo, double y_hi);

// f of a run's samples (any type with the penetration `d` [m], increasing strictly after the
// start, which ends before contact) at penetration d, linear between the samples around it;
// clamped to the first and last.
template <typename S, typename F>
double AtPenetration(const std::vector<S>& s, double d, F f) {
  auto it = std::lower_bound(s.begin(), s.end(), d, [](const S& a, double x) { return a.d < x; });
  if (it == s.begin()) return f(*it);
  if (it == s.end()) return f(s.back());
  const S &b = *it, &a = *(it - 1);
  return f(a) + (d - a.d) / (b.d - a.d) * (f(b) - f(a));
}

// The round-off of a reaction's average against dE_W/dd over [a, b] (samples of any type with
// the penetration `d` [m] and the needle's work `W` [J]): the trapezoid sum over the window's
// samples, and the ledger's E_W, a sum over every step since t = 0 whose difference over the
// window loses W(b) / (W(b) - W(a)); rounding errors that do not correlate add up as sqrt(n) u
// (Higham's rule of thumb; n u is the worst case).
template <typename S>
double ReactionRoundOff(const std::vector<S>& s, double a, double b) {
  double n_window = 0.0, wa = 0.0, wb = 0.0, n_total = 0.0;
  for (const S& x : s) {
    if (x.d > b) break;
    n_total += 1.0;
    if (x.d < a) continue;
    if (n_window == 0.0) wa = x.W;
    wb = x.W;
    n_window += 1.0;
  }
  const double u = 0.5 * std::numeric_limits<double>::epsilon();
  return u * (std::sqrt(n_window) + std::sqrt(n_total) * std::abs(wb) / std::abs(wb - wa));
}

}  // namespace stitchsim::scenes::needle

#endif  // STITCHSIM_SCENES_NEEDLE_H_
