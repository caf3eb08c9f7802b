#ifndef STITCHSIM_VERIFICATION_IMPLICIT_KINSOL_STATIC_H_
#define STITCHSIM_VERIFICATION_IMPLICIT_KINSOL_STATIC_H_

#include <string>
#include <vector>

#include "core/model/model.h"

namespace stitchsim {

// Static equilibrium of a Model by KINSOL (SUNDIALS 6): Newton with line search
// (KIN_LINESEARCH), a fresh Jacobian every iteration (full Newton), band matrix and band LU
// (SUNBandMatrix, SUNLinSol_Band) over the free DOFs of StaticProblem.
//
// Load path: load step k = 1..K solves r(x; t_k, g_k) = 0 with t_k = time * k / K, the model's
// own time, so point loads, prescribed displacements and moving rigid surfaces follow their
// amplitudes exactly as they do in the explicit run of the same Model (and a later IDA run will
// use the same t). Gravity has no amplitude in the Model (the explicit run applies it in full
// from t = 0); with ramp_gravity it is scaled by g_k = k / K, else g_k = 1. Each step starts
// from the previous solution (the first from the model's current displacement) or, with
// predictor, from the extrapolation of the last two.
// Convergence: max_i |r_i| <= residual_tolerance * force_scale (KINSOL's fnormtol on the
// fscale = 1 / force_scale scaled max-norm). Every SUNDIALS return code is checked: a failure
// throws Error naming KINSOL, the call, the load step, t and the residual norm; a step that
// stops without meeting the tolerance (KIN_STEP_LT_STPTOL, KIN_MAXITER_REACHED, line-search
// failure, ...) is an error, never a returned last iterate.
// Frictional contact is refused (Error naming the contributor and its mu): a FibreContact,
// RigidContact or SolidNodeContact with mu > 0. At v = 0 the return mapping's step
// displacement is 0, so friction never acts and the solve would be silently frictionless;
// SolveIda (ida_quasistatic.h) follows the friction history.
struct StaticSettings {
  double time = 1.0;          // model time of the last load step [s], > 0
  int load_steps = 10;        // K >= 1
  bool ramp_gravity = false;  // scale gravity by k / K along the load steps
  // kAnalyticTruss: dr/dx from TrussGroup::ElementTangent (models without contributors);
  // kBandDifference: KINSOL's own banded difference quotient (no Jacobian function): the DOFs
  // are coloured by the bandwidth, one residual evaluation per colour (2 b + 1 in all) gives
  // the whole band; the increment is sqrt(uround) * max(|u_j|, length_scale).
  enum class Jacobian { kAnalyticTruss, kBandDifference };
  Jacobian jacobian = Jacobian::kAnalyticTruss;
  double residual_tolerance = 1e-10;  // max |r_i| / force_scale at convergence
  double force_scale = 0.0;           // [N]; 0 = StaticProblem::force_scale()
  int max_iterations = 50;            // Newton iterations per load step
  // Start each load step from the linear extrapolation 2 x_(k-1) - x_(k-2) of the previous two
  // solutions (from step 3; steps 1 and 2 start from the last solution).
  bool predictor = true;
  // Largest scaled Newton step ||du||_2 / length_scale; 0 = KINSOL's default.
  double max_newton_step = 0.0;
};

struct StaticStepReport {
  int step = 0;                   // 1..K
  double time = 0.0;              // t_k [s]
  double gravity_factor = 1.0;    // g_k
  long iterations = 0;            // Newton iterations
  long residual_evaluations = 0;  // KINSOL's own count (the DQ Jacobian's excluded)
  long backtracks = 0;            // line-search step reductions
  double residual = 0.0;          // max |r_i| at the solution [N]
};

struct StaticResult {
  std::vector<StaticStepReport> steps;
  std::vector<double> reactions;  // per model.constraints entry at the last step [N]
  long iterations = 0;            // Newton iterations over all steps
  long residual_evaluations = 0;  // all residual evaluations, difference quotients included
  long jacobian_evaluations = 0;
  double residual = 0.0;     // max |r_i| at the last step [N]
  double force_scale = 0.0;  // [N]
  int unknowns = 0;
  int bandwidth = 0;
  double wall_seconds = 0.0;
};

// Solves, leaving the model in the equilibrium of the last step (nodes.u; nodes.v = 0;
// nodes.f = the operator force, minus the reactions at constrained DOFs). Throws Error as above
// and for bad settings (naming the setting, its value and the allowed range).
StaticResult SolveStatic(Model& model, const StaticSettings& settings);

}  // namespace stitchsim

#endif  // STITCHSIM_VERIFICATION_IMPLICIT_KINSOL_STATIC_H_
