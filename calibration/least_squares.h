#ifndef STITCHSIM_CALIBRATION_LEAST_SQUARES_H_
#define STITCHSIM_CALIBRATION_LEAST_SQUARES_H_

#include <functional>
#include <string>
#include <vector>

#include "calibration/law_fit.h"

namespace stitchsim::calibration {

// A bounded nonlinear least-squares problem min 0.5 sum r_i(p)^2 over the parameters not held,
// solved by Ceres (Levenberg-Marquardt, dense QR), with covariance-based standard errors (see
// FitResult in law_fit.h).
struct LeastSquaresProblem {
  int num_residuals = 0;
  // r(p) for the full parameter vector p (held ones included); may throw Error.
  std::function<void(const std::vector<double>& p, std::vector<double>& r)> residual;
  // Optional analytic Jacobian, row-major num_residuals x p.size(). When empty, central
  // differences r(p + h e_k) - r(p - h e_k) / 2h with the absolute steps fd_step (a simulation
  // residual is noisy: its step must be large against the noise, see the caller), the 2 x
  // (fitted count) evaluations run on `threads` threads.
  std::function<void(const std::vector<double>& p, std::vector<double>& jac)> jacobian;
  std::vector<double> fd_step;
  int threads = 1;
  int max_iterations = 50;
  // Ceres's convergence tests: relative cost change and relative step (its defaults 1e-6 and
  // 1e-8 suit smooth residuals; a simulation residual needs looser ones, see damage_fit.h).
  double function_tolerance = 1e-6;
  double parameter_tolerance = 1e-8;
  // false: no covariance (standard errors NaN, correlation empty), for refits whose spread is
  // measured otherwise (the damage fit's bootstrap replicates); a rank-deficient Jacobian is
  // then not an error.
  bool covariance = true;
  // Called after each residual evaluation with the running count and the cost (progress).
  std::function<void(int evaluations, double cost)> progress;
  std::string what;  // for messages: "sharp needle law", "damage parameters"
};

FitResult SolveLeastSquares(const LeastSquaresProblem& problem,
                            std::vector<FitParameter> parameters);

}  // namespace stitchsim::calibration

#endif  // STITCHSIM_CALIBRATION_LEAST_SQUARES_H_
