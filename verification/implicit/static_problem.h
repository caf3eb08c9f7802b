#ifndef STITCHSIM_VERIFICATION_IMPLICIT_STATIC_PROBLEM_H_
#define STITCHSIM_VERIFICATION_IMPLICIT_STATIC_PROBLEM_H_

#include <functional>
#include <string>
#include <vector>

#include "core/model/model.h"
#include "core/solver/operator.h"

namespace stitchsim {

// The static equilibrium of a Model as a nonlinear system r(x) = 0 over its free DOFs, built on
// the same SemiDiscreteOperator the explicit stepper uses (no second copy of element or contact
// code):
//   r(x; t, g) = [f_ext(t) - f_int(u) + f_contributors(u, t) + M g_factor * gravity]_free,
// i.e. the operator's full right-hand side M a (Evaluate) at v = 0 (so damping and contact
// damping vanish), evaluated as a trial state (commit = false).
// Unknowns x: the displacements u of the free DOFs, ordered node by node, x, y, z within a node
// (nodes are numbered along each chain, so a truss couples DOFs at most `bandwidth()` apart).
// Constrained DOFs follow the Model: fixed ones keep the displacement they had at construction,
// prescribed ones u_initial + magnitude * a(t), as in ExplicitSolver.
// Fibre-fibre contact (FibreContact) couples a node to the segments of other fibres it touches.
// With one in the model the unknowns are ordered by station along the chains instead (node j
// of every chain of n elements at j / n, ties in model order: the fibres of a bundle are
// interleaved, 3 x fibres unknowns per station), and the band also covers every node-segment
// pair of different chains within kContactReach = 4 fibre radii at construction (a contact at
// 2 r_f, and pairs up to one fibre diameter apart that may close). The band is geometric, not
// exact: a pair that comes within reach later (fibres sliding by more than an element, a fibre
// folding onto itself: self contact is not in the band) couples outside it, where a banded
// Jacobian is inexact; the residual, and so the converged solution, always contains every
// contact (only the Newton path changes).
// Refused (Error) unless Solids::kAllow: solid groups (path-dependent history, which a static
// solve does not follow; IdaQuasiStatic allows them, verification/implicit/ida_quasistatic.h).
// With kAllow the axisymmetric groups' r and z DOFs (node x, y) are unknowns and couple within
// their elements (bandwidth over both groups); their third DOF, which no axisymmetric force
// acts on, is left out (it keeps its value), as is any free DOF of a node in no element.
class StaticProblem {
 public:
  enum class Solids { kRefuse, kAllow };
  explicit StaticProblem(Model& model, Solids solids = Solids::kRefuse);

  int size() const { return static_cast<int>(free_.size()); }
  static constexpr double kContactReach = 4.0;  // fibre radii; see above
  // Half-bandwidth (upper = lower) of dr/dx over the truss and solid connectivity and the fibre
  // contact pairs within reach at construction.
  int bandwidth() const { return bandwidth_; }
  // The fibre contact pairs' share of it (0 without fibre contact).
  int contact_bandwidth() const { return contact_bandwidth_; }
  bool has_contributors() const { return !model_.contributors.empty(); }

  // Writes the model state for x at time t: free DOFs from x (may be null: left as they are),
  // constrained DOFs from their fixity or prescription, v = 0.
  void SetState(double t, const double* x);
  // The free DOFs of the model's current displacement.
  void GetState(double* x) const;

  // r (size()) for x at time t, with gravity scaled by gravity_factor. Leaves the model in the
  // state x with nodes.f = the full operator force (so Reactions() reads the supports).
  // Returns false when a force is not finite (the state is not admissible).
  bool Residual(double t, double gravity_factor, const double* x, double* r);

  // Analytic dr/dx of the truss groups at x (r = f_ext - f_int, so dr/dx = -K with the
  // element tangent K_e = k_a n n^T + (N / l)(I - n n^T) of TrussGroup::ElementTangent, exact
  // for N = E A (l - L0) / L0). Calls add(row, column, value) once per element coupling of free
  // DOFs; all within the band. Valid only when !has_contributors() (point loads and gravity do
  // not depend on x).
  void TrussJacobian(double t, const double* x, const std::function<void(int, int, double)>& add);

  // Reaction of every model.constraints entry after the last Residual: -f at that DOF, the
  // force the support applies [N] (the sign ExplicitSolver uses).
  std::vector<double> Reactions() const;

  // Scales for KINSOL: a force [N], the largest of |point loads|, the weight |M g|,
  // max E A |eps0| and E A |prescribed displacement| / (longest chain length), the tension a
  // prescribed motion would give if it stretched a whole chain (1e-3 E A when all are zero);
  // and a length, the mean element length [m].
  double force_scale() const { return force_scale_; }
  double length_scale() const { return length_scale_; }

  // "node <i> <x|y|z>" of free DOF k, for messages.
  std::string DofName(int k) const;
  // Node index and direction (0 = x, 1 = y, 2 = z) of free DOF k.
  int node_of(int k) const { return free_[k].node; }
  int dof_of(int k) const { return free_[k].dof; }

  Model& model() { return model_; }

 private:
  struct Dof {
    int node;
    int dof;
  };
  // The stages of the constructor (see the .cc).
  void NumberUnknowns(const std::vector<int>& order, const std::vector<char>& stiff);
  void FindElementBandwidth();
  void FindContactBandwidth(double fibre_radius);
  void SetScales(double length_sum, int elements, double ea_eps0);

  Model& model_;
  SemiDiscreteOperator op_;
  std::vector<Dof> free_;
  std::vector<int> index_;         // 3 * node + dof -> free index, or -1
  std::vector<double> u_initial_;  // per model.constraints entry
  int bandwidth_ = 0, contact_bandwidth_ = 0;
  double force_scale_ = 1.0, length_scale_ = 1.0;
};

}  // namespace stitchsim

#endif  // STITCHSIM_VERIFICATION_IMPLICIT_STATIC_PROBLEM_H_
