#ifndef STITCHSIM_CORE_CONTACT_SOLID_H_
#define STITCHSIM_CORE_CONTACT_SOLID_H_

#include <memory>
#include <string>
#include <vector>

#include "core/contact/law.h"
#include "core/contact/rigid_surface.h"
#include "core/solver/operator.h"

namespace stitchsim {

class NeedleSurface;

// Contact of the nodes of a node set of solids, axisymmetric or hexahedral (a foam's surface, or
// all its nodes) with one analytical rigid surface (the needle): node-to-surface penalty with
// Coulomb friction through the shared contact law (core/contact/law.h), SI units.
//
// Which nodes: every node of the set is checked against the surface at every step. Against a
// NeedleSurface: the nodes in its bounding cylinder (a test without square root), then one
// batched call for their distances and normals; any other surface: one batched distance call
// for all, then a Distance with the normal for each touching node. With the set "<foam>.all",
// surfaces that element deletion exposes are in contact without any surface tracking. Nodes whose
// elements are all deleted ("free" nodes) stay in contact, as point masses the needle pushes aside
// (ABAQUS/Explicit keeps them too: NODAL EROSION = NO by default): their mass stays on them
// (the solid groups keep it, so momentum is kept) and skipping them would let the needle pass
// through matter that is still there. Their spring is stable on its own (below).
// Axisymmetric groups: node x = r, y = z, z = 0, so the normal has no z component and every
// force is a full-ring (360 degree) force, consistent with the element forces (also 360
// degree quantities): the node's ring is pushed as a whole. A node on the axis (r = 0) has
// u_r = 0 imposed; any radial contact force on it is reacted by that constraint (a
// NeedleSurface gives it none: its normal on the axis is axial).
//
// Normal: gap g = d(x) < 0, f_n = max(0, k_n <-g> - c v_n), c = 2 damping_ratio sqrt(k_n m_i),
// stored 0.5 k_n g^2; friction: elastic slip, k_t = stick_factor k_n, |f_t| <= mu f_n (the
// return mapping of EvaluateContact), stored 0.5 |f_t|^2 / k_t, slip dissipation to E_FD,
// contact damping to E_VD; the moving surface's work F . dr (trapezoidal) to E_W.
//
// Penalty, per node: k_n,i = penalty_factor m_i omega_i^2, with m_i the node's lumped mass
// (mass scaling included) and omega_i = max over its elements of omega_e = 2 c_d / L_e, the
// element's own highest-frequency bound (the solid groups: L_e = 2 c_d / omega_e, so this is
// 4 penalty_factor m_i (c_d / L_e)^2), both taken at the first AddForces (after the mass is
// assembled and scaled). So the spring's own frequency is sqrt(penalty_factor) omega_i (0.32
// omega_i at the default 0.1), k_n,i is of the order penalty_factor times the element's
// stiffness whatever the mass scaling (m omega^2 does not change with density) and a node
// resting on the needle under a pressure p sinks about p h / (2 penalty_factor E) into it (h
// the size of square elements at nu = 0, k = 4 pi f r E for a ring of radius r): 7.6 % of h
// under the tip at the crush stress of Rohacell 71 RIST (1.6 MPa, E = 105 MPa), less along
// the body (its pressure is the foam's elastic recovery only).
// Stable increment, the bound: split each contact node's mass, a share beta to its spring and
// 1 - beta to its elements; by Irons' element-by-element theorem omega_max^2 <= the largest of
// the parts' own: omega_e^2 / (1 - beta) for the adjacent elements and k / (beta m_i) =
// f omega_i^2 / beta for the springs, f = penalty_factor max(1, stick_factor) (the stick
// spring k_t acts too). beta = f / (1 + f) makes both (1 + f) omega^2, so
//   dt_contact = s(zeta_e) min(min_e dt_e, min_i 2 / omega_i) / sqrt(1 + f),
// dt_e the adjacent (not deleted) elements' own increments at the current state (with their
// bulk-viscosity factor), omega_i the reference frequency of the springs (free nodes, expanded
// elements), s(x) = sqrt(1 + x^2) - x the central-difference factor of the contact damping,
// whose fraction of critical in the node's highest mode is zeta_e = damping_ratio sqrt(f / (1 +
// f)). At the defaults (f = 0.1, damping 0.2) dt_contact = 0.953 x 0.942 = 0.90 of the
// adjacent elements' increment; elements elsewhere are bounded by their own increment.
// Measured on a tube pressed onto a needle and sliding (tests/core/solid_contact_test.cc): stable
// at 1.2 times this bound, unstable at 1.3 times, at f = 0.1 and 1 alike.
// A node that starts inside the surface (surface at t = 0) by more than overlap_tolerance times
// its smallest element's size sqrt(A_0) is refused with an Error naming the node, its position
// and its depth.
class SolidNodeContact : public ForceContributor {
 public:
  struct Settings {
    double friction = 0.0;            // mu, >= 0 (0.3 in the thesis)
    double penalty_factor = 0.1;      // f, > 0 (see above)
    double stick_factor = 1.0;        // k_t / k_n, > 0
    double damping_ratio = 0.2;       // normal contact damping, fraction of critical, [0, 1)
    double overlap_tolerance = 0.01;  // initial overlap allowed / element size, >= 0
  };

  // Throws Error for an unknown node set, a node that belongs to no solid group, bad
  // settings (naming the value and what is allowed) or a node starting inside the surface.
  SolidNodeContact(const Model& model, const std::string& node_set,
                   std::shared_ptr<const RigidSurface> surface, const Settings& settings);

  double AddForces(double t, Model& model) override;
  double DissipatedEnergy() const override { return dissipated_; }
  double ContactOnsetEnergy() const override { return onset_; }
  double ViscousEnergy() const override { return viscous_; }
  double ExternalWork() const override { return work_; }
  double StableIncrement(const Model& model) const override;
  std::string name() const override { return name_; }
  // At the last AddForces: the sum of the normal forces [N]; the force on the rigid surface
  // x, y, z [N] (the reaction on the needle; for an axisymmetric set x is r, so rigid_fx is the
  // sum of the full-ring radial forces, whose net on the needle is zero by symmetry: a measure
  // of the squeeze, not a net force; rigid_fy is the full axial force); the number of nodes in
  // contact; the friction part of rigid_fy [N] (the axial friction on a needle) and the sum of
  // the friction force magnitudes [N] (mu times the normal force sum where all nodes slide).
  std::vector<std::string> HistoryNames() const override;
  std::vector<double> HistoryValues() const override;
  // The needle's broad phase in pieces of kBroadPiece nodes on the pool's threads (each piece
  // lists its candidates, the lists joined in piece order: the same list as one pass).
  void set_pool(StepPool* pool) override { pool_ = pool; }
  static constexpr int kBroadPiece = 8192;

  const std::vector<int>& nodes() const { return nodes_; }
  double friction() const { return settings_.friction; }  // mu
  // k_n of the j-th node of the set [N/m] (0 before the first AddForces).
  double normal_stiffness(int j) const { return kn_.empty() ? 0.0 : kn_[j]; }
  // The undamped reference frequency omega_i of the j-th node [1/s] (0 before).
  double reference_omega(int j) const;

 private:
  void Prepare(const Model& model);
  // The displacement of node i relative to the surface over the last step [m].
  void RelativeStep(const Nodes& nd, int i, double dt_prev, const RigidSurface::Vec& dr,
                    double du[3]) const;
  // Node j leaves contact: books the second half of its last damping work and clears it.
  void Leave(const Nodes& nd, int j, double dt_prev, const RigidSurface::Vec& dr);

  std::shared_ptr<const RigidSurface> surface_;
  const NeedleSurface* needle_ = nullptr;  // surface_ when it is a needle (batched normals)
  Settings settings_;
  std::string name_, prefix_;
  std::vector<int> nodes_;
  bool contiguous_ = false;  // nodes_[j] = nodes_[0] + j
  // Adjacent elements, CSR: for node j, adj_[adj_start_[j] .. adj_start_[j + 1]) = (group,
  // element) pairs; unique_ lists each adjacent element once (for the stable increment).
  std::vector<int> adj_start_;
  std::vector<std::pair<int, int>> adj_, unique_;
  bool prepared_ = false;
  std::vector<double> kn_, omega2_;  // per node [N/m], [1/s^2]
  std::vector<ContactPointState> state_;
  std::vector<unsigned char> touching_;  // 1 while a node's state holds a contact
  // Scratch (sized once: no allocation in AddForces).
  std::vector<double> px_, py_, pz_, d_;
  std::vector<int> cand_, leaving_;  // candidates' and leaving nodes' j
  std::vector<int> piece_counts_;    // per broad-phase piece: candidates, leaving nodes
  StepPool* pool_ = nullptr;
  std::vector<double> ax_, ay_, az_, ad_, anx_, any_, anz_;
  double t_prev_ = 0.0;
  bool started_ = false;
  RigidSurface::Vec offset_prev_{0.0, 0.0, 0.0};
  RigidSurface::Vec force_{0.0, 0.0, 0.0}, force_prev_{0.0, 0.0, 0.0};  // on the nodes [N]
  double normal_sum_ = 0.0, friction_y_ = 0.0, friction_sum_ = 0.0;
  int active_ = 0;
  double dissipated_ = 0.0, viscous_ = 0.0, work_ = 0.0;
  double onset_ = 0.0;  // ContactOnsetEnergy [J]
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_CONTACT_SOLID_H_
