#include <gtest/gtest.h>

#include <cmath>

#include "verification/oracles/bar_wave.h"
#include "verification/oracles/standing_wave.h"

namespace stitchsim::oracles {
namespace {

TEST(StandingWave, StringFormulaGivesTheThesisTheoreticalValueAtStrain1e7) {
  // Table 5.6, strain 1e-7: T = E A eps, printed 50.32 Hz (the stretch is negligible here).
  const double T = 73e9 * 0.785e-6 * 1e-7;
  EXPECT_NEAR(StringFrequency(4, 0.1, T, 1153 * 0.785e-6), 50.32, 0.005);
}

TEST(StandingWave, ChainWithOneBeadMatchesTheHandDerivation) {
  // N = 2: one mass mu a between two springs of stiffness T / a: omega^2 = 2 T / (mu a^2).
  const double T = 2.0, mu = 0.01, L = 0.3, a = L / 2;
  EXPECT_NEAR(ChainFrequency(1, 2, L, T, mu), std::sqrt(2 * T / (mu * a * a)) / (2 * M_PI), 1e-12);
}

TEST(StandingWave, ChainTendsToTheStringWithSecondOrderError) {
  const double T = 1.0, mu = 1e-3, L = 1.0;
  for (int n = 1; n <= 5; ++n) {
    const double f = StringFrequency(n, L, T, mu);
    const double e1 = 1 - ChainFrequency(n, 1000, L, T, mu) / f;
    const double e2 = 1 - ChainFrequency(n, 2000, L, T, mu) / f;
    EXPECT_NEAR(std::log2(e1 / e2), 2.0, 1e-4);
    EXPECT_NEAR(e1, ChainDispersionLeading(n, 1000), 1e-4 * e1);
  }
}

TEST(BarWave, SpeedAndArrival) {
  EXPECT_NEAR(BarWaveSpeed(73e9, 1153), 7956.9, 0.1);  // sqrt(6.3313e7)
  EXPECT_DOUBLE_EQ(ArrivalTime(0.1, 1000.0), 1e-4);
}

}  // namespace
}  // namespace stitchsim::oracles
