#ifndef STITCHSIM_CORE_CONTACT_RIGID_H_
#define STITCHSIM_CORE_CONTACT_RIGID_H_

#include <memory>
#include <string>
#include <vector>

#include "core/contact/law.h"
#include "core/contact/rigid_surface.h"
#include "core/solver/operator.h"

namespace stitchsim {

// Contact of the chains of one truss group (a yarn of fibre radius r_f) with one analytical
// rigid surface, by penalty with Coulomb friction.
//
// Where: kNode puts a sphere of radius r_f on every node (gap g = d(x) - r_f); kSegment samples
// every segment as a capsule: Q = samples_per_segment spheres per segment at
// p = (1 - xi) x_a + xi x_b, xi = q / Q, each with 1/Q of the penalty, their forces carried to
// the nodes by the weights (1 - xi, xi). The yarn's contact surface is then a capsule to within
// r_f - sqrt(r_f^2 - (a / 2Q)^2) (7 um for a = 0.67 mm, Q = 4, r_f = 0.5 mm, against 0.13 mm for
// node spheres), so a polygonal yarn does not catch on a convex surface at its nodes ("truss
// element locking", thesis 8.3.1), and the contact energy stays a smooth function of the node
// positions, so it is conservative.
// The damping force of step n acts over the half steps on either side of t_n, as the
// integrator sees it: half its work is booked with the displacement up to t_n, half at the
// next step with the displacement that follows. (A single closest point per segment is not: where
// two segments' closest points meet at their shared node the contact count jumps from two to one.)
// Normal: f_n = k_n <-g> along the outward normal, stored energy 0.5 k_n g^2;
// k_n = penalty_factor * max_e E A / L0_e (the stiffest element's axial stiffness).
// Friction: elastic slip (return mapping); with du_t the tangential relative displacement of
// the contact point over the last step, trial f_t* = f_t - k_t du_t, and if |f_t*| > mu f_n then
// f_t = mu f_n f_t*/|f_t*| with dissipation mu f_n (|f_t*| - mu f_n) / k_t; the stick stiffness
// is k_t = stick_factor * k_n and the elastic tangential energy 0.5 |f_t|^2 / k_t is stored.
// Normal contact damping: f_n = max(0, k_n <-g> - c v_n), v_n the normal velocity of the
// contact point relative to the surface and c = 2 damping_ratio sqrt(k_n m), m the mass at the
// contact point ((1 - s) m_a + s m_b); it removes the undamped rattling of a node on its penalty
// spring, which would otherwise lower the mean friction force (the friction limit follows the
// oscillating normal force). Its dissipation is booked as viscous energy (ABAQUS's contact
// damping goes into ALLVD too).
// A moving surface does work (F . dr, trapezoidal in time) on the yarn: ExternalWork.
// The weights (1 - s, s) carry a segment contact's force to its nodes.
class RigidContact : public ForceContributor {
 public:
  enum class Variant { kNode, kSegment };
  struct Settings {
    Variant variant = Variant::kSegment;
    double fibre_radius = 0.0;    // r_f [m], > 0
    double friction = 0.0;        // mu, >= 0
    double penalty_factor = 1.0;  // > 0
    double stick_factor = 1.0;    // > 0
    double damping_ratio = 0.2;   // normal contact damping, fraction of critical, >= 0
    int samples_per_segment = 4;  // Q, kSegment
  };

  RigidContact(const Model& model, int truss_group, std::shared_ptr<const RigidSurface> surface,
               const Settings& settings);

  double AddForces(double t, Model& model) override;
  double DissipatedEnergy() const override { return dissipated_; }
  double ContactOnsetEnergy() const override { return onset_; }
  double ViscousEnergy() const override { return viscous_; }
  double ExternalWork() const override { return work_; }
  // 2 sqrt(m / (4 k_e + 2 max(k_n, k_t))) with m the smallest interior nodal mass: the
  // Gershgorin bound of a chain node held by two elements and a contact spring (normal k_n,
  // tangential k_t while sticking); an end node has half the mass and one element, which the
  // factor 2 on the contact spring covers. Contact damping (0.2 of critical) lowers the limit by
  // sqrt(1 + 0.2^2) - 0.2 = 0.82 for that spring alone, which the default safety factor 0.9
  // and the Gershgorin bound's margin (the element springs are not all in phase) absorb.
  double StableIncrement(const Model& model) const override;
  std::string name() const override { return name_; }
  // normal force sum [N], force on the rigid surface x, y, z [N], active contact points.
  std::vector<std::string> HistoryNames() const override;
  std::vector<double> HistoryValues() const override;

  double friction() const { return settings_.friction; }  // mu
  double normal_stiffness() const { return kn_; }
  // Smallest gap of any node or segment in the current state with the surface placed as at
  // t = 0 [m] (< 0: the yarn starts inside the surface).
  double SmallestGap(const Model& model) const;

 private:
  using PointState = ContactPointState;
  // weight scales the penalty, stick stiffness and damping of this point (1 / Q for a sample).
  void Apply(Model& model, int a, int b, double s, double gap, const RigidSurface::Vec& n,
             double weight, PointState* state, unsigned char* touching, double dt_prev,
             const RigidSurface::Vec& dr, double* stored);
  // A point out of contact now: if it touched at the last step (*touching), the uncertainty of
  // its release joins onset_: 0.5 f_e max(0, |du| - f_e / k_n), the part of the step's travel
  // outside the surface over which the integrator still applied f_e; and its state is cleared.
  // The flags are a byte a point, so that the points out of contact touch no state.
  void Release(const Model& model, int a, int b, double s, double weight, PointState* state,
               unsigned char* touching, double dt_prev, const RigidSurface::Vec& dr) {
    if (!*touching) return;
    ReleaseTouching(model, a, b, s, weight, state, dt_prev, dr);
    *state = {};
    *touching = 0;
  }
  void ReleaseTouching(const Model& model, int a, int b, double s, double weight,
                       const PointState* state, double dt_prev, const RigidSurface::Vec& dr);

  int group_;
  std::shared_ptr<const RigidSurface> surface_;
  Settings settings_;
  std::string name_, prefix_;
  double kn_ = 0.0, kt_ = 0.0;
  double ea_over_l0_ = 0.0;
  std::vector<PointState> node_state_;
  std::vector<PointState> sample_state_;                        // (Q + 1) per element, kSegment
  std::vector<unsigned char> node_touching_, sample_touching_;  // 1: in contact at the last step
  // Per-chain scratch of the broad phase (kept to avoid allocation per step).
  std::vector<double> px_, py_, pz_, mx_, my_, mz_, half_, bound_;
  std::vector<double> sx_, sy_, sz_, sample_gap_;  // samples of the segments within reach
  std::vector<int> sample_of_;                     // their j * (Q + 1) + q
  double t_prev_ = 0.0;
  bool started_ = false;
  RigidSurface::Vec offset_prev_{0.0, 0.0, 0.0};
  RigidSurface::Vec force_{0.0, 0.0, 0.0}, force_prev_{0.0, 0.0, 0.0};  // on the yarn [N]
  double normal_sum_ = 0.0;
  int active_ = 0;
  double dissipated_ = 0.0, viscous_ = 0.0, work_ = 0.0;
  double onset_ = 0.0;  // ContactOnsetEnergy [J]
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_CONTACT_RIGID_H_
