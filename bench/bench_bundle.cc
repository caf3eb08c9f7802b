// Google Benchmark: the die benchmark with fibre bundles (thesis Section 5.3, Tables 5.3 and
// 5.4): 1, 7, 19 and 37 fibres in closed hexagonal packing, 30 elements each, mu = 0.3, pulled
// 0.1 % in 0.01 s and in 0.1 s (the thesis's choice). One run per benchmark; counters: the
// viscous dissipation over the external work (Table 5.4's E_VD/E_W), the bundle's tension ratio
// against exp(mu alpha), the cross-section's width / height at the middle of the wrap (1.155
// before the pull), steps and elements; and 19 fibres stacked in columns against the usual
// hexagon (the thesis's snagging, Section 5.3.2), and 7, 19 and 37 fibres in open packing.
// Run: build/release/bench/bench_bundle
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "scenes/die_bundle.h"

namespace stitchsim {
namespace {

void BM_DieBundle(benchmark::State& state) {
  const int fibres = static_cast<int>(state.range(0));
  const bool stacked = state.range(2) == 1;
  const double spacing = state.range(2) == 2 ? 1.25 : 1.05;  // open packing: 25 % clearance
  scenes::DieSetup d;
  d.mu = 0.3;
  d.pull_time = 1e-3 * static_cast<double>(state.range(1));
  RunResult r;
  PreparedRun run;
  for (auto _ : state) {
    const SceneSpec s = scenes::DieBundleScene(d, fibres, spacing, stacked);
    run = PrepareRun(s);
    run.settings.output_interval = s.solver.output_interval;  // no observers
    ExplicitSolver solver(run.model, run.settings);
    r = solver.Run();
  }
  const Model& m = run.model;
  double in = 0.0, out = 0.0, zmin = 1e9, zmax = -1e9, rmin = 1e9, rmax = -1e9;
  for (const TrussGroup& g : m.trusses) {
    const std::vector<double> N = g.AxialForces(m.nodes);
    in += N.front();
    out += N.back();
    const TrussGroup::Chain& c = g.chains()[0];
    int best = c.first_node;
    double gap = 1e9;
    for (int j = 0; j <= c.num_elements; ++j) {
      const int i = c.first_node + j;
      const double th = std::atan2(m.nodes.Position(i, 0), m.nodes.Position(i, 1));
      if (std::abs(th - 0.25 * M_PI) < gap) gap = std::abs(th - 0.25 * M_PI), best = i;
    }
    const double z = m.nodes.Position(best, 2);
    const double rr = std::hypot(m.nodes.Position(best, 0), m.nodes.Position(best, 1));
    zmin = std::min(zmin, z), zmax = std::max(zmax, z);
    rmin = std::min(rmin, rr), rmax = std::max(rmax, rr);
  }
  state.counters["VD_over_W"] = r.ledger.viscous / r.ledger.external_work;
  state.counters["ratio_over_capstan"] = out / in / std::exp(0.3 * 0.5 * M_PI);
  state.counters["width_over_height"] = fibres > 1 ? (zmax - zmin) / (rmax - rmin) : 0.0;
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["balance"] = r.ledger.relative_error();
}
// Arguments: fibres, pull time [ms], packing: 0 closed (hexagon, rows along the die, 5 %
// clearance), 1 closed stacked (the hexagon turned: columns), 2 open (25 % clearance).
BENCHMARK(BM_DieBundle)
    ->ArgsProduct({{1, 7, 19, 37}, {10, 100}, {0}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK(BM_DieBundle)
    ->ArgsProduct({{19}, {10, 100}, {1}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK(BM_DieBundle)
    ->ArgsProduct({{7, 19, 37}, {10, 100}, {2}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace stitchsim

BENCHMARK_MAIN();
