// Google Benchmark: CrushableFoam::Update (crushable foam, volumetric hardening, ductile damage)
// per material point and step, Rohacell 71 RIST of data/foam/ (thesis Tables 6.3-6.4; nu = 0).
//   BM_FoamElastic: every point inside the surface, strain increments of +-1e-7 (elastic).
//   BM_FoamPlastic: every point on the surface and compacting, increments of 1e-6 axial plus
//                   shear (an explicit step at dt ~ 1e-8 s and strain rates ~ 100 1/s), so every
//                   point does a full return mapping (counter "plastic" = fraction that did).
// Arguments: points, damage (1: with the Table 6.4 damage, 8 state values per point; 0: 4),
// nu x 100 (0: the radial return of the thesis's nu = 0; 30: the general case).
// Counter per_point: wall time per material point and step.
// Run: build/.../bench/bench_foam --benchmark_filter=Foam
#include <benchmark/benchmark.h>

#include <vector>

#include "core/materials/crushable_foam.h"
#include "core/materials/foam_curve.h"

namespace stitchsim {
namespace {

struct Points {
  CrushableFoam m;
  int n;
  std::vector<double> deps, length, stress, state;
  Points(const CrushableFoamParameters& p, int count)
      : m(p), n(count), deps(6 * n), length(n, 2e-4), stress(6 * n), state(m.num_state() * n) {
    for (int i = 0; i < n; ++i) m.InitState(&state[m.num_state() * i]);
  }
  void Step() { m.Update(n, deps.data(), length.data(), stress.data(), state.data()); }
};

CrushableFoamParameters Rohacell71(bool damage, double nu) {
  FoamCurveLaw law;
  law.youngs_modulus = 105e6;
  law.sigma_c0 = 1.6e6;
  law.densification_strain = 0.70;
  CrushableFoamParameters p;
  p.youngs_modulus = 105e6;
  p.poisson_ratio = nu;
  p.density = 75.0;
  p.hardening = FoamHardeningCurve(law, FoamDensificationCoefficient(law));
  if (damage) {
    DuctileDamageParameters d;
    d.initiation_strain = 1.1;
    d.fracture_energy = 1.0;
    p.damage = d;
  }
  return p;
}

void SetCounters(benchmark::State& state, int n) {
  state.counters["per_point"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_FoamElastic(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Points pts(Rohacell71(state.range(1) != 0, 0.01 * state.range(2)), n);
  for (int i = 0; i < n; ++i) {  // a stress state inside the surface, different per point
    pts.stress[6 * i + 0] = -0.5e6 - 10.0 * (i % 100);
    pts.stress[6 * i + 1] = -0.2e6;
    pts.stress[6 * i + 3] = 0.1e6;
  }
  double sign = 1.0;
  for (auto _ : state) {
    for (int i = 0; i < 6 * n; ++i) pts.deps[i] = sign * 1e-7 * ((i % 7) - 3) / 3.0;
    sign = -sign;
    pts.Step();
    benchmark::DoNotOptimize(pts.stress.data());
    benchmark::ClobberMemory();
  }
  SetCounters(state, n);
}

void BM_FoamPlastic(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Points pts(Rohacell71(state.range(1) != 0, 0.01 * state.range(2)), n);
  for (int i = 0; i < n; ++i) {
    double* d = &pts.deps[6 * i];
    d[0] = -1e-6 * (1.0 + 0.1 * (i % 10));
    d[1] = -0.2e-6;
    d[3] = 0.3e-6 * ((i % 5) - 2);
    d[4] = 0.1e-6;
  }
  // Onto the surface and some way along the curve: 2 % of compaction in big steps.
  for (double& x : pts.deps) x *= 2e3;
  for (int k = 0; k < 10; ++k) pts.Step();
  for (double& x : pts.deps) x /= 2e3;
  const int ns = pts.m.num_state();
  for (auto _ : state) {
    pts.Step();
    benchmark::DoNotOptimize(pts.state.data());
    benchmark::ClobberMemory();
  }
  SetCounters(state, n);
  std::vector<double> peeq(n);
  for (int i = 0; i < n; ++i) peeq[i] = pts.state[ns * i + CrushableFoam::kPeeq];
  pts.Step();
  int plastic = 0;
  for (int i = 0; i < n; ++i) plastic += pts.state[ns * i + CrushableFoam::kPeeq] > peeq[i];
  state.counters["plastic"] = static_cast<double>(plastic) / n;
}

void Args(benchmark::internal::Benchmark* b) {
  for (int n : {10000, 100000})
    for (int damage : {1, 0}) b->Args({n, damage, 0});
  for (int n : {10000, 100000}) b->Args({n, 1, 30});
}
BENCHMARK(BM_FoamElastic)->Apply(Args);
BENCHMARK(BM_FoamPlastic)->Apply(Args);

}  // namespace
}  // namespace stitchsim
