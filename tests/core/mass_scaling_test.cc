#include "core/solver/mass_scaling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "core/base/error.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/solid_material.h"
#include "core/model/scene.h"
#include "tests/core/test_models.h"

namespace stitchsim {
namespace {

TEST(MassScaling, FactorScalesMassAndIncrementBySqrt) {
  Model m = BuildModel(testing::StringScene(10, 0.0));
  const MassScalingReport r = ApplyMassScaling(m, {4.0, 0.0});
  EXPECT_NEAR(r.mass_after, 4.0 * r.mass_before, 1e-15);
  EXPECT_NEAR(r.added_mass, 3.0 * r.mass_before, 1e-15);
  EXPECT_NEAR(r.dt_min_after, 2.0 * r.dt_min_before, 1e-18);
  EXPECT_NEAR(r.mass_before, 1153.0 * 0.785e-6 * 0.1, 1e-15);
}

TEST(MassScaling, TargetIncrementScalesOnlyTheFastElements) {
  // Two chains: one of 10 elements (dt_e = 1.257 us), one of 40 (0.314 us). Target 1 us.
  SceneSpec sc = testing::StringScene(10, 0.0);
  ChainSpec fine = sc.chains[0];
  fine.name = "fine";
  fine.start = {0.0, 0.01, 0.0};
  fine.end = {0.1, 0.01, 0.0};
  fine.elements = 40;
  sc.chains.push_back(fine);
  Model m = BuildModel(sc);
  const double c = std::sqrt(73e9 / 1153.0);
  const MassScalingReport r = ApplyMassScaling(m, {1.0, 1e-6});
  EXPECT_EQ(r.elements_scaled, 40);
  EXPECT_NEAR(r.dt_min_after, 1e-6, 1e-18);
  const double fine_mass = 1153.0 * 0.785e-6 * 0.1;
  const double k = 1e-6 / (0.0025 / c);
  EXPECT_NEAR(r.added_mass, fine_mass * (k * k - 1.0), 1e-12 * fine_mass * k * k);
}

TEST(MassScaling, RejectsAFactorBelowOne) {
  Model m = BuildModel(testing::StringScene(10, 0.0));
  EXPECT_THROW(ApplyMassScaling(m, {0.5, 0.0}), Error);
}

// A chain and a graded foam disc in one model, its mass assembled, as a hand-built model is.
Model ChainAndDisc() {
  Model m = BuildModel(testing::StringScene(10, 1e-3));
  AxisymMeshSpec disc;
  disc.r_outer = 10e-3;
  disc.height = 5e-3;
  disc.elements_r = 7;
  disc.elements_z = 5;
  disc.grading_r = 3.0;
  AddAxisymMesh(m, disc, std::make_shared<LinearElastic>(75e6, 0.1, 52.0));
  m.AssembleMass();
  return m;
}

TEST(MassScaling, DefaultSettingsLeaveTheMassesBitIdentical) {
  Model m = ChainAndDisc();
  const std::vector<double> mass = m.nodes.mass, inv_mass = m.nodes.inv_mass;
  const MassScalingReport r = ApplyMassScaling(m, {});
  EXPECT_EQ(r.elements_scaled, 0);
  EXPECT_EQ(r.mass_after, r.mass_before);
  ASSERT_EQ(m.nodes.mass.size(), mass.size());
  for (std::size_t i = 0; i < mass.size(); ++i) {
    EXPECT_EQ(m.nodes.mass[i], mass[i]) << "node " << i;
    EXPECT_EQ(m.nodes.inv_mass[i], inv_mass[i]) << "node " << i;
  }
}

TEST(PrepareRun, AModelKeepsItsMassesAndSettings) {
  Model m = ChainAndDisc();
  const std::vector<double> mass = m.nodes.mass;
  ExplicitSettings s;
  s.duration = 2e-3;
  s.safety_factor = 0.5;
  const PreparedRun run = PrepareRun(std::move(m), {}, s);
  EXPECT_EQ(run.model.nodes.mass, mass);
  EXPECT_EQ(run.mass.elements_scaled, 0);
  EXPECT_EQ(run.settings.duration, 2e-3);
  EXPECT_EQ(run.settings.safety_factor, 0.5);
  EXPECT_EQ(run.settings.output_interval, 0.0);  // no default interval for a model
}

TEST(PrepareRun, ASceneIsItsModelWithTheSceneMassScalingAndInterval) {
  SceneSpec sc = testing::StringScene(10, 0.0);
  sc.mass_scaling = {4.0, 0.0};
  const PreparedRun run = PrepareRun(sc);
  EXPECT_NEAR(run.mass.mass_after, 4.0 * run.mass.mass_before, 1e-15);
  EXPECT_EQ(run.settings.output_interval, sc.solver.duration / 1000.0);
  const PreparedRun by_model = PrepareRun(BuildModel(sc), sc.mass_scaling, run.settings);
  EXPECT_EQ(by_model.model.nodes.mass, run.model.nodes.mass);
  sc.output.history_interval = 1e-5;
  EXPECT_EQ(PrepareRun(sc).settings.output_interval, 1e-5);
  sc.solver.output_interval = 2e-5;  // a caller's own interval is kept
  EXPECT_EQ(PrepareRun(sc).settings.output_interval, 2e-5);
}

}  // namespace
}  // namespace stitchsim
