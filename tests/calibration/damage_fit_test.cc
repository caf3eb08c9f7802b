#include "calibration/damage_fit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "calibration/damage_report.h"
#include "core/base/error.h"

namespace stitchsim::calibration {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// A smooth stand-in for the simulation with the shape of a needle curve: a force rising with
// d, its slope set by eps_D and its curvature by G_f (both identifiable), scaled by mu.
std::vector<double> Fake(const NeedleSimParameters& p, const std::vector<double>& d,
                         bool with_gf = true) {
  std::vector<double> f;
  for (double x : d) {
    const double s = x / 30e-3;
    f.push_back(10.0 * p.friction / 0.3 *
                (p.initiation_strain * 4.0 * s +
                 (with_gf ? 2.0 * std::log10(p.fracture_energy) * s * s : 0.0) + 0.5));
  }
  return f;
}

// A curve of `model` (called as model(parameters, displacements)) at d = 1 .. 30 mm plus
// Gaussian noise [N].
template <class Model>
ForceCurve NoisyCurve(const Model& model, const NeedleSimParameters& truth, double noise,
                      unsigned seed) {
  ForceCurve c;
  c.source = "fake";
  for (int i = 1; i <= 30; ++i) c.displacement.push_back(i * 1e-3);
  c.force = model(truth, c.displacement);
  std::mt19937 rng(seed);
  std::normal_distribution<double> e(0.0, noise);
  for (double& v : c.force) v += e(rng);
  return c;
}

ForceCurve FakeData(const NeedleSimParameters& truth, double noise, unsigned seed) {
  return NoisyCurve(
      [](const NeedleSimParameters& p, const std::vector<double>& d) { return Fake(p, d); }, truth,
      noise, seed);
}

// The parameters of the smooth model's curves: eps_D 1.6, G_f 20 J/m^2, mu 0.3.
NeedleSimParameters SmoothTruth() {
  NeedleSimParameters truth;
  truth.initiation_strain = 1.6;
  truth.fracture_energy = 20.0;
  return truth;
}

DamageFitOptions Options() {
  DamageFitOptions o;
  NeedleSimParameters start;  // eps_D 1.1, G_f 1, mu 0.3
  o.parameters = DefaultDamageParameters(start);
  o.scan_points = {3, 3, 3};
  o.slice_points = 5;
  o.threads = 2;
  return o;
}

TEST(DamageFit, RecoversTheParametersOfASmoothModelWithinTwoStandardErrors) {
  const ForceCurve data = FakeData(SmoothTruth(), 0.2, 5);
  const std::vector<double> d = data.displacement;
  const DamageFitResult r =
      FitDamage([&](const NeedleSimParameters& p) { return Fake(p, d); }, data, Options());
  ASSERT_EQ(r.fit.free.size(), 2u);
  const FitParameter& e = r.fit.parameters[0];
  const FitParameter& g = r.fit.parameters[1];
  EXPECT_LT(std::abs(e.value - 1.6), 2.0 * e.std_error);
  EXPECT_LT(std::abs(g.value - std::log10(20.0)), 2.0 * g.std_error);
  EXPECT_GT(e.std_error, 0.0);
  EXPECT_TRUE(r.fit.parameters[2].held);
  EXPECT_DOUBLE_EQ(r.fit.parameters[2].value, 0.3);
  EXPECT_EQ(r.scan.size(), 3u * 3u + 1u);
  ASSERT_EQ(r.slices.size(), 2u);
  // Every slice point costs at least the solution (the slices pass through the minimum).
  for (const auto& slice : r.slices)
    for (const CostPoint& c : slice) EXPECT_GE(c.cost, r.fit.cost * (1.0 - 1e-9));
  // A smooth model has no noise: the tiny change is 1e-3 of the step's, linearly.
  EXPECT_NEAR(r.noise_rms / r.step_change_rms, 1e-3, 1e-6);
  EXPECT_EQ(r.fitted_force.size(), data.force.size());
  EXPECT_GT(r.simulations, 10);
  // The Jacobian (4 simulations here) is evaluated at the start and at each accepted point only:
  // the projected line search asks for costs alone (least_squares.cc). With Ceres's default
  // cubic interpolation every trial point also costs a Jacobian (41 against 22 simulations in
  // the coarse round trip).
  EXPECT_GE(r.fit.successful_steps, 1);
  EXPECT_EQ(r.fit.jacobians, r.fit.successful_steps + 1);
}

// Oracle of the bootstrap: for a model linear in its parameters (Fake is linear in eps_D and
// log10 G_f) the refits to F(p_hat) + e_b, e_b ~ N(0, sigma^2), are p_hat + (J^T J)^-1 J^T e_b
// exactly, whose covariance is sigma^2 (J^T J)^-1: the covariance standard errors. With B = 200
// replicates the sample standard deviation has a relative sampling error of 1 / sqrt(2 (B - 1)) =
// 5 %; tolerance 20 % (4 of those); the correlation's sampling error is (1 - rho^2) / sqrt(B),
// tolerance 4 of it. The mean of the refits is not p_hat exactly: each refit starts at the same
// scan point and Ceres stops on the function tolerance (kDamageFitFunctionTolerance of the cost)
// without taking the last step, which leaves the same offset in every refit (measured: 0.27
// standard errors in both parameters at a 1e-2 tolerance, 0.21 at 5 %; printed below); the bound of
// that offset is the cost excess tol cost = 0.5 sigma^2 (n - p) tol over the minimum, i.e. sqrt(tol
// (n - p)) standard errors per parameter (n = 30, p = 2; 1.18 at 5 %), plus the mean's sampling
// error (4 / sqrt(B) = 0.28 of them).
TEST(DamageFit, BootstrapOfALinearModelReproducesTheCovarianceErrors) {
  const ForceCurve data = FakeData(SmoothTruth(), 0.2, 5);
  const std::vector<double> d = data.displacement;
  DamageFitOptions o = Options();
  o.bootstrap = 200;
  o.bootstrap_seed = 11;
  const DamageFitResult r =
      FitDamage([&](const NeedleSimParameters& p) { return Fake(p, d); }, data, o);
  const DamageBootstrap& b = r.bootstrap;
  ASSERT_EQ(b.values.size(), 200u);
  EXPECT_TRUE(b.failures.empty());
  EXPECT_DOUBLE_EQ(b.noise_sd, r.fit.sigma);
  ASSERT_EQ(b.std_error.size(), 2u);
  for (int a = 0; a < 2; ++a) {
    const double cov_se = r.fit.parameters[r.fit.free[a]].std_error;
    std::printf(
        "%s: bootstrap standard error %.4g, covariance %.4g (ratio %.3f); mean - fitted %.3f "
        "covariance errors\n",
        r.fit.parameters[r.fit.free[a]].name.c_str(), b.std_error[a], cov_se,
        b.std_error[a] / cov_se, (b.mean[a] - r.fit.parameters[r.fit.free[a]].value) / cov_se);
    EXPECT_NEAR(b.std_error[a] / cov_se, 1.0, 0.20) << r.fit.parameters[r.fit.free[a]].name;
    // The refits scatter about the fitted value (the bootstrap's truth), offset by at most the
    // stopping bound (above).
    EXPECT_NEAR(b.mean[a], r.fit.parameters[r.fit.free[a]].value,
                (std::sqrt(kDamageFitFunctionTolerance * 28.0) + 4.0 / std::sqrt(200.0)) * cov_se);
    EXPECT_LE(b.min[a], b.mean[a]);
    EXPECT_GE(b.max[a], b.mean[a]);
    // The reported bootstrap error, the rms of refit - fitted, is the spread and the offset
    // together: rms^2 = (B - 1) / B sd^2 + (mean - fitted)^2 (an identity, to round-off), so for
    // this unbiased estimator it agrees with the covariance error as the spread does, within
    // the spread's 20 % and the offset's bound (above) in quadrature.
    const double offset = b.mean[a] - r.fit.parameters[r.fit.free[a]].value;
    EXPECT_NEAR(b.rms_error[a] * b.rms_error[a],
                199.0 / 200.0 * b.std_error[a] * b.std_error[a] + offset * offset,
                1e-9 * b.rms_error[a] * b.rms_error[a]);
    const double bound = std::sqrt(kDamageFitFunctionTolerance * 28.0) + 4.0 / std::sqrt(200.0);
    EXPECT_GE(b.rms_error[a] / cov_se, 0.8 * std::sqrt(199.0 / 200.0));
    EXPECT_LE(b.rms_error[a] / cov_se, std::sqrt(1.2 * 1.2 + bound * bound));
    std::printf("%s: bootstrap error (rms of refit - fitted) %.4g, ratio to covariance %.3f\n",
                r.fit.parameters[r.fit.free[a]].name.c_str(), b.rms_error[a],
                b.rms_error[a] / cov_se);
  }
  const double rho = r.fit.correlation[0][1];
  EXPECT_NEAR(b.correlation[0][1], rho, 4.0 * (1.0 - rho * rho) / std::sqrt(200.0));
  EXPECT_GT(b.simulations, 0);
  // The same seed gives the same replicates (the draws are made in replicate order, before the
  // parallel refits).
  o.bootstrap = 4;
  const DamageFitResult r1 =
      FitDamage([&](const NeedleSimParameters& p) { return Fake(p, d); }, data, o);
  o.threads = 1;
  const DamageFitResult r2 =
      FitDamage([&](const NeedleSimParameters& p) { return Fake(p, d); }, data, o);
  EXPECT_EQ(r1.bootstrap.values, r2.bootstrap.values);
}

// Profiles (DamageProfile): for the smooth model both parameters are determined, each profile
// point costs no more than the slice point it starts from (the refit starts there and keeps its
// best point), and the brackets hold the truth without reaching a bound.
TEST(DamageFit, ProfilesOfASmoothModelDetermineBothParameters) {
  const ForceCurve data = FakeData(SmoothTruth(), 0.2, 5);
  const std::vector<double> d = data.displacement;
  DamageFitOptions o = Options();
  o.profile = true;
  const DamageFitResult r =
      FitDamage([&](const NeedleSimParameters& p) { return Fake(p, d); }, data, o);
  ASSERT_EQ(r.profiles.size(), 2u);
  // Smooth: the threshold is the likelihood-ratio level 0.5 x 3.841 sigma^2 (jitter ~ 0).
  EXPECT_NEAR(r.profile_threshold, 0.5 * 3.841 * r.fit.sigma * r.fit.sigma,
              1e-3 * r.profile_threshold);
  const double t[2] = {1.6, std::log10(20.0)};
  for (int q = 0; q < 2; ++q) {
    const DamageProfile& pr = r.profiles[q];
    EXPECT_EQ(pr.parameter, q);
    EXPECT_TRUE(pr.failures.empty());
    ASSERT_EQ(pr.points.size(), r.slices[q].size());
    for (std::size_t i = 0; i < pr.points.size(); ++i)
      EXPECT_LE(pr.points[i].cost, r.slices[q][i].cost * (1.0 + 1e-12));
    EXPECT_FALSE(pr.at_lower);
    EXPECT_FALSE(pr.at_upper);
    EXPECT_LE(pr.bracket_lo, t[q]);
    EXPECT_GE(pr.bracket_hi, t[q]);
    // Each point is the cost's minimum over the other parameter (the other's bounds searched by
    // brute force on a 1e-4 grid), located to within twice the search's tolerance (0.01 in eps_D,
    // 0.02 in log10 G_f: damage_fit.h): the cost is quadratic in each, so Brent's bound holds.
    const int k = 1 - q;
    const double lo = o.parameters[k].lower, hi = o.parameters[k].upper;
    for (const CostPoint& c : pr.points) {
      double best = 0.0, best_cost = std::numeric_limits<double>::infinity();
      for (double v = lo; v <= hi + 1e-12; v += 1e-4) {
        std::vector<double> p = c.p;
        p[k] = v;
        const std::vector<double> f = Fake(ToSimParameters(p), d);
        double cost = 0.0;
        for (std::size_t i = 0; i < f.size(); ++i)
          cost += 0.5 * (f[i] - data.force[i]) * (f[i] - data.force[i]);
        if (cost < best_cost) best = v, best_cost = cost;
      }
      EXPECT_NEAR(c.p[k], best, 2.0 * (k == 0 ? 0.01 : 0.02) + 1e-4) << "held " << c.p[q];
    }
  }
  EXPECT_FALSE(r.fit_is_local);
  std::printf("profiles: %d simulations, %d continuation passes, %d points lowered\n",
              r.profile_simulations, r.profile_passes, r.profile_continued);
  EXPECT_GT(r.profile_simulations, 0);
  // A refit: the fitted value and the scan's 3 values of the other parameter, then Brent's
  // method (at most 20, its first memoised); each continuation pass at most 2 candidates per
  // point, and Brent's method again (at most 19 new runs) for each point it lowers.
  EXPECT_LE(r.profile_simulations,
            2 * 5 * (4 + 19) + r.profile_passes * 2 * 5 * 2 + r.profile_continued * 19);
}

// A parameter the force hardly depends on below a level (as G_f below a few tens of J/m^2 in
// the needle scene: docs/calibration.md, "G_f not determined"): its profile is flat from the lower
// bound to that level and rises above it, so the curve gives only an upper bound, which must hold
// the truth; the slope parameter stays determined. The weak dependence below the level (0.002 per
// decade) keeps the covariance computable; its cost change over the flat range, at most about
// 0.03 N^2 (0.003 measured), is below the threshold (0.5 x 3.841 x 0.2^2 = 0.077 N^2).
TEST(DamageFit, AProfileFlatUpToALevelGivesOnlyAnUpperBound) {
  auto model = [](const NeedleSimParameters& p, const std::vector<double>& d) {
    const double g = std::log10(p.fracture_energy);
    std::vector<double> f;
    for (double x : d) {
      const double s = x / 30e-3;
      f.push_back(10.0 * (4.0 * p.initiation_strain * s +
                          (0.002 * g + 2.0 * std::max(g - 1.5, 0.0)) * s * s + 0.5));
    }
    return f;
  };
  NeedleSimParameters truth;
  truth.initiation_strain = 1.4;
  truth.fracture_energy = 3.0;
  const ForceCurve data = NoisyCurve(model, truth, 0.2, 11);
  const std::vector<double> d = data.displacement;
  DamageFitOptions o = Options();
  o.profile = true;
  const DamageFitResult r =
      FitDamage([&](const NeedleSimParameters& p) { return model(p, d); }, data, o);
  ASSERT_EQ(r.profiles.size(), 2u);
  const DamageProfile& g = r.profiles[1];
  for (const CostPoint& c : g.points)
    std::printf("profile log10 G_f %.3f: eps_D %.4f, cost %.4f N^2 (threshold %.4f above %.4f)\n",
                c.p[1], c.p[0], c.cost, r.profile_threshold, r.profile_lowest);
  EXPECT_TRUE(g.at_lower);
  EXPECT_FALSE(g.at_upper);
  EXPECT_LE(g.bracket_lo, std::log10(3.0));
  EXPECT_GE(g.bracket_hi, std::log10(3.0));
  EXPECT_LE(g.bracket_hi, 3.0);  // the profile rises above 1.5: bounded above inside the bounds
  const DamageProfile& eps = r.profiles[0];
  EXPECT_FALSE(eps.at_lower || eps.at_upper);
  EXPECT_LE(eps.bracket_lo, 1.4);
  EXPECT_GE(eps.bracket_hi, 1.4);
}

// Two basins, the better one narrow and between the scan's grid values (as the experiment's
// eps_D ~ 1.4 valley between the scan's 1.125 and 1.675). Broad (eps_D outside 1.8 .. 2.1): a
// misfit 0.3 F sin(7 s) that the parameters' shapes s and s^2 cannot take up, minimum near
// eps_D 0.95, log10 G_f 2.5; narrow (eps_D in 1.8 .. 2.1, missed by the scan's 2.133): exact at
// eps_D 1.95 (a slice grid value: 0.3, 0.85, 1.4, 1.95, 2.5), log10 G_f 1. The fit stays in the
// broad basin; the profiles find the narrow one, whose cost (the noise's) is below the fit's by
// far more than the threshold (0.5 x 3.841 sigma^2): a local minimum, said so, with the point to
// refit from; refitted from it, the fit is the narrow minimum and no longer marked.
TEST(DamageFit, AProfilePointBelowTheFitMarksTheFitALocalMinimum) {
  auto model = [](const NeedleSimParameters& p, const std::vector<double>& d) {
    const double e = p.initiation_strain, g = std::log10(p.fracture_energy);
    const bool narrow = std::abs(e - 1.95) < 0.15;
    std::vector<double> f;
    for (double x : d) {
      const double s = x / 30e-3;
      f.push_back(
          narrow ? 20.0 * (s + s * (e - 1.95) / 0.1 + 0.5 * s * s * (g - 1.0))
                 : 20.0 * (s + 0.3 * std::sin(7.0 * s) + s * (e - 0.95) + 0.5 * s * s * (g - 2.5)));
    }
    return f;
  };
  ForceCurve data;
  data.source = "fake";
  for (int i = 1; i <= 30; ++i) data.displacement.push_back(i * 1e-3);
  std::mt19937 rng(5);
  std::normal_distribution<double> e(0.0, 0.1);
  for (double x : data.displacement) data.force.push_back(20.0 * x / 30e-3 + e(rng));
  const std::vector<double> d = data.displacement;
  DamageFitOptions o = Options();
  o.profile = true;
  const DamageFitResult r =
      FitDamage([&](const NeedleSimParameters& p) { return model(p, d); }, data, o);
  EXPECT_GT(std::abs(r.fit.parameters[0].value - 1.95), 0.15);  // the broad basin
  EXPECT_TRUE(r.fit_is_local);
  EXPECT_NEAR(r.profile_best.p[0], 1.95, 0.03);  // Brent's method: within 2 x 0.01 (+ noise)
  EXPECT_LT(r.profile_best.cost, r.fit.cost - r.profile_threshold);
  EXPECT_THAT(LocalMinimumWarning(r),
              AllOf(HasSubstr("local minimum"), HasSubstr("--params eps_D=")));
  // Continuation: the G_f profile's candidates for eps_D (the fit's, in the broad basin, and the
  // scan's 0.667, 1.4, 2.133) all lie outside the narrow valley, but the eps_D profile's point at
  // 1.95 has found it (at log10 G_f ~ 1, a scan value) and passes it on to the G_f profile's point
  // at log10 G_f = 1 (grid -1, 0, 1, 2, 3), which is then in the valley too.
  const CostPoint& at1 = r.profiles[1].points[2];
  EXPECT_DOUBLE_EQ(at1.p[1], 1.0);
  EXPECT_LT(std::abs(at1.p[0] - 1.95), 0.15) << at1.p[0];
  EXPECT_LT(at1.cost, r.fit.cost - r.profile_threshold);
  EXPECT_GE(r.profile_continued, 1);
  EXPECT_GE(r.profile_passes, 2);  // the last pass improves nothing
  o.parameters[0].start = r.profile_best.p[0];
  o.parameters[1].start = r.profile_best.p[1];
  const DamageFitResult again =
      FitDamage([&](const NeedleSimParameters& p) { return model(p, d); }, data, o);
  EXPECT_NEAR(again.fit.parameters[0].value, 1.95, 0.01);
  EXPECT_NEAR(again.fit.parameters[1].value, 1.0, 0.1);
  EXPECT_FALSE(again.fit_is_local);
  EXPECT_EQ(LocalMinimumWarning(again), "");
}

// A cost that rises steeply beyond the minimum (an exponential in eps_D, as the deletion
// cascade makes the needle's force rise once eps_D passes a level): from the start 1.0 the
// Gauss-Newton step (e^3 - 1) / 10 = 1.9 lands on the bound 2.5, whose cost is 10^10 times the
// start's, and Ceres's projected line search cuts it to 1e-3 of itself at once; the cut step
// changes the cost by 0.2 %, below the function tolerance, and Ceres reports convergence at the
// start (measured without the restarts: 0 iterations, eps_D 1.0, cost 1899 N^2), as on the
// round trip's curve at seed 6. The fit must not end at a point that costs more than one it has
// evaluated (by more than the function tolerance): it restarts from the lowest one
// (damage_fit.cc, LocalFit), here its difference point 0.05 higher, and reaches the minimum.
TEST(DamageFit, AFitThatStopsAboveAPointItEvaluatedRestartsFromIt) {
  auto model = [](const NeedleSimParameters& p, const std::vector<double>& d) {
    std::vector<double> f;
    for (double x : d)
      f.push_back(20.0 * x / 30e-3 * (std::exp(10.0 * (p.initiation_strain - 1.3)) - 1.0));
    return f;
  };
  NeedleSimParameters truth;
  truth.initiation_strain = 1.3;
  const ForceCurve data = NoisyCurve(model, truth, 0.1, 7);
  const std::vector<double> d = data.displacement;
  DamageFitOptions o = Options();
  o.parameters[0].start = 1.0;
  o.parameters[1].held = true;
  o.scan_points = {1, 1, 1};  // eps_D 1.4 against the start 1.0, which costs less
  const DamageFitResult r =
      FitDamage([&](const NeedleSimParameters& p) { return model(p, d); }, data, o);
  const FitResult& f = r.fit;
  std::printf("eps_D %.4f +- %.4f, cost %.4g, %d restarts, %d iterations, %d evaluations: %s\n",
              f.parameters[0].value, f.parameters[0].std_error, f.cost, f.restarts, f.iterations,
              f.evaluations, f.termination.c_str());
  EXPECT_GE(f.restarts, 1);
  EXPECT_NEAR(f.parameters[0].value, 1.3, 0.01);
}

TEST(DamageFit, ABootstrapOfOneReplicateIsRefused) {
  NeedleSimParameters truth;
  const ForceCurve data = FakeData(truth, 0.2, 5);
  const std::vector<double> d = data.displacement;
  DamageFitOptions o = Options();
  o.bootstrap = 1;
  EXPECT_THAT([&] { FitDamage([&](const NeedleSimParameters& p) { return Fake(p, d); }, data, o); },
              ::testing::ThrowsMessage<Error>(HasSubstr("bootstrap replicates 1")));
}

TEST(DamageFit, AParameterTheForceDoesNotDependOnIsReportedNotIdentifiable) {
  NeedleSimParameters truth;
  truth.initiation_strain = 1.4;
  const ForceCurve data = FakeData(truth, 0.2, 9);
  const std::vector<double> d = data.displacement;
  EXPECT_THAT(
      [&] {
        FitDamage([&](const NeedleSimParameters& p) { return Fake(p, d, false); }, data, Options());
      },
      ::testing::ThrowsMessage<Error>(
          AllOf(HasSubstr("rank deficient"), HasSubstr("log10_G_f_J_m2"))));
}

TEST(DamageFit, AFailedScanRunIsSkippedAndAWrongSizeIsAnError) {
  const ForceCurve data = FakeData(SmoothTruth(), 0.2, 5);
  const std::vector<double> d = data.displacement;
  int failures = 0;
  const DamageFitResult r = FitDamage(
      [&](const NeedleSimParameters& p) {
        if (p.initiation_strain < 0.7) {
          ++failures;
          throw Error("stopped: inverted element");
        }
        return Fake(p, d);
      },
      data, Options());
  EXPECT_GT(failures, 0);
  int infinite = 0;
  for (const CostPoint& c : r.scan) infinite += std::isinf(c.cost);
  EXPECT_EQ(infinite, 3);  // the eps_D = 0.667 column of the 3 x 3 scan
  EXPECT_LT(std::abs(r.fit.parameters[0].value - 1.6), 2.0 * r.fit.parameters[0].std_error);
  EXPECT_THAT(
      [&] {
        FitDamage([&](const NeedleSimParameters&) { return std::vector<double>(3, 0.0); }, data,
                  Options());
      },
      ::testing::ThrowsMessage<Error>(HasSubstr("every scan simulation failed")));
}

}  // namespace
}  // namespace stitchsim::calibration
