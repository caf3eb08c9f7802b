// Google Benchmark: yarn-to-rigid contact (RigidContact::AddForces) per node and step.
// A yarn of N elements of 0.67 mm (fibre radius 0.5 mm, E = 3 GPa) wound as a helix of pitch
// 2 mm on a rigid die of radius 5 mm, so that every segment touches (the worst case: all
// contact points active). Counter per_node_step: wall time per node of the yarn and step.
// Run: ./stitchsim bench --benchmark_filter=Contact
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/model/scene.h"
#include "core/solver/operator.h"

namespace stitchsim {
namespace {

Model WoundYarn(int elements, ContactSpec::Variant variant) {
  const double rc = 5.5e-3, a = 0.67e-3;
  // Nodes slightly inside (by 1 % of the fibre radius) so that every contact point is active.
  const double rp = (rc - 0.005e-3) / std::cos(0.5 * a / rc);
  const double pitch = 2e-3, turn = std::hypot(2 * M_PI * rp, pitch);
  const double turns = elements * a / turn;
  SceneSpec s;
  ChainSpec c;
  c.name = "yarn";
  c.start = {0.0, rp, 0.0};
  c.elements = elements;
  c.material = {3e9, 1153.0, M_PI * 0.25e-6};
  PathSegment helix;
  helix.kind = PathSegment::Kind::kArc;
  helix.axis = {0.0, 0.0, -1.0};
  helix.angle = 2 * M_PI * turns;
  helix.advance = pitch * turns;
  c.path = {helix};
  s.chains.push_back(c);
  RigidSpec die;
  die.name = "die";
  die.shape = RigidSpec::Shape::kCylinder;
  die.axis_start = {0.0, 0.0, 1e-3};
  die.axis_end = {0.0, 0.0, -pitch * turns - 1e-3};
  die.radius = 5e-3;
  s.rigids.push_back(die);
  ContactSpec k;
  k.chain = "yarn";
  k.rigid = "die";
  k.variant = variant;
  k.fibre_radius = 0.5e-3;
  k.friction = 0.3;
  s.contacts.push_back(k);
  return BuildModel(s);
}

void BM_Contact(benchmark::State& state, ContactSpec::Variant variant) {
  const int n = static_cast<int>(state.range(0));
  Model m = WoundYarn(n, variant);
  ForceContributor& contact = *m.contributors[0];
  double t = 0.0, e = 0.0;
  for (auto _ : state) {
    t += 1e-7;
    e += contact.AddForces(t, m);
    benchmark::DoNotOptimize(e);
  }
  state.counters["active"] = contact.HistoryValues().back();
  state.counters["per_node_step"] = benchmark::Counter(
      n + 1.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_ContactSegment(benchmark::State& s) { BM_Contact(s, ContactSpec::Variant::kSegment); }
void BM_ContactNode(benchmark::State& s) { BM_Contact(s, ContactSpec::Variant::kNode); }
BENCHMARK(BM_ContactSegment)->RangeMultiplier(10)->Range(1000, 100000);
BENCHMARK(BM_ContactNode)->RangeMultiplier(10)->Range(1000, 100000);

}  // namespace
}  // namespace stitchsim
