#ifndef STITCHSIM_CALIBRATION_LAW_FIT_H_
#define STITCHSIM_CALIBRATION_LAW_FIT_H_

#include <string>
#include <vector>

#include "calibration/force_curve.h"

namespace stitchsim::calibration {

// One fitted (or held) parameter. Values in the unit its name ends with.
struct FitParameter {
  std::string name;
  double start = 0.0;
  double lower = 0.0, upper = 0.0;  // bounds (lower < upper)
  bool held = false;                // kept at `start`, not fitted
  double value = 0.0;               // the fit's result (= start when held)
  double std_error = 0.0;           // covariance-based standard error (NaN when held)
  bool at_bound = false;            // the fit ended on a bound: std_error not meaningful
};

struct FitResult {
  std::vector<FitParameter> parameters;
  std::vector<int> free;                         // indices of the fitted parameters
  std::vector<std::vector<double>> correlation;  // between the fitted ones (free x free)
  double cost = 0.0;                             // 0.5 sum r_i^2 at the end [N^2]
  double rms = 0.0;                              // sqrt(sum r_i^2 / n) [N]
  double sigma = 0.0;  // residual standard deviation sqrt(sum r^2 / (n - p)) [N]
  int points = 0;
  int iterations = 0;
  int evaluations = 0;  // residual evaluations (for a simulation residual: simulations run)
  int jacobians = 0;    // Jacobian evaluations Ceres asked for (each 2 x fitted residuals)
  int successful_steps = 0, unsuccessful_steps = 0;  // Ceres's trust-region steps
  int line_search_steps = 0;  // of Ceres's projected line search (bounded problems)
  int restarts = 0;           // of the damage fit's local fit from a better point it evaluated
                              // (damage_fit.cc, LocalFit); the counts above are summed over them
  double wall_s = 0.0;
  std::string termination;  // Ceres's message
};

// Standard errors: the Gauss-Newton covariance (J^T J)^-1 of Ceres (ceres::Covariance, dense
// SVD) scaled by the residual variance sigma^2 = sum r^2 / (n - p), p the fitted count, i.e.
// the usual least-squares estimate when the residuals are independent with equal variance.
// Throws Error when Ceres does not converge, or when the covariance cannot be computed (the
// Jacobian is rank deficient: the fitted parameters are not identifiable from this curve), with
// the names of the parameters.

// The analytical needle laws of verification/oracles/needle.h with lumped parameters (so that
// a force curve alone can determine them): pressures times mu [MPa].
enum class NeedleLawKind { kBlunt, kSharp };
struct NeedleLawGeometry {
  double radius = 1.5e-3;    // needle radius [m]
  double tip_length = 6e-3;  // sharp tip length [m] (sharp law only)
  double thickness = 30e-3;  // foam thickness H [m]
};

// The law's parameters with default start values and bounds:
//  blunt: mu_sigma_N_MPa (side friction per unit wetted area), sigma_c_MPa (crushing under the
//         face), f_shear_MPa (push-out shear strength);
//  sharp: mu_sigma_N1_MPa (tip), mu_sigma_N2_MPa (body), sigma_c_MPa (crushing on the tip's
//         projected area). In the sharp law mu_sigma_N1 and sigma_c multiply the same function
//         of d (both act on the tip inside the foam: friction on the cone's wetted area times
//         cos(theta) is pi (R/L) (z2^2 - z1^2) per unit pressure, the crushing area is (R/L)
//         times that), so only mu_sigma_N1 + (R/L) sigma_c is determined by a curve: sigma_c is
//         held by default.
std::vector<FitParameter> DefaultLawParameters(NeedleLawKind kind);

// The law's force [N] at d [m] for parameters p (in the units of their names), and its
// derivatives d F / d p_k [N per unit] when grad is not null.
double LawForce(NeedleLawKind kind, const NeedleLawGeometry& g, const double* p, double d,
                double* grad);

// Fits the law to the curve (least squares on F, one residual per point).
FitResult FitNeedleLaw(NeedleLawKind kind, const NeedleLawGeometry& g, const ForceCurve& curve,
                       std::vector<FitParameter> parameters);

// Checks bounds and start values; throws Error naming the parameter, its start and bounds.
void CheckParameters(const std::vector<FitParameter>& parameters);

}  // namespace stitchsim::calibration

#endif  // STITCHSIM_CALIBRATION_LAW_FIT_H_
