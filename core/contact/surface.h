#ifndef STITCHSIM_CORE_CONTACT_SURFACE_H_
#define STITCHSIM_CORE_CONTACT_SURFACE_H_

#include <array>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/contact/law.h"
#include "core/solver/operator.h"

namespace stitchsim {

// The boundary of a deformable solid as a contact surface: quadrilateral faces over model nodes,
// each with its nodes ordered counter-clockwise seen from outside (the right-hand normal points
// out of the solid). A solid element group provides one, refreshed when element deletion
// exposes new faces.
class ContactFaces {
 public:
  virtual ~ContactFaces() = default;
  // Brings the faces up to date with the model (called at the start of every contact
  // evaluation); revision() changes whenever faces() does.
  virtual void Update(const Model& model) = 0;
  virtual const std::vector<std::array<int, 4>>& faces() const = 0;
  virtual long revision() const = 0;
  // An upper bound of the highest frequency of the solid's elements around `node` [1/s] (0 for
  // a node without elements).
  virtual double NodeOmega(const Model& model, int node) const = 0;
  virtual std::string name() const = 0;
};

// A fixed list of faces (a surface of constrained or massless nodes, or a solid without
// deletion), every node with the same element frequency bound.
class FixedFaces final : public ContactFaces {
 public:
  FixedFaces(std::string name, std::vector<std::array<int, 4>> faces, double node_omega = 0.0)
      : name_(std::move(name)), faces_(std::move(faces)), omega_(node_omega) {}
  void Update(const Model&) override {}
  const std::vector<std::array<int, 4>>& faces() const override { return faces_; }
  long revision() const override { return 0; }
  double NodeOmega(const Model&, int) const override { return omega_; }
  std::string name() const override { return name_; }

 private:
  std::string name_;
  std::vector<std::array<int, 4>> faces_;
  double omega_;
};

// The boundary of a hexahedral group (model.hex[group]): the faces of its elements that no
// other of its elements not deleted shares, recomputed when the group has deleted elements
// since the last Update (a new revision), so the faces that deletion exposes join the contact.
// NodeOmega: the largest 2 / dt_e of the node's elements not deleted (dt_e the group's own
// element increment, with its bulk-viscosity factor).
class HexGroupFaces final : public ContactFaces {
 public:
  HexGroupFaces(const Model& model, int group);
  void Update(const Model& model) override;
  const std::vector<std::array<int, 4>>& faces() const override { return faces_; }
  long revision() const override { return revision_; }
  double NodeOmega(const Model& model, int node) const override;
  std::string name() const override { return name_; }

 private:
  int group_;
  std::string name_;
  int deleted_seen_ = -1;
  long revision_ = 0;
  std::vector<std::array<int, 4>> faces_;
  int first_node_ = 0;                // smallest node of the group
  std::vector<int> adj_start_, adj_;  // node - first_node_ -> its elements (CSR)
};

// Contact of a yarn (the chains of truss groups, capsules of the yarn's radius r about their
// segments) with the boundary faces of a deformable solid, by penalty with Coulomb friction
// through the shared contact law (core/contact/law.h), SI units.
//
// The capsule is sampled as the rigid contact's segment variant does it: Q = samples_per_segment
// spheres of radius r per segment at x = (1 - xi) x_a + xi x_b, xi = q / Q (q = 0 .. Q - 1, and
// the chain's last node), each with 1 / Q of the penalty and its force carried to the two nodes
// by (1 - xi, xi); Q = 1 is node spheres only. Every interior node then has the node spheres'
// stiffness against a uniform sink (the weights it collects sum to Q), and a segment across a
// convex edge of the solid is held by the samples between its nodes, to within the sagitta
// r - sqrt(r^2 - (a / 2Q)^2) of the sampling.
// Geometry: each face is four flat triangles (node k, node k + 1, the face's centre c = the
// mean of its nodes), so a warped face is covered without gaps. Every sample touches the
// surface at most once, at its nearest point p over all triangles within reach (the distance to
// the surface is continuous in the node positions, so the penalty energy is conservative, as in
// the fibre contact): with d = x - p and n_t the outward normal of that triangle, the sample is
// outside when d . n_t >= 0, gap g = |d| - r along n = d / |d|, and inside otherwise (it went
// through the face), g = -|d| - r along n = -d / |d| (the gap's gradient, so that the force is
// conservative also where q lies on an edge of its triangle, where n_t is not that gradient). The
// force F = f_n n + f_t acts on the sample and -F on p, carried to the face's nodes by the
// weights of p (barycentric in its triangle, the centre's share split equally over the four nodes).
// What it does not see: a face node (a convex corner of the solid) pushed into the capsule
// between two samples, and a sample touching two separate parts of the surface at once (it
// takes the nearer one).
// The surface pass (passes = kSurface or kBoth), the other way round: every node of the
// surface against the yarn's capsules, at its nearest point q = (1 - t) x_0 + t x_1 on the yarn's
// polyline (one contact per surface node; the distance to a polyline is continuous in the node
// positions, so this penalty energy is conservative too): gap g = |x_a - q| - r along n = (x_a -
// q) / |x_a - q|, F on the surface node and -F on the segment's nodes by (1 - t, t); at |x_a - q|
// = 0 (the node on the yarn's axis) the last step's normal is kept. It sees what the first pass
// cannot: a convex edge or corner of the solid pressed into a capsule between its samples, and
// a capsule lying in a dent, which the surface's nodes carry as distributed springs where one
// nearest point per sample would wander over the many faces about as near. Its penalty is the
// node's own, k_2 = penalty_factor min(k_y,min, m_a omega_a^2) (as the solid node contact's;
// k_y,min the smallest E A / L0 of the yarn, the same whichever segment it touches), taken at
// the first evaluation (for a node a deletion exposes later, at its first contact) and fixed
// from then on; with it every node sinks about alike under a uniform pressure (its load and
// m_a both go with its share of the surface). It sees the whole capsule at once: a yarn meshed
// on an arc that touches a convex surface at its nodes cuts into it between them by the chords'
// sagitta (the capstan die, 0.67 mm elements on an arc of 5.5 mm: 10 um; on a fixed die of 45
// to 720 facets an initial contact energy of 4e-3 to 1.8e-2 J, 10 to 40 times the pull's work,
// which throws the yarn into vibration), so such a yarn must start with its chords clear; the
// scene reader refuses a yarn that starts inside the solid, by either pass, by more than 1 % of
// its radius. kBoth runs both passes: where a sample rests on a surface node, both push
// (locally twice the penalty).
//
// Law: f_n = max(0, k_n <-g> - c v_n), c = 2 damping_ratio sqrt(k_n m_c), m_c the point's
// reduced mass 1 / ((1 - xi)^2 / m_0 + xi^2 / m_1 + sum_a w_a^2 / m_a) (m_0, m_1 the sample's
// yarn nodes; a massless face node is immovable and adds nothing); friction: elastic slip, k_t =
// stick_factor k_n, |f_t| <= mu f_n; stored 0.5 k_n g^2 + 0.5 |f_t|^2 / k_t; slip to E_FD, damping
// to E_VD (EvaluateContact); the relative motion is the sample's ((1 - xi) v_0 + xi v_1) against
// the face point's (sum_a w_a v_a). Penalty: k_n = penalty_factor min(k_y, k_s) / Q per sample, k_y
// = the largest E A / L0 of the truss elements at its nodes, k_s = the mean m_a omega_a^2 over the
// surface's nodes with mass (omega_a from ContactFaces::NodeOmega), both taken at the first
// evaluation and fixed from then on (a k_n that changed with the face touched, or with the
// deformation, would make 0.5 k_n g^2 jump without work: energy from nothing): of the order of the
// softer side's own stiffness, so a yarn on a foam sinks about as far as a rigid body on it would
// under the same pressure at that factor (the solid node contact's estimate). Not the lightest
// node's (a block's corner has an eighth of an element's mass): that penalty let a yarn sink
// through a whole element, where the nearest face of the boundary can switch (a side instead of the
// top) and the distance with it.
// Stable increment: with M^(-1/2) K M^(-1/2) = A + B, A the elements' part, B the contacts',
// Weyl gives omega_max^2 <= lambda_max(A) + lambda_max(B). lambda_max(A) is bounded by the
// largest element frequency at a node that can touch, on the mass not given to B: splitting
// those nodes' masses in the same proportion, beta to the springs and 1 - beta to their
// elements (Irons' theorem), omega^2 <= max(omega_A^2 / (1 - beta), lambda_B / beta), smallest
// at beta = lambda_B / (omega_A^2 + lambda_B), i.e. omega^2 <= omega_A^2 + lambda_B. lambda_B
// is bounded by Gershgorin on the scaled contact stiffness: a contact's spring k = max(k_n, k_t)
// couples u = ((1 - xi) / sqrt(m_0), xi / sqrt(m_1), -w_a / sqrt(m_a)), so row i gets
// k |u_i| sum_j |u_j| <= k |u_i| (g_y + g), g_y = (1 - xi) / sqrt(m_0) + xi / sqrt(m_1), g the
// largest 1 / sqrt(m_a) of the face nodes; a yarn node's row sums its samples' (one contact
// each), a face node's one for each sample in the Verlet lists of its faces (at weight at most
// 1), and at least one. The surface pass's spring k_2 couples (1 / sqrt(m_a), -(1 - t) /
// sqrt(m_0), -t / sqrt(m_1)): a surface node's row gets k_2 g_a (g_a + G_y) (one contact), a
// yarn node's g_i (g + G_y) times the sum of k_2 over the surface nodes listed near its
// segments (at weight at most 1; at least the largest k_2), G_y the largest 1 / sqrt(m) of the
// yarn's nodes. A node whose three DOFs are all fixed or prescribed is not in the eigenproblem:
// its 1 / sqrt(m) counts as 0 and its elements' frequencies are left out (a prescribed yarn
// adds nothing). So
//   dt = s(damping_ratio) 2 / sqrt(omega_A^2 + lambda_B),
// omega_A^2 the largest over the yarn and face nodes of their elements' frequency bound (truss:
// 2 / dt_e of each adjacent element, exact for it with its own lumped mass; solid: NodeOmega),
// s(x) =
// sqrt(1 + x^2) - x for the contact damping. It holds for the listed contacts at any positions;
// the solver recomputes it every dt_update_interval steps.
// Faces removed (the solid deleted elements): a sample touching a face that is gone loses
// its contact; the energy its spring stored goes with it, as the energy of a deleted element
// does, and is held in the contact's energy from then on (released_by_deletion in the history),
// so the ledger stays closed. A sample that touches another face at once (a neighbour, or a newly
// exposed face it finds itself inside) keeps a spring of that face's gap: the jump between the
// two springs' energies is what the removal released (negative when the new one is deeper).
// In the surface pass a node that is no longer on the surface loses its contact the same way,
// and a node that a removal exposed and that is inside a capsule at once books its new spring's
// energy the same way (negative).
// Broad phase: a Verlet list of faces per sample within r + skin (skin = max(r / 2, the
// longest face edge / 4)), found through a uniform grid of face centres; rebuilt when a yarn or
// face node has moved more than skin / 4 since the last build, or the faces changed.
class SurfaceContact : public ForceContributor {
 public:
  struct Settings {
    double yarn_radius = 0.0;     // r [m], >= 0
    double friction = 0.0;        // mu, >= 0
    double penalty_factor = 0.1;  // > 0
    double stick_factor = 1.0;    // k_t / k_n, > 0
    double damping_ratio = 0.2;   // [0, 1)
    int samples_per_segment = 4;  // Q, 1 .. 64: 1 = the nodes only
    // kYarn: the yarn's samples against the faces; kSurface: the surface's nodes against the
    // yarn's capsules; kBoth: both.
    enum class Passes { kYarn, kSurface, kBoth } passes = Passes::kYarn;
  };

  // The yarn: every chain of the given truss groups. Throws Error for a group out of range or
  // bad settings (naming the value and what is allowed).
  SurfaceContact(const Model& model, const std::vector<int>& truss_groups,
                 std::shared_ptr<ContactFaces> faces, const Settings& settings);

  double AddForces(double t, Model& model) override;
  double DissipatedEnergy() const override { return dissipated_; }
  double ContactOnsetEnergy() const override { return onset_; }
  double ViscousEnergy() const override { return viscous_; }
  double StableIncrement(const Model& model) const override;
  std::string name() const override { return name_; }
  // At the last AddForces: the sum of the normal forces [N], of the friction force magnitudes
  // [N], the number of yarn samples in contact, the energy released by deleted faces [J], and
  // with the surface pass the number of surface nodes in contact.
  std::vector<std::string> HistoryNames() const override;
  std::vector<double> HistoryValues() const override;

  // The smallest gap of the yarn's samples against the surface, and with the surface pass of
  // the surface's nodes against the capsules, at the current state [m] (+inf when none is within
  // reach); rebuilds the lists.
  double SmallestGap(const Model& model);
  double friction() const { return settings_.friction; }
  int active() const { return active_; }

 private:
  struct Nearest {
    int face = -1;
    double dist = 0.0;           // |x - p| [m]
    double w[4] = {0, 0, 0, 0};  // weights of p on the face's nodes
    double p[3] = {0, 0, 0};
    double normal[3] = {0, 0, 0};  // the triangle's outward unit normal
  };
  void UpdateLists(const Model& model);
  void BuildGrid(const Model& model);
  // The nearest point of the listed faces of yarn node j (face -1: none within reach).
  Nearest Find(const Model& model, int j) const;

  std::shared_ptr<ContactFaces> faces_;
  Settings settings_;
  std::string name_;
  // A contact point of the yarn: x = (1 - xi) x_a + xi x_b on the segment from yarn node a to
  // b (b = a for a chain's last node), with `weight` (1 / Q) of the penalty.
  struct SamplePoint {
    int a = 0, b = 0;
    double xi = 0.0, weight = 1.0;
  };
  std::vector<SamplePoint> points_;
  void PointPosition(const Nodes& n, int j, double* x) const;
  double PointPenalty(std::size_t j, double k_s) const;  // weight x penalty_factor x min(k_y, k_s)
  std::vector<int> yarn_;                                // model node of yarn node j
  std::vector<double> yarn_k_;                           // per yarn node: largest E A / L0 [N/m]
  // Per yarn node: its truss group and its elements before and after it (-1: none).
  std::vector<std::array<int, 3>> yarn_elements_;
  double skin_ = 0.0, reach_ = 0.0, cell_ = 0.0;
  long revision_ = -1;
  std::unordered_map<long long, std::vector<int>> grid_;
  std::vector<int> list_start_, list_;
  std::vector<double> built_yarn_, built_face_;  // positions at the last build
  std::vector<int> face_nodes_;                  // the nodes of the faces at the last build
  // The surface pass: the yarn's segments (yarn node indices), the surface nodes with a
  // segment within reach at the last build (model node numbers) and their segments (CSR), and
  // per model node its contact state, its spring's energy at the last evaluation [J], its last
  // normal, and whether it was a surface node at the last evaluation.
  bool yarn_pass() const { return settings_.passes != Settings::Passes::kSurface; }
  bool surface_pass() const { return settings_.passes != Settings::Passes::kYarn; }
  std::vector<std::array<int, 2>> segments_;
  std::vector<int> near_nodes_, seg_start_, seg_list_;
  std::vector<ContactPointState> node_state_;
  std::vector<double> node_stored_last_;
  std::vector<std::array<double, 3>> node_normal_;
  std::vector<unsigned char> node_touching_, node_on_surface_;
  std::vector<unsigned char> exposed_;  // exposed by the faces' last change
  int node_active_ = 0;
  std::vector<double> node_k_;  // per model node: its k_n in the surface pass [N/m], 0 unset
  // penalty_factor min(k_y,min, m_a omega_a^2) of surface node a (k_y,min without omega_a).
  double NodePenalty(const Model& model, int a) const;
  void BuildSegmentLists(const Model& model);
  // The nearest point of the yarn to surface node a among the segments l0 .. l1 of seg_list_:
  // the segment (-1: none), t, and the squared distance.
  void NearestSegment(const Nodes& nd, int a, int l0, int l1, int* seg, double* t,
                      double* d2) const;
  // The surface pass's forces; returns its stored energy [J].
  double SurfacePass(Model& model, double dt_prev, bool faces_changed);
  void Prepare(const Model& model);
  bool prepared_ = false;
  double k_s_ = 0.0;       // the face side's stiffness scale [N/m] (Prepare)
  std::vector<double> k_;  // k_n per yarn node [N/m] (Prepare)
  std::vector<ContactPointState> state_;
  std::vector<unsigned char> touching_;
  // Per yarn node touching: its face's nodes and its spring's stored energy [J] at the last
  // evaluation (for the faces a deletion removes).
  std::vector<std::array<int, 4>> touched_face_;
  std::vector<double> stored_last_;
  long faces_seen_ = -1;                // the faces' revision at the last evaluation
  double released_ = 0.0;               // energy of the springs whose face was removed [J]
  std::vector<unsigned char> rehomed_;  // lost its face at this evaluation
  // Drops the contacts whose face the last change of the faces removed (books their energy).
  void ReleaseRemovedFaces(const std::vector<std::array<int, 4>>& faces);
  double t_prev_ = 0.0;
  bool started_ = false;
  double dissipated_ = 0.0, viscous_ = 0.0, onset_ = 0.0;
  double normal_sum_ = 0.0, friction_sum_ = 0.0;
  int active_ = 0;
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_CONTACT_SURFACE_H_
