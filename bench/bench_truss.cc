// Google Benchmark: the truss force kernel and one full explicit step (forces + update +
// ledger) for straight prestressed chains of 1e3 .. 1e6 elements, and the set-up of chains of
// 1e5 .. 1e7 elements. The counter per_elem_step is
// wall time per element and step. Run: ./stitchsim bench  (or build/release/bench/bench_truss)
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"

namespace stitchsim {
namespace {

// A Table 5.5-like chain (E = 73 GPa, rho = 1153 kg/m^3, A = 0.785 mm^2), 1 mm elements,
// prestrain 1e-3, both ends fixed, started in a transverse sine so that the forces are general.
Model Chain(int elements) {
  SceneSpec s;
  ChainSpec c;
  c.name = "yarn";
  c.end = {1e-3 * elements, 0.0, 0.0};
  c.elements = elements;
  c.material = {73e9, 1153.0, 0.785e-6};
  c.prestrain = 1e-3;
  s.chains.push_back(c);
  s.boundaries.push_back({"yarn.start", {true, true, true}});
  s.boundaries.push_back({"yarn.end", {true, true, true}});
  s.initial.push_back({InitialFieldSpec::Quantity::kDisplacement,
                       InitialFieldSpec::Shape::kSine,
                       "yarn",
                       {0, 1, 1},
                       1e-4,
                       3,
                       0.0});
  return BuildModel(s);
}

void BM_TrussForces(benchmark::State& state) {
  Model m = Chain(static_cast<int>(state.range(0)));
  double e = 0.0;
  for (auto _ : state) {
    e += m.trusses[0].AddInternalForces(m.nodes);
    benchmark::DoNotOptimize(e);
    benchmark::ClobberMemory();
  }
  // Inverted per-iteration rate: seconds per element-step, printed in ns.
  state.counters["per_elem_step"] = benchmark::Counter(
      static_cast<double>(state.range(0)),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TrussForces)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMicrosecond);

// One benchmark iteration = a run of kSteps explicit steps (the solver's whole loop: force
// assembly, constraints, fused velocity/position update with kinetic energy and powers, energy
// ledger and guard, stable-increment refresh every 100 steps), for the chain of state.range(0)
// elements on `threads` threads.
void ChainSteps(benchmark::State& state, int threads) {
  constexpr long kSteps = 200;
  const int n = static_cast<int>(state.range(0));
  ExplicitSettings s;
  s.duration = 1.0;
  s.max_steps = kSteps;
  s.threads = threads;
  PreparedRun run = PrepareRun(Chain(n), {}, s);
  for (auto _ : state) {
    ExplicitSolver solver(run.model, run.settings);
    const RunResult r = solver.Run();
    benchmark::DoNotOptimize(r.ledger.total);
  }
  state.counters["per_elem_step"] = benchmark::Counter(
      static_cast<double>(n) * kSteps,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_ExplicitStep(benchmark::State& state) { ChainSteps(state, 1); }
BENCHMARK(BM_ExplicitStep)
    ->RangeMultiplier(10)
    ->Range(1000, 1000000)
    ->Unit(benchmark::kMillisecond);

// The same step on N threads (ExplicitSettings::threads, args: elements, threads): the speed-up
// is the ratio to /1 measured in the same run (the results are identical, tests/core/
// threads_test.cc).
void BM_ExplicitStepThreads(benchmark::State& state) {
  ChainSteps(state, static_cast<int>(state.range(1)));
}
BENCHMARK(BM_ExplicitStepThreads)
    ->ArgsProduct({{100000, 1000000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The set-up of a chain scene (BuildModel: path, nodes, elements, node sets, constraints, mass)
// per element: constant per element when the set-up is linear in the model (it was not while
// every array grew by doubling: 1e7 elements took 10 s against 0.4 s for 1e6).
void BM_ChainSetUp(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) {
    Model m = Chain(n);
    benchmark::DoNotOptimize(m.nodes.mass.data());
  }
  state.counters["per_element"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}
BENCHMARK(BM_ChainSetUp)->Arg(100000)->Arg(1000000)->Arg(10000000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace stitchsim

BENCHMARK_MAIN();
