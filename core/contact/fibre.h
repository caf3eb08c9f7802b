#ifndef STITCHSIM_CORE_CONTACT_FIBRE_H_
#define STITCHSIM_CORE_CONTACT_FIBRE_H_

#include <array>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/contact/law.h"
#include "core/solver/operator.h"

namespace stitchsim {

// Contact between fibres (truss chains of radius r_f) and of a fibre with itself, by penalty
// with Coulomb friction: every node against the nearest point of each polyline (another fibre,
// or its own fibre beyond the node's two segments and those within 2.5 fibre diameters of arc
// length, so that only a fibre folded back on itself touches itself), gap
// g = |x_node - x_seg(t)| - 2 r_f, the force F = k_n <-g> n on the node and -F on the segment
// point, carried to the segment's nodes by the weights (1 - t, t).
// One contact per node and polyline, at the polyline's nearest point: the distance to a polyline
// is continuous in the node positions (unlike one contact per segment, which doubles where two
// segments' nearest points meet at their node), so the contact energy 0.5 k_n g^2 is
// conservative. Each pair of touching fibres is seen from both sides (A's nodes against B and
// B's nodes against A), which the penalty k_n = penalty_factor * max E A / L0 accounts for.
// Friction, damping and energy books as in RigidContact; a node keeps up to kSlots contact
// states, one per polyline (in a closed hexagonal bundle an inner fibre has six neighbours).
// Broad phase: a Verlet list. Each node keeps the segments within 2 r_f plus a skin of r_f / 2,
// found through a uniform grid of segment midpoints (cell size half the longest segment plus
// the reach, 27 cells searched); the list is rebuilt when any fibre node has moved more than a
// quarter of the skin since the last build (then no segment can have come within reach unseen:
// a node and a segment's points each moved less than skin / 4).
class FibreContact : public ForceContributor {
 public:
  struct Settings {
    double fibre_radius = 0.0;    // r_f [m], > 0, the same for all fibres
    double friction = 0.0;        // mu, >= 0
    double penalty_factor = 0.1;  // > 0; see StableIncrement
    double stick_factor = 1.0;    // > 0
    double damping_ratio = 0.2;   // >= 0
  };
  static constexpr int kSlots = 8;

  // All chains of the given truss groups take part.
  FibreContact(const Model& model, const std::vector<int>& truss_groups, const Settings& s);

  double AddForces(double t, Model& model) override;
  double DissipatedEnergy() const override { return dissipated_; }
  double ContactOnsetEnergy() const override { return onset_; }
  double ViscousEnergy() const override { return viscous_; }
  // 2 sqrt(m / (4 k_e + 2 * 12 max(k_n, k_t))): a node may touch six fibres and carry, through
  // its segments, the reactions of about as many nodes of others. With the default
  // penalty_factor 0.1 the contact terms (2.4 k_e) cost no more increment than a rigid contact
  // at factor 1 (2 k_e); 0.25 took 25 % more steps for the same bundle results.
  double StableIncrement(const Model& model) const override;
  std::string name() const override { return "fibre contact"; }
  std::vector<std::string> HistoryNames() const override;
  std::vector<double> HistoryValues() const override;

  // Smallest gap over all node-polyline pairs in the current state [m] (< 0: overlap).
  double SmallestGap(const Model& model);
  double normal_stiffness() const { return kn_; }
  double fibre_radius() const { return settings_.fibre_radius; }  // r_f [m]
  double friction() const { return settings_.friction; }          // mu

 private:
  struct Segment {
    int a;      // first node (the second is a + 1)
    int fibre;  // index into fibres_
    int index;  // position along its fibre
  };
  struct Slot {
    int fibre = -1;  // the polyline this state belongs to, -1 = free
    ContactPointState point;
  };
  struct Best {
    int fibre = -1;
    int segment = -1;
    double dist = 0.0, t = 0.0;
  };
  // Nearest point of each polyline within reach of node i (fibre f), over its Verlet list.
  void Candidates(const Model& model, int i, std::vector<Best>* best) const;
  mutable std::vector<double> scratch_d2_, scratch_t_;  // Candidates' per-node work space
  void BuildGrid(const Model& model);
  // Per segment, once a step: start point, edge vector and 1 / |edge|^2 (seg_geo_).
  void SegmentGeometry(const Model& model);
  // Rebuilds the Verlet lists if a node has moved more than skin / 4 since the last build.
  void UpdateLists(const Model& model);

  std::vector<std::array<int, 3>> fibres_;  // first node, elements, first segment index
  std::vector<Segment> segments_;
  std::vector<int> node_fibre_, node_index_;  // per model node: fibre (-1: none), position
  Settings settings_;
  double kn_ = 0.0, kt_ = 0.0, ea_over_l0_ = 0.0;
  double cell_ = 0.0;
  int exclude_ = 1;  // segments ignored on each side along a node's own fibre
  std::unordered_map<long long, std::vector<int>> grid_;  // cell key -> segments
  std::vector<int> list_start_, list_;  // Verlet lists: node i's segments in list_[start..]
  std::vector<double> built_at_;        // node positions (x, y, z) at the last build
  std::vector<double> seg_geo_;         // 7 per segment, see SegmentGeometry
  double skin_ = 0.0;
  long builds_ = 0;
  std::vector<std::array<Slot, kSlots>> slots_;  // per model node
  double t_prev_ = 0.0;
  bool started_ = false;
  double dissipated_ = 0.0, viscous_ = 0.0;
  double onset_ = 0.0;  // ContactOnsetEnergy [J]: onsets only (a forgotten slot has no du)
  double normal_sum_ = 0.0;
  int active_ = 0;
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_CONTACT_FIBRE_H_
