#include "core/solver/modal.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/model/scene.h"
#include "tests/core/test_models.h"

namespace stitchsim {
namespace {

TEST(Modal, OneBeadOnAStringHasTheHandDerivedFrequency) {
  // Two segments of length a, one free mass m = rho A a in the middle, tension T:
  // transverse stiffness 2 T / a, so omega^2 = 2 T / (a m). Derived by hand, not from the oracle.
  const double eps = 1e-4, E = 73e9, A = 0.785e-6, rho = 1153.0, a = 0.05;
  const Model m = BuildModel(testing::StringScene(2, eps));
  const ModalResult r = ComputeModes(m);
  const double T = E * A * eps, mass = rho * A * a;
  ASSERT_EQ(r.transverse_frequencies.size(), 1u);
  EXPECT_NEAR(r.transverse_frequencies[0], std::sqrt(2.0 * T / (a * mass)) / (2 * M_PI),
              1e-12 * r.transverse_frequencies[0]);
  // The axial mode: stiffness 2 E A / L0 with L0 = a / (1 + eps).
  double axial = 0.0;
  for (const Mode& md : r.modes)
    if (md.transverse_fraction < 1e-6) axial = md.frequency;
  EXPECT_NEAR(axial, std::sqrt(2.0 * E * A * (1 + eps) / (a * mass)) / (2 * M_PI), 1e-9 * axial);
  EXPECT_EQ(r.num_blocks, 3);  // x, y and z decouple for a chain along x
}

TEST(Modal, FrequenciesDoNotDependOnTheChainsOrientation) {
  // The same string along a skew direction: the blocks couple, the physics must not change.
  SceneSpec along_x = testing::StringScene(20, 1e-3);
  SceneSpec skew = along_x;
  const double L = 0.1;
  skew.chains[0].end = {L / std::sqrt(3.0), L / std::sqrt(3.0), L / std::sqrt(3.0)};
  const ModalResult a = ComputeModes(BuildModel(along_x));
  const ModalResult b = ComputeModes(BuildModel(skew));
  ASSERT_GE(b.transverse_frequencies.size(), 5u);
  EXPECT_EQ(b.num_blocks, 1);
  // Coupled with the axial block (1e3 times stiffer), the transverse eigenvalues carry
  // round-off of ~1e-16 * ||K|| / lambda ~ 1e-11 relative.
  for (int n = 0; n < 5; ++n)
    EXPECT_NEAR(b.transverse_frequencies[n], a.transverse_frequencies[n],
                1e-8 * a.transverse_frequencies[n]);
}

}  // namespace
}  // namespace stitchsim
