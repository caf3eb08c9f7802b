#include "calibration/least_squares.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "core/base/error.h"
#include "core/base/parallel.h"

namespace stitchsim::calibration {

namespace {

// One cost function for all residuals, one parameter block of size 1 per parameter (so that
// each can be held constant and bounded on its own).
class Residuals final : public ceres::CostFunction {
 public:
  Residuals(const LeastSquaresProblem& p, int num_params, std::atomic<int>& count,
            std::atomic<int>& jacobians)
      : p_(p), m_(num_params), count_(count), jacobians_(jacobians) {
    set_num_residuals(p.num_residuals);
    for (int k = 0; k < m_; ++k) mutable_parameter_block_sizes()->push_back(1);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    std::vector<double> x(m_);
    for (int k = 0; k < m_; ++k) x[k] = parameters[k][0];
    std::vector<double> r;
    Call(x, r);
    const int n = p_.num_residuals;
    for (int i = 0; i < n; ++i) residuals[i] = r[i];
    if (!jacobians) return true;
    ++jacobians_;
    if (p_.jacobian) {
      std::vector<double> jac;
      p_.jacobian(x, jac);
      for (int k = 0; k < m_; ++k)
        if (jacobians[k])
          for (int i = 0; i < n; ++i) jacobians[k][i] = jac[static_cast<std::size_t>(i) * m_ + k];
      return true;
    }
    // Central differences over the requested blocks, 2 evaluations each, in parallel.
    std::vector<int> want;
    for (int k = 0; k < m_; ++k)
      if (jacobians[k]) want.push_back(k);
    std::vector<std::vector<double>> plus(want.size()), minus(want.size());
    std::vector<std::function<void()>> jobs;
    for (std::size_t j = 0; j < want.size(); ++j) {
      const int k = want[j];
      jobs.push_back([&, j, k] {
        std::vector<double> y = x;
        y[k] += p_.fd_step[k];
        Call(y, plus[j]);
      });
      jobs.push_back([&, j, k] {
        std::vector<double> y = x;
        y[k] -= p_.fd_step[k];
        Call(y, minus[j]);
      });
    }
    ParallelFor(static_cast<int>(jobs.size()), p_.threads, [&](int j) { jobs[j](); });
    for (std::size_t j = 0; j < want.size(); ++j) {
      const int k = want[j];
      for (int i = 0; i < n; ++i)
        jacobians[k][i] = (plus[j][i] - minus[j][i]) / (2.0 * p_.fd_step[k]);
    }
    return true;
  }

  void Residual(const std::vector<double>& x, std::vector<double>& r) const { Call(x, r); }

 private:
  // Ceres evaluates the residual again at a point it has just tried (with the Jacobian this
  // time): a simulation is deterministic, so a point already evaluated is taken from the cache.
  void Call(const std::vector<double>& x, std::vector<double>& r) const {
    {
      std::lock_guard<std::mutex> lock(cache_mutex_);
      for (const auto& [key, value] : cache_)
        if (key == x) {
          r = value;
          return;
        }
    }
    p_.residual(x, r);
    if (static_cast<int>(r.size()) != p_.num_residuals)
      throw Error(p_.what + ": the residual returned " + std::to_string(r.size()) +
                  " values, expected " + std::to_string(p_.num_residuals));
    double cost = 0.0;
    for (double v : r) cost += 0.5 * v * v;
    {
      std::lock_guard<std::mutex> lock(cache_mutex_);
      cache_.emplace_back(x, r);
    }
    const int c = ++count_;
    if (p_.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex_);
      p_.progress(c, cost);
    }
  }

  const LeastSquaresProblem& p_;
  int m_;
  std::atomic<int>& count_;
  std::atomic<int>& jacobians_;
  mutable std::mutex progress_mutex_;
  mutable std::mutex cache_mutex_;
  mutable std::vector<std::pair<std::vector<double>, std::vector<double>>> cache_;
};

}  // namespace

FitResult SolveLeastSquares(const LeastSquaresProblem& problem,
                            std::vector<FitParameter> parameters) {
  CheckParameters(parameters);
  const auto t0 = std::chrono::steady_clock::now();
  const int m = static_cast<int>(parameters.size());
  const int n = problem.num_residuals;
  FitResult out;
  for (int k = 0; k < m; ++k)
    if (!parameters[k].held) out.free.push_back(k);
  const int p = static_cast<int>(out.free.size());
  if (p == 0) throw Error(problem.what + ": every parameter is held; nothing to fit");
  if (n < p + 2)
    throw Error(problem.what + ": " + std::to_string(n) + " points for " + std::to_string(p) +
                " fitted parameters; need at least " + std::to_string(p + 2) +
                " (two more than the parameters, for a residual variance)");
  if (!problem.jacobian && static_cast<int>(problem.fd_step.size()) != m)
    throw Error(problem.what + ": a finite-difference step is needed for every parameter");

  std::vector<double> x(m);
  for (int k = 0; k < m; ++k) x[k] = parameters[k].start;
  std::atomic<int> count{0}, jacobians{0};
  ceres::Problem cp;
  auto* cost = new Residuals(problem, m, count, jacobians);
  std::vector<double*> blocks;
  for (int k = 0; k < m; ++k) blocks.push_back(&x[k]);
  cp.AddResidualBlock(cost, nullptr, blocks);
  for (int k = 0; k < m; ++k) {
    if (parameters[k].held) {
      cp.SetParameterBlockConstant(&x[k]);
    } else {
      cp.SetParameterLowerBound(&x[k], 0, parameters[k].lower);
      cp.SetParameterUpperBound(&x[k], 0, parameters[k].upper);
    }
  }
  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_QR;
  opt.max_num_iterations = problem.max_iterations;
  opt.function_tolerance = problem.function_tolerance;
  opt.parameter_tolerance = problem.parameter_tolerance;
  // With bounds Ceres searches along each trust-region step (a projected Armijo line search).
  // Its default cubic interpolation asks for the gradient, i.e. the whole Jacobian, at every
  // trial point, which for a finite-difference residual is 2 x (fitted count) more residual
  // evaluations per trial, most of them at points that are then rejected. Quadratic
  // interpolation needs only the trial point's cost (and the gradient at the current point,
  // which Ceres has); the Jacobian is then evaluated only at accepted points.
  opt.line_search_interpolation_type = ceres::QUADRATIC;
  opt.logging_type = ceres::SILENT;
  opt.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(opt, &cp, &summary);
  out.termination = summary.message;
  out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  out.jacobians = jacobians;
  // Ceres counts iteration 0 (the start's evaluation) as a successful step; it is not a step.
  out.successful_steps = std::max(0, summary.num_successful_steps - 1);
  out.unsuccessful_steps = summary.num_unsuccessful_steps;
  out.line_search_steps = summary.num_line_search_steps;
  if (summary.termination_type != ceres::CONVERGENCE)
    throw Error(problem.what + ": Ceres did not converge after " + std::to_string(out.iterations) +
                " iterations (" + summary.message + "); final cost " +
                ShowNumber(summary.final_cost));

  std::vector<double> r;
  cost->Residual(x, r);  // from the cache: Ceres has evaluated the solution
  double ss = 0.0;
  for (double v : r) ss += v * v;
  out.points = n;
  out.cost = 0.5 * ss;
  out.rms = std::sqrt(ss / n);
  out.sigma = std::sqrt(ss / (n - p));

  for (int k = 0; k < m; ++k) {
    FitParameter& q = parameters[k];
    q.value = x[k];
    q.std_error = std::nan("");
    q.at_bound = !q.held && (x[k] <= q.lower || x[k] >= q.upper);
  }
  out.evaluations = count;
  if (!problem.covariance) {
    out.parameters = std::move(parameters);
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }

  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (int a : out.free)
    for (int b : out.free) pairs.emplace_back(&x[a], &x[b]);
  std::string names;
  for (int a : out.free) names += (names.empty() ? "" : ", ") + parameters[a].name;
  // A rank-deficient Jacobian is reported by the Error below, not by Ceres's own log line.
  const int log_level = FLAGS_minloglevel;
  FLAGS_minloglevel = google::GLOG_FATAL;
  const bool computed = cov.Compute(pairs, &cp);
  FLAGS_minloglevel = log_level;
  if (!computed)
    throw Error(problem.what + ": the covariance of (" + names +
                ") cannot be computed: the Jacobian at the solution is rank deficient, so these "
                "parameters are not all determined by this curve; hold one of them");
  std::vector<std::vector<double>> c(p, std::vector<double>(p));
  for (int i = 0; i < p; ++i)
    for (int j = 0; j < p; ++j) cov.GetCovarianceBlock(&x[out.free[i]], &x[out.free[j]], &c[i][j]);
  out.correlation.assign(p, std::vector<double>(p));
  for (int i = 0; i < p; ++i)
    for (int j = 0; j < p; ++j) out.correlation[i][j] = c[i][j] / std::sqrt(c[i][i] * c[j][j]);
  for (int i = 0; i < p; ++i) parameters[out.free[i]].std_error = out.sigma * std::sqrt(c[i][i]);
  out.parameters = std::move(parameters);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace stitchsim::calibration
