#ifndef STITCHSIM_CORE_SOLVER_EXPLICIT_SOLVER_H_
#define STITCHSIM_CORE_SOLVER_EXPLICIT_SOLVER_H_

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/base/step_pool.h"
#include "core/model/model.h"
#include "core/solver/energy.h"
#include "core/solver/operator.h"

namespace stitchsim {

// Central-difference integration of M a = f_ext - f_int with lumped mass (ABAQUS/Explicit):
//   v_(n+1/2) = v_(n-1/2) + (dt_n + dt_(n+1))/2 a_n,   u_(n+1) = u_n + dt_(n+1) v_(n+1/2),
//   a_n = M^-1 (f_ext - f_int)(t_n, u_n) + g - alpha v_(n-1/2),
// started with v_(1/2) = v_0 + dt_1/2 a_0. The increment is safety_factor times the smallest
// element estimate (see TrussGroup, AxisymQuadGroup), recomputed every dt_update_interval steps.
// Solid groups commit their stress update once per step (at t_n, in Assemble).
struct ExplicitSettings {
  double duration = 0.0;         // simulated time [s], > 0
  double safety_factor = 0.9;    // dt = safety_factor * min_e dt_e; > 1 allowed with a warning
  int dt_update_interval = 100;  // steps between recomputations of the stable increment
  double energy_guard = 0.05;    // stop when |balance error| > energy_guard * largest energy
                                 // and still growing (see Run)
  bool guard_enabled = true;     // false: run on through instability (tests of the guard only)
  double output_interval = 0.0;  // [s] between observer calls; 0 = only first and last step
  long max_steps = 0;            // stop after this many steps; 0 = no limit
  // When set and true (a signal handler sets it), the run ends at the current step: that step
  // is output (an observer call with final = true) and the status is kInterrupted.
  const std::atomic<bool>* stop = nullptr;
  // Called on a long run about every progress_seconds of wall time.
  std::function<void(const std::string&)> progress;
  double progress_seconds = 2.0;
  // Threads of the step (core/base/step_pool.h): 1 = the calling thread alone, 0 = every
  // hardware thread. The loops that run on them (truss forces, the node update) are cut into
  // pieces fixed by the model, never by this number, so results are the same bit for bit for
  // any value; a model smaller than one piece runs on the caller whatever it is.
  int threads = 1;
};

// kEnergyBalance: the run reached its end, but its final energy balance error is above the guard
// (energy created or lost more slowly than the growth test catches, or a force whose work is not
// booked): the state is valid at t_end, the result is not to be trusted.
// kInverted: an element inverted whose material cannot fail (so it cannot be deleted): the run
// stops at that step, with the element, step, time and position in the message.
// kInterrupted: ExplicitSettings::stop was raised; the state at that step is output.
enum class RunStatus {
  kCompleted,
  kUnstable,
  kNonFinite,
  kStepLimit,
  kEnergyBalance,
  kInverted,
  kInterrupted
};

// What the solver hands an observer at an output time t_n: model.nodes.u holds u_n while the
// observer runs; the velocity at t_n (not the half step in nodes.v) is in *velocity.
struct StepInfo {
  long step = 0;
  double time = 0.0;  // [s]
  double dt = 0.0;    // increment about to be taken [s]
  const EnergyLedger* ledger = nullptr;
  // Reaction force of every model.constraints entry at t_n [N].
  const std::vector<double>* reactions = nullptr;
  const std::array<std::vector<double>, 3>* velocity = nullptr;  // v_n [m/s]
  bool final = false;
};

struct RunResult {
  RunStatus status = RunStatus::kCompleted;
  std::string message;  // why the run stopped, when it did not complete
  std::vector<std::string> warnings;
  long steps = 0;
  double end_time = 0.0;    // [s]
  double dt_initial = 0.0;  // first increment [s]
  // Smallest and largest stable increment chosen [s] (a last step shortened to end exactly at
  // the duration is not counted).
  double dt_min = 0.0, dt_max = 0.0;
  std::string critical_element;  // "<group>[<element>]" with the smallest dt_e
  double critical_dt = 0.0;      // its dt_e [s]
  EnergyLedger ledger;           // at end_time
  // Largest |balance error| over the run / the largest energy of the run (the final ledger's
  // `largest`), so that the first steps' errors on tiny energies do not dominate it.
  double max_relative_error = 0.0;
  // The integrator's own energy uncertainty: the largest over the run of (dt^2 / 8) sum m a^2,
  // the gap between the ledger's E_KE at t_n and the energy central differences conserve,
  // 1/2 v_(n-1/2).M v_(n+1/2) [J]. For a linear model at a constant increment it bounds
  // the balance error exactly; in general it is the leading term's size. The guard and the
  // final check count only the balance error beyond it (see ExplicitSolver::Run).
  double integrator_energy = 0.0;
  // The contacts' onset uncertainty at the end (ForceContributor::ContactOnsetEnergy, summed)
  // [J]: a penalty force that switches on (or off) within a step does work over the step's
  // whole approach (ContactForce::onset). The guard and the final check allow it beside the
  // above.
  double contact_onset_energy = 0.0;
  // Largest E_KE / E_I over the second half of the run (the quasi-static check).
  double kinetic_over_internal_late = 0.0;
  double wall_seconds = 0.0;
  int threads = 1;  // threads the step ran on (ExplicitSettings::threads resolved)
};

class ExplicitSolver {
 public:
  ExplicitSolver(Model& model, ExplicitSettings settings);
  // Takes its threads back from the model's contributors.
  ~ExplicitSolver();
  ExplicitSolver(const ExplicitSolver&) = delete;
  ExplicitSolver& operator=(const ExplicitSolver&) = delete;

  void AddObserver(std::function<void(const StepInfo&)> f) { observers_.push_back(std::move(f)); }

  // Integrates from t = 0 (the state in the model) to settings.duration, or until the guard
  // stops it. Observers see t = 0, every output interval, and the last step taken.
  RunResult Run();

  // safety_factor * smallest element (and contributor) increment for the current state [s];
  // fills result.critical_* with the element that sets it.
  double StableTimeIncrement(RunResult* result) const;

 private:
  struct RunState;
  struct StepPowers;
  // The stages of Run (see the .cc).
  void BeginRun(RunState* s, RunResult* r);
  bool Step(RunState* s, RunResult* r);
  void UpdateVelocities(bool first, bool output, RunState* s, StepPowers* p);
  void BookLedger(const SemiDiscreteOperator::Energies& e, const StepPowers& p, bool first,
                  RunState* s, RunResult* r) const;
  void Output(bool last, RunState* s);
  bool GuardStops(RunState* s, RunResult* r) const;
  bool RunEnds(bool interrupted, bool last, const RunState& s, RunResult* r) const;
  void AdvanceTime(bool output, RunState* s, RunResult* r);
  void ReportProgress(RunState* s) const;
  void EndRun(const RunState& s, RunResult* r);

  // One fused pass over the nodes: velocity update, kinetic energy and the powers of gravity
  // and damping; positions advance by dt_next unless advance_positions is false.
  void UpdateNodes(double dt_avg, double half_prev, double dt_next, bool advance_positions,
                   double* kinetic2, double* gravity_power, double* damping_power,
                   double* mass_accel2);
  void AdvancePositions(double dt_next);
  // Constrained DOFs: sets nodes.f so the update gives the prescribed motion, stores the
  // reactions and returns their power R . v_n.
  double ApplyConstraints(double t, double dt_avg, double half_prev, double dt_next);
  void EnforceConstrainedPositions(double t_next);
  double LoadPower(double half_prev) const;
  void StartVelocities(double dt_next);
  // Solid elements that inverted since the last call: a deleted one becomes a warning in r, one
  // that cannot be deleted sets r's status to kInverted (the run stops) with a message naming
  // it, the step, the time and its position.
  void ReportInversions(long step, double t, std::vector<std::size_t>* seen, RunResult* r) const;

  Model& model_;
  ExplicitSettings settings_;
  SemiDiscreteOperator op_;
  std::unique_ptr<StepPool> pool_;  // null: one thread
  std::vector<double> node_sums_;   // UpdateNodes: 4 sums per component and node piece
  std::vector<std::function<void(const StepInfo&)>> observers_;
  std::vector<double> reactions_;
  std::array<std::vector<double>, 3> v_output_;  // v_n at output steps
};

const char* ToString(RunStatus s);

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_SOLVER_EXPLICIT_SOLVER_H_
