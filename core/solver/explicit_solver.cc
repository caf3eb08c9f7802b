#include "core/solver/explicit_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/base/error.h"
#include "core/base/memory.h"
#include "core/solver/operator.h"

namespace stitchsim {

const char* ToString(RunStatus s) {
  switch (s) {
    case RunStatus::kCompleted:
      return "completed";
    case RunStatus::kUnstable:
      return "unstable";
    case RunStatus::kNonFinite:
      return "non-finite";
    case RunStatus::kStepLimit:
      return "step-limit";
    case RunStatus::kEnergyBalance:
      return "energy-balance";
    case RunStatus::kInverted:
      return "inverted";
    case RunStatus::kInterrupted:
      return "interrupted";
  }
  return "?";
}

ExplicitSolver::ExplicitSolver(Model& model, ExplicitSettings settings)
    : model_(model), settings_(std::move(settings)), op_(model) {
  if (!(settings_.duration > 0.0) || !std::isfinite(settings_.duration))
    throw Error("duration = " + std::to_string(settings_.duration) + " s: must be > 0");
  if (!(settings_.safety_factor > 0.0) || !std::isfinite(settings_.safety_factor))
    throw Error("safety_factor = " + std::to_string(settings_.safety_factor) + ": must be > 0");
  if (settings_.dt_update_interval < 1) throw Error("dt_update_interval must be >= 1");
  if (!(settings_.energy_guard > 0.0)) throw Error("energy_guard must be > 0");
  if (settings_.threads < 0)
    throw Error("threads = " + std::to_string(settings_.threads) +
                ": must be >= 1, or 0 for every hardware thread");
  if (StepPool::Resolve(settings_.threads) > 1)
    pool_ = std::make_unique<StepPool>(settings_.threads);
  op_.set_pool(pool_.get());  // null: one thread (also for a contributor an earlier solver had)
  for (const ConstrainedDof& c : model_.constraints)
    if (c.dof < 0 || c.dof > 2 || c.node < 0 || c.node >= static_cast<int>(model_.nodes.size()))
      throw Error("constraint on node " + std::to_string(c.node) + " dof " + std::to_string(c.dof) +
                  ": out of range");
}

ExplicitSolver::~ExplicitSolver() { op_.set_pool(nullptr); }

double ExplicitSolver::StableTimeIncrement(RunResult* r) const {
  double dt = std::numeric_limits<double>::infinity();
  auto consider = [&](const auto& group, const StableIncrement& s) {
    if (s.dt < dt) {
      dt = s.dt;
      if (r) {
        r->critical_element = group.name() + "[" + std::to_string(s.element) + "]";
        r->critical_dt = s.dt;
      }
    }
  };
  for (const TrussGroup& g : model_.trusses) consider(g, g.ComputeStableIncrement(model_.nodes));
  for (const AxisymQuadGroup& g : model_.axisym)
    consider(g, g.ComputeStableIncrement(model_.nodes, pool_.get()));
  for (const HexGroup& g : model_.hex) consider(g, g.ComputeStableIncrement(model_.nodes));
  for (const auto& c : model_.contributors) {
    const double dc = c->StableIncrement(model_);
    if (dc < dt) {
      dt = dc;
      if (r) {
        r->critical_element = c->name();
        r->critical_dt = dc;
      }
    }
  }
  return settings_.safety_factor * dt;
}

void ExplicitSolver::StartVelocities(double dt_next) {
  // v_(-1/2) = v_0 - dt_1/2 a_0, so that the first regular update gives v_(1/2) = v_0 + dt_1/2 a_0
  // and v at t_0 (the average) is v_0.
  Nodes& n = model_.nodes;
  std::vector<double> constrained_v0;
  for (const ConstrainedDof& c : model_.constraints) constrained_v0.push_back(n.v[c.dof][c.node]);
  const double alpha = model_.damping_alpha;
  for (int d = 0; d < 3; ++d) {
    const double g = model_.gravity[d];
    for (std::size_t i = 0; i < n.size(); ++i) {
      const double a = n.f[d][i] * n.inv_mass[i] + g - alpha * n.v[d][i];
      n.v[d][i] -= 0.5 * dt_next * a;
    }
  }
  // Constrained DOFs keep v_0: ApplyConstraints imposes their motion.
  for (std::size_t k = 0; k < model_.constraints.size(); ++k)
    n.v[model_.constraints[k].dof][model_.constraints[k].node] = constrained_v0[k];
}

double ExplicitSolver::ApplyConstraints(double t, double dt_avg, double half_prev, double dt_next) {
  Nodes& n = model_.nodes;
  const double alpha = model_.damping_alpha;
  double power = 0.0;
  reactions_.resize(model_.constraints.size());
  for (std::size_t k = 0; k < model_.constraints.size(); ++k) {
    const ConstrainedDof& c = model_.constraints[k];
    const int i = c.node, d = c.dof;
    double v_target = 0.0;
    if (c.prescribed)
      v_target = c.magnitude * (c.amplitude.Value(t + dt_next) - c.amplitude.Value(t)) / dt_next;
    const double vm = n.v[d][i];
    const double a_req = (v_target - vm) / dt_avg;
    const double m = n.mass[i];
    const double f_free = n.f[d][i] + m * (model_.gravity[d] - alpha * vm);
    const double r = m * a_req - f_free;
    n.f[d][i] += r;
    reactions_[k] = r;
    power += r * (vm + half_prev * a_req);
  }
  return power;
}

void ExplicitSolver::EnforceConstrainedPositions(double t_next) {
  Nodes& n = model_.nodes;
  for (const ConstrainedDof& c : model_.constraints) {
    const double a1 = c.prescribed ? c.amplitude.Value(t_next) : 0.0;
    n.u[c.dof][c.node] = c.u_initial + c.magnitude * a1;
  }
}

double ExplicitSolver::LoadPower(double half_prev) const {
  // v_n at a loaded node, from the same formula the update uses.
  const Nodes& n = model_.nodes;
  double p = 0.0;
  for (std::size_t k = 0; k < model_.loads.size(); ++k) {
    const int i = model_.loads[k].node;
    for (int d = 0; d < 3; ++d) {
      const double vm = n.v[d][i];
      const double a = n.f[d][i] * n.inv_mass[i] + model_.gravity[d] - model_.damping_alpha * vm;
      p += op_.load_forces()[k][d] * (vm + half_prev * a);
    }
  }
  return p;
}

namespace {

// The fused node pass for one component. kOutput: keep u_n (the observer needs it) and store
// v_n in vo instead of advancing the positions.
template <bool kOutput>
void UpdateComponent(std::size_t count, const double* __restrict m, const double* __restrict im,
                     const double* __restrict f, double* __restrict v, double* __restrict u,
                     double* __restrict vo, double g, double alpha, double dt_avg, double half_prev,
                     double dt_next, double* ke2, double* pg, double* pd, double* ma2) {
  double k = 0.0, wg = 0.0, wd = 0.0, q = 0.0;
#pragma omp simd reduction(+ : k, wg, wd, q)
  for (std::size_t i = 0; i < count; ++i) {
    const double vm = v[i];
    const double a = f[i] * im[i] + g - alpha * vm;
    const double vp = vm + dt_avg * a;
    const double vn = vm + half_prev * a;
    k += m[i] * vn * vn;
    wg += m[i] * g * vn;
    wd += alpha * m[i] * vm * vn;
    q += m[i] * a * a;
    v[i] = vp;
    if constexpr (kOutput)
      vo[i] = vn;
    else
      u[i] += dt_next * vp;
  }
  *ke2 += k;
  *pg += wg;
  *pd += wd;
  *ma2 += q;
}

// The node loops run over pieces of kNodePiece nodes (fixed by the model's size), each piece's
// sums in its own slots, added in piece order: the same bits on any number of threads, and for
// a model of one piece the same as a single pass.
constexpr std::size_t kNodePiece = 8192;

int NodePieces(std::size_t nodes) {
  return static_cast<int>(std::max<std::size_t>(1, (nodes + kNodePiece - 1) / kNodePiece));
}

}  // namespace

void ExplicitSolver::UpdateNodes(double dt_avg, double half_prev, double dt_next,
                                 bool advance_positions, double* kinetic2, double* gravity_power,
                                 double* damping_power, double* mass_accel2) {
  Nodes& n = model_.nodes;
  const int pieces = NodePieces(n.size());
  node_sums_.assign(12 * static_cast<std::size_t>(pieces), 0.0);
  auto* pass = advance_positions ? &UpdateComponent<false> : &UpdateComponent<true>;
  auto piece = [&](int k) {
    const std::size_t lo = k * kNodePiece, hi = std::min(n.size(), lo + kNodePiece);
    for (int d = 0; d < 3; ++d) {
      double* sums = &node_sums_[12 * static_cast<std::size_t>(k) + 4 * d];
      pass(hi - lo, n.mass.data() + lo, n.inv_mass.data() + lo, n.f[d].data() + lo,
           n.v[d].data() + lo, n.u[d].data() + lo, v_output_[d].data() + lo, model_.gravity[d],
           model_.damping_alpha, dt_avg, half_prev, dt_next, &sums[0], &sums[1], &sums[2],
           &sums[3]);
    }
  };
  if (pool_)
    pool_->Run(pieces, piece);
  else
    for (int k = 0; k < pieces; ++k) piece(k);
  // Per component the pieces in order, then the components, as one pass over each component.
  *kinetic2 = *gravity_power = *damping_power = *mass_accel2 = 0.0;
  for (int d = 0; d < 3; ++d) {
    double sum[4] = {0.0, 0.0, 0.0, 0.0};
    for (int k = 0; k < pieces; ++k)
      for (int q = 0; q < 4; ++q)
        sum[q] += node_sums_[12 * static_cast<std::size_t>(k) + 4 * d + q];
    *kinetic2 += sum[0];
    *gravity_power += sum[1];
    *damping_power += sum[2];
    *mass_accel2 += sum[3];
  }
}

void ExplicitSolver::AdvancePositions(double dt_next) {
  Nodes& n = model_.nodes;
  auto piece = [&](int k) {
    const std::size_t lo = k * kNodePiece, hi = std::min(n.size(), lo + kNodePiece);
    for (int d = 0; d < 3; ++d) {
      double* __restrict u = n.u[d].data();
      const double* __restrict v = n.v[d].data();
#pragma omp simd
      for (std::size_t i = lo; i < hi; ++i) u[i] += dt_next * v[i];
    }
  };
  const int pieces = NodePieces(n.size());
  if (pool_)
    pool_->Run(pieces, piece);
  else
    for (int k = 0; k < pieces; ++k) piece(k);
}

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kGuardLag = 5;  // steps per span of the guard's growth test (see GuardStops)

}  // namespace

// What Run carries from one step to the next.
struct ExplicitSolver::RunState {
  Clock::time_point wall_start, last_progress;
  double t_end = 0.0;
  double t = 0.0, dt_prev = 0.0, dt_next = 0.0;
  double next_output = 0.0;
  long step = 0;
  EnergyLedger L;
  double e0 = 0.0;  // E_total at t = 0
  double p_ext_prev = 0.0, p_vis_prev = 0.0;
  double solver_work = 0.0;            // of loads, gravity and constrained DOFs [J]
  double solver_viscous = 0.0;         // of mass-proportional damping [J]
  double max_abs_balance_error = 0.0;  // [J]
  // |balance error| of the last 2 kGuardLag steps: step m is in slot (m + kGuardLag) mod 10, so
  // at step n slot n mod 10 holds step n - 5 and slot (n + 5) mod 10 step n - 10.
  double err_history[2 * kGuardLag] = {};
  // The integrator's energy uncertainty (RunResult::integrator_energy): its largest value so far,
  // and the same as it was 2 kGuardLag steps ago, in the same slots as err_history. The guard
  // discounts the lagged value, so that an instability, which grows the uncertainty as fast as
  // the balance error, cannot discount its own growth: under the growth the guard looks for
  // (x4 per kGuardLag steps) the lagged value is 16 times below the current one.
  double integrator_max = 0.0;
  // The contributors' contact-onset uncertainty (RunResult::contact_onset_energy), summed.
  double contact_onset = 0.0;
  double integrator_history[2 * kGuardLag] = {};
  std::vector<std::size_t> inversions_seen;
};

// The powers and node sums at t_n that the ledger books.
struct ExplicitSolver::StepPowers {
  double react = 0.0;  // of the constrained DOFs' reactions [W]
  double load = 0.0;   // of the point loads [W]
  double grav = 0.0;   // of gravity [W]
  double damp = 0.0;   // of mass-proportional damping [W]
  double ke2 = 0.0;    // sum m v_n^2
  double ma2 = 0.0;    // sum m a_n^2
};

RunResult ExplicitSolver::Run() {
  RunState s;
  s.wall_start = Clock::now();
  RunResult r;
  BeginRun(&s, &r);
  while (Step(&s, &r)) ReportProgress(&s);
  EndRun(s, &r);
  return r;
}

// Checks the model, records the constrained DOFs' start and the first increment, and sets up
// the state of step 0.
void ExplicitSolver::BeginRun(RunState* s, RunResult* r) {
  Nodes& n = model_.nodes;
  r->threads = pool_ ? pool_->threads() : 1;
  if (n.size() == 0) throw Error("the model has no nodes");
  for (std::size_t i = 0; i < n.size(); ++i)
    if (!(n.mass[i] > 0.0))
      throw Error("node " + std::to_string(i) + " has no mass: every node needs an element");
  if (settings_.safety_factor > 1.0) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "safety_factor = %g > 1: the increment exceeds the element stable limit; the "
                  "energy guard will stop the run if it goes unstable",
                  settings_.safety_factor);
    r->warnings.push_back(buf);
  }
  for (ConstrainedDof& c : model_.constraints) c.u_initial = n.u[c.dof][c.node];
  for (int d = 0; d < 3; ++d) {
    ReserveLarge(v_output_[d], n.size());
    v_output_[d].assign(n.size(), 0.0);
  }

  const double dt_next = StableTimeIncrement(r);
  if (!(dt_next > 0.0) || !std::isfinite(dt_next))
    throw Error("no finite stable increment: the model has no elements");
  r->dt_initial = dt_next;
  r->dt_min = r->dt_max = dt_next;
  s->dt_next = dt_next;

  s->inversions_seen.assign(model_.axisym.size() + model_.hex.size(), 0);
  for (std::size_t g = 0; g < model_.axisym.size(); ++g)
    s->inversions_seen[g] = model_.axisym[g].inversions().size();
  for (std::size_t g = 0; g < model_.hex.size(); ++g)
    s->inversions_seen[model_.axisym.size() + g] = model_.hex[g].inversions().size();
  s->last_progress = s->wall_start;
  s->t_end = settings_.duration;
}

// Step n at t_n: forces, velocity update, ledger, output and the stop tests, then the advance
// to t_(n+1). Returns false when the run stops at t_n.
bool ExplicitSolver::Step(RunState* s, RunResult* r) {
  const bool interrupted = settings_.stop && settings_.stop->load(std::memory_order_relaxed);
  const bool last = interrupted || s->t >= s->t_end * (1.0 - 1e-14);
  if (last) s->dt_next = s->dt_prev;  // the final "update" only yields v_n for the ledger
  if (!last && s->t + s->dt_next > s->t_end) s->dt_next = s->t_end - s->t;

  const SemiDiscreteOperator::Energies e = op_.Assemble(s->t);
  ReportInversions(s->step, s->t, &s->inversions_seen, r);
  if (r->status == RunStatus::kInverted) return false;  // outputs so far stay valid
  const bool first = s->step == 0;
  const bool output = first || last || (settings_.output_interval > 0.0 && s->t >= s->next_output);
  StepPowers p;
  UpdateVelocities(first, output, s, &p);
  BookLedger(e, p, first, s, r);
  if (output) Output(last, s);
  // The state has advanced past t_n: the last output written stays the last valid one.
  if (GuardStops(s, r)) return false;
  if (RunEnds(interrupted, last, *s, r)) return false;
  AdvanceTime(output, s, r);
  return true;
}

// The velocities to v_(n+1/2) with the constraints and loads applied, the positions to u_(n+1)
// unless output (the observer needs u_n), and the powers and node sums at t_n into p.
void ExplicitSolver::UpdateVelocities(bool first, bool output, RunState* s, StepPowers* p) {
  const double dt_next = s->dt_next, dt_prev = s->dt_prev;
  if (first) StartVelocities(dt_next);
  const double dt_avg = first ? dt_next : 0.5 * (dt_prev + dt_next);
  // v_n = v_(n-1/2) + dt_n/2 a_n, the velocity at t_n also when the increment changes.
  const double half_prev = 0.5 * (first ? dt_next : dt_prev);
  p->react = ApplyConstraints(s->t, dt_avg, half_prev, dt_next);
  p->load = LoadPower(half_prev);
  UpdateNodes(dt_avg, half_prev, dt_next, !output, &p->ke2, &p->grav, &p->damp, &p->ma2);
  // The integrator's energy uncertainty at t_n: E_KE(v_n) - 1/2 v_(n-1/2).M v_(n+1/2) =
  // (dt^2 / 8) sum m a^2 at a constant increment (v_(n -+ 1/2) = v_n -+ dt/2 a_n).
  s->integrator_max = std::max(s->integrator_max, 0.5 * half_prev * half_prev * p->ma2);
}

// The energy ledger at t_n: the work and dissipation integrated by the trapezoidal rule, the
// balance error and the largest energies.
void ExplicitSolver::BookLedger(const SemiDiscreteOperator::Energies& e, const StepPowers& p,
                                bool first, RunState* s, RunResult* r) const {
  EnergyLedger& L = s->L;
  const double p_ext = p.react + p.load + p.grav;
  if (!first) {
    s->solver_work += 0.5 * s->dt_prev * (s->p_ext_prev + p_ext);
    s->solver_viscous += 0.5 * s->dt_prev * (s->p_vis_prev + p.damp);
  }
  s->p_ext_prev = p_ext;
  s->p_vis_prev = p.damp;
  L.internal = e.internal;
  L.artificial = e.artificial;
  L.eroded = e.eroded;
  L.contact = e.contributor;
  L.kinetic = 0.5 * p.ke2;
  L.frictional = 0.0;
  double contributor_work = 0.0;
  double contributor_viscous = 0.0;
  s->contact_onset = 0.0;
  for (const auto& c : model_.contributors) {
    s->contact_onset += c->ContactOnsetEnergy();
    L.frictional += c->DissipatedEnergy();
    contributor_viscous += c->ViscousEnergy();
    contributor_work += c->ExternalWork();
  }
  L.viscous = s->solver_viscous + contributor_viscous + e.viscous;
  L.external_work = s->solver_work + contributor_work;
  L.total = L.internal + L.kinetic + L.viscous + L.frictional + L.contact + L.artificial -
            L.external_work;
  if (first) s->e0 = L.total;
  L.balance_error = L.total - s->e0;
  L.largest = std::max({L.largest, std::abs(L.internal), L.kinetic, std::abs(L.viscous),
                        std::abs(L.frictional), std::abs(L.contact), std::abs(L.artificial),
                        std::abs(L.external_work)});
  s->max_abs_balance_error = std::max(s->max_abs_balance_error, std::abs(L.balance_error));
  if (s->t >= 0.5 * s->t_end && L.internal > 0.0)
    r->kinetic_over_internal_late = std::max(r->kinetic_over_internal_late, L.kinetic / L.internal);
}

// Calls the observers at t_n and schedules the next output.
void ExplicitSolver::Output(bool last, RunState* s) {
  StepInfo info{s->step, s->t, s->dt_next, &s->L, &reactions_, &v_output_, last};
  for (auto& obs : observers_) obs(info);
  if (settings_.output_interval > 0.0) {
    s->next_output += settings_.output_interval;
    if (s->next_output <= s->t) s->next_output = s->t + settings_.output_interval;
  }
}

// Guard: a non-finite state, or a balance error above the guard that grows geometrically:
// more than 4 times over each of the last two spans of kGuardLag steps. An instability does
// (its energy grows at least x1.7 a step once dt is 1 % above the limit), while the start of
// a ramp from rest, or the first touch of a contact, gives a large relative error on tiny
// energies once, which is not mistaken for one. (An instability too slow for this, under
// x1.3 a step, still ends in a non-finite state, which stops the run.) Records step n's error
// in the history; returns true (with r's status and message set) when the run stops.
bool ExplicitSolver::GuardStops(RunState* s, RunResult* r) const {
  const EnergyLedger& L = s->L;
  const long step = s->step;
  const double err = std::abs(L.balance_error);
  const double err_5 = s->err_history[step % (2 * kGuardLag)];
  const double err_10 = s->err_history[(step + kGuardLag) % (2 * kGuardLag)];
  const double integrator_10 = s->integrator_history[(step + kGuardLag) % (2 * kGuardLag)];
  s->err_history[(step + kGuardLag) % (2 * kGuardLag)] = err;
  s->integrator_history[(step + kGuardLag) % (2 * kGuardLag)] = s->integrator_max;
  // The contact onsets' uncertainty is booked in the step whose error it bounds: not lagged.
  const double allowance = integrator_10 + s->contact_onset;
  const double rel = L.largest > 0.0 ? std::max(0.0, err - allowance) / L.largest : 0.0;
  if (!std::isfinite(L.kinetic) || !std::isfinite(L.internal) || !std::isfinite(L.total)) {
    r->status = RunStatus::kNonFinite;
  } else if (settings_.guard_enabled && rel > settings_.energy_guard && err_10 > 0.0 &&
             err_5 > 4.0 * err_10 && err > 4.0 * err_5) {
    r->status = RunStatus::kUnstable;
  }
  if (r->status == RunStatus::kCompleted) return false;
  char buf[600];
  std::snprintf(
      buf, sizeof buf,
      "%s at step %ld, t = %.6e s: energy balance error %.3e of the largest energy "
      "%.3e J (guard %.3g, beyond the integrator's own %.3e J, contact onsets included); dt = "
      "%.4e s = %.3g x "
      "the smallest element limit %.4e s of element %s",
      r->status == RunStatus::kNonFinite ? "non-finite energy (NaN or Inf)"
                                         : "energy balance error grew past the guard",
      step, s->t, L.relative_error(), L.largest, settings_.energy_guard, integrator_10, s->dt_prev,
      settings_.safety_factor, r->critical_dt, r->critical_element.c_str());
  r->message = buf;
  return true;
}

// The run ends at t_n when interrupted, at its last step, or at the step limit (setting r's
// status and message).
bool ExplicitSolver::RunEnds(bool interrupted, bool last, const RunState& s, RunResult* r) const {
  if (interrupted) {
    r->status = RunStatus::kInterrupted;
    char buf[160];
    std::snprintf(buf, sizeof buf, "interrupted at step %ld, t = %.6e s", s.step, s.t);
    r->message = buf;
    return true;
  }
  if (last) return true;
  if (settings_.max_steps > 0 && s.step + 1 >= settings_.max_steps) {
    r->status = RunStatus::kStepLimit;
    r->message = "stopped at the step limit " + std::to_string(settings_.max_steps);
    return true;
  }
  return false;
}

// The positions to u_(n+1) (if the node pass kept u_n), the time to t_(n+1), and every
// dt_update_interval steps a new stable increment.
void ExplicitSolver::AdvanceTime(bool output, RunState* s, RunResult* r) {
  if (output) AdvancePositions(s->dt_next);
  EnforceConstrainedPositions(s->t + s->dt_next);
  s->t += s->dt_next;
  s->dt_prev = s->dt_next;
  ++s->step;
  if (s->step % settings_.dt_update_interval == 0) {
    s->dt_next = StableTimeIncrement(r);
    r->dt_min = std::min(r->dt_min, s->dt_next);
    r->dt_max = std::max(r->dt_max, s->dt_next);
  }
}

// Every 1024 steps, at most every progress_seconds of wall time: the progress line.
void ExplicitSolver::ReportProgress(RunState* s) const {
  if (!settings_.progress || (s->step & 1023) != 0) return;
  const auto now = Clock::now();
  if (!(std::chrono::duration<double>(now - s->last_progress).count() >=
        settings_.progress_seconds))
    return;
  s->last_progress = now;
  const double t = s->t, t_end = s->t_end;
  const double wall = std::chrono::duration<double>(now - s->wall_start).count();
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "step %ld  t = %.4e s (%.1f %%)  dt = %.3e s  balance %.2e  wall %.1f s, "
                "about %.0f s to go",
                s->step, t, 100.0 * t / t_end, s->dt_prev, s->L.relative_error(), wall,
                wall * (t_end - t) / std::max(t, 1e-300));
  settings_.progress(buf);
}

// The result: v at t_end, the final energy balance check, and the run's totals.
void ExplicitSolver::EndRun(const RunState& s, RunResult* r) {
  const EnergyLedger& L = s.L;
  Nodes& n = model_.nodes;
  if (r->status == RunStatus::kCompleted)
    for (int d = 0; d < 3; ++d) n.v[d] = v_output_[d];  // leave v at t_end, not the half step
  r->integrator_energy = s.integrator_max;
  r->contact_onset_energy = s.contact_onset;
  const double allowance = s.integrator_max + s.contact_onset;
  if (r->status == RunStatus::kCompleted && settings_.guard_enabled &&
      std::abs(L.balance_error) - allowance > settings_.energy_guard * L.largest) {
    // The growth test in GuardStops stops fast instabilities; this catches what it lets through.
    char buf[500];
    std::snprintf(buf, sizeof buf,
                  "reached t = %.6e s, but the final energy balance error is %.3e of the largest "
                  "energy %.3e J (guard %.3g, beyond the integrator's own %.3e J, contact onsets "
                  "included): energy was "
                  "created or lost (an instability slower than the growth test, or a force whose "
                  "work is not booked); do not trust the result",
                  s.t, L.relative_error(), L.largest, settings_.energy_guard, allowance);
    r->status = RunStatus::kEnergyBalance;
    r->message = buf;
  }
  r->steps = s.step;
  r->end_time = s.t;
  r->ledger = L;
  // Against the largest energy of the whole run, not of the run so far: a step's error over the
  // energies reached by then reads large in the first steps of a contact or a ramp (measured:
  // 44 % at the first touch of a needle run, 5e-10 J over 1e-9 J), which says nothing of the run.
  r->max_relative_error = L.largest > 0.0 ? s.max_abs_balance_error / L.largest : 0.0;
  r->wall_seconds = std::chrono::duration<double>(Clock::now() - s.wall_start).count();
}

}  // namespace stitchsim
