#include "core/solver/explicit_solver.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.h"
#include "core/model/scene.h"
#include "core/solver/operator.h"
#include "tests/core/test_models.h"

namespace stitchsim {
namespace {

// A free two-node element; both nodes carry the same force, so it translates rigidly.
Model FreeElement() {
  SceneSpec s;
  ChainSpec c;
  c.name = "e";
  c.end = {0.01, 0.0, 0.0};
  c.elements = 1;
  c.material = {1e9, 1000.0, 1e-6};
  s.chains.push_back(c);
  return BuildModel(s);
}

// "<chain>.<i>" sets are made on first use, for chains only, within the chain's nodes.
TEST(ModelNodeSets, PerNodeSetsOfAChainResolveOnDemand) {
  const Model m = BuildModel(testing::StringScene(20, 1e-3));
  EXPECT_EQ(m.NodeSet("yarn.0"), std::vector<int>{m.NodeSet("yarn.start").front()});
  EXPECT_EQ(m.NodeSet("yarn.20"), std::vector<int>{m.NodeSet("yarn.end").front()});
  EXPECT_EQ(m.NodeSet("yarn.7"), std::vector<int>{m.NodeSet("yarn.all")[7]});
  EXPECT_EQ(&m.NodeSet("yarn.7"), &m.NodeSet("yarn.7"));  // made once
  EXPECT_THROW(m.NodeSet("yarn.21"), Error);
  EXPECT_THROW(m.NodeSet("rope.3"), Error);
  EXPECT_EQ(m.node_sets.count("yarn.7"), 0u);  // not listed
}

// A prescribed DOF takes no other constraint (the two would fight and the reaction's work be
// booked twice); fixing a DOF twice is allowed. The scene's error names the file and the set.
TEST(ModelConstraints, APrescribedDofCannotAlsoBeFixedOrPrescribedAgain) {
  Model m = BuildModel(testing::StringScene(10, 1e-3));
  m.Fix("yarn.start", 0);
  EXPECT_NO_THROW(m.Fix("yarn.all", 0));  // yarn.start's x fixed twice: allowed
  EXPECT_NO_THROW(m.Prescribe("yarn.5", 1, 1e-3, {}));
  try {
    m.Fix("yarn.interior", 1);  // holds yarn.5's y, which is prescribed
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("already prescribed by 'yarn.5.y'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(m.Prescribe("yarn.all", 1, 2e-3, {}), Error);  // yarn.5's y again
  EXPECT_THROW(m.Prescribe("yarn.end", 0, 1e-3, {}), Error);  // x fixed by yarn.all
  SceneSpec s = testing::StringScene(10, 1e-3);
  s.source = "scene.toml";
  s.prescribed.push_back({"yarn.end", 0, 1e-3, {}});  // yarn.end is fixed in x,y,z there
  try {
    BuildModel(s);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scene.toml: [[prescribed]] on 'yarn.end'"),
              std::string::npos)
        << e.what();
  }
}

TEST(ExplicitSolver, ConstantForceOnAFreeMassIsIntegratedExactly) {
  Model m = FreeElement();
  const double F = 2.5e-3;
  for (int i = 0; i < 2; ++i) m.loads.push_back({i, {0.0, F, 0.0}, {}});
  ExplicitSettings s;
  s.duration = 2e-5;
  ExplicitSolver solver(m, s);
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  const double a = F / m.nodes.mass[0];
  const double t = r.end_time;
  // Central differences integrate constant acceleration exactly: u = a t^2 / 2, v = a t.
  EXPECT_NEAR(m.nodes.u[1][0], 0.5 * a * t * t, 1e-12 * 0.5 * a * t * t);
  EXPECT_NEAR(m.nodes.v[1][1], a * t, 1e-12 * a * t);
  // The trapezoidal external work equals the kinetic energy to round-off.
  EXPECT_NEAR(r.ledger.external_work, r.ledger.kinetic, 1e-12 * r.ledger.kinetic);
  EXPECT_LT(r.max_relative_error, 1e-12);
}

TEST(ExplicitSolver, GravityDoesWorkEqualToKineticEnergy) {
  Model m = FreeElement();
  m.gravity = {0.0, 0.0, -9.81};
  ExplicitSettings s;
  s.duration = 1e-4;
  ExplicitSolver solver(m, s);
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted);
  const double t = r.end_time;
  EXPECT_NEAR(m.nodes.u[2][0], -0.5 * 9.81 * t * t, 1e-12 * 9.81 * t * t);
  EXPECT_NEAR(r.ledger.external_work, r.ledger.kinetic, 1e-12 * r.ledger.kinetic);
}

TEST(ExplicitSolver, SlowPrescribedStretchGivesHookesLawAndClosesTheBalance) {
  // One end fixed, the other pulled 10 um along x with a smooth step over 200 axial periods:
  // quasi-static, so the reaction is E A u / L and the work is the stored energy.
  SceneSpec sc = testing::StringScene(10, 0.0);
  sc.boundaries.pop_back();
  sc.boundaries.push_back({"yarn.end", {false, true, true}});
  sc.boundaries.push_back({"yarn.interior", {false, true, true}});
  const double u = 1e-5, L = 0.1, E = 73e9, A = 0.785e-6;
  const double c = std::sqrt(E / 1153.0);
  const double t_ramp = 200.0 * 2.0 * L / c;
  sc.prescribed.push_back({"yarn.end", 0, u, {AmplitudeShape::kSmoothStep, 0.0, t_ramp}});
  Model m = BuildModel(sc);
  ExplicitSettings s;
  s.duration = t_ramp;
  double reaction = 0.0;
  s.output_interval = t_ramp / 10;
  ExplicitSolver solver(m, s);
  solver.AddObserver([&](const StepInfo& i) {
    if (i.final) reaction = i.reactions->back();
  });
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_DOUBLE_EQ(m.nodes.u[0][10], u);
  const double N = E * A * u / L;
  // Quasi-static error: the smooth step excites the axial modes by ~(T1/t_ramp)^3 ~ 1e-7.
  EXPECT_NEAR(reaction, N, 1e-4 * N);
  EXPECT_NEAR(r.ledger.internal, 0.5 * N * u, 1e-4 * 0.5 * N * u);
  // The final balance; over the first few steps the relative error of the trapezoidal work is
  // O(1) on energies of 1e-20 J (power ~ t^5 at the start of a smooth step), so the maximum
  // over the run is not the measure here.
  EXPECT_LT(r.ledger.relative_error(), 1e-6);
}

TEST(ExplicitSolver, DampedVibrationBooksTheDissipatedEnergy) {
  SceneSpec sc = testing::StringScene(20, 1e-3);
  sc.initial.push_back(testing::SineDisplacement(1, 1e-4));
  sc.damping_alpha = 2000.0;  // [1/s]: the first mode (1257 Hz) decays over a few periods
  Model m = BuildModel(sc);
  // The prestress energy stays; the vibration energy on top of it is what damping removes.
  SceneSpec at_rest = sc;
  at_rest.initial.clear();
  Model rest = BuildModel(at_rest);
  const double e_static = rest.trusses[0].AddInternalForces(rest.nodes);
  const double e_vibration = m.trusses[0].AddInternalForces(m.nodes) - e_static;
  ExplicitSettings s;
  s.duration = 3e-3;  // amplitude decays as exp(-alpha t / 2): energy left ~ exp(-6) = 0.25 %
  ExplicitSolver solver(m, s);
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted);
  const double left = r.ledger.kinetic + r.ledger.internal - e_static;
  EXPECT_LT(left, 0.01 * e_vibration);
  // The ledger's own discretisation error is O((omega dt)^2) of the vibration energy:
  // omega_1 dt = 2 pi 1257 Hz * 5.7e-7 s = 4.5e-3, squared 2e-5.
  EXPECT_NEAR(r.ledger.viscous, e_vibration - left, 1e-4 * e_vibration);
  EXPECT_LT(r.max_relative_error, 1e-5);
}

TEST(ExplicitSolver, RejectsBadSettingsWithAClearMessage) {
  Model m = FreeElement();
  ExplicitSettings s;
  s.duration = 0.0;
  try {
    ExplicitSolver solver(m, s);
    FAIL() << "no error for duration 0";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("duration"), std::string::npos);
  }
}

}  // namespace
}  // namespace stitchsim

namespace stitchsim {
namespace {

TEST(SemiDiscreteOperator, EvaluateIsTheWholeRightHandSide) {
  // M a = f_ext - f_int + M g - alpha M v, for the SUNDIALS adapter: check each term on a
  // stretched free element with a velocity, gravity, damping and a point load.
  Model m = FreeElement();
  m.nodes.u[0][1] = 1e-5;  // strain 1e-3: N = E A eps = 1 N
  m.nodes.v[1][0] = 0.2;
  m.gravity = {0.0, -9.81, 0.0};
  m.damping_alpha = 50.0;
  m.loads.push_back({0, {0.0, 0.0, 3e-3}, {}});
  SemiDiscreteOperator op(m);
  const SemiDiscreteOperator::Energies e = op.Evaluate(0.0);
  const double mass = m.nodes.mass[0], N = 1e9 * 1e-6 * 1e-3;
  EXPECT_NEAR(m.nodes.f[0][0], N, 1e-12);
  EXPECT_NEAR(m.nodes.f[0][1], -N, 1e-12);
  EXPECT_NEAR(m.nodes.f[1][0], mass * (-9.81 - 50.0 * 0.2), 1e-15);
  EXPECT_NEAR(m.nodes.f[2][0], 3e-3, 1e-15);
  EXPECT_NEAR(e.internal, 0.5 * N * 1e-5, 1e-15);
}

}  // namespace
}  // namespace stitchsim
