// The stability guard: an increment above the stable limit must be stopped with a message that
// names the step, the time and the element with the smallest stable increment.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "core/solver/operator.h"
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

// A hidden energy source: negative damping f = +beta m v whose work is not booked (as a contact
// or a material that created energy would be). The vibration energy then grows as
// exp(beta t), by a factor 1 + beta dt a step, far more slowly than the guard's growth test
// (x4 over 5 steps), so the run reaches its end; the final check must flag it rather than
// print it as a result. beta = 2000 1/s over 2 ms: the vibration energy grows x55, the balance
// error to about 20 % of the largest energy (the string's prestress energy).
class HiddenSource : public ForceContributor {
 public:
  double AddForces(double, Model& m) override {
    for (int d = 0; d < 3; ++d)
      for (std::size_t i = 0; i < m.nodes.size(); ++i)
        m.nodes.f[d][i] += 2000.0 * m.nodes.mass[i] * m.nodes.v[d][i];
    return 0.0;
  }
  std::string name() const override { return "hidden source"; }
};

TEST(StabilityGuard, ASlowEnergyGainIsFlaggedAtTheEnd) {
  Model m = VibratingString();
  m.contributors.push_back(std::make_unique<HiddenSource>());
  ExplicitSettings s = Settings(0.9, true);
  s.max_steps = 0;
  s.duration = 2e-3;
  ExplicitSolver solver(m, s);
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kEnergyBalance)
      << ToString(r.status) << ": balance error " << r.ledger.relative_error();
  EXPECT_GT(r.ledger.relative_error(), s.energy_guard);
  EXPECT_NE(r.message.find("do not trust"), std::string::npos) << r.message;
  EXPECT_STREQ(ToString(r.status), "energy-balance");
  // Without the hidden source the same run completes.
  Model clean = VibratingString();
  ExplicitSolver ok(clean, s);
  EXPECT_EQ(ok.Run().status, RunStatus::kCompleted);
}

// 50 elements of a 0.1 m nylon monofilament of 1 mm diameter along x.
ChainSpec NylonChain() {
  ChainSpec c;
  c.name = "yarn";
  c.end = {0.1, 0.0, 0.0};
  c.elements = 50;
  c.material.youngs_modulus = 3e9;
  c.material.density = 1153.0;
  c.material.area = 0.785e-6;
  return c;
}

// A chain under compression (prestrain -0.02 between fixed ends, in the x-y plane, under
// gravity) buckles, shortest waves first, and central differences do not conserve the ledger's
// energy there: its balance error is second order in dt (7.7e-2, 2.4e-2, 5.0e-3 of the largest
// energy at safety factors 0.9, 0.45, 0.225), the integrator's own, not a booking error. The
// integrator's energy uncertainty (dt^2 / 8) sum m a^2, an exact bound for a linear model at a
// constant increment, bounds it here too (measured 0.36 .. 0.49 of it; asserted: between a
// fifth of it and it) and falls as dt^2; the guard counts only the error beyond it, so this run
// completes, as it should, also under a guard of 1 % (its final error is 1.4 % at safety 0.9,
// against an uncertainty of 21 %).
Model BucklingChain() {
  SceneSpec sc;
  ChainSpec c = NylonChain();
  c.prestrain = -0.02;
  sc.chains.push_back(c);
  sc.boundaries.push_back({"yarn.start", {true, true, true}});
  sc.boundaries.push_back({"yarn.end", {true, true, true}});
  sc.boundaries.push_back({"yarn.all", {false, false, true}});
  InitialFieldSpec f;
  f.shape = InitialFieldSpec::Shape::kSine;
  f.chain = "yarn";
  f.value = 1e-6;
  sc.initial.push_back(f);
  sc.gravity = {0.0, -9.81, 0.0};
  return BuildModel(sc);
}

TEST(StabilityGuard, ABucklingChainsBalanceErrorIsTheIntegratorsOwn) {
  double previous = 0.0;
  for (double safety : {0.9, 0.45, 0.225}) {
    Model m = BucklingChain();
    ExplicitSettings s = Settings(safety, true);
    s.max_steps = 0;
    s.duration = 0.02;
    s.energy_guard = 0.01;
    ExplicitSolver solver(m, s);
    const RunResult r = solver.Run();
    EXPECT_EQ(r.status, RunStatus::kCompleted) << safety << ": " << r.message;
    const double integrator = r.integrator_energy / r.ledger.largest;
    EXPECT_LE(r.max_relative_error, integrator) << "safety factor " << safety;
    EXPECT_GE(r.max_relative_error, 0.2 * integrator) << "safety factor " << safety;
    if (previous > 0.0) {
      EXPECT_LT(integrator, previous / 3.0) << "safety factor " << safety;
    }
    previous = integrator;
  }
}

// The allowance does not hide a booking error: the buckling chain with the hidden source of
// negative damping above is still flagged at its end.
TEST(StabilityGuard, TheIntegratorsAllowanceDoesNotHideAHiddenSource) {
  Model m = BucklingChain();
  m.contributors.push_back(std::make_unique<HiddenSource>());
  ExplicitSettings s = Settings(0.9, true);
  s.max_steps = 0;
  s.duration = 0.02;
  ExplicitSolver solver(m, s);
  const RunResult r = solver.Run();
  EXPECT_NE(r.status, RunStatus::kCompleted) << r.message;
}

// A free chain (no supports) with a sine sag of 1 mm, dropped under gravity onto a plane 1 mm
// below its lowest point: its nodes touch at different times and bounce.
Model DroppedChain(ContactSpec::Variant variant) {
  SceneSpec sc;
  sc.chains.push_back(NylonChain());
  sc.boundaries.push_back({"yarn.all", {false, false, true}});
  InitialFieldSpec f;
  f.shape = InitialFieldSpec::Shape::kSine;
  f.chain = "yarn";
  f.value = 1e-3;
  f.direction = {0.0, -1.0, 0.0};
  sc.initial.push_back(f);
  sc.gravity = {0.0, -9.81, 0.0};
  RigidSpec r;
  r.name = "floor";
  r.shape = RigidSpec::Shape::kPlane;
  r.point = {0.0, -2.2e-3, 0.0};
  r.normal = {0.0, 1.0, 0.0};
  sc.rigids.push_back(r);
  ContactSpec k;
  k.chain = "yarn";
  k.rigid = "floor";
  k.variant = variant;
  k.fibre_radius = 0.2e-3;
  sc.contacts.push_back(k);
  return BuildModel(sc);
}

// A dropped chain's balance error is the integrator's and the contact onsets': a penalty force
// that switches on within a step acts, for the integrator, over the step's whole approach, while
// the spring stores only 0.5 k g^2 of the penetration g (likewise on release). Measured at safety
// factors 0.9, 0.45, 0.225: node contact 4.9e-2, 1.8e-2, 3.6e-3 of the largest energy against
// an integrator term of 2.9e-2, 7.2e-3, 1.8e-3 alone (so the guard stopped it) and an onset term
// of 5.9e-2, 1.7e-2, 3.7e-3 (0.55-0.77 of the two together); segment contact likewise, 0.68-0.77.
// Asserted: the error within the two, above a fifth of them, and above the integrator's alone for
// node contact at the largest increment (the onset term is needed).
TEST(StabilityGuard, ADroppedChainsBalanceErrorIsTheIntegratorsAndTheContactOnsets) {
  for (auto variant : {ContactSpec::Variant::kNode, ContactSpec::Variant::kSegment})
    for (double safety : {0.9, 0.45, 0.225}) {
      Model m = DroppedChain(variant);
      ExplicitSettings s = Settings(safety, true);
      s.max_steps = 0;
      s.duration = 0.04;
      s.energy_guard = 0.01;
      ExplicitSolver solver(m, s);
      const RunResult r = solver.Run();
      const std::string where =
          std::string(variant == ContactSpec::Variant::kNode ? "node" : "segment") +
          " contact, safety factor " + std::to_string(safety);
      EXPECT_EQ(r.status, RunStatus::kCompleted) << where << ": " << r.message;
      const double integrator = r.integrator_energy / r.ledger.largest;
      const double allowance = integrator + r.contact_onset_energy / r.ledger.largest;
      EXPECT_LE(r.max_relative_error, allowance) << where;
      EXPECT_GE(r.max_relative_error, 0.2 * allowance) << where;
      if (variant == ContactSpec::Variant::kNode && safety == 0.9) {
        EXPECT_GT(r.max_relative_error, integrator) << where;
      }
    }
}

// Nor an instability of the contact springs: above the stable increment (contact sets it here)
// the dropped chain is stopped.
TEST(StabilityGuard, TheOnsetAllowanceDoesNotHideAContactInstability) {
  for (auto variant : {ContactSpec::Variant::kNode, ContactSpec::Variant::kSegment}) {
    Model m = DroppedChain(variant);
    ExplicitSettings s = Settings(1.3, true);
    s.max_steps = 0;
    s.duration = 0.04;
    ExplicitSolver solver(m, s);
    const RunResult r = solver.Run();
    EXPECT_NE(r.status, RunStatus::kCompleted) << r.message;
    EXPECT_NE(r.critical_element.find("contact"), std::string::npos) << r.critical_element;
  }
}

// The onset allowance does not hide a booking error either.
TEST(StabilityGuard, TheOnsetAllowanceDoesNotHideAHiddenSource) {
  Model m = DroppedChain(ContactSpec::Variant::kSegment);
  m.contributors.push_back(std::make_unique<HiddenSource>());
  ExplicitSettings s = Settings(0.9, true);
  s.max_steps = 0;
  s.duration = 0.04;
  ExplicitSolver solver(m, s);
  const RunResult r = solver.Run();
  EXPECT_NE(r.status, RunStatus::kCompleted) << r.message;
}

}  // namespace
}  // namespace stitchsim
