#ifndef STITCHSIM_VERIFICATION_IMPLICIT_IDA_QUASISTATIC_H_
#define STITCHSIM_VERIFICATION_IMPLICIT_IDA_QUASISTATIC_H_

#include <functional>
#include <string>
#include <vector>

#include "core/model/model.h"

namespace stitchsim {

// Path-dependent quasi-static solve of a Model by IDA (SUNDIALS 6, variable-step BDF), on the
// same SemiDiscreteOperator the explicit stepper integrates (no second copy of element, material
// or contact code).
//
// Equations. The semi-discrete equations of motion M u'' = f(t, u, u') (f = Evaluate's right-hand
// side: point loads, -f_int, contact, M g - alpha M v) over the free DOFs of StaticProblem
// (Solids::kAllow), as the first-order system in y = (u, v), interleaved per DOF
// (y_2k = u_k, y_2k+1 = v_k, so the Jacobian stays banded, half-bandwidth 2 b + 1 for the
// displacement band b):
//   F_2k   = u_k' - v_k                 [m/s]
//   F_2k+1 = m_k v_k' - f_k(t, u, v)    [N]
// Inertia is kept (M is the lumped, positive mass of every free DOF, so this is an ODE in
// implicit form, index 0) and the steps are large: the quasi-static path is reached by a
// loading time long against the model's periods, and the stiff vibration modes, far shorter
// than a step, are damped by BDF (order <= 2 by default: A-stable, so an undamped mode of any
// frequency is never amplified; BDF 3-5 are not stable near the imaginary axis, where these
// modes sit). The alternative, dropping M (an index-1 DAE, static equilibrium at every step),
// would be singular wherever a DOF has no stiffness (a sliding contact node along its wrap), so
// we keep the inertia. Initial conditions are consistent by construction (no IDACalcIC): u from
// the model, v = model.nodes.v, v' = f(0, u, v) / m, u' = v.
//
// History (the consistency argument). Friction stick points (RigidContact, SolidNodeContact:
// the tangential force f_t and the damping half-step work in ContactPointState, the clock
// t_prev, the dissipated and viscous energy) and the solids' stress, plastic state and
// committed displacement are history: each evaluation advances them. commit = false leaves the
// solids alone (they take du = u - u_committed from their own committed state) but NOT the
// contributors, whose AddForces always advances their state (core/contact/rigid.cc: the return
// mapping writes state->ft, t_prev_ and dissipated_ on every call). IDA evaluates F many times
// per step (Newton iterations, difference-quotient Jacobian columns, steps rejected by the error
// test or by a Newton failure and retried smaller), so here:
//  1. every residual evaluation first restores every contributor from a copy taken at the last
//     accepted time t_n, so each trial sees the history of t_n, and F is a function of (t, y, y')
//     alone, as IDA assumes (Newton and the DQ Jacobian are then consistent, and a rejected step
//     leaves no trace);
//  2. the contributors receive the velocity v* = (u - u_n) / (t - t_n) in nodes.v, so their
//     step displacement (t - t_prev) v* is exactly the increment u - u_n from the accepted state
//     (a backward-Euler return mapping over the step, independent of IDA's BDF order and as
//     the solids compute theirs), and the mass-proportional damping is corrected back to the
//     DAE's v (f += -alpha m (v - v*));
//  3. after each accepted step (IDASolve in IDA_ONE_STEP mode returns t_n+1 with y(t_n+1)), the
//     contributors are restored once more, Evaluate(t_n+1, commit = true) advances contributors
//     and solids by the accepted increment, and the copy is retaken.
// So the history advances once per accepted step by the accepted increment, the implicit
// counterpart of the explicit stepper's one commit per step, and the converged solution is that
// of the incremental (return-mapping) problem with IDA's step sequence. Contributors of another
// type are refused (Error): their history cannot be copied.
//
// Element deletion (AxisymQuadGroup: damage at D = 1, or an inverted element with
// delete_inverted) happens only in the commit of step 3, never in a trial evaluation: the step
// t_n -> t_n+1 is solved and accepted with the element present, and the commit removes it. F is
// then discontinuous at t_n+1 (the element's hourglass and bulk-viscosity forces, and any stress
// it still carries, vanish), so IDA's BDF history (the divided differences of y over the last
// steps, from which it predicts y and estimates its local error) belongs to another residual.
// So after every accepted step whose commit changed the number of deleted elements (over all
// solid groups) and that is not the last, SolveIda restarts IDA there (IDAReInit at t_n+1, order
// 1 again), with y as accepted and the consistent derivative for the new element set: u' = v,
// v' = f(t_n+1, u, v) / m, f evaluated as a trial (commit = false) at the committed state, with
// the new element set (an empty step: the solids' rates and the contacts' step are zero, so
// their rate terms, bulk viscosity and contact damping, do not enter v'). The first step after
// the restart is reinit_initial_step, or by default the last accepted step's size (IDA's own
// first-step estimate from ||u'|| would start orders of magnitude smaller and climb back by
// doublings at every deletion); IDA shortens it if the Newton iteration or the error test
// fails. Counted in IdaResult::reinitialisations (and flagged on IdaStep); IDA's own counters,
// which IDAReInit resets, are summed over the restarts. The explicit stepper needs nothing of
// the kind: it has no history of past steps beyond the state.
//
// Tolerances: IDA's local error test, weighted RMS over u with weights 1 / (rtol |u_i| + atol_u)
// (atol_u [m]); the Newton iteration of each step converges to 0.33 of that (IDA's default
// epsNewt). By default v is left out of the error test (IDASetId + IDASetSuppressAlg): the
// quasi-static path is u's, v's own error reaches u through u' = v, which the u test controls,
// while testing v against any atol_v would make IDA resolve every vibration of velocity
// amplitude omega A > atol_v, i.e. take steps of the stiff periods (measured on the friction
// spring-mass of the tests: 40000 steps of 5e-4 s with atol_v = 1e-8 m/s against a few hundred
// without). atol_v > 0 puts v back in the test with that absolute tolerance. Every SUNDIALS return
// code is checked: a failure throws Error naming IDA, the call, the flag name
// (IDAGetReturnFlagName), the time, the accepted step count and step size, and the residual norm at
// IDA's last evaluation (largest |m v' - f| [N] with its DOF, largest |u' - v| [m/s]); a run that
// does not reach the end time is an error, never a returned last iterate.
struct IdaSettings {
  double time = 1.0;  // end time [s], > 0: the model's own time (its amplitudes)
  double rtol = 1e-6;
  double atol_u = 0.0;        // [m]; 0 = 1e-9 StaticProblem::length_scale() (the mean element size)
  double atol_v = 0.0;        // [m/s]; 0 = v not in the error test (see above)
  int max_order = 2;          // BDF order 1..5 (see above)
  double initial_step = 0.0;  // [s]; 0 = IDA's estimate
  double max_step = 0.0;      // [s]; 0 = unlimited
  // The first step after a reinitialisation at an element deletion (see above) [s]; 0 = the
  // last accepted step's size.
  double reinit_initial_step = 0.0;
  // false: no reinitialisation at deletions (IDA carries its BDF history across the jump in F);
  // kept to measure what the restart buys.
  bool reinitialise_at_deletion = true;
  long max_steps = 100000;  // accepted steps before the run is an error
  // Newton iterations per step attempt before IDA calls it a convergence failure and retries a
  // shorter step (IDASetMaxNonlinIters; IDA's default 4).
  int max_newton_iterations = 4;
  // IDASetNonlinConvCoef: the Newton iteration stops when its estimated error is below this
  // fraction of the local error test's weighted norm (IDA's default 0.33).
  double newton_convergence_coefficient = 0.33;
  // IDASetMaxConvFails / IDASetMaxErrTestFails: failures of one step before IDASolve gives up
  // (IDA's defaults 10 and 10).
  int max_convergence_failures = 10;
  int max_error_test_failures = 10;
  // IDASetDeltaCjLSetup: the Jacobian is re-evaluated when c_j = alpha / h has changed by more
  // than this fraction since the last one (IDA's default 0.25; a convergence failure always
  // re-evaluates it before the step is reduced), in [0, 1).
  double jacobian_cj_change = 0.25;
  // Times IDA must step onto exactly (IDASetStopTime), increasing, in (0, time]: the observer
  // sees the committed state there (an output strain, for instance).
  std::vector<double> stop_times;
  // true: the history scheme above. false: what a naive adapter does, Evaluate(t, commit =
  // false) at (u, v) with no restore, so every trial evaluation advances the contributors'
  // history, with the DAE's v as their velocity; wrong, and kept only for the test that shows
  // what it corrupts.
  bool isolate_trials = true;
};

struct IdaStep {
  double t = 0.0;                 // accepted time [s]
  long step = 0;                  // accepted steps so far
  bool at_stop_time = false;      // t is one of the settings' stop_times (or the end)
  bool reinitialised = false;     // this step's commit deleted elements: IDA restarts at t
  std::vector<double> reactions;  // -f per model.constraints entry at t [N] (quasi-static)
};

struct IdaResult {
  long steps = 0;                 // accepted steps
  long residual_evaluations = 0;  // all, the difference-quotient Jacobian's included
  long jacobian_evaluations = 0;
  long newton_iterations = 0;
  long newton_failures = 0;  // nonlinear convergence failures (step retried smaller)
  long error_test_failures = 0;
  long reinitialisations = 0;  // IDAReInit after a step that deleted elements (see above)
  long deleted_elements = 0;   // over all solid groups at the end (those deleted before t = 0 too)
  int last_order = 0;
  double last_step = 0.0;                         // [s]
  double residual = 0.0;                          // max |m v' - f| at the last accepted state [N]
  std::vector<double> reactions;                  // per model.constraints entry at the end [N]
  int unknowns = 0;                               // size of y (2 per free DOF)
  int bandwidth = 0;                              // half-bandwidth of dF/dy
  double rtol = 0.0, atol_u = 0.0, atol_v = 0.0;  // as used (atol_v 0: not tested)
  double wall_seconds = 0.0;
};

// Integrates from the model's current state at t = 0 to settings.time, calling on_step (if set)
// after every accepted step with the committed state in the model. Leaves the model at the end
// state (nodes.u, nodes.v = the DAE's v; history committed there). Throws Error as above, and for
// bad settings (naming the setting, its value and the allowed range).
IdaResult SolveIda(Model& model, const IdaSettings& settings,
                   const std::function<void(const IdaStep&)>& on_step = {});

}  // namespace stitchsim

#endif  // STITCHSIM_VERIFICATION_IMPLICIT_IDA_QUASISTATIC_H_
