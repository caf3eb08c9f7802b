// Google Benchmark: the axisymmetric quad force loop (strain increment at mid-step, rotation,
// material update, hourglass, bulk viscosity, forces, energies) with a linear elastic material
// and with the crushable foam compacting in every step,
// one full explicit step, and the stable-increment pass, on graded r-z meshes of 1e4 and 1e5
// elements. The counter per_elem_step is wall time per element and step.
// Run: build/release/bench/bench_axisym
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"

namespace stitchsim {
namespace {

// A foam block r in [0, 20 mm], z in [-10 mm, 0] of about `elements` elements (nr = nz), graded
// 4x towards the axis and the top, in a small general deformation (so that every term works).
Model Block(int elements,
            std::shared_ptr<const SolidMaterial> material = std::make_shared<LinearElastic>(75e6,
                                                                                            0.1,
                                                                                            52.0),
            const AxisymQuadSettings& settings = {}) {
  const int n = static_cast<int>(std::lround(std::sqrt(static_cast<double>(elements))));
  Model m;
  AxisymMeshSpec s;
  s.r_outer = 20e-3;
  s.z_bottom = -10e-3;
  s.height = 10e-3;
  s.elements_r = n;
  s.elements_z = n;
  s.grading_r = 4.0;
  s.grading_z = 4.0;
  AddAxisymMesh(m, s, material, settings);
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const double r = m.nodes.X[0][i], z = m.nodes.X[1][i];
    m.nodes.u[0][i] = 1e-3 * r * std::sin(300.0 * z);
    m.nodes.u[1][i] = -2e-3 * (z + 10e-3) + 1e-3 * r * std::cos(200.0 * r);
  }
  m.AssembleMass();
  return m;
}

void PerElementStep(benchmark::State& state, double elements_per_iteration) {
  state.counters["per_elem_step"] =
      benchmark::Counter(elements_per_iteration, benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}

// The committed update of one explicit step: AddInternalForces(commit = true).
void BM_AxisymForces(benchmark::State& state) {
  Model m = Block(static_cast<int>(state.range(0)));
  AxisymQuadGroup& g = m.axisym[0];
  double t = 0.0;
  for (auto _ : state) {
    // Move the nodes a little each step so every update is a real increment.
    const double a = 1e-9 * std::sin(1e6 * t);
    for (std::size_t i = 0; i < m.nodes.size(); ++i) m.nodes.u[1][i] += a;
    const SolidEnergies e = g.AddInternalForces(m.nodes, t, true);
    benchmark::DoNotOptimize(e.internal);
    benchmark::ClobberMemory();
    t += 1e-7;
  }
  PerElementStep(state, g.num_elements());
}
BENCHMARK(BM_AxisymForces)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

// The same with the crushable foam (51 WF constants: E = 75 MPa, nu = 0, sigma_c0 = 0.8 MPa,
// k = 1, kt = 0.1; a two-point hardening table), the block compressed 3 % axially first (past
// the 1.1 % yield strain) and then further by a uniform 1e-6 per step, so that every element
// runs its return mapping in every step: the foam element step the 60 ns target is
// about. Compare with BM_AxisymForces for the share of the material update.
void BM_AxisymFoamForces(benchmark::State& state) {
  CrushableFoamParameters p;
  p.youngs_modulus = 75e6;
  p.density = 52.0;
  p.hardening.eps_vol_pl = {0.0, 1.0};
  p.hardening.sigma_c = {0.8e6, 2.0e6};
  Model m = Block(static_cast<int>(state.range(0)), std::make_shared<CrushableFoam>(p));
  AxisymQuadGroup& g = m.axisym[0];
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    m.nodes.u[1][i] = -0.03 * (m.nodes.X[1][i] + 10e-3);
  double t = 1e-7;
  g.AddInternalForces(m.nodes, t, true);
  for (auto _ : state) {
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
      m.nodes.u[1][i] -= 1e-6 * (m.nodes.X[1][i] + 10e-3);
    t += 1e-7;
    const SolidEnergies e = g.AddInternalForces(m.nodes, t, true);
    benchmark::DoNotOptimize(e.internal);
    benchmark::ClobberMemory();
  }
  // Every element plastic at the end (else the figure would not be the plastic step's).
  int plastic = 0;
  for (int e = 0; e < g.num_elements(); ++e) plastic += g.state(e)[CrushableFoam::kEpsVolPl] > 0.0;
  state.counters["plastic_fraction"] = static_cast<double>(plastic) / g.num_elements();
  PerElementStep(state, g.num_elements());
}
BENCHMARK(BM_AxisymFoamForces)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

// The same foam step with full integration (settings.integration = kFull: 4 points, no
// hourglass control): per_elem_step is per element (4 material points) and step.
void BM_AxisymFoamForcesFull(benchmark::State& state) {
  CrushableFoamParameters p;
  p.youngs_modulus = 75e6;
  p.density = 52.0;
  p.hardening.eps_vol_pl = {0.0, 1.0};
  p.hardening.sigma_c = {0.8e6, 2.0e6};
  AxisymQuadSettings settings;
  settings.integration = AxisymIntegration::kFull;
  Model m = Block(static_cast<int>(state.range(0)), std::make_shared<CrushableFoam>(p), settings);
  AxisymQuadGroup& g = m.axisym[0];
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    m.nodes.u[1][i] = -0.03 * (m.nodes.X[1][i] + 10e-3);
  double t = 1e-7;
  g.AddInternalForces(m.nodes, t, true);
  for (auto _ : state) {
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
      m.nodes.u[1][i] -= 1e-6 * (m.nodes.X[1][i] + 10e-3);
    t += 1e-7;
    const SolidEnergies e = g.AddInternalForces(m.nodes, t, true);
    benchmark::DoNotOptimize(e.internal);
    benchmark::ClobberMemory();
  }
  int plastic = 0;
  for (int e = 0; e < g.num_elements(); ++e)
    for (int q = 0; q < 4; ++q) plastic += g.point_state(e, q)[CrushableFoam::kEpsVolPl] > 0.0;
  state.counters["plastic_fraction"] = static_cast<double>(plastic) / (4 * g.num_elements());
  PerElementStep(state, g.num_elements());
}
BENCHMARK(BM_AxisymFoamForcesFull)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

// A trial evaluation (commit = false: the tile's stress and state are copied first).
void BM_AxisymTrialForces(benchmark::State& state) {
  Model m = Block(static_cast<int>(state.range(0)));
  AxisymQuadGroup& g = m.axisym[0];
  g.AddInternalForces(m.nodes, 0.0, true);
  for (auto _ : state) {
    const SolidEnergies e = g.AddInternalForces(m.nodes, 1e-7, false);
    benchmark::DoNotOptimize(e.internal);
    benchmark::ClobberMemory();
  }
  PerElementStep(state, g.num_elements());
}
BENCHMARK(BM_AxisymTrialForces)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

// The element stable-increment pass (the solver runs it every dt_update_interval steps).
void BM_AxisymStableIncrement(benchmark::State& state) {
  Model m = Block(static_cast<int>(state.range(0)));
  const AxisymQuadGroup& g = m.axisym[0];
  for (auto _ : state) {
    const StableIncrement s = g.ComputeStableIncrement(m.nodes);
    benchmark::DoNotOptimize(s.dt);
  }
  PerElementStep(state, g.num_elements());
}
BENCHMARK(BM_AxisymStableIncrement)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

// One benchmark iteration = kSteps explicit steps of the whole solver loop (forces, axis
// constraints, node update, ledger and guard, stable increment every 100 steps).
void BM_AxisymExplicitStep(benchmark::State& state) {
  constexpr long kSteps = 200;
  ExplicitSettings s;
  s.duration = 1.0;
  s.max_steps = kSteps;
  PreparedRun run = PrepareRun(Block(static_cast<int>(state.range(0))), {}, s);
  for (auto _ : state) {
    ExplicitSolver solver(run.model, run.settings);
    const RunResult r = solver.Run();
    benchmark::DoNotOptimize(r.ledger.total);
  }
  PerElementStep(state, static_cast<double>(run.model.axisym[0].num_elements()) * kSteps);
}
BENCHMARK(BM_AxisymExplicitStep)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// The foam disc's explicit step on N threads (ExplicitSettings::threads; args: elements,
// threads): the crushable foam of BM_AxisymFoamForces, the block released from a 3 % axial
// compression (past yield), kSteps steps of the whole solver loop as above. The speed-up is the
// ratio to /1 measured in the same run (the results are identical: tests/core/
// axisym_threads_test.cc).
void BM_AxisymStepThreads(benchmark::State& state) {
  constexpr long kSteps = 200;
  CrushableFoamParameters p;
  p.youngs_modulus = 75e6;
  p.density = 52.0;
  p.hardening.eps_vol_pl = {0.0, 1.0};
  p.hardening.sigma_c = {0.8e6, 2.0e6};
  Model m = Block(static_cast<int>(state.range(0)), std::make_shared<CrushableFoam>(p));
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    m.nodes.u[1][i] = -0.03 * (m.nodes.X[1][i] + 10e-3);
  ExplicitSettings s;
  s.duration = 1.0;
  s.max_steps = kSteps;
  s.threads = static_cast<int>(state.range(1));
  PreparedRun run = PrepareRun(std::move(m), {}, s);
  for (auto _ : state) {
    ExplicitSolver solver(run.model, run.settings);
    const RunResult r = solver.Run();
    benchmark::DoNotOptimize(r.ledger.total);
  }
  PerElementStep(state, static_cast<double>(run.model.axisym[0].num_elements()) * kSteps);
}
BENCHMARK(BM_AxisymStepThreads)
    ->ArgsProduct({{100000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace stitchsim

BENCHMARK_MAIN();
