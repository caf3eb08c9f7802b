// The hard-case stability suite: each case's expected outcome asserted. The
// cases and their scenes are in verification/reports/stability.h; `stitchsim report stability`
// lists the same cases with the same criteria (and runs the free vibration for 1e7 steps).
#include "verification/reports/stability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace stitchsim::reports {
namespace {

bool Stopped(const RunResult& r) {
  return r.status == RunStatus::kUnstable || r.status == RunStatus::kNonFinite;
}

class TimeStepAboveTheLimit : public ::testing::TestWithParam<double> {};

TEST_P(TimeStepAboveTheLimit, IsCaughtWithinHundredStepsOfTheBlowUpNamingTheElement) {
  const TimeStepCase t = TimeStepAboveLimit(GetParam());
  ASSERT_GE(t.blow_up_step, 0) << "the unguarded run did not blow up";
  const RunResult& r = t.guarded.run;
  ASSERT_TRUE(Stopped(r)) << ToString(r.status) << ": " << r.message;
  EXPECT_LE(r.steps, t.blow_up_step + 100);
  EXPECT_NE(r.message.find("element yarn["), std::string::npos) << r.message;
  EXPECT_EQ(r.critical_element.rfind("yarn[", 0), 0u) << r.critical_element;
  EXPECT_FALSE(r.warnings.empty());  // a factor above 1 is warned about
  RecordProperty("blow_up_step", std::to_string(t.blow_up_step));
  RecordProperty("guard_step", std::to_string(r.steps));
}

INSTANTIATE_TEST_SUITE_P(Factors, TimeStepAboveTheLimit, ::testing::Values(1.01, 1.1, 2.0));

TEST(Stability, SlackChainUnderGravityStaysFinite) {
  const CaseRun c = SlackChain();
  EXPECT_EQ(c.run.status, RunStatus::kCompleted) << c.run.message;
  EXPECT_TRUE(c.finite_state);
}

TEST(Stability, ZeroTensionStringStaysFinite) {
  const CaseRun c = ZeroTensionString();
  EXPECT_EQ(c.run.status, RunStatus::kCompleted) << c.run.message;
  EXPECT_TRUE(c.finite_state);
}

TEST(Stability, SnapBackTurnsTheStrainEnergyIntoMotionAndBalances) {
  const SnapBackCase s = SnapBack();
  ASSERT_EQ(s.r.run.status, RunStatus::kCompleted) << s.r.run.message;
  EXPECT_TRUE(s.r.finite_state);
  // The ledger books E_KE with v_n, exact to O((omega dt)^2) of each mode's energy; the step
  // release excites the chain's highest modes (omega dt near 1.8), which hold a small part of
  // the energy: measured 2.7e-3 of the largest energy, bound 1 % (a fifth of the 5 % guard).
  EXPECT_LT(s.r.run.max_relative_error, 1e-2);
  // At t = L/c the unloading front reaches the fixed end and the whole bar moves at c eps0:
  // E_KE = E_I(0). The lumped chain disperses the front (oscillations behind it keep some
  // strain energy): measured 0.7 % short; bound 2 %. The peak falls at L/c to within the time
  // the front needs to cross a few of the 100 elements: bound 5 %.
  EXPECT_NEAR(s.peak_kinetic / s.strain_energy0, 1.0, 0.02);
  EXPECT_NEAR(s.peak_kinetic_time / s.transit_time, 1.0, 0.05);
}

TEST(Stability, SteelOnFoamRunsAtTheSteelIncrement) {
  const CaseRun c = SteelOnFoam();
  EXPECT_EQ(c.run.status, RunStatus::kCompleted) << c.run.message;
  EXPECT_TRUE(c.finite_state);
  EXPECT_EQ(c.run.critical_element.rfind("steel[", 0), 0u) << c.run.critical_element;
}

TEST(Stability, FrictionOneOverATwoTurnHelixStaysFiniteAndFollowsCapstanNearThePulledEnd) {
  const HelixCase h = HelicalWrap(2.0);
  EXPECT_EQ(h.r.run.status, RunStatus::kCompleted) << h.r.run.message;
  EXPECT_TRUE(h.r.finite_state);
  ASSERT_TRUE(std::isfinite(h.ratio));
  // exp(mu alpha cos psi) = 2.8e5 is not reached: the pull of 0.1 % slips only part of the
  // wrap, the rest sticks; where it slips (next to the pulled end) the tension must follow
  // the capstan law. Over the last half turn: measured 1.4 %, bound 5 % (the capstan case's
  // distribution bound of 2e-3 at 4 times finer elements, times 16 for a^2, plus the sticking
  // boundary's transition).
  EXPECT_LT(h.worst_near_high_end, 0.05);
  EXPECT_GT(h.ratio, 1.0);
  EXPECT_LT(h.ratio, h.oracle_ratio);
  RecordProperty("ratio", std::to_string(h.ratio));
}

TEST(Stability, MassScalingOfHundredAndMoreIsFlaggedByTheQuasiStaticChecks) {
  // Pulled over 1 ms (80 axial transits): KE/IE 0.4 % unscaled; x100 makes the transits 10
  // times longer and KE/IE grows with the factor (8 %), x1000 (77 %) even reverses the ratio.
  EXPECT_FALSE(MassScaledDieRun(1.0, 1e-3).flagged);
  for (double factor : {100.0, 1000.0}) {
    const MassScaledDie d = MassScaledDieRun(factor, 1e-3);
    EXPECT_TRUE(d.flagged) << "factor " << factor;
    EXPECT_TRUE(d.r.finite_state);
  }
}

TEST(Stability, FreeVibrationDoesNotDrift) {
  const FreeVibrationCase f = FreeVibration(100000);
  EXPECT_EQ(f.r.run.status, RunStatus::kStepLimit) << f.r.run.message;
  EXPECT_TRUE(f.r.finite_state);
  ASSERT_GT(f.vibration_energy, 0.0);
  // Central differences conserve a shadow energy: the ledger's error oscillates at about
  // (omega_1 dt)^2 / 8 = 1e-7 of the vibration energy (omega_1 dt = 9e-4) and round-off adds
  // about sqrt(steps) 1e-16 of the prestress energy (200 times the vibration energy): 6e-12.
  // Measured 2e-7; bound 1e-5, far below any secular drift of a non-symplectic scheme.
  EXPECT_LT(f.final_error, 1e-5 * f.vibration_energy);
  // And no growth: the error at the end is not larger than its largest over the first half
  // by more than the same oscillation amplitude.
  double first_half = 0.0;
  for (const auto& [step, e] : f.history)
    if (step <= 50000) first_half = std::max(first_half, e);
  EXPECT_LT(f.final_error / f.vibration_energy, first_half + 1e-6);
}

TEST(Stability, InvertedFoamElementStopsTheRunNamingIt) {
  const InvertedCase i = InvertedFoam(false);
  ASSERT_EQ(i.r.run.status, RunStatus::kInverted) << ToString(i.r.run.status);
  EXPECT_EQ(i.inversions, 1);
  EXPECT_NE(i.r.run.message.find("element foam[0] inverted at step "), std::string::npos)
      << i.r.run.message;
  EXPECT_NE(i.r.run.message.find("(r, z) = ("), std::string::npos) << i.r.run.message;
}

TEST(Stability, CrushedFoamElementWithDamageIsDeleted) {
  const InvertedCase i = InvertedFoam(true);
  EXPECT_EQ(i.deleted, 1);
  EXPECT_TRUE(i.r.finite_state);
  EXPECT_NE(i.r.run.status, RunStatus::kNonFinite) << i.r.run.message;
  EXPECT_NE(i.r.run.status, RunStatus::kInverted) << i.r.run.message;
}

TEST(Stability, NeedleAtFiftyMetresPerSecondEndsWithAClearStatus) {
  const CaseRun c = FastNeedle();
  EXPECT_TRUE(c.finite_state);
  EXPECT_NE(c.run.status, RunStatus::kNonFinite) << c.run.message;
  if (c.run.status != RunStatus::kCompleted) {
    EXPECT_FALSE(c.run.message.empty());
  }
  EXPECT_TRUE(std::isfinite(c.run.ledger.total));
}

}  // namespace
}  // namespace stitchsim::reports
