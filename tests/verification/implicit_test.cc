#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/contact/rigid.h"
#include "core/contact/rigid_surface.h"
#include "core/contact/solid.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/solid_material.h"
#include "core/model/scene.h"
#include "core/solver/operator.h"
#include "scenes/die.h"
#include "tests/verification/implicit_test_util.h"
#include "verification/implicit/kinsol_static.h"
#include "verification/implicit/scenes.h"
#include "verification/implicit/static_problem.h"

namespace stitchsim {
namespace {

using implicit::PointLoadedString;

Model SmallString(double load, int elements = 10) {
  PointLoadedString s;
  s.load = load;
  s.elements = elements;
  return BuildModel(implicit::PointLoadedStringScene(s));
}

using testing_util::ErrorText;

TEST(StaticProblem, FreeDofsAndBandOfAFixedFixedChain) {
  Model m = SmallString(1.0);
  StaticProblem p(m);
  EXPECT_EQ(p.size(), 3 * 9);   // 11 nodes, both ends fixed in x, y, z
  EXPECT_EQ(p.bandwidth(), 5);  // node a's x to node a + 1's z
}

TEST(StaticProblem, AnalyticTrussJacobianMatchesCentralDifferencesOfTheResidual) {
  Model m = SmallString(3.0);
  StaticProblem p(m);
  const int n = p.size();
  std::vector<double> x(n);
  for (int k = 0; k < n; ++k) x[k] = 1e-3 * std::sin(1.7 * k + 0.3);  // a bent, stretched state
  std::vector<double> jac(n * n, 0.0);
  p.TrussJacobian(0.6, x.data(), [&](int i, int j, double v) {
    EXPECT_LE(std::abs(i - j), p.bandwidth());
    jac[i * n + j] += v;
  });
  double scale = 0.0;
  for (double v : jac) scale = std::max(scale, std::abs(v));
  std::vector<double> rp(n), rm(n);
  const double h = 1e-7;  // [m]: central difference error ~ h^2 f''' / 6, round-off ~ 1e-16 N / h
  double worst = 0.0;
  for (int j = 0; j < n; ++j) {
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    ASSERT_TRUE(p.Residual(0.6, 1.0, xp.data(), rp.data()));
    ASSERT_TRUE(p.Residual(0.6, 1.0, xm.data(), rm.data()));
    for (int i = 0; i < n; ++i)
      worst = std::max(worst, std::abs((rp[i] - rm[i]) / (2 * h) - jac[i * n + j]));
  }
  EXPECT_LT(worst, 1e-6 * scale);
}

TEST(StaticProblem, ResidualIsTheOperatorForceAndRespectsPrescribedDofs) {
  implicit::HangingCord c;
  c.elements = 4;
  Model m = BuildModel(implicit::HangingCordScene(c));
  StaticProblem p(m);
  std::vector<double> x(p.size(), 0.0), r(p.size());
  ASSERT_TRUE(p.Residual(0.5, 1.0, x.data(), r.data()));
  // The end node moved halfway along its prescription, the start node not at all.
  EXPECT_NEAR(m.nodes.Position(4, 0), 0.5 * (c.span + c.length * (1 + c.prestrain)), 1e-15);
  EXPECT_NEAR(m.nodes.Position(4, 2), 0.5 * c.height, 1e-15);
  EXPECT_EQ(m.nodes.Position(0, 0), 0.0);
  // With gravity_factor 0 the residual loses exactly the nodal weights m g.
  std::vector<double> r0(p.size());
  ASSERT_TRUE(p.Residual(0.5, 0.0, x.data(), r0.data()));
  double weight_diff = 0.0;
  for (int k = 0; k < p.size(); ++k) weight_diff += r[k] - r0[k];
  double interior_mass = 0.0;
  for (int i = 1; i < 4; ++i) interior_mass += m.nodes.mass[i];
  EXPECT_NEAR(weight_diff, -9.81 * interior_mass, 1e-12);
  EXPECT_DOUBLE_EQ(m.gravity[2], -9.81);  // the model's gravity is restored
}

TEST(PointLoadedStringOracle, SmallLoadGivesTheLinearStringDeflection) {
  // P -> 0: d = P a / (2 T) with T = E A eps0 (the tension does not change to first order).
  const double ea = 5e4, eps0 = 1e-3, a = 0.05, P = 1e-4;
  const double d = implicit::PointLoadedStringDeflection(a, a / (1 + eps0), ea, P);
  EXPECT_NEAR(d, P * a / (2 * ea * eps0), 1e-4 * d);
}

TEST(SolveStatic, PointLoadedStringIsTheExactDiscreteEquilibrium) {
  for (const auto jac :
       {StaticSettings::Jacobian::kAnalyticTruss, StaticSettings::Jacobian::kBandDifference}) {
    Model m = SmallString(10.0);
    StaticSettings s;
    s.load_steps = 5;
    s.jacobian = jac;
    const StaticResult r = SolveStatic(m, s);
    const double L = 0.1, ea = 73e9 * 0.785e-6;
    const double d = implicit::PointLoadedStringDeflection(0.5 * L, 0.5 * L / 1.001, ea, 10.0);
    for (int j = 0; j <= 10; ++j) {
      const int k = std::min(j, 10 - j);
      EXPECT_NEAR(m.nodes.u[1][j], -d * k / 5.0, 1e-9 * d) << "node " << j;
      EXPECT_NEAR(m.nodes.u[0][j], 0.0, 1e-9 * d);
    }
    EXPECT_EQ(r.steps.size(), 5u);
    EXPECT_LE(r.residual, 1e-10 * r.force_scale);
    EXPECT_GT(r.wall_seconds, 0.0);
  }
}

TEST(SolveStatic, HangingCordReactionsCarryTheWholeWeight) {
  implicit::HangingCord c;
  c.elements = 8;
  Model m = BuildModel(implicit::HangingCordScene(c));
  StaticSettings s;
  s.load_steps = 10;
  s.ramp_gravity = true;
  const StaticResult r = SolveStatic(m, s);
  double rx = 0.0, rz = 0.0;
  for (std::size_t k = 0; k < m.constraints.size(); ++k) {
    if (m.constraints[k].dof == 0) rx += r.reactions[k];
    if (m.constraints[k].dof == 2) rz += r.reactions[k];
  }
  const double weight = 9.81 * m.TotalMass();
  EXPECT_NEAR(rz, weight, 1e-9 * weight);
  EXPECT_NEAR(rx, 0.0, 1e-9 * weight);
  EXPECT_NEAR(m.nodes.Position(8, 0), c.span, 1e-14);
  EXPECT_NEAR(m.nodes.Position(8, 2), c.height, 1e-14);
  EXPECT_LT(m.nodes.Position(4, 2), 0.0);  // it sags below A
}

TEST(SolveStatic, NonConvergenceIsAnErrorNamingSolverCallStepAndResidual) {
  Model m = SmallString(10.0);
  StaticSettings s;
  s.load_steps = 2;
  s.max_iterations = 1;  // one Newton iteration cannot reach 1e-10 on this nonlinear load step
  const std::string what = ErrorText([&] { SolveStatic(m, s); });
  EXPECT_NE(what.find("KINSOL"), std::string::npos) << what;
  EXPECT_NE(what.find("KINSol"), std::string::npos) << what;
  EXPECT_NE(what.find("KIN_MAXITER_REACHED"), std::string::npos) << what;
  EXPECT_NE(what.find("load step 1/2"), std::string::npos) << what;
  EXPECT_NE(what.find("residual max |r|"), std::string::npos) << what;
}

TEST(SolveStatic, BadSettingsNameTheKeyAndTheAllowedRange) {
  Model m = SmallString(1.0);
  StaticSettings s;
  s.load_steps = 0;
  EXPECT_NE(ErrorText([&] { SolveStatic(m, s); }).find("load_steps = 0; allowed: >= 1"),
            std::string::npos);
  s = {};
  s.time = -1.0;
  EXPECT_NE(ErrorText([&] { SolveStatic(m, s); }).find("time = -1"), std::string::npos);
}

class ConstantPush : public ForceContributor {
 public:
  double AddForces(double, Model& m) override {
    m.nodes.f[1][3] += 1.0;
    return 0.0;
  }
  std::string name() const override { return "push"; }
};

TEST(SolveStatic, ContributorsNeedTheDifferenceJacobianAndAreIncludedByIt) {
  Model m = SmallString(0.0);
  m.contributors.push_back(std::make_unique<ConstantPush>());
  StaticSettings s;
  s.load_steps = 1;
  EXPECT_NE(ErrorText([&] { SolveStatic(m, s); }).find("kBandDifference"), std::string::npos);
  s.jacobian = StaticSettings::Jacobian::kBandDifference;
  SolveStatic(m, s);
  EXPECT_GT(m.nodes.u[1][3], 0.0);  // pushed along +y by the contributor's force
}

// At v = 0 the friction return mapping never moves, so a static solve with mu > 0 would be
// frictionless without saying so: refused, naming the contact and its mu. The die (RigidContact)
// with mu = 0 is the frictionless benchmark KINSOL solves (cases/implicit.cc).
TEST(SolveStatic, RefusesFrictionalRigidContact) {
  scenes::DieSetup d;
  d.mu = 0.3;
  scenes::DieGeometry g;
  Model m = BuildModel(scenes::DieScene(d, &g));
  ASSERT_EQ(m.contributors.size(), 1u);
  ASSERT_NE(dynamic_cast<const RigidContact*>(m.contributors[0].get()), nullptr);
  StaticSettings s;
  s.time = d.pull_time;
  s.jacobian = StaticSettings::Jacobian::kBandDifference;
  const std::string what = ErrorText([&] { SolveStatic(m, s); });
  EXPECT_NE(what.find("contributor '" + m.contributors[0]->name() + "' has friction mu = 0.3"),
            std::string::npos)
      << what;
}

// A frictional SolidNodeContact is named for its friction, not only refused for its solid group
// (which a static solve refuses as well); with mu = 0 the solid group is what is refused.
TEST(SolveStatic, RefusesFrictionalSolidNodeContactNamingItsFriction) {
  auto build = [](double mu) {
    Model m;
    AxisymMeshSpec spec;
    spec.name = "disc";
    spec.r_outer = 1e-3;
    spec.height = 1e-3;
    AddAxisymMesh(m, spec, std::make_shared<LinearElastic>(75e6, 0.0, 52.0));
    m.Fix("disc.bottom", 1);
    m.AssembleMass();
    // A plate 1 mm above the top, free side below (the disc starts outside it).
    auto plate = std::make_shared<PlaneSurface>("plate", RigidSurface::Vec{0.0, 2e-3, 0.0},
                                                RigidSurface::Vec{0.0, -1.0, 0.0},
                                                RigidSurface::Vec{0.0, 0.0, 0.0}, Amplitude{});
    SolidNodeContact::Settings cs;
    cs.friction = mu;
    m.contributors.push_back(std::make_unique<SolidNodeContact>(m, "disc.top", plate, cs));
    return m;
  };
  StaticSettings s;
  s.jacobian = StaticSettings::Jacobian::kBandDifference;
  Model m = build(0.25);
  const std::string what = ErrorText([&] { SolveStatic(m, s); });
  EXPECT_NE(what.find("contributor 'contact disc.top-plate' has friction mu = 0.25"),
            std::string::npos)
      << what;
  Model m0 = build(0.0);
  const std::string what0 = ErrorText([&] { SolveStatic(m0, s); });
  EXPECT_EQ(what0.find("friction"), std::string::npos) << what0;
  EXPECT_NE(what0.find("axisymmetric solid groups ('disc')"), std::string::npos) << what0;
}

}  // namespace
}  // namespace stitchsim
