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

// One solve's SUNDIALS objects, counters and result, shared by the stages of SolveIda.
class IdaSolve {
 public:
  IdaSolve(Model& model, const IdaSettings& settings, StaticProblem& problem,
           ContributorHistory& history, SemiDiscreteOperator& op)
      : model_(model), settings_(settings), problem_(problem), n_(problem.size()) {
    data_.model = &model;
    data_.problem = &problem;
    data_.op = &op;
    data_.history = &history;
  }

  // The user data IDA's residual sees: the trial scheme and every free DOF's (positive) mass.
  void SetUpData() {
    data_.isolate = settings_.isolate_trials;
    data_.mass.resize(n_);
    data_.x.resize(n_);
    data_.f.resize(n_);
    for (int k = 0; k < n_; ++k) {
      data_.mass[k] = model_.nodes.mass[problem_.node_of(k)];
      if (!(data_.mass[k] > 0.0))
        throw Error("IDA quasi-static solve: " + problem_.DofName(k) + " has mass " +
                    ShowNumber(data_.mass[k]) + " kg; every free DOF needs a positive mass (M v')");
    }
  }

  // The system's size, its Jacobian's half-bandwidth and the tolerances as used.
  void SetUpSizes() {
    unknowns_ = 2 * n_;
    band_ = std::min(2 * problem_.bandwidth() + 1, unknowns_ - 1);
    result_.unknowns = unknowns_;
    result_.bandwidth = band_;
    result_.rtol = settings_.rtol;
    result_.atol_u = settings_.atol_u > 0.0 ? settings_.atol_u : 1e-9 * problem_.length_scale();
    suppress_v_ = !(settings_.atol_v > 0.0);
    result_.atol_v = settings_.atol_v;
  }

  // The SUNDIALS context and the vectors y, y', atol and id.
  void CreateVectors() {
    Check(SUNContext_Create(nullptr, &s_.ctx), "SUNContext_Create");
    for (N_Vector* v : {&s_.y, &s_.yp, &s_.atol, &s_.id}) {
      *v = N_VNew_Serial(unknowns_, s_.ctx);
      CheckPtr(*v, "N_VNew_Serial");
    }
  }

  // Consistent initial values: u, v from the model, v' = f(0) / m, u' = v; committed at t = 0
  // (the contributors' clock and the solids' committed state start there). Also the tolerance
  // and id vectors.
  void SetInitialState() {
    double* y = N_VGetArrayPointer(s_.y);
    double* yp = N_VGetArrayPointer(s_.yp);
    double* atol = N_VGetArrayPointer(s_.atol);
    double* id = N_VGetArrayPointer(s_.id);
    problem_.GetState(data_.x.data());
    for (int k = 0; k < n_; ++k) {
      y[2 * k] = data_.x[k];
      y[2 * k + 1] = model_.nodes.v[problem_.dof_of(k)][problem_.node_of(k)];
    }
    problem_.SetState(0.0, data_.x.data());
    for (int c = 0; c < 3; ++c) data_.u_committed[c] = model_.nodes.u[c];
    data_.t_committed = 0.0;
    Commit(data_, 0.0, y, nullptr);
    for (int k = 0; k < n_; ++k) {
      yp[2 * k] = y[2 * k + 1];
      yp[2 * k + 1] = data_.f[k] / data_.mass[k];
      atol[2 * k] = result_.atol_u;
      atol[2 * k + 1] = suppress_v_ ? 1.0 : result_.atol_v;  // unused when suppressed
      id[2 * k] = 1.0;
      id[2 * k + 1] = suppress_v_ ? 0.0 : 1.0;
    }
  }

  // IDA itself: the residual, tolerances, banded linear solver and the settings' options.
  void ConfigureIda() {
    s_.ida = IDACreate(s_.ctx);
    CheckPtr(s_.ida, "IDACreate");
    Check(IDASetErrHandlerFn(s_.ida, implicit_util::RecordLastMessage<UserData>, &data_),
          "IDASetErrHandlerFn");
    Check(IDAInit(s_.ida, ResidualFn, 0.0, s_.y, s_.yp), "IDAInit");
    Check(IDASVtolerances(s_.ida, settings_.rtol, s_.atol), "IDASVtolerances");
    Check(IDASetUserData(s_.ida, &data_), "IDASetUserData");
    s_.jac = SUNBandMatrix(unknowns_, band_, band_, s_.ctx);
    CheckPtr(s_.jac, "SUNBandMatrix");
    s_.ls = SUNLinSol_Band(s_.y, s_.jac, s_.ctx);
    CheckPtr(s_.ls, "SUNLinSol_Band");
    Check(IDASetLinearSolver(s_.ida, s_.ls, s_.jac), "IDASetLinearSolver");
    Check(IDASetJacFn(s_.ida, nullptr), "IDASetJacFn");  // IDA's banded difference quotient
    Check(IDASetMaxOrd(s_.ida, settings_.max_order), "IDASetMaxOrd");
    if (suppress_v_) {
      // Marks v as "algebraic" for the error test only (IDA uses the id vector for IDACalcIC,
      // which we do not call, and for IDASetSuppressAlg).
      Check(IDASetId(s_.ida, s_.id), "IDASetId");
      Check(IDASetSuppressAlg(s_.ida, SUNTRUE), "IDASetSuppressAlg");
    }
    Check(IDASetMaxNonlinIters(s_.ida, settings_.max_newton_iterations), "IDASetMaxNonlinIters");
    Check(IDASetNonlinConvCoef(s_.ida, settings_.newton_convergence_coefficient),
          "IDASetNonlinConvCoef");
    Check(IDASetMaxConvFails(s_.ida, settings_.max_convergence_failures), "IDASetMaxConvFails");
    Check(IDASetMaxErrTestFails(s_.ida, settings_.max_error_test_failures),
          "IDASetMaxErrTestFails");
    Check(IDASetDeltaCjLSetup(s_.ida, settings_.jacobian_cj_change), "IDASetDeltaCjLSetup");
    if (settings_.initial_step > 0.0)
      Check(IDASetInitStep(s_.ida, settings_.initial_step), "IDASetInitStep");
    if (settings_.max_step > 0.0) Check(IDASetMaxStep(s_.ida, settings_.max_step), "IDASetMaxStep");
  }

  // IDASolve step by step to the end time: commits each accepted step, restarts IDA after a
  // commit that deleted elements, stops on the stop times and calls on_step.
  void Integrate(const std::function<void(const IdaStep&)>& on_step) {
    double* y = N_VGetArrayPointer(s_.y);
    double* yp = N_VGetArrayPointer(s_.yp);
    std::vector<double> stops = settings_.stop_times;
    if (stops.empty() || stops.back() < settings_.time) stops.push_back(settings_.time);
    std::size_t next_stop = 0;
    Check(IDASetStopTime(s_.ida, stops[next_stop]), "IDASetStopTime");
    double t = 0.0;
    long deleted = DeletedElements(model_);
    for (;;) {
      data_.last_message.clear();
      sunrealtype tret = t;
      const int flag = IDASolve(s_.ida, settings_.time, &tret, s_.y, s_.yp, IDA_ONE_STEP);
      if (flag < 0) ThrowSolveFailure(flag, tret);
      t = tret;
      ++accepted_;
      Check(IDAGetLastStep(s_.ida, &h_last_), "IDAGetLastStep");
      result_.residual = Commit(data_, t, y, yp);
      IdaStep step;
      step.t = t;
      step.step = accepted_;
      const long deleted_now = DeletedElements(model_);
      if (settings_.reinitialise_at_deletion && deleted_now != deleted && !(t >= settings_.time)) {
        step.reinitialised = true;
        Reinitialise(t);
      }
      deleted = deleted_now;
      step.at_stop_time = flag == IDA_TSTOP_RETURN;
      if (step.at_stop_time && ++next_stop < stops.size())
        Check(IDASetStopTime(s_.ida, stops[next_stop]), "IDASetStopTime");
      if (on_step) {
        step.reactions = problem_.Reactions();
        on_step(step);
      }
      if (step.at_stop_time && next_stop >= stops.size()) break;
      if (accepted_ >= settings_.max_steps)
        throw Error("IDA: IDASolve took max_steps = " + std::to_string(settings_.max_steps) +
                    " accepted steps without reaching t = " + ShowNumber(settings_.time) + " s (" +
                    Where(t) + "); " + ResidualText());
    }
  }

  // The counters (summed over the restarts), the last step and the end state's reactions.
  IdaResult Finish() {
    result_.steps = accepted_;
    result_.residual_evaluations = data_.calls;
    Check(IDAGetNumJacEvals(s_.ida, &result_.jacobian_evaluations), "IDAGetNumJacEvals");
    Check(IDAGetNumNonlinSolvIters(s_.ida, &result_.newton_iterations), "IDAGetNumNonlinSolvIters");
    Check(IDAGetNumNonlinSolvConvFails(s_.ida, &result_.newton_failures),
          "IDAGetNumNonlinSolvConvFails");
    Check(IDAGetNumErrTestFails(s_.ida, &result_.error_test_failures), "IDAGetNumErrTestFails");
    result_.jacobian_evaluations += jac_before_;
    result_.newton_iterations += nni_before_;
    result_.newton_failures += ncfn_before_;
    result_.error_test_failures += netf_before_;
    result_.deleted_elements = DeletedElements(model_);
    Check(IDAGetLastOrder(s_.ida, &result_.last_order), "IDAGetLastOrder");
    result_.last_step = h_last_;
    result_.reactions = problem_.Reactions();
    return result_;
  }

 private:
  // Elements deleted by the commit at t: F jumps there, so IDA's BDF history (the divided
  // differences of y over the last steps) no longer describes the solution. Restarts at t from
  // the accepted (u, v) with y' consistent for the new element set, keeping IDA's counters.
  void Reinitialise(double t) {
    ++result_.reinitialisations;
    ConsistentDerivative(data_, t, N_VGetArrayPointer(s_.y), N_VGetArrayPointer(s_.yp));
    long v = 0;
    CheckAt(IDAGetNumJacEvals(s_.ida, &v), "IDAGetNumJacEvals", t);
    jac_before_ += v;
    CheckAt(IDAGetNumNonlinSolvIters(s_.ida, &v), "IDAGetNumNonlinSolvIters", t);
    nni_before_ += v;
    CheckAt(IDAGetNumNonlinSolvConvFails(s_.ida, &v), "IDAGetNumNonlinSolvConvFails", t);
    ncfn_before_ += v;
    CheckAt(IDAGetNumErrTestFails(s_.ida, &v), "IDAGetNumErrTestFails", t);
    netf_before_ += v;
    CheckAt(IDAReInit(s_.ida, t, s_.y, s_.yp), "IDAReInit", t);
    const double h0 = settings_.reinit_initial_step > 0.0 ? settings_.reinit_initial_step : h_last_;
    if (h0 > 0.0) CheckAt(IDASetInitStep(s_.ida, h0), "IDASetInitStep", t);
  }

  // The error of an IDASolve that failed: where, what IDA was attempting, the last residual.
  [[noreturn]] void ThrowSolveFailure(int flag, sunrealtype tret) {
    sunrealtype tcur = tret, hcur = 0.0;
    IDAGetCurrentTime(s_.ida, &tcur);
    IDAGetCurrentStep(s_.ida, &hcur);
    throw Error("IDA: IDASolve returned " + FlagName(flag) + " at " + Where(tret) +
                ", attempting t = " + ShowNumber(tcur) + " s with h = " + ShowNumber(hcur) +
                " s; " + ResidualText() +
                (data_.last_message.empty() ? "" : "; " + data_.last_message));
  }

  // The time, the accepted steps and the last step size, for messages.
  std::string Where(double t) const {
    return "t = " + ShowNumber(t) + " s, after " + std::to_string(accepted_) +
           " accepted steps (last h = " + ShowNumber(h_last_) + " s)";
  }
  // The residual norms at IDA's last evaluation, for messages.
  std::string ResidualText() const {
    return "residual at IDA's last evaluation (t = " + ShowNumber(data_.last_t) +
           " s): max |m v' - f| = " + ShowNumber(data_.last_fv) + " N at " +
           problem_.DofName(data_.last_worst) + ", max |u' - v| = " + ShowNumber(data_.last_fu) +
           " m/s";
  }
  // Throws for a failed setup call (or one outside the run's steps).
  void Check(int flag, const char* call) const {
    if (flag < 0)
      throw Error("IDA: " + std::string(call) + " returned " + FlagName(flag) + " (setup, " +
                  Where(0.0) + ")" + (data_.last_message.empty() ? "" : ": " + data_.last_message));
  }
  // Throws for a failed call during the run, at t.
  void CheckAt(int flag, const char* call, double t) const {
    if (flag < 0)
      throw Error("IDA: " + std::string(call) + " returned " + FlagName(flag) + " at " + Where(t) +
                  (data_.last_message.empty() ? "" : ": " + data_.last_message));
  }
  // Throws for a constructor that returned NULL.
  static void CheckPtr(const void* p, const char* call) {
    if (p == nullptr) throw Error("IDA: " + std::string(call) + " returned NULL (setup)");
  }

  Model& model_;
  const IdaSettings& settings_;
  StaticProblem& problem_;
  const int n_;             // free DOFs
  int unknowns_ = 0;        // 2 n_
  int band_ = 0;            // half-bandwidth of dF/dy
  bool suppress_v_ = true;  // v left out of the error test
  UserData data_;
  IdaResult result_;
  Sundials s_;  // after data_: freed before it
  long accepted_ = 0;
  double h_last_ = 0.0;
  // IDA's counters restart at every IDAReInit (the linear solver's at the next IDASolve): the
  // totals of the runs before the last one.
  long jac_before_ = 0, nni_before_ = 0, ncfn_before_ = 0, netf_before_ = 0;
};

}  // namespace

IdaResult SolveIda(Model& model, const IdaSettings& settings,
                   const std::function<void(const IdaStep&)>& on_step) {
  const auto start = std::chrono::steady_clock::now();
  CheckSettings(settings);
  StaticProblem problem(model, StaticProblem::Solids::kAllow);
  if (problem.size() == 0) throw Error("IDA quasi-static solve: the model has no free DOF");
  ContributorHistory history(model);
  SemiDiscreteOperator op(model);
  IdaSolve solve(model, settings, problem, history, op);
  solve.SetUpData();
  solve.SetUpSizes();
  solve.CreateVectors();
  solve.SetInitialState();
  solve.ConfigureIda();
  solve.Integrate(on_step);
  IdaResult result = solve.Finish();
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace stitchsim
