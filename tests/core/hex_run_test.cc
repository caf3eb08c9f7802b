// Hexahedron groups through the explicit solver and the run output: the ledger closes, the
// critical element and an inversion are named, mass scaling scales them, VTK frames are
// written as VTK_HEXAHEDRON cells.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "core/elements/hex/hex.h"
#include "core/materials/solid_material.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "core/solver/mass_scaling.h"
#include "io/run_output.h"

namespace stitchsim {
namespace {

namespace fs = std::filesystem;

// A block of nx x ny x nz cubes of side h, group "block", node sets block.bottom, block.top.
Model Block(int nx, int ny, int nz, double h, HexSettings s = {}) {
  Model m;
  auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const int n = m.nodes.Add(h * i, h * j, h * k);
        if (k == 0) m.node_sets["block.bottom"].push_back(n);
        if (k == nz) m.node_sets["block.top"].push_back(n);
      }
  HexGroup g("block", std::make_shared<LinearElastic>(75e6, 0.3, 52.0), s);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        g.AddElement(m.nodes, {id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                               id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                               id(i, j + 1, k + 1)});
  m.hex.push_back(std::move(g));
  return m;
}

// The block of HexRun tests: 2 x 2 x 3 cubes of 1 mm, the bottom held, the top pushed down and
// sideways by a smooth step over T (compression and shear, so hourglass modes are excited too).
RunResult RunBlock(HexIntegration integ, double T, double safety_factor) {
  HexSettings s;
  s.integration = integ;
  Model m = Block(2, 2, 3, 1e-3, s);
  m.Fix("block.bottom", 0);
  m.Fix("block.bottom", 1);
  m.Fix("block.bottom", 2);
  m.Prescribe("block.top", 2, -1e-5, {AmplitudeShape::kSmoothStep, 0.0, T});
  m.Prescribe("block.top", 0, 5e-6, {AmplitudeShape::kSmoothStep, 0.0, T});
  m.AssembleMass();
  ExplicitSettings es;
  es.duration = 2.0 * T;
  es.safety_factor = safety_factor;
  ExplicitSolver solver(m, es);
  return solver.Run();
}

TEST(HexRun, ACompressedBlockRunsWithAClosedLedgerAndANamedCriticalElement) {
  for (HexIntegration integ : {HexIntegration::kReduced, HexIntegration::kFull}) {
    const char* label = integ == HexIntegration::kFull ? "full" : "reduced";
    // T = 80 us: 370 (one point) and 550 (eight points) steps.
    const RunResult r = RunBlock(integ, 8e-5, 0.9);
    ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
    EXPECT_EQ(r.critical_element.rfind("block[", 0), 0u) << r.critical_element;
    EXPECT_GT(r.ledger.internal, 0.0);
    // The ledger's error is the central difference's O(dt^2) (below); measured 7.9e-5 and
    // 3.6e-5 of the largest energy.
    EXPECT_LT(r.max_relative_error, 2e-4) << label;
    // Second order: halving the increment divides it by about 4 (measured 4.0 for both, at a
    // faster push, T = 20 us, where it is largest).
    const double e1 = RunBlock(integ, 2e-5, 0.9).max_relative_error;
    const double e2 = RunBlock(integ, 2e-5, 0.45).max_relative_error;
    EXPECT_GT(e1 / e2, 3.0) << label;
    EXPECT_LT(e1 / e2, 5.0) << label;
    if (integ == HexIntegration::kReduced) {
      EXPECT_GT(r.ledger.artificial, 0.0);
      EXPECT_LT(r.ledger.artificial, 0.05 * r.ledger.internal);
    }
  }
}

TEST(HexRun, AnInversionStopsTheRunNamingGroupElementAndStep) {
  Model m = Block(1, 1, 1, 1e-3);
  m.Fix("block.bottom", 2);
  // The top driven through the bottom within a few steps.
  m.Prescribe("block.top", 2, -3e-3, {AmplitudeShape::kLinear, 0.0, 2e-6});
  m.AssembleMass();
  ExplicitSettings es;
  es.duration = 1e-5;
  ExplicitSolver solver(m, es);
  const RunResult r = solver.Run();
  EXPECT_EQ(r.status, RunStatus::kInverted);
  EXPECT_NE(r.message.find("element block[0] inverted at step"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("volume"), std::string::npos) << r.message;
}

TEST(HexRun, MassScalingScalesHexElementsToTheTarget) {
  Model m = Block(2, 1, 1, 1e-3);
  m.AssembleMass();
  const double dt0 = m.hex[0].ComputeStableIncrement(m.nodes).dt;
  MassScalingSettings ms;
  ms.target_dt = 2.0 * dt0;
  const MassScalingReport rep = ApplyMassScaling(m, ms);
  EXPECT_EQ(rep.elements_scaled, 2);
  EXPECT_NEAR(m.hex[0].ComputeStableIncrement(m.nodes).dt, 2.0 * dt0, 1e-9 * dt0);
  EXPECT_NEAR(rep.mass_after, 4.0 * rep.mass_before, 1e-9 * rep.mass_after);
}

TEST(HexRun, VtkFramesHoldHexahedraWithStressStateAndTheDeletedFlag) {
  Model m = Block(2, 1, 1, 1e-3);
  m.Fix("block.bottom", 2);
  m.Prescribe("block.top", 2, -1e-6, {AmplitudeShape::kSmoothStep, 0.0, 1e-5});
  m.AssembleMass();
  SceneSpec scene;
  scene.name = "hex block";
  scene.solver.duration = 1e-5;
  scene.output.vtk_frames = 2;
  const fs::path dir = fs::path(::testing::TempDir()) / "stitchsim_hex_run_output";
  fs::remove_all(dir);
  ExplicitSettings es = scene.solver;
  es.output_interval = 1e-6;
  ExplicitSolver solver(m, es);
  RunOutput out(dir.string(), m, scene);
  solver.AddObserver([&](const StepInfo& i) { out.Observe(i); });
  const RunResult r = solver.Run();
  out.Finish(r, MassScalingReport{});
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  ASSERT_TRUE(fs::exists(dir / "hex.pvd"));
  std::ifstream f(dir / "vtk" / "hex_000002.vtu");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string v = ss.str();
  EXPECT_NE(v.find("NumberOfPoints=\"12\" NumberOfCells=\"2\""), std::string::npos);
  for (const char* name : {"pressure_Pa", "mises_Pa", "stress_zx_Pa", "deleted", "position_m"})
    EXPECT_NE(v.find(std::string("Name=\"") + name + "\""), std::string::npos) << name;
  EXPECT_NE(v.find("types\" format=\"ascii\">\n12\n12\n"), std::string::npos);
  EXPECT_NE(v.find("offsets\" format=\"ascii\">\n8\n16\n"), std::string::npos);
}

}  // namespace
}  // namespace stitchsim
