#include "core/solver/mass_scaling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.h"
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

}  // namespace
}  // namespace stitchsim
