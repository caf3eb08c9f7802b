// The synthetic round trip of the damage fit on a coarse needle scene: a curve
// made by the scene at known parameters plus recorded noise is fitted, and the parameter must
// come back within two reported standard errors. The scene is small and mass scaled x100 so
// that one run takes about 0.1 s: what is tested is the fit against the model it inverts, for
// which quasi-static accuracy does not matter (the curve and the fit run the same scene).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "calibration/damage_fit.h"
#include "verification/needle_sim.h"
#include "verification/suite.h"

namespace stitchsim::calibration {
namespace {

// data/scenes/tiny_needle.toml (12 x 24 elements, 6 mm of foam, mass scaled x100), shared with
// the command-line test app.calibrate_damage.
std::string TinyScene() { return DataPath("scenes/tiny_needle.toml"); }

TEST(DamageRoundTrip, ParametersComeBackWithinTwoStandardErrors) {
  std::vector<double> d;
  for (int i = 1; i <= 14; ++i) d.push_back(0.5e-3 * i);  // 0.5 .. 7 mm
  const NeedleSimulation sim(TinyScene(), d, 0.5e-3);
  NeedleSimParameters truth = sim.scene_parameters();
  truth.initiation_strain = 1.3;
  ForceCurve data;
  data.source = "synthetic";
  data.displacement = d;
  data.force = sim.Run(truth).force;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> e(0.0, 0.1);  // [N]
  for (double& f : data.force) f += e(rng);

  DamageFitOptions o;
  o.parameters = DefaultDamageParameters(sim.scene_parameters());  // starts at eps_D = 1.1
  o.parameters[1].held = true;  // G_f: see the report; this test is about eps_D
  o.scan_points = {4, 4, 4};    // eps_D alone is free: 4 + 1 scan runs
  o.slice_points = 5;
  o.threads = 2;
  o.bootstrap = 10;  // as the report's round trip (--bootstrap 10)
  const DamageFitResult r = FitDamage(sim, data, o);
  const FitParameter& eps = r.fit.parameters[0];
  std::printf(
      "round trip: eps_D %.4f +- %.4f (truth %.2f), %d iterations (%d line-search steps, %d "
      "Jacobians), %d simulations, %.1f s, noise "
      "probe "
      "%.3g N vs %.3g N over the step\n",
      eps.value, eps.std_error, truth.initiation_strain, r.fit.iterations, r.fit.line_search_steps,
      r.fit.jacobians, r.simulations, r.wall_s, r.noise_rms, r.step_change_rms);
  std::printf(
      "bootstrap: eps_D error %.4f (rms of refit - fitted; standard deviation %.4f; %zu of 10 "
      "refits), %d simulations, %.1f s\n",
      r.bootstrap.rms_error[0], r.bootstrap.std_error[0], r.bootstrap.values.size(),
      r.bootstrap.simulations, r.bootstrap.wall_s);
  // Both reported errors: the covariance one (smooth-residual approximation) and the bootstrap
  // one (which includes the deletion jitter, damage_fit.h).
  EXPECT_LT(std::abs(eps.value - truth.initiation_strain), 2.0 * eps.std_error)
      << "eps_D " << eps.value << " +- " << eps.std_error;
  ASSERT_EQ(r.bootstrap.values.size(), 10u);
  // The reported bootstrap error (the rms of refit - fitted), and the refits' spread alone.
  EXPECT_LT(std::abs(eps.value - truth.initiation_strain), 2.0 * r.bootstrap.rms_error[0])
      << "eps_D " << eps.value << " +- " << r.bootstrap.rms_error[0] << " (bootstrap)";
  EXPECT_LT(std::abs(eps.value - truth.initiation_strain), 2.0 * r.bootstrap.std_error[0])
      << "eps_D " << eps.value << " +- " << r.bootstrap.std_error[0] << " (bootstrap spread)";
  EXPECT_GT(eps.std_error, 0.0);
  EXPECT_LT(eps.std_error, 0.2);  // the curve does determine eps_D
  EXPECT_EQ(r.fit.free.size(), 1u);
}

}  // namespace
}  // namespace stitchsim::calibration
