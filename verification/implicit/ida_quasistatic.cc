#include "verification/implicit/ida_quasistatic.h"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include "core/base/error.h"
#include "core/contact/fibre.h"
#include "core/contact/rigid.h"
#include "core/contact/solid.h"
#include "core/solver/operator.h"
#include "verification/implicit/static_problem.h"
#include "verification/implicit/sundials_util.h"

namespace stitchsim {

namespace {

// A copy of every contributor's history (its whole object: the contact types are plain values
// with shared, immutable surfaces), restored before each trial evaluation and retaken after
// each accepted step.
class ContributorHistory {
 public:
  explicit ContributorHistory(Model& model) {
    for (const auto& c : model.contributors)
      if (!Bind<RigidContact>(c.get()) && !Bind<SolidNodeContact>(c.get()) &&
          !Bind<FibreContact>(c.get()))
        throw Error("IDA quasi-static solve: contributor '" + c->name() +
                    "' is of a type whose history cannot be saved and restored between trial "
                    "evaluations (supported: RigidContact, SolidNodeContact, FibreContact)");
  }
  void Save() {
    for (auto& f : save_) f();
  }
  void Restore() {
    for (auto& f : restore_) f();
  }

 private:
  template <class T>
  bool Bind(ForceContributor* c) {
    T* live = dynamic_cast<T*>(c);
    if (live == nullptr) return false;
    auto saved = std::make_shared<T>(*live);
    save_.push_back([live, saved] { *saved = *live; });
    restore_.push_back([live, saved] { *live = *saved; });
    return true;
  }
  std::vector<std::function<void()>> save_, restore_;
};

struct UserData {
  Model* model = nullptr;
  StaticProblem* problem = nullptr;
  SemiDiscreteOperator* op = nullptr;
  ContributorHistory* history = nullptr;
  bool isolate = true;
  std::vector<double> mass;                        // per free DOF [kg]
  std::vector<double> x, f;                        // free u [m], free f [N] (scratch)
  std::array<std::vector<double>, 3> u_committed;  // every node's u at t_committed [m]
  double t_committed = 0.0;
  long calls = 0;
  // The last residual evaluation, for messages.
  double last_t = 0.0, last_fv = 0.0, last_fu = 0.0;
  int last_worst = 0;
  std::string last_message;  // IDA's last error text
};

// Writes (t, u of y) into the model, evaluates the operator (see the header for the velocity
// the contributors see) and stores the free DOFs' f in d.f. false: a force is not finite.
bool EvaluateAt(UserData& d, double t, const double* y, bool commit) {
  if (d.isolate) d.history->Restore();
  const int n = d.problem->size();
  for (int k = 0; k < n; ++k) d.x[k] = y[2 * k];
  d.problem->SetState(t, d.x.data());  // constrained DOFs from their prescription; v = 0
  Nodes& nd = d.model->nodes;
  if (d.isolate) {
    const double dt = t - d.t_committed;
    if (dt > 0.0)
      for (int c = 0; c < 3; ++c)
        for (std::size_t i = 0; i < nd.size(); ++i)
          nd.v[c][i] = (nd.u[c][i] - d.u_committed[c][i]) / dt;
  } else {
    for (int k = 0; k < n; ++k) nd.v[d.problem->dof_of(k)][d.problem->node_of(k)] = y[2 * k + 1];
  }
  d.op->Evaluate(t, commit);
  bool finite = true;
  const double alpha = d.model->damping_alpha;
  for (int k = 0; k < n; ++k) {
    const int i = d.problem->node_of(k), c = d.problem->dof_of(k);
    d.f[k] = nd.f[c][i];
    if (d.isolate) d.f[k] -= alpha * d.mass[k] * (y[2 * k + 1] - nd.v[c][i]);
    finite = finite && std::isfinite(d.f[k]);
  }
  return finite;
}

int ResidualFn(sunrealtype t, N_Vector yv, N_Vector ypv, N_Vector rv, void* user) {
  auto& d = *static_cast<UserData*>(user);
  ++d.calls;
  const double* y = N_VGetArrayPointer(yv);
  const double* yp = N_VGetArrayPointer(ypv);
  double* r = N_VGetArrayPointer(rv);
  const bool finite = EvaluateAt(d, t, y, /*commit=*/false);
  d.last_t = t;
  d.last_fv = d.last_fu = 0.0;
  d.last_worst = 0;
  for (int k = 0; k < d.problem->size(); ++k) {
    r[2 * k] = yp[2 * k] - y[2 * k + 1];
    r[2 * k + 1] = d.mass[k] * yp[2 * k + 1] - d.f[k];
    d.last_fu = std::max(d.last_fu, std::abs(r[2 * k]));
    if (!(std::abs(r[2 * k + 1]) <= d.last_fv)) {
      d.last_fv = std::abs(r[2 * k + 1]);
      d.last_worst = k;
    }
  }
  // A non-finite force (an inverted element, say) is recoverable: IDA retries a smaller step.
  return finite ? 0 : 1;
}

// Takes the accepted state y(t) as the new history; returns max |m v' - f| there [N].
double Commit(UserData& d, double t, const double* y, const double* yp) {
  EvaluateAt(d, t, y, /*commit=*/true);
  if (d.isolate) d.history->Save();
  Nodes& nd = d.model->nodes;
  for (int c = 0; c < 3; ++c) d.u_committed[c] = nd.u[c];
  d.t_committed = t;
  double worst = 0.0;
  for (int k = 0; k < d.problem->size(); ++k) {
    nd.v[d.problem->dof_of(k)][d.problem->node_of(k)] = y[2 * k + 1];
    if (yp != nullptr) worst = std::max(worst, std::abs(d.mass[k] * yp[2 * k + 1] - d.f[k]));
  }
  return worst;
}

// Deleted elements over every solid group.
long DeletedElements(const Model& m) {
  long n = 0;
  for (const AxisymQuadGroup& g : m.axisym) n += g.num_deleted();
  return n;
}

// The consistent derivative at the committed state y(t) for the element set after the commit
// (see the header: u' = v, v' = f(t) / m), written into yp; leaves the model as Commit left it
// (contributors' history restored, nodes.v and nodes.f put back).
void ConsistentDerivative(UserData& d, double t, const double* y, double* yp) {
  Nodes& nd = d.model->nodes;
  const std::array<std::vector<double>, 3> v = nd.v, f = nd.f;
  EvaluateAt(d, t, y, /*commit=*/false);  // t = t_committed: the step is empty
  if (d.isolate) d.history->Restore();
  for (int k = 0; k < d.problem->size(); ++k) {
    yp[2 * k] = y[2 * k + 1];
    yp[2 * k + 1] = d.f[k] / d.mass[k];
  }
  nd.v = v;
  nd.f = f;
}

std::string FlagName(long flag) {
  return implicit_util::FlagName(IDAGetReturnFlagName(flag), flag);
}

// Owns every SUNDIALS object of one solve; frees them in reverse order.
struct Sundials {
  SUNContext ctx = nullptr;
  void* ida = nullptr;
  N_Vector y = nullptr, yp = nullptr, atol = nullptr, id = nullptr;
  SUNMatrix jac = nullptr;
  SUNLinearSolver ls = nullptr;
  ~Sundials() {
    if (ida) IDAFree(&ida);
    if (ls) SUNLinSolFree(ls);
    if (jac) SUNMatDestroy(jac);
    if (id) N_VDestroy(id);
    if (atol) N_VDestroy(atol);
    if (yp) N_VDestroy(yp);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

void CheckSettings(const IdaSettings& s) {
  auto bad = [](const std::string& key, double v, const std::string& allowed) {
    throw Error("IDA settings: " + key + " = " + ShowNumber(v) + "; allowed: " + allowed);
  };
  if (!(s.time > 0.0) || !std::isfinite(s.time)) bad("time", s.time, "> 0 [s]");
  if (!(s.rtol > 0.0) || !(s.rtol < 1.0)) bad("rtol", s.rtol, "(0, 1)");
  if (!(s.atol_u >= 0.0)) bad("atol_u", s.atol_u, ">= 0 [m] (0 = automatic)");
  if (!(s.atol_v >= 0.0)) bad("atol_v", s.atol_v, ">= 0 [m/s] (0 = automatic)");
  if (s.max_order < 1 || s.max_order > 5) bad("max_order", s.max_order, "1 .. 5");
  if (!(s.initial_step >= 0.0)) bad("initial_step", s.initial_step, ">= 0 [s] (0 = IDA's)");
  if (!(s.max_step >= 0.0)) bad("max_step", s.max_step, ">= 0 [s] (0 = unlimited)");
  if (!(s.reinit_initial_step >= 0.0))
    bad("reinit_initial_step", s.reinit_initial_step, ">= 0 [s] (0 = the last step's)");
  if (s.max_newton_iterations < 1) bad("max_newton_iterations", s.max_newton_iterations, ">= 1");
  if (!(s.newton_convergence_coefficient > 0.0))
    bad("newton_convergence_coefficient", s.newton_convergence_coefficient, "> 0");
  if (s.max_convergence_failures < 1)
    bad("max_convergence_failures", s.max_convergence_failures, ">= 1");
  if (s.max_error_test_failures < 1)
    bad("max_error_test_failures", s.max_error_test_failures, ">= 1");
  if (!(s.jacobian_cj_change >= 0.0 && s.jacobian_cj_change < 1.0))
    bad("jacobian_cj_change", s.jacobian_cj_change, "[0, 1)");
  if (s.max_steps < 1) bad("max_steps", static_cast<double>(s.max_steps), ">= 1");
  double previous = 0.0;
  for (double t : s.stop_times) {
    if (!(t > previous) || t > s.time)
      bad("stop_times entry", t, "increasing, in (0, time = " + ShowNumber(s.time) + "] [s]");
    previous = t;
  }
}

}  // namespace

IdaResult SolveIda(Model& model, const IdaSettings& settings,
                   const std::function<void(const IdaStep&)>& on_step) {
  const auto start = std::chrono::steady_clock::now();
  CheckSettings(settings);
  StaticProblem problem(model, StaticProblem::Solids::kAllow);
  const int n = problem.size();
  if (n == 0) throw Error("IDA quasi-static solve: the model has no free DOF");
  ContributorHistory history(model);
  SemiDiscreteOperator op(model);

  UserData data;
  data.model = &model;
  data.problem = &problem;
  data.op = &op;
  data.history = &history;
  data.isolate = settings.isolate_trials;
  data.mass.resize(n);
  data.x.resize(n);
  data.f.resize(n);
  for (int k = 0; k < n; ++k) {
    data.mass[k] = model.nodes.mass[problem.node_of(k)];
    if (!(data.mass[k] > 0.0))
      throw Error("IDA quasi-static solve: " + problem.DofName(k) + " has mass " +
                  ShowNumber(data.mass[k]) + " kg; every free DOF needs a positive mass (M v')");
  }

  const int N = 2 * n;
  const int b = std::min(2 * problem.bandwidth() + 1, N - 1);
  IdaResult result;
  result.unknowns = N;
  result.bandwidth = b;
  result.rtol = settings.rtol;
  result.atol_u = settings.atol_u > 0.0 ? settings.atol_u : 1e-9 * problem.length_scale();
  const bool suppress_v = !(settings.atol_v > 0.0);
  result.atol_v = settings.atol_v;

  Sundials s;
  long accepted = 0;
  double h_last = 0.0;
  auto where = [&](double t) {
    return "t = " + ShowNumber(t) + " s, after " + std::to_string(accepted) +
           " accepted steps (last h = " + ShowNumber(h_last) + " s)";
  };
  auto residual_text = [&] {
    return "residual at IDA's last evaluation (t = " + ShowNumber(data.last_t) +
           " s): max |m v' - f| = " + ShowNumber(data.last_fv) + " N at " +
           problem.DofName(data.last_worst) + ", max |u' - v| = " + ShowNumber(data.last_fu) +
           " m/s";
  };
  auto check = [&](int flag, const char* call) {
    if (flag < 0)
      throw Error("IDA: " + std::string(call) + " returned " + FlagName(flag) + " (setup, " +
                  where(0.0) + ")" + (data.last_message.empty() ? "" : ": " + data.last_message));
  };
  auto check_at = [&](int flag, const char* call, double t) {  // a call during the run
    if (flag < 0)
      throw Error("IDA: " + std::string(call) + " returned " + FlagName(flag) + " at " + where(t) +
                  (data.last_message.empty() ? "" : ": " + data.last_message));
  };
  auto check_ptr = [&](const void* p, const char* call) {
    if (p == nullptr) throw Error("IDA: " + std::string(call) + " returned NULL (setup)");
  };
  check(SUNContext_Create(nullptr, &s.ctx), "SUNContext_Create");
  s.y = N_VNew_Serial(N, s.ctx);
  check_ptr(s.y, "N_VNew_Serial");
  s.yp = N_VNew_Serial(N, s.ctx);
  check_ptr(s.yp, "N_VNew_Serial");
  s.atol = N_VNew_Serial(N, s.ctx);
  check_ptr(s.atol, "N_VNew_Serial");
  s.id = N_VNew_Serial(N, s.ctx);
  check_ptr(s.id, "N_VNew_Serial");

  // Consistent initial values: u, v from the model, v' = f(0) / m, u' = v; committed at t = 0
  // (the contributors' clock and the solids' committed state start there).
  double* y = N_VGetArrayPointer(s.y);
  double* yp = N_VGetArrayPointer(s.yp);
  double* atol = N_VGetArrayPointer(s.atol);
  double* id = N_VGetArrayPointer(s.id);
  problem.GetState(data.x.data());
  for (int k = 0; k < n; ++k) {
    y[2 * k] = data.x[k];
    y[2 * k + 1] = model.nodes.v[problem.dof_of(k)][problem.node_of(k)];
  }
  problem.SetState(0.0, data.x.data());
  for (int c = 0; c < 3; ++c) data.u_committed[c] = model.nodes.u[c];
  data.t_committed = 0.0;
  Commit(data, 0.0, y, nullptr);
  for (int k = 0; k < n; ++k) {
    yp[2 * k] = y[2 * k + 1];
    yp[2 * k + 1] = data.f[k] / data.mass[k];
    atol[2 * k] = result.atol_u;
    atol[2 * k + 1] = suppress_v ? 1.0 : result.atol_v;  // unused when suppressed
    id[2 * k] = 1.0;
    id[2 * k + 1] = suppress_v ? 0.0 : 1.0;
  }

  s.ida = IDACreate(s.ctx);
  check_ptr(s.ida, "IDACreate");
  check(IDASetErrHandlerFn(s.ida, implicit_util::RecordLastMessage<UserData>, &data),
        "IDASetErrHandlerFn");
  check(IDAInit(s.ida, ResidualFn, 0.0, s.y, s.yp), "IDAInit");
  check(IDASVtolerances(s.ida, settings.rtol, s.atol), "IDASVtolerances");
  check(IDASetUserData(s.ida, &data), "IDASetUserData");
  s.jac = SUNBandMatrix(N, b, b, s.ctx);
  check_ptr(s.jac, "SUNBandMatrix");
  s.ls = SUNLinSol_Band(s.y, s.jac, s.ctx);
  check_ptr(s.ls, "SUNLinSol_Band");
  check(IDASetLinearSolver(s.ida, s.ls, s.jac), "IDASetLinearSolver");
  check(IDASetJacFn(s.ida, nullptr), "IDASetJacFn");  // IDA's banded difference quotient
  check(IDASetMaxOrd(s.ida, settings.max_order), "IDASetMaxOrd");
  if (suppress_v) {
    // Marks v as "algebraic" for the error test only (IDA uses the id vector for IDACalcIC,
    // which we do not call, and for IDASetSuppressAlg).
    check(IDASetId(s.ida, s.id), "IDASetId");
    check(IDASetSuppressAlg(s.ida, SUNTRUE), "IDASetSuppressAlg");
  }
  check(IDASetMaxNonlinIters(s.ida, settings.max_newton_iterations), "IDASetMaxNonlinIters");
  check(IDASetNonlinConvCoef(s.ida, settings.newton_convergence_coefficient),
        "IDASetNonlinConvCoef");
  check(IDASetMaxConvFails(s.ida, settings.max_convergence_failures), "IDASetMaxConvFails");
  check(IDASetMaxErrTestFails(s.ida, settings.max_error_test_failures), "IDASetMaxErrTestFails");
  check(IDASetDeltaCjLSetup(s.ida, settings.jacobian_cj_change), "IDASetDeltaCjLSetup");
  if (settings.initial_step > 0.0)
    check(IDASetInitStep(s.ida, settings.initial_step), "IDASetInitStep");
  if (settings.max_step > 0.0) check(IDASetMaxStep(s.ida, settings.max_step), "IDASetMaxStep");

  std::vector<double> stops = settings.stop_times;
  if (stops.empty() || stops.back() < settings.time) stops.push_back(settings.time);
  std::size_t next_stop = 0;
  check(IDASetStopTime(s.ida, stops[next_stop]), "IDASetStopTime");
  double t = 0.0;
  long deleted = DeletedElements(model);
  // IDA's counters restart at every IDAReInit (the linear solver's at the next IDASolve): the
  // totals of the runs before the last one.
  long jac_before = 0, nni_before = 0, ncfn_before = 0, netf_before = 0;
  for (;;) {
    data.last_message.clear();
    sunrealtype tret = t;
    const int flag = IDASolve(s.ida, settings.time, &tret, s.y, s.yp, IDA_ONE_STEP);
    if (flag < 0) {
      sunrealtype tcur = tret, hcur = 0.0;
      IDAGetCurrentTime(s.ida, &tcur);
      IDAGetCurrentStep(s.ida, &hcur);
      throw Error("IDA: IDASolve returned " + FlagName(flag) + " at " + where(tret) +
                  ", attempting t = " + ShowNumber(tcur) + " s with h = " + ShowNumber(hcur) +
                  " s; " + residual_text() +
                  (data.last_message.empty() ? "" : "; " + data.last_message));
    }
    t = tret;
    ++accepted;
    check(IDAGetLastStep(s.ida, &h_last), "IDAGetLastStep");
    result.residual = Commit(data, t, y, yp);
    IdaStep step;
    step.t = t;
    step.step = accepted;
    const long deleted_now = DeletedElements(model);
    if (settings.reinitialise_at_deletion && deleted_now != deleted && !(t >= settings.time)) {
      // Elements deleted by this commit: F jumps here, so IDA's BDF history (the divided
      // differences of y over the last steps) no longer describes the solution. Restart at t
      // from the accepted (u, v) with y' consistent for the new element set.
      step.reinitialised = true;
      ++result.reinitialisations;
      ConsistentDerivative(data, t, y, yp);
      long v = 0;
      check_at(IDAGetNumJacEvals(s.ida, &v), "IDAGetNumJacEvals", t);
      jac_before += v;
      check_at(IDAGetNumNonlinSolvIters(s.ida, &v), "IDAGetNumNonlinSolvIters", t);
      nni_before += v;
      check_at(IDAGetNumNonlinSolvConvFails(s.ida, &v), "IDAGetNumNonlinSolvConvFails", t);
      ncfn_before += v;
      check_at(IDAGetNumErrTestFails(s.ida, &v), "IDAGetNumErrTestFails", t);
      netf_before += v;
      check_at(IDAReInit(s.ida, t, s.y, s.yp), "IDAReInit", t);
      const double h0 = settings.reinit_initial_step > 0.0 ? settings.reinit_initial_step : h_last;
      if (h0 > 0.0) check_at(IDASetInitStep(s.ida, h0), "IDASetInitStep", t);
    }
    deleted = deleted_now;
    step.at_stop_time = flag == IDA_TSTOP_RETURN;
    if (step.at_stop_time && ++next_stop < stops.size())
      check(IDASetStopTime(s.ida, stops[next_stop]), "IDASetStopTime");
    if (on_step) {
      step.reactions = problem.Reactions();
      on_step(step);
    }
    if (step.at_stop_time && next_stop >= stops.size()) break;
    if (accepted >= settings.max_steps)
      throw Error("IDA: IDASolve took max_steps = " + std::to_string(settings.max_steps) +
                  " accepted steps without reaching t = " + ShowNumber(settings.time) + " s (" +
                  where(t) + "); " + residual_text());
  }

  result.steps = accepted;
  result.residual_evaluations = data.calls;
  check(IDAGetNumJacEvals(s.ida, &result.jacobian_evaluations), "IDAGetNumJacEvals");
  check(IDAGetNumNonlinSolvIters(s.ida, &result.newton_iterations), "IDAGetNumNonlinSolvIters");
  check(IDAGetNumNonlinSolvConvFails(s.ida, &result.newton_failures),
        "IDAGetNumNonlinSolvConvFails");
  check(IDAGetNumErrTestFails(s.ida, &result.error_test_failures), "IDAGetNumErrTestFails");
  result.jacobian_evaluations += jac_before;
  result.newton_iterations += nni_before;
  result.newton_failures += ncfn_before;
  result.error_test_failures += netf_before;
  result.deleted_elements = DeletedElements(model);
  check(IDAGetLastOrder(s.ida, &result.last_order), "IDAGetLastOrder");
  result.last_step = h_last;
  result.reactions = problem.Reactions();
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace stitchsim
