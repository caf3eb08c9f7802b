#include "verification/implicit/kinsol_static.h"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/base/error.h"
#include "core/contact/fibre.h"
#include "core/contact/rigid.h"
#include "core/contact/solid.h"
#include "verification/implicit/static_problem.h"
#include "verification/implicit/sundials_util.h"

namespace stitchsim {

namespace {

// What the KINSOL callbacks need; KINSOL's own error messages are kept for ours.
struct UserData {
  StaticProblem* problem = nullptr;
  double t = 0.0;
  double gravity_factor = 1.0;
  long residual_calls = 0;
  std::string last_message;  // KINSOL's last error text
};

int ResidualFn(N_Vector x, N_Vector r, void* user) {
  auto* d = static_cast<UserData*>(user);
  ++d->residual_calls;
  // A non-finite force (an element collapsed to zero length) is recoverable: the line search
  // shortens the step.
  return d->problem->Residual(d->t, d->gravity_factor, N_VGetArrayPointer(x), N_VGetArrayPointer(r))
             ? 0
             : 1;
}

int JacobianFn(N_Vector x, N_Vector, SUNMatrix jac, void* user, N_Vector, N_Vector) {
  auto* d = static_cast<UserData*>(user);
  SUNMatZero(jac);
  d->problem->TrussJacobian(d->t, N_VGetArrayPointer(x), [jac](int i, int j, double v) {
    SM_COLUMN_ELEMENT_B(SM_COLUMN_B(jac, j), i, j) += v;
  });
  return 0;
}

std::string FlagName(long flag) {
  return implicit_util::FlagName(KINGetReturnFlagName(flag), flag);
}

// Owns every SUNDIALS object of one solve; frees them in reverse order.
struct Sundials {
  SUNContext ctx = nullptr;
  void* kin = nullptr;
  N_Vector x = nullptr, uscale = nullptr, fscale = nullptr;
  SUNMatrix jac = nullptr;
  SUNLinearSolver ls = nullptr;
  ~Sundials() {
    if (kin) KINFree(&kin);
    if (ls) SUNLinSolFree(ls);
    if (jac) SUNMatDestroy(jac);
    if (fscale) N_VDestroy(fscale);
    if (uscale) N_VDestroy(uscale);
    if (x) N_VDestroy(x);
    if (ctx) SUNContext_Free(&ctx);
  }
};

// The Coulomb coefficient of a contact contributor (FibreContact, RigidContact,
// SolidNodeContact), 0 for any other contributor.
double ContactFriction(const ForceContributor& c) {
  if (const auto* f = dynamic_cast<const FibreContact*>(&c)) return f->friction();
  if (const auto* r = dynamic_cast<const RigidContact*>(&c)) return r->friction();
  if (const auto* s = dynamic_cast<const SolidNodeContact*>(&c)) return s->friction();
  return 0.0;
}

void CheckSettings(const StaticSettings& s) {
  auto bad = [](const std::string& key, double v, const std::string& allowed) {
    throw Error("implicit static settings: " + key + " = " + ShowNumber(v) +
                "; allowed: " + allowed);
  };
  if (!(s.time > 0.0) || !std::isfinite(s.time)) bad("time", s.time, "> 0 [s]");
  if (s.load_steps < 1) bad("load_steps", s.load_steps, ">= 1");
  if (!(s.residual_tolerance > 0.0)) bad("residual_tolerance", s.residual_tolerance, "> 0");
  if (!(s.force_scale >= 0.0)) bad("force_scale", s.force_scale, ">= 0 [N] (0 = automatic)");
  if (s.max_iterations < 1) bad("max_iterations", s.max_iterations, ">= 1");
  if (!(s.max_newton_step >= 0.0))
    bad("max_newton_step", s.max_newton_step, ">= 0 (0 = KINSOL's default)");
}

}  // namespace

StaticResult SolveStatic(Model& model, const StaticSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  CheckSettings(settings);
  // Before StaticProblem, so that a frictional SolidNodeContact is named for its friction
  // rather than refused only for its solid group.
  for (const auto& c : model.contributors) {
    const double mu = ContactFriction(*c);
    if (mu > 0.0)
      throw Error("implicit static solve: contributor '" + c->name() +
                  "' has friction mu = " + ShowNumber(mu) +
                  "; at v = 0 its return mapping never moves (a static solve would be "
                  "frictionless); allowed: mu = 0 (or IDA, SolveIda)");
  }
  StaticProblem problem(model);
  const bool analytic = settings.jacobian == StaticSettings::Jacobian::kAnalyticTruss;
  if (analytic && problem.has_contributors())
    throw Error(
        "implicit static solve: the analytic truss Jacobian does not include the "
        "model's contributors ('" +
        model.contributors.front()->name() + "'); use Jacobian::kBandDifference");
  const int n = problem.size();
  if (n == 0) throw Error("implicit static solve: the model has no free DOF");
  const int b = std::min(problem.bandwidth(), n - 1);
  const double force_scale =
      settings.force_scale > 0.0 ? settings.force_scale : problem.force_scale();

  UserData data;
  data.problem = &problem;
  Sundials s;
  std::string where = "setup";
  auto check = [&](int flag, const char* call) {
    if (flag < 0)
      throw Error("KINSOL: " + std::string(call) + " returned " + FlagName(flag) + " (" + where +
                  ")" + (data.last_message.empty() ? "" : ": " + data.last_message));
  };
  auto check_ptr = [&](const void* p, const char* call) {
    if (p == nullptr)
      throw Error("KINSOL: " + std::string(call) + " returned NULL (" + where + ")");
  };
  check(SUNContext_Create(nullptr, &s.ctx), "SUNContext_Create");
  s.x = N_VNew_Serial(n, s.ctx);
  check_ptr(s.x, "N_VNew_Serial");
  s.uscale = N_VNew_Serial(n, s.ctx);
  check_ptr(s.uscale, "N_VNew_Serial");
  s.fscale = N_VNew_Serial(n, s.ctx);
  check_ptr(s.fscale, "N_VNew_Serial");
  N_VConst(1.0 / problem.length_scale(), s.uscale);
  N_VConst(1.0 / force_scale, s.fscale);
  s.jac = SUNBandMatrix(n, b, b, s.ctx);
  check_ptr(s.jac, "SUNBandMatrix");
  s.ls = SUNLinSol_Band(s.x, s.jac, s.ctx);
  check_ptr(s.ls, "SUNLinSol_Band");
  s.kin = KINCreate(s.ctx);
  check_ptr(s.kin, "KINCreate");
  check(KINSetErrHandlerFn(s.kin, implicit_util::RecordLastMessage<UserData>, &data),
        "KINSetErrHandlerFn");
  check(KINSetUserData(s.kin, &data), "KINSetUserData");
  problem.GetState(N_VGetArrayPointer(s.x));
  check(KINInit(s.kin, ResidualFn, s.x), "KINInit");
  check(KINSetLinearSolver(s.kin, s.ls, s.jac), "KINSetLinearSolver");
  check(KINSetJacFn(s.kin, analytic ? JacobianFn : nullptr), "KINSetJacFn");
  check(KINSetMaxSetupCalls(s.kin, 1), "KINSetMaxSetupCalls");  // full Newton
  check(KINSetNumMaxIters(s.kin, settings.max_iterations), "KINSetNumMaxIters");
  check(KINSetFuncNormTol(s.kin, settings.residual_tolerance), "KINSetFuncNormTol");
  // A scaled step of 1e-14 element lengths is below round-off: reaching it means the residual
  // tolerance cannot be met, which is reported as a failure.
  check(KINSetScaledStepTol(s.kin, 1e-14), "KINSetScaledStepTol");
  if (settings.max_newton_step > 0.0)
    check(KINSetMaxNewtonStep(s.kin, settings.max_newton_step), "KINSetMaxNewtonStep");

  StaticResult result;
  result.force_scale = force_scale;
  result.unknowns = n;
  result.bandwidth = b;
  std::vector<double> r(n), previous(n), current(n);
  const int K = settings.load_steps;
  for (int k = 1; k <= K; ++k) {
    double* x = N_VGetArrayPointer(s.x);
    // Secant predictor: steps are equal in t and g, so x_k ~ 2 x_(k-1) - x_(k-2) to O(step^2).
    std::copy(x, x + n, current.begin());
    if (settings.predictor && k >= 3)
      for (int i = 0; i < n; ++i) x[i] = 2.0 * current[i] - previous[i];
    previous = current;
    data.t = settings.time * k / K;
    data.gravity_factor = settings.ramp_gravity ? static_cast<double>(k) / K : 1.0;
    where = "load step " + std::to_string(k) + "/" + std::to_string(K) +
            ", t = " + ShowNumber(data.t) + " s";
    data.last_message.clear();
    const int flag = KINSol(s.kin, s.x, KIN_LINESEARCH, s.uscale, s.fscale);
    // The residual at the iterate KINSOL hands back, by our own evaluation (not its norm).
    const bool finite =
        problem.Residual(data.t, data.gravity_factor, N_VGetArrayPointer(s.x), r.data());
    int worst = 0;
    for (int i = 0; i < n; ++i)
      if (!(std::abs(r[i]) <= std::abs(r[worst]))) worst = i;
    const double rmax = std::abs(r[worst]);
    StaticStepReport rep;
    rep.step = k;
    rep.time = data.t;
    rep.gravity_factor = data.gravity_factor;
    rep.residual = rmax;
    check(KINGetNumNonlinSolvIters(s.kin, &rep.iterations), "KINGetNumNonlinSolvIters");
    check(KINGetNumFuncEvals(s.kin, &rep.residual_evaluations), "KINGetNumFuncEvals");
    check(KINGetNumBacktrackOps(s.kin, &rep.backtracks), "KINGetNumBacktrackOps");
    double fnorm = 0.0;
    check(KINGetFuncNorm(s.kin, &fnorm), "KINGetFuncNorm");
    long jevals = 0;
    check(KINGetNumJacEvals(s.kin, &jevals), "KINGetNumJacEvals");
    const bool met = finite && rmax <= settings.residual_tolerance * force_scale;
    if (flag < 0 || flag == KIN_STEP_LT_STPTOL || !met) {
      throw Error("KINSOL: KINSol returned " + FlagName(flag) + " at " + where + " after " +
                  std::to_string(rep.iterations) + " Newton iterations: residual max |r| = " +
                  ShowNumber(rmax) + " N at " + problem.DofName(worst) + " (tolerance " +
                  ShowNumber(settings.residual_tolerance * force_scale) +
                  " N), KINGetFuncNorm = " + ShowNumber(fnorm) + " (scaled by 1/" +
                  ShowNumber(force_scale) + " N)" + (finite ? "" : ", non-finite force") +
                  (data.last_message.empty() ? "" : "; " + data.last_message));
    }
    result.iterations += rep.iterations;
    result.jacobian_evaluations += jevals;
    result.steps.push_back(rep);
  }
  result.residual = result.steps.back().residual;
  result.residual_evaluations = data.residual_calls;
  result.reactions = problem.Reactions();
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace stitchsim
