// The surface contact's surface pass: the solid's boundary nodes against the yarn's capsules.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "core/contact/surface.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "io/scene_reader.h"
#include "tests/core/surface_test_util.h"
#include "verification/suite.h"

namespace stitchsim {
namespace {

using Passes = SurfaceContact::Settings::Passes;

TEST(SurfacePass, ABoxsEdgePressedIntoACapsuleBetweenItsNodesIsHeld) {
  // The box of ConvexEdgeFaces (top z = 0 for x in [0, 1] mm, side x = 0 below, y in [0, 0.2]
  // mm) and one yarn element from (-0.3, 0, -0.28) to (0.3, 0, 0.32) mm: both nodes are clear
  // of the box, and the node spheres (Q = 1) do not see it. The box's corner node at the
  // origin is at distance 0.02 / sqrt 2 mm from the segment, at t = 0.348 / 0.72 along it:
  // the surface pass pushes it with k_2 = 0.1 E A / L0 (fixed faces: no k_s) times the gap
  // along n = (1, 0, -1) / sqrt 2, and the yarn's two nodes the other way by (1 - t, t). The
  // node at y = 0.2 mm is clear (0.2 mm away), as are the others.
  SceneSpec s;
  s.chains.push_back(Yarn({-0.3e-3, 0.0, -0.28e-3}, {0.3e-3, 0.0, 0.32e-3}, 1));
  for (const Passes passes : {Passes::kYarn, Passes::kSurface, Passes::kBoth}) {
    Model m = BuildModel(s);
    const std::vector<std::array<int, 4>> faces = ConvexEdgeFaces(m);
    SurfaceContact::Settings cs;
    cs.yarn_radius = kR;
    cs.samples_per_segment = 1;
    cs.passes = passes;
    SurfaceContact c(m, {0}, std::make_shared<FixedFaces>("box", faces), cs);
    const double dist = 0.02e-3 / std::sqrt(2.0), gap = dist - kR;
    const double expected_gap = passes == Passes::kYarn ? 0.3e-3 - kR : gap;
    EXPECT_NEAR(c.SmallestGap(m), expected_gap, 1e-15);
    const double stored = c.AddForces(0.0, m);
    const double l0 = std::sqrt(0.72) * 1e-3;
    const double k2 = 0.1 * 3e9 * M_PI * kR * kR / l0;
    const double f = passes == Passes::kYarn ? 0.0 : k2 * -gap;  // on the corner node, along n
    const double t = 0.348 / 0.72;
    const int corner = 2;  // the box's first node, after the yarn's two
    const double n[3] = {1.0 / std::sqrt(2.0), 0.0, -1.0 / std::sqrt(2.0)};
    for (int d = 0; d < 3; ++d) {
      const double tol = 1e-9 * k2 * kR + 1e-300;
      EXPECT_NEAR(m.nodes.f[d][corner], f * n[d], tol) << "d " << d;
      EXPECT_NEAR(m.nodes.f[d][0], -(1.0 - t) * f * n[d], tol) << "d " << d;
      EXPECT_NEAR(m.nodes.f[d][1], -t * f * n[d], tol) << "d " << d;
    }
    EXPECT_NEAR(stored, 0.5 * k2 * gap * gap * (passes != Passes::kYarn), 1e-9 * k2 * kR * kR);
    if (passes != Passes::kYarn) {
      EXPECT_EQ(c.HistoryValues()[4], 1.0);
    }
  }
}

TEST(SurfacePass, ACapsuleOverAPlaneOfNodesPressesEveryNodeInsideIt) {
  // A straight capsule of radius 0.5 mm along x, its axis at height h = 0.45 mm over a fixed
  // plane of faces (nodes every 0.1 mm): every plane node whose distance d from the axis is
  // below r is pushed along its own (node - axis) direction with k_2 (r - d); the yarn takes
  // the sum. Computed here node by node from the plane's positions.
  const double r = 0.5e-3, h = 0.45e-3;
  SceneSpec s;
  s.chains.push_back(Yarn({0.05e-3, 0.6e-3, h}, {1.05e-3, 0.6e-3, h}, 4));
  Model m = BuildModel(s);
  const int first = static_cast<int>(m.nodes.size());
  const auto faces = FlatFaces(m, 12, 12, 0.1e-3, 0.0, 0.0);
  SurfaceContact::Settings cs;
  cs.yarn_radius = r;
  cs.passes = Passes::kSurface;
  SurfaceContact c(m, {0}, std::make_shared<FixedFaces>("plane", faces), cs);
  const double stored = c.AddForces(0.0, m);
  const double k2 = 0.1 * 3e9 * M_PI * kR * kR / 0.25e-3;
  double fx = 0.0, fy = 0.0, fz = 0.0, energy = 0.0;
  int touching = 0;
  for (int a = first; a < static_cast<int>(m.nodes.size()); ++a) {
    // The nearest point of the axis: the node's x on the axis, or an end beyond the ends.
    const double dx = m.nodes.X[0][a] - std::clamp(m.nodes.X[0][a], 0.05e-3, 1.05e-3);
    const double dy = m.nodes.X[1][a] - 0.6e-3;
    const double d = std::sqrt(dx * dx + dy * dy + h * h);
    if (d >= r) continue;
    ++touching;
    // On the yarn: -k_2 (r - d) (node - q) / d.
    fx -= k2 * (r - d) * dx / d;
    fy -= k2 * (r - d) * dy / d;
    fz += k2 * (r - d) * h / d;
    energy += 0.5 * k2 * (r - d) * (r - d);
  }
  ASSERT_GT(touching, 20);
  double yarn_f[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < first; ++i)
    for (int d = 0; d < 3; ++d) yarn_f[d] += m.nodes.f[d][i];
  EXPECT_EQ(c.HistoryValues()[4], touching);
  EXPECT_NEAR(yarn_f[0], fx, 1e-12 * fz);
  EXPECT_NEAR(yarn_f[1], fy, 1e-12 * fz);
  EXPECT_NEAR(yarn_f[2], fz, 1e-12 * fz);
  EXPECT_NEAR(stored, energy, 1e-12 * energy);
}

// A yarn of 10 elements of 0.2 mm along a row of a fixed plane's nodes (every 0.2 mm), free in
// z only, held down at its equilibrium sink by 1 mN a node, penalty factor 10, no damping, the
// surface pass only; a small alternating motion keeps every contact closed. Run at `safety`
// times the bound with the increment updated every step; returns the run's status.
RunStatus RunOnTheSurfacesSprings(double safety) {
  SceneSpec s;
  const double k2 = 10.0 * 3e9 * M_PI * kR * kR / 0.2e-3;
  const double sink = 1e-3 / k2;
  s.chains.push_back(Yarn({0.2e-3, 0.4e-3, kR - sink}, {2.2e-3, 0.4e-3, kR - sink}, 10));
  s.boundaries.push_back({"yarn.all", {true, true, false}});
  s.loads.push_back({"yarn.all", {0, 0, -1e-3}, {}});
  s.solver.duration = 2e-4;
  s.solver.safety_factor = safety;
  s.solver.dt_update_interval = 1;
  Model m = BuildModel(s);
  const auto faces = FlatFaces(m, 12, 4, 0.2e-3, 0.0, 0.0);
  SurfaceContact::Settings cs;
  cs.yarn_radius = kR;
  cs.penalty_factor = 10.0;
  cs.damping_ratio = 0.0;
  cs.passes = Passes::kSurface;
  m.contributors.push_back(std::make_unique<SurfaceContact>(
      m, std::vector<int>{0}, std::make_shared<FixedFaces>("plane", faces), cs));
  for (int i = 0; i <= 10; ++i) m.nodes.v[2][i] = (i % 2 ? 1e-5 : -1e-5);  // alternating, small
  ExplicitSolver solver(m, s.solver);
  return solver.Run().status;
}

TEST(SurfacePass, TheStableIncrementBoundsAYarnOnTheSurfacesSprings) {
  // Each yarn node sits on one plane node (the nodes beside the row are 0.2 mm away, r = 0.1
  // mm): a spring k_2 = 10 k, k = E A / L0, m the mass of an interior yarn node. The highest
  // mode is an end node (mass m / 2) on its spring alone, 20 k / m (the chain has no
  // transverse stiffness without tension). The bound: omega_A^2 = 4 k / m (the elements' own
  // limit) plus the largest Gershgorin row, an interior yarn node's: k_2 (1 / sqrt m) (G_y + g)
  // with G_y = sqrt(2 / m) (the end nodes') and g (the 1 kg plane nodes') negligible, once for
  // each plane node listed near its two segments, 3 (the reach is r plus a skin of a quarter of
  // the faces' longest edge, 0.15 mm): 30 sqrt 2 k / m. So 46.4 k / m, and the true limit is
  // sqrt(46.4 / 20) = 1.52 times the bound. Measured: stable at 1.5, growing (the guard stops
  // it) at 1.54.
  EXPECT_EQ(RunOnTheSurfacesSprings(1.0), RunStatus::kCompleted);
  EXPECT_EQ(RunOnTheSurfacesSprings(1.5), RunStatus::kCompleted);
  EXPECT_NE(RunOnTheSurfacesSprings(1.55), RunStatus::kCompleted);
}

// The shipped yarn_on_foam_block scene (a yarn of radius 0.4 mm across a Rohacell 71 RIST block,
// mu = 0.3) with its ends pulled down 0.3 mm instead of 0.02 mm, so that the taut yarn bends
// hard over the block's two top edges, on a block of 0.5 mm elements (8 x 4 x 4), by the
// given pass. Returns the run's final balance error over its largest energy (NaN if it stopped).
double HardPulledYarnBalance(const std::string& passes) {
  const std::string path = DataPath("scenes/yarn_on_foam_block.toml");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  auto replace = [&](const std::string& from, const std::string& to) {
    for (std::size_t at = t.find(from); at != std::string::npos; at = t.find(from, at + to.size()))
      t.replace(at, from.size(), to);
  };
  replace("displacement_mm = -0.02", "displacement_mm = -0.3");
  replace("elements_x = 16", "elements_x = 8");
  replace("elements_y = 8", "elements_y = 4");
  replace("elements_z = 8", "elements_z = 4");
  replace("friction = 0.3", "friction = 0.3\npasses = \"" + passes + "\"");
  PreparedRun run = PrepareRun(ParseScene(t, path));
  ExplicitSolver solver(run.model, run.settings);
  const RunResult r = solver.Run();
  return r.status == RunStatus::kCompleted ? r.ledger.relative_error() : NAN;
}

TEST(SurfacePass, AYarnPulledHardOverABlocksEdgesKeepsTheBalance) {
  // The block's convex top edges press into the yarn between its nodes. The yarn's samples
  // alone (passes "yarn") sink into the edges' elements, where the nearest face of a deep
  // sample switches between the top and the side: final balance error 1.9e-2 of the largest
  // energy here (0.29 on the shipped 0.25 mm mesh, where the guard stops the run). The surface
  // pass carries the edges' nodes on the yarn's capsules: 4.0e-5 here (7.6e-6 on the 0.25 mm
  // mesh). A regression bound: it shows the pass closing the balance, not its error's order.
  EXPECT_LT(HardPulledYarnBalance("surface"), 1e-3);
}

}  // namespace
}  // namespace stitchsim
