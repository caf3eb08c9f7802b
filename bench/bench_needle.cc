// Google Benchmark: foam nodes against the rigid needle (SolidNodeContact::AddForces with a
// NeedleSurface), per node of the contact set and step. Counter per_node_step.
//   BM_NeedleBroadPhase/N: a foam disc of about N nodes (set "foam.all"), the cone needle
//     1 mm above it: no node touches, the cost is the gather and the batched distance.
//   BM_NeedleActive/N: a foam tube of N nodes on its inner surface (set "foam.inner"), the
//     needle's body 1e-4 of an element inside each of them: every node is an active contact
//     (narrow phase: the batched normals and the friction law), mu = 0.3.
//   BM_NeedleDistances/N: NeedleSurface::Distances alone (5 pieces of the cone profile).
// Run: ./build/<dir>/bench/bench_needle
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/contact/needle_surface.h"
#include "core/contact/solid.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/solid_material.h"
#include "core/model/model.h"

namespace stitchsim {
namespace {

constexpr double kR = 1.5e-3;  // needle radius [m]

std::shared_ptr<const NeedleSurface> Needle(double tip_y, double length) {
  NeedleProfile p;
  p.tip = NeedleProfile::Tip::kCone;
  p.radius = kR;
  p.tip_length = 6e-3;
  p.tip_y = tip_y;
  p.length = length;
  return std::make_shared<NeedleSurface>("needle", p, RigidSurface::Vec{0.0, 0.0, 0.0},
                                         Amplitude{});
}

void Run(benchmark::State& state, Model& m, ForceContributor& contact, double nodes) {
  double t = 0.0, e = 0.0;
  for (auto _ : state) {
    t += 1e-8;
    e += contact.AddForces(t, m);
    benchmark::DoNotOptimize(e);
  }
  state.counters["active"] = contact.HistoryValues()[4];
  state.counters["per_node_step"] = benchmark::Counter(
      nodes, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_NeedleBroadPhase(benchmark::State& state) {
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(state.range(0)))));
  Model m;
  AxisymMeshSpec s;
  s.r_outer = 20e-3;
  s.height = 30e-3;
  s.elements_r = side - 1;
  s.elements_z = side - 1;
  AddAxisymMesh(m, s, std::make_shared<LinearElastic>(105e6, 0.0, 75.0));
  m.AssembleMass();
  SolidNodeContact contact(m, "foam.all", Needle(31e-3, 50e-3), {0.3});
  Run(state, m, contact, static_cast<double>(contact.nodes().size()));
}

void BM_NeedleActive(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double hz = 0.05e-3;
  Model m;
  AxisymMeshSpec s;
  s.r_inner = kR - 1e-4 * std::sqrt(1e-3 * hz);  // 1e-4 of the element size sqrt(A) inside
  s.r_outer = s.r_inner + 1e-3;
  s.height = (n - 1) * hz;
  s.elements_r = 1;
  s.elements_z = n - 1;
  AddAxisymMesh(m, s, std::make_shared<LinearElastic>(105e6, 0.0, 75.0));
  m.AssembleMass();
  // The body covers the tube: tip 7.6 mm below it (tip and fillet 7.5 mm).
  SolidNodeContact contact(m, "foam.inner", Needle(-7.6e-3, s.height + 8e-3), {0.3});
  Run(state, m, contact, static_cast<double>(contact.nodes().size()));
}

void BM_NeedleDistances(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto needle = Needle(0.0, 20e-3);
  std::vector<double> x(n), y(n), z(n, 0.0), d(n);
  for (int i = 0; i < n; ++i) {
    x[i] = 3e-3 * (i % 97) / 97.0;
    y[i] = -2e-3 + 25e-3 * (i % 89) / 89.0;
  }
  for (auto _ : state) {
    needle->Distances(x.data(), y.data(), z.data(), n, d.data());
    benchmark::DoNotOptimize(d.data());
  }
  state.counters["per_node_step"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_NeedleBroadPhase)->Arg(10000)->Arg(100000);
BENCHMARK(BM_NeedleActive)->Arg(10000)->Arg(100000);
BENCHMARK(BM_NeedleDistances)->Arg(10000)->Arg(100000);

}  // namespace
}  // namespace stitchsim
