#ifndef STITCHSIM_CALIBRATION_DAMAGE_FIT_H_
#define STITCHSIM_CALIBRATION_DAMAGE_FIT_H_

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "calibration/force_curve.h"
#include "calibration/law_fit.h"
#include "verification/needle_sim.h"

namespace stitchsim::calibration {

// Fit of the foam's damage parameters (and optionally the friction) with the needle simulation
// inside the residual: r_i = F_sim(d_i) - F_data(d_i) at the data's displacements, F_sim the
// energy-derived force of the scene (NeedleSimulation).
//
// Parameters (names as in reports and on the command line):
//   eps_D            damage initiation strain [-]
//   log10_G_f_J_m2   log10 of the fracture energy G_f [J/m^2]: G_f is a scale parameter
//                    whose plausible range spans decades (0.1 .. 1000 J/m^2), and the force
//                    depends on it through u_f = 2 G_f / sigma_y0 relative to the element
//                    length, i.e. multiplicatively; its standard error is that of log10 G_f
//   mu               Coulomb friction of the needle-foam contact (held by default)
// Steps of the central differences: 0.05 in eps_D, 0.1 in log10 G_f (26 %), 0.02 in mu. Why
// so large: the residual is a simulation with element deletion, piecewise constant between
// the parameter values at which one more or one fewer element is deleted at a given depth;
// a difference over a step much smaller than the spacing of those jumps measures the jumps,
// not the slope. The fit measures the noise it works against (see `noise` below) and reports
// it next to the change over the step.
//
// Procedure: (1) a coarse scan over the free parameters (scan_points[k] values of parameter k,
// between the bounds, all combinations, run in parallel), (2) Ceres (Levenberg-Marquardt, bounds)
// from the best scan point, (3) slices of the cost along each free parameter through the solution
// (the others held at their fitted values: a slice, not a re-optimised profile), (4) the noise
// probe, (5) optionally a parametric bootstrap of the whole estimator (below), (6) optionally
// profiles of the cost along each free parameter with the others re-optimised (DamageProfile).
//
// Why a bootstrap. The covariance standard errors of (2) assume a residual that is smooth in the
// parameters with independent noise of equal variance. A deletion residual is not smooth: it
// jumps whenever one element more or fewer is deleted at a depth, so the cost near the minimum
// is a smooth bowl plus a rough, deterministic jitter of several per cent, and
// Levenberg-Marquardt stops in whichever dent of it the scan start and the noise lead to. The
// covariance sees only the bowl's curvature, not where in the jitter the fit ends (measured on
// the full synthetic round trip: eps_D 1.261 +- 0.0066 against the truth 1.3). The parametric
// bootstrap repeats the estimator on curves the fitted model would produce: B curves
// F_sim(p_hat) + e_b, e_b independent Gaussian with the fit's residual standard deviation (so
// the jitter of F_sim enters both the curves and their refits), each refitted exactly as the
// data were (scan costs recomputed from the scan's stored forces, best scan point, the same
// Ceres settings); the root mean square of (refit - fitted) is the standard error that includes
// where the fit ends (rms_error: the bootstrap's estimate of the estimator's root mean squared
// error). Why not the refits' standard deviation: the refits need not scatter about the value
// their curves were made at, since they stop in the jitter's dents, not at the curve's own
// minimum (synthetic curve at G_f = 316 J/m^2: the refits' mean 0.042 above the fitted log10
// G_f, 3.5 of their standard deviations), and on fits of that curve made with five noise seeds
// the standard deviation was 1.9-2.0 times smaller than the scatter of the fits about the truth,
// the rms within 11 % of it (docs/calibration.md, the bootstrap). For an unbiased estimator the two
// agree (the linear model's test). It inherits the noise model's assumption (independent Gaussian
// residuals), which a smoothed or reconstructed curve does not meet. Nor does it measure the
// length of a flat valley: the refits share the scan's start and stop near where the fit did
// (synthetic curve: G_f's bootstrap error missed the truth by 4.9 of itself); the profiles (6)
// show the valley. Simulations are memoised by parameter vector over the whole procedure
// (refits from the same scan point share their first evaluations), and the replicates run in
// parallel, one simulation each at a time.
struct DamageFitOptions {
  std::vector<FitParameter> parameters;  // DefaultDamageParameters() then the user's changes
  // Values per parameter of the coarse scan (1), in the order eps_D, log10 G_f, mu. Why 8 in
  // eps_D: at fixed G_f the cost's valley along eps_D is narrow, about 0.3 wide where it
  // matters (the experiment curve at G_f = 0.1-0.3 J/m^2: 231 N^2 at eps_D 1.56, 2563 at 1.675 and
  // 12,108 at 1.125), and a 4-value scan's spacing of 0.55 stepped over it into a local minimum
  // (0.95, 530 J/m^2: 1240 N^2 against 172 in the valley); 8 values are 0.275 apart. Why 3 in
  // log10 G_f: 1.33 decades apart; the force depends on G_f only above a few tens of J/m^2
  // (the synthetic round trip's profile is flat below), and the local fit and the profiles
  // follow it from there. 8 x 3 + 1 = 25 simulations against the 4 x 4 scan's 17.
  std::array<int, 3> scan_points = {8, 3, 4};
  int slice_points = 7;
  int threads = 2;
  bool profile = false;              // (6) below: profiles with the others re-optimised
  int bootstrap = 0;                 // replicates (0: none); >= 2 for a standard deviation
  unsigned long bootstrap_seed = 1;  // std::mt19937_64, draws in replicate order
  std::function<void(const std::string&)> progress;
};

// Ceres's function tolerance of the damage fit's local fits (2) and of the bootstrap's refits:
// the fit stops at a trial point whose cost lies within this fraction of the current cost. Near
// the minimum the deletion jitter scatters the cost of trial points by several per cent about
// its floor (the experiment curve: 182-211 N^2 over 60 trial points in the valley; the
// synthetic curve: 12-16 N^2 about 12), so a tighter test chases the jitter: at 1 % the
// experiment fit ran 13 iterations, 74 simulations and 759 s to go from 205 to 182 N^2, a
// change smaller than the jitter alone makes (the profile threshold, 143 N^2), and on the
// synthetic curve 40 iterations at 1e-4.
constexpr double kDamageFitFunctionTolerance = 0.05;

// The bootstrap of the damage fit (empty when DamageFitOptions::bootstrap = 0).
struct DamageBootstrap {
  int requested = 0;
  unsigned long seed = 0;
  double noise_sd = 0.0;                    // of the synthetic curves: the fit's sigma [N]
  std::vector<std::vector<double>> values;  // full parameter vector of each converged refit
  std::vector<std::string> failures;        // one message per refit that did not converge
  std::vector<double> mean, std_error;      // per free parameter (fit.free order)
  // sqrt(mean over the refits of (refit - fitted)^2) per free parameter: the bootstrap's estimate
  // of the estimator's root mean squared error, its spread and its offset together (rms^2 =
  // (B - 1) / B std_error^2 + (mean - fitted)^2); the bootstrap error the report states (see
  // the header's note on the bootstrap).
  std::vector<double> rms_error;
  std::vector<double> min, max;                  // per free parameter
  std::vector<std::vector<double>> correlation;  // between the free parameters
  int simulations = 0;  // run for the bootstrap (memoised ones not counted)
  double wall_s = 0.0;
};

std::vector<FitParameter> DefaultDamageParameters(const NeedleSimParameters& scene);

struct CostPoint {
  std::vector<double> p;  // full parameter vector
  double cost = 0.0;      // 0.5 sum r^2 [N^2]
};

// (6) The profile of the cost along one free parameter: at each of the slice's grid values that
// parameter is held and the other free ones are refitted. One other (the default: eps_D and G_f
// free): the cost at the candidates, its fitted value and the scan's scan_points values of it,
// then Brent's method (MinimizeOnInterval) between the best candidate's neighbours, to within a
// fifth of its difference step (0.01 in eps_D, 0.02 in log10 G_f, 0.004 in mu; at most 20
// simulations). Why candidates: the cost along the other parameter has more than one basin (the
// experiment curve at log10 G_f = -1: 197 N^2 at eps_D 1.56, 848 N^2 near 1.4), and a local search
// stays in the one it starts in; why between the neighbours: Brent's method over the whole bounds
// (before 2026-12-21) takes its first golden-section step into the larger part of the bounds,
// away from the best candidate, so its runs are not spent on that candidate's basin. Then
// continuation, up to 3 passes while one improves a point: each refit also tries the other
// parameter's values at the known points nearest to it along the held parameter, one on each side
// (its profile neighbours, the other profile's points, the fit, the bootstrap's refits), and from
// one that costs less searches again within a scan spacing of it. Why: a valley narrower than the
// scan's spacing can lie between every candidate; a profile point that has found it passes it on
// (the experiment curve at G_f = 215 J/m^2: 846 N^2 at eps_D 1.72, where the eps_D profile had
// found 227 N^2 at eps_D 1.4, G_f 204 J/m^2, and an earlier run 187 N^2 at G_f 215 J/m^2). That is,
// a valley one profile has found is followed along the grid. More than one other:
// Levenberg-Marquardt with the fit's settings. Why not Levenberg-Marquardt for one: away from the
// fit the cost along G_f is flat then steep, and the local fit wandered there (synthetic curve: 28
// simulations per refit on average, one refit not converged in 25 iterations); the bounded search
// needs no slope, cannot leave the bounds, and its answer, the lowest point it ran, never costs
// more than any candidate (the fitted value: the slice point, memoised). A slice holds the others
// at their fitted values, so along a valley of correlated parameters it rises where the profile
// stays low: the profile, not the slice, says whether the curve determines a parameter. The set of
// grid values whose profile cost lies within `threshold` of the lowest cost found (fit or profile)
// is the range the data cannot tell apart; threshold = 0.5 n delta^2 + 0.5 chi2(1, 0.95) sigma^2:
// the first is the cost change the deletion jitter alone makes between neighbouring parameter
// values (delta the noise probe's rms residual change, n points), the second the likelihood-ratio
// 95 % level for one parameter with the fit's residual deviation sigma. The range's bracket extends
// it to the neighbouring grid values outside it (the bounds when it reaches them): the interval
// reported for the parameter, since the grid resolves the range's edges only to a grid step.
struct DamageProfile {
  int parameter = 0;                  // index in the full vector
  std::vector<CostPoint> points;      // refitted; cost infinite where the refit failed
  std::vector<std::string> failures;  // one message per failed refit
  std::vector<std::string> notes;     // one per refit stopped unconverged (cost: an upper bound)
  double lo = 0.0, hi = 0.0;          // the grid values within the threshold: lowest, highest
  double bracket_lo = 0.0, bracket_hi = 0.0;
  bool at_lower = false, at_upper = false;  // the range reaches the bound
  // Whether v lies in the bracket (the round trip of a parameter against a known value).
  bool Holds(double v) const { return v >= bracket_lo && v <= bracket_hi; }
};

struct DamageFitResult {
  FitResult fit;  // its evaluations and wall_s count the whole procedure (scan to noise probe)
  std::vector<CostPoint> scan;
  std::vector<std::vector<CostPoint>> slices;  // one per free parameter, in fit.free order
  std::vector<double> fitted_force;            // F_sim at the data points, fitted parameters
  // Noise probe at the solution: rms over the points of r(p + delta) - r(p - delta) for a
  // tiny delta (1e-3 of each step, first free parameter), against the same over the
  // finite-difference step [N].
  double noise_rms = 0.0, step_change_rms = 0.0;
  DamageBootstrap bootstrap;
  int simulations = 0;  // of (1)-(4); the bootstrap's are counted in bootstrap.simulations
  double wall_s = 0.0;  // of (1)-(4)
  std::vector<DamageProfile> profiles;  // (6), one per free parameter, in fit.free order
  double profile_threshold = 0.0;       // [N^2], see DamageProfile
  double profile_lowest = 0.0;          // the lowest cost of the fit and the profiles [N^2]
  // The profile point of lowest cost, and whether it costs less than the fit by more than the
  // threshold: then the curve tells that point from the fit, which stopped in a local minimum
  // (the scan's grid missed the better basin); refit from it (its values as start: the scan
  // includes the start).
  CostPoint profile_best;
  bool fit_is_local = false;
  int profile_simulations = 0;
  int profile_passes = 0;     // continuation passes run (the last improved nothing, or 3)
  int profile_continued = 0;  // profile points the continuation lowered, over all passes
  double profile_wall_s = 0.0;
};

// The force at the data's displacements for a parameter set (NeedleSimulation::Run's force in
// use; a closed form in the tests). May throw Error (a run that stops).
using ForceModel = std::function<std::vector<double>(const NeedleSimParameters&)>;

DamageFitResult FitDamage(const ForceModel& model, const ForceCurve& data,
                          const DamageFitOptions& options);
// With the simulation (whose sample points must be the data's displacements).
DamageFitResult FitDamage(const NeedleSimulation& sim, const ForceCurve& data,
                          const DamageFitOptions& options);

// The simulation's parameters from a full parameter vector (eps_D, log10_G_f_J_m2, mu).
NeedleSimParameters ToSimParameters(const std::vector<double>& p);

}  // namespace stitchsim::calibration

#endif  // STITCHSIM_CALIBRATION_DAMAGE_FIT_H_
