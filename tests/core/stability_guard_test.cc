// The stability guard: an increment above the stable limit must be stopped with a message that
// names the step, the time and the element with the smallest stable increment.
#include <gtest/gtest.h>

#include <cmath>

#include "core/explicit_solver.h"
#include "core/scene.h"
#include "tests/core/test_models.h"

namespace stitchsim {
namespace {

// The Table 5.5 string at prestrain 1e-3 vibrating in mode 1.
Model VibratingString() {
  SceneSpec sc = testing::StringScene(100, 1e-3);
  sc.initial.push_back(testing::SineDisplacement(1, 1e-4));
  return BuildModel(sc);
}

ExplicitSettings Settings(double safety, bool guard) {
  ExplicitSettings s;
  s.duration = 1.0;
  s.max_steps = 20000;
  s.safety_factor = safety;
  s.guard_enabled = guard;
  return s;
}

TEST(StabilityGuard, FactorAboveOneIsCaughtWithinHundredStepsOfTheBlowUp) {
  // Unguarded, the same run blows up: we take the blow-up as the first step at which the
  // balance error reaches 100 % of the largest energy (the amplification factor of the highest
  // axial mode is about 2.4 a step at omega dt = 2.2, so from there to overflow is few steps).
  Model unguarded = VibratingString();
  long blow_up = -1;
  ExplicitSettings watch = Settings(1.1, false);
  watch.output_interval = 1e-300;  // observe every step
  ExplicitSolver watched(unguarded, watch);
  watched.AddObserver([&](const StepInfo& i) {
    if (blow_up < 0 && !(i.ledger->relative_error() < 1.0)) blow_up = i.step;
  });
  const RunResult u = watched.Run();
  ASSERT_GE(blow_up, 0) << "the unguarded run did not blow up: " << ToString(u.status);

  Model guarded = VibratingString();
  ExplicitSolver solver(guarded, Settings(1.1, true));
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kUnstable) << r.message;
  EXPECT_LE(r.steps, blow_up + 100);
  EXPECT_FALSE(r.warnings.empty());  // the factor above 1 was warned about
  EXPECT_NE(r.message.find("step " + std::to_string(r.steps)), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("t = "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("element yarn["), std::string::npos) << r.message;
  RecordProperty("blow_up_step", std::to_string(blow_up));
  RecordProperty("guard_step", std::to_string(r.steps));
}

TEST(StabilityGuard, DefaultFactorRunsWithoutAFalseAlarm) {
  Model m = VibratingString();
  ExplicitSolver solver(m, Settings(0.9, true));
  const RunResult r = solver.Run();
  EXPECT_EQ(r.status, RunStatus::kStepLimit) << r.message;
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_LT(r.max_relative_error, 1e-6);
}

}  // namespace
}  // namespace stitchsim
