#include "calibration/damage_report.h"

#include <cmath>
#include <sstream>

#include "core/base/error.h"

namespace stitchsim::calibration {

namespace {

// The profiles (--profile) for the report.
std::string ProfileSection(const DamageFitResult& r, const std::vector<FitParameter>& truth,
                           bool have_truth) {
  std::ostringstream o;
  o << "## Profiles of the cost (the other parameters refitted)\n\n";
  if (r.profiles.empty()) {
    o << "Not run (--profile not given): the slices above hold the other parameters, so along a "
         "valley of correlated parameters they rise where a profile stays low; rerun with "
         "--profile (7 refits per fitted parameter, 9-15 simulations each) to know which "
         "parameters the data "
         "determine.\n\n";
    return o.str();
  }
  o << "At each grid value the parameter is held and the others are refitted from the fitted "
       "values ("
    << (r.fit.free.size() == 2
            ? "the cost at the other parameter's fitted value and at the scan's values of it, "
              "then Brent's method between the best one's neighbours to a fifth of its "
              "difference step; then continuation: each refit also tries the other "
              "parameter's values at the known points nearest to it along the held one, one on "
              "each side (the profiles' points, the fit, the bootstrap's refits), and searches "
              "again from one that costs less"
            : "Levenberg-Marquardt, the fit's Ceres settings")
    << "): " << r.profile_simulations << " more simulations, " << ShowNumber(r.profile_wall_s)
    << " s";
  if (r.fit.free.size() == 2)
    o << "; continuation: " << r.profile_passes << " pass" << (r.profile_passes == 1 ? "" : "es")
      << ", " << r.profile_continued << " point" << (r.profile_continued == 1 ? "" : "s")
      << " lowered";
  o << ". Grid values whose cost lies within " << ShowNumber(r.profile_threshold)
    << " N^2 of the lowest cost found (" << ShowNumber(r.profile_lowest)
    << " N^2) cannot be told apart by this curve: the threshold is "
       "0.5 n delta^2 (the cost change the deletion jitter alone makes, delta the noise probe's "
       "rms change above) + 0.5 chi2(1, 95 %) sigma^2 (the likelihood-ratio level with the "
       "fit's residual deviation). The bracket reaches to the neighbouring grid values outside "
       "that range (the bounds when it reaches them): it is the interval the curve gives for "
       "the parameter.\n\n";
  if (r.fit_is_local) o << "**" << LocalMinimumWarning(r) << "**\n\n";
  for (const DamageProfile& pr : r.profiles) {
    const FitParameter& p = r.fit.parameters[pr.parameter];
    o << "**" << p.name << "**: " << ProfileVerdict(pr, p);
    if (have_truth) {
      const double t = truth[pr.parameter].value;
      o << "; truth " << ShowNumber(t) << ": "
        << (pr.Holds(t) ? "inside the bracket" : "OUTSIDE the bracket");
    }
    o << ".\n\n| " << p.name << " (held) |";
    for (int k : r.fit.free)
      if (k != pr.parameter) o << " " << r.fit.parameters[k].name << " (refitted) |";
    o << " cost [N^2] | within |\n|---|";
    for (std::size_t k = 1; k < r.fit.free.size(); ++k) o << "---|";
    o << "---|---|\n";
    for (const CostPoint& c : pr.points) {
      o << "| " << ShowNumber(c.p[pr.parameter]) << " |";
      for (int k : r.fit.free)
        if (k != pr.parameter) o << " " << ShowNumber(c.p[k]) << " |";
      o << " " << ShowNumber(c.cost) << " | "
        << (c.cost <= r.profile_lowest + r.profile_threshold ? "yes" : "") << " |\n";
    }
    for (const std::string& f : pr.failures) o << "\nRefit failed: " << f << "\n";
    for (const std::string& f : pr.notes) o << "\nRefit unconverged: " << f << "\n";
    o << "\n";
  }
  return o.str();
}

// The bootstrap's table (and the round trip against --truth) for the report.
std::string BootstrapSection(const DamageFitResult& r, const std::vector<FitParameter>& truth,
                             bool have_truth) {
  const DamageBootstrap& b = r.bootstrap;
  std::ostringstream o;
  o << "## Bootstrap standard errors\n\n";
  if (b.requested == 0) {
    o << "Not run (--bootstrap B not given): only the covariance errors above, which leave out "
         "the deletion jitter and are a lower bound (4.5 times too small for eps_D in the "
         "synthetic round trip of docs/calibration.md). Rerun with --bootstrap 10 for errors that "
         "include it "
         "(about 3.5 times this fit's wall time).\n\n";
    return o.str();
  }
  o << b.requested << " refits (" << b.values.size() << " converged) to curves F_sim(fitted) + "
    << "independent Gaussian noise of " << ShowNumber(b.noise_sd)
    << " N (the fit's residual standard deviation; std::mt19937_64 seed " << b.seed
    << "), each refitted as the data were (scan costs from the stored scan forces, the best "
       "scan point, the same Ceres settings): "
    << b.simulations << " more simulations, " << ShowNumber(b.wall_s)
    << " s. The bootstrap error is the root mean square of refit - fitted: the bootstrap's "
       "estimate of the estimator's root mean squared error, which includes where the fit ends "
       "in the deletion jitter, the refits' spread and their offset from the fitted value "
       "together (rms^2 = (B - 1) / B sd^2 + (mean - fitted)^2). Why not the spread alone: the "
       "refits need not scatter about the value their curves were made at (their offset is the "
       "estimator's bias as the bootstrap sees it; the fit's own stop, Ceres's function "
       "tolerance of "
    << ShowNumber(100.0 * kDamageFitFunctionTolerance) << " % of the cost, leaves up to sqrt("
    << ShowNumber(kDamageFitFunctionTolerance)
    << " (n - p)) covariance errors per parameter; the deletion jitter more), and on "
       "docs/calibration.md's "
       "fits of one needle curve with five noise seeds the spread alone was about half the "
       "fits' scatter about the truth (1.9-2.0 times smaller), the rms within 11 %. With B refits "
       "the error is itself uncertain by about 1 / sqrt(2 B) of itself ("
    << ShowNumber(100.0 / std::sqrt(2.0 * std::max(1, static_cast<int>(b.values.size()))))
    << " % here).\n\n";
  for (const std::string& f : b.failures) o << "- did not converge: " << f << "\n";
  if (!b.failures.empty()) o << "\n";
  o << "| parameter | fitted | covariance error | bootstrap error | refits' standard deviation | "
       "bootstrap mean - fitted | refits min .. max |";
  if (have_truth) o << " truth | (fitted - truth) / bootstrap error | within 2 |";
  o << "\n|---|---|---|---|---|---|---|" << (have_truth ? "---|---|---|" : "") << "\n";
  for (std::size_t a = 0; a < r.fit.free.size(); ++a) {
    const FitParameter& p = r.fit.parameters[r.fit.free[a]];
    o << "| " << p.name << " | " << ShowNumber(p.value) << " | " << ShowNumber(p.std_error) << " | "
      << ShowNumber(b.rms_error[a]) << " | " << ShowNumber(b.std_error[a]) << " | "
      << ShowNumber(b.mean[a] - p.value) << " | " << ShowNumber(b.min[a]) << " .. "
      << ShowNumber(b.max[a]) << " |";
    if (have_truth) {
      const double t = truth[r.fit.free[a]].value, z = (p.value - t) / b.rms_error[a];
      o << " " << ShowNumber(t) << " | ";
      if (b.std_error[a] == 0.0)
        o << "- | not measured (every refit ended at one point)";
      else
        o << ShowNumber(z) << " | " << (std::abs(z) < 2.0 ? "yes" : "NO");
      if (!r.profiles.empty() && (r.profiles[a].at_lower || r.profiles[a].at_upper)) {
        // A parameter the profile finds bounded on one side only has no standard error to
        // speak of: the round trip is the bracket's (Profiles below).
        o << " (not applicable: the profile gives only a bound; truth "
          << (r.profiles[a].Holds(t) ? "inside" : "OUTSIDE") << " it)";
      }
      o << " |";
    }
    o << "\n";
  }
  for (std::size_t a = 0; a < r.fit.free.size(); ++a)
    if (b.std_error[a] == 0.0)
      o << "\n"
        << r.fit.parameters[r.fit.free[a]].name
        << ": every refit ended at the same value, so the bootstrap measured no spread (the "
           "refits start at the same scan point, and in a dent of the deletion jitter every "
           "step from it is rejected): its error, that value's offset alone, is not an "
           "uncertainty; the profiles below are.\n";
  if (r.fit.free.size() == 2)
    o << "\nCorrelation of the refits: " << ShowNumber(b.correlation[0][1])
      << " (covariance: " << ShowNumber(r.fit.correlation[0][1]) << ").\n";
  o << "\n| refit | ";
  for (int k : r.fit.free) o << r.fit.parameters[k].name << " | ";
  o << "\n|---|";
  for (std::size_t a = 0; a < r.fit.free.size(); ++a) o << "---|";
  o << "\n";
  for (std::size_t i = 0; i < b.values.size(); ++i) {
    o << "| " << i + 1 << " | ";
    for (int k : r.fit.free) o << ShowNumber(b.values[i][k]) << " | ";
    o << "\n";
  }
  o << "\n";
  return o.str();
}

}  // namespace

// What a profile says of its parameter, in words (damage_fit.h, DamageProfile).
std::string ProfileVerdict(const DamageProfile& pr, const FitParameter& p) {
  const std::string range = "within the threshold from " + ShowNumber(pr.lo) + " to " +
                            ShowNumber(pr.hi) + ", bracket [" + ShowNumber(pr.bracket_lo) + ", " +
                            ShowNumber(pr.bracket_hi) + "]";
  // With a bound on one side only (or none) the parameter's standard errors do not apply.
  if (pr.at_lower && pr.at_upper)
    return "NOT DETERMINED (" + range + ": the whole bounds; its standard errors do not apply)";
  if (pr.at_lower)
    return "only an upper bound, " + p.name + " < " + ShowNumber(pr.bracket_hi) + " (" + range +
           "; its standard errors do not apply)";
  if (pr.at_upper)
    return "only a lower bound, " + p.name + " > " + ShowNumber(pr.bracket_lo) + " (" + range +
           "; its standard errors do not apply)";
  return "determined, in [" + ShowNumber(pr.bracket_lo) + ", " + ShowNumber(pr.bracket_hi) + "] (" +
         range + ")";
}

std::string LocalMinimumWarning(const DamageFitResult& r) {
  if (!r.fit_is_local) return "";
  std::string at, params;
  for (int k : r.fit.free) {
    const std::string v = ShowNumber(r.profile_best.p[k]);
    at += (at.empty() ? "" : ", ") + r.fit.parameters[k].name + " = " + v;
    params += (params.empty() ? "" : ",") + r.fit.parameters[k].name + "=" + v;
  }
  return "The fit is a local minimum: the profile point " + at + " costs " +
         ShowNumber(r.profile_best.cost) + " N^2 against the fit's " + ShowNumber(r.fit.cost) +
         " N^2, lower by more than the threshold (" + ShowNumber(r.profile_threshold) +
         " N^2), so the curve prefers it (the scan's grid missed its basin); the parameters, "
         "errors and slices above belong to the local minimum. Refit from it: --params " +
         params + " (the scan includes the start).";
}

std::string DamageReportSections(const DamageFitResult& r, const std::vector<FitParameter>& truth,
                                 bool have_truth) {
  std::ostringstream extra;
  const FitParameter& gf = r.fit.parameters[1];
  extra << "## Derived\n\n- G_f = 10^log10_G_f = " << ShowNumber(std::pow(10.0, gf.value))
        << " J/m^2";
  if (!gf.held)
    extra << " (one standard error: " << ShowNumber(std::pow(10.0, gf.value - gf.std_error))
          << " .. " << ShowNumber(std::pow(10.0, gf.value + gf.std_error)) << " J/m^2)";
  extra << "\n\n## Noise of the simulation residual\n\n"
        << "rms change of the residuals for a change of " << r.fit.parameters[r.fit.free[0]].name
        << " by +-1e-3 of its finite-difference step: " << ShowNumber(r.noise_rms)
        << " N; over the step itself: " << ShowNumber(r.step_change_rms)
        << " N. The step is justified when the second is much larger than the first. The "
           "standard errors above assume a smooth residual; this one jumps with the deletion "
           "pattern, so they understate the uncertainty (in the synthetic round trip of "
           "docs/calibration.md "
           "eps_D came back 5.8 of them off, 1.3 bootstrap errors): read them as a lower bound; "
           "the bootstrap errors below include the jitter.\n\n"
        << BootstrapSection(r, truth, have_truth) << "## Coarse scan (" << r.scan.size()
        << " simulations; the last row is the start)\n\n"
        << "| eps_D | G_f [J/m^2] | mu | cost [N^2] |\n|---|---|---|---|\n";
  for (const CostPoint& c : r.scan)
    extra << "| " << ShowNumber(c.p[0]) << " | " << ShowNumber(std::pow(10.0, c.p[1])) << " | "
          << ShowNumber(c.p[2]) << " | " << ShowNumber(c.cost) << " |\n";
  extra << "\n## Cost along each fitted parameter through the solution\n\n"
        << "Slices (the other parameters at their fitted values, not re-optimised). A flat "
           "slice means the data do not determine that parameter.\n\n";
  for (std::size_t f = 0; f < r.slices.size(); ++f) {
    const int k = r.fit.free[f];
    extra << "| " << r.fit.parameters[k].name << " | cost [N^2] |\n|---|---|\n";
    for (const CostPoint& c : r.slices[f])
      extra << "| " << ShowNumber(c.p[k]) << " | " << ShowNumber(c.cost) << " |\n";
    extra << "\n";
  }
  extra << ProfileSection(r, truth, have_truth);
  return extra.str();
}

}  // namespace stitchsim::calibration
