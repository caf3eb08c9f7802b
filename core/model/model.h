#ifndef STITCHSIM_CORE_MODEL_MODEL_H_
#define STITCHSIM_CORE_MODEL_MODEL_H_

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/contact/rigid_surface.h"
#include "core/elements/axisymmetric/quad.h"
#include "core/elements/hex/hex.h"
#include "core/elements/truss.h"
#include "core/model/amplitude.h"
#include "core/model/nodes.h"

namespace stitchsim {

// One constrained degree of freedom: fixed (u = 0) or prescribed u(t) = magnitude * a(t)
// added to the displacement the DOF had at t = 0.
struct ConstrainedDof {
  int node = 0;
  int dof = 0;              // 0 = x, 1 = y, 2 = z
  bool prescribed = false;  // false: fixed
  double magnitude = 0.0;   // [m]
  Amplitude amplitude;
  double u_initial = 0.0;  // displacement at t = 0 [m], set when the solver starts
  int label = -1;          // index into Model::constraint_labels (for output), or -1
};

// A concentrated force F(t) = force * a(t) on one node [N] (a preload, say).
struct PointLoad {
  int node = 0;
  std::array<double, 3> force{0.0, 0.0, 0.0};  // [N]
  Amplitude amplitude;
};

class ForceContributor;  // core/solver/operator.h

// Everything a run needs that is geometry, material, loading and constraint: SI units.
// Solver settings (duration, safety factor, mass scaling) live in ExplicitSettings.
struct Model {
  Nodes nodes;
  std::vector<TrussGroup> trusses;
  std::vector<AxisymQuadGroup> axisym;  // r-z quads: node dof 0 = r, dof 1 = z
  std::vector<HexGroup> hex;            // 3D hexahedra: node dofs x, y, z
  std::vector<ConstrainedDof> constraints;
  std::vector<PointLoad> loads;
  std::array<double, 3> gravity{0.0, 0.0, 0.0};  // body acceleration [m/s^2]
  double damping_alpha = 0.0;  // mass-proportional damping: f_d = -alpha M v [1/s]
  std::map<std::string, std::vector<int>> node_sets;  // "<chain>.start", "<chain>.end", ...
  // The one-node sets "<chain>.<i>", made by NodeSet on first use (not listed in node_sets:
  // a set per node made set-up super-linear in the node count). So NodeSet of such a name is
  // not safe from two threads at once on one Model (a Model belongs to one run).
  mutable std::map<std::string, std::vector<int>> node_sets_per_node;
  std::vector<std::string> constraint_labels;  // "<node set>.<dof>", e.g. "yarn.start.x"
  std::vector<std::shared_ptr<const RigidSurface>> rigids;
  std::vector<std::unique_ptr<ForceContributor>> contributors;  // contact, say

  Model();
  ~Model();
  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;

  // Recomputes nodes.mass and nodes.inv_mass from the element groups (after mass scaling too).
  void AssembleMass();

  // Total mass [kg].
  double TotalMass() const;

  // Node indices of a named set; throws Error naming the set and the known ones if absent.
  const std::vector<int>& NodeSet(const std::string& name) const;

  // Constrains dof (0 = x, 1 = y, 2 = z) of every node of a set under one label
  // "<set>.<x|y|z>" (its reactions are summed under it in the output): fixed, or prescribed
  // u(t) = magnitude * a(t). Returns the label's index into constraint_labels.
  int Fix(const std::string& set, int dof);
  int Prescribe(const std::string& set, int dof, double magnitude, const Amplitude& a);
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_MODEL_MODEL_H_
