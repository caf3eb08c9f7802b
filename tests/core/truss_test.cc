#include "core/elements/truss.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/model/model.h"

namespace stitchsim {
namespace {

// One element from (0,0,0) to (l_m, 0, 0) with prestrain eps0.
struct OneElement {
  Nodes nodes;
  TrussGroup group{"t", {2e9, 1000.0, 1e-6}};
  explicit OneElement(double lm = 0.01, double eps0 = 0.0) {
    nodes.Add(0, 0, 0);
    nodes.Add(lm, 0, 0);
    group.AddChain(nodes, 0, 1, eps0);
  }
};

TEST(Truss, StoredEnergyIsExactlyHalfEAL0EpsSquared) {
  OneElement t(0.01, 0.002);
  t.nodes.u[0][1] = 3e-5;  // stretch along the axis
  t.nodes.u[1][1] = 4e-5;  // and across it
  const double l = std::hypot(0.01 + 3e-5, 4e-5);
  const double L0 = 0.01 / 1.002;
  const double eps = (l - L0) / L0;
  const double ea = 2e9 * 1e-6;
  const double energy = t.group.AddInternalForces(t.nodes);
  EXPECT_NEAR(energy, 0.5 * ea * L0 * eps * eps, 1e-14 * energy);
  // Node b is pulled back along the element with N = E A eps.
  const double N = ea * eps;
  EXPECT_NEAR(t.nodes.f[0][1], -N * (0.01 + 3e-5) / l, 1e-12 * N);
  EXPECT_NEAR(t.nodes.f[1][1], -N * 4e-5 / l, 1e-12 * N);
  EXPECT_NEAR(t.nodes.f[0][0], -t.nodes.f[0][1], 1e-15 * N);
  EXPECT_NEAR(t.group.AxialForces(t.nodes)[0], N, 1e-12 * N);
}

TEST(Truss, TinyPrestrainKeepsFullPrecision) {
  // Strain 1e-7 on a chain whose nodes sit near x = 0.1 m: the force must be E A eps0 to
  // round-off of eps0 itself, not of the positions (which would give ~1e-9 relative).
  Nodes nodes;
  for (int i = 0; i <= 10; ++i) nodes.Add(0.1 + 0.001 * i / 3.0, 0, 0);
  TrussGroup g("t", {73e9, 1153, 0.785e-6});
  g.AddChain(nodes, 0, 10, 1e-7);
  const std::vector<double> N = g.AxialForces(nodes);
  for (double n : N) EXPECT_NEAR(n, 73e9 * 0.785e-6 * 1e-7, 1e-13 * n);
}

TEST(Truss, ForcesAreMinusTheEnergyGradient) {
  Nodes nodes;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-1e-4, 1e-4);
  for (int i = 0; i <= 6; ++i) nodes.Add(0.002 * i, 0.0005 * i * i, 0.0);
  TrussGroup g("t", {3e9, 1153, 0.785e-6});
  g.AddChain(nodes, 0, 6, 1e-3);
  for (int d = 0; d < 3; ++d)
    for (int i = 0; i <= 6; ++i) nodes.u[d][i] = jitter(rng);
  g.AddInternalForces(nodes);
  const auto f = nodes.f;
  const double h = 1e-9;
  for (int d = 0; d < 3; ++d) {
    for (int i = 0; i <= 6; ++i) {
      Nodes p = nodes, m = nodes;
      p.u[d][i] += h;
      m.u[d][i] -= h;
      const double dE = (g.AddInternalForces(p) - g.AddInternalForces(m)) / (2 * h);
      EXPECT_NEAR(f[d][i], -dE, 1e-6 * std::abs(dE) + 1e-6) << "node " << i << " dof " << d;
    }
  }
}

TEST(Truss, StableIncrementIsLengthOverWaveSpeedAndMassIsLumpedHalfAndHalf) {
  OneElement t(0.01, 0.0);
  const StableIncrement s = t.group.ComputeStableIncrement(t.nodes);
  EXPECT_NEAR(s.dt, 0.01 / std::sqrt(2e9 / 1000.0), 1e-18);
  EXPECT_EQ(s.element, 0);
  t.nodes.mass.assign(2, 0.0);
  t.group.AddLumpedMass(t.nodes);
  EXPECT_DOUBLE_EQ(t.nodes.mass[0], 0.5 * 1000.0 * 1e-6 * 0.01);
  EXPECT_DOUBLE_EQ(t.nodes.mass[1], t.nodes.mass[0]);
}

}  // namespace
}  // namespace stitchsim
