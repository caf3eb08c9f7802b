// The step's threads: the pool runs every piece once, and a run is the same bit for bit on any
// number of threads.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/base/step_pool.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"

namespace stitchsim {
namespace {

TEST(StepPool, RunsEveryPieceOnceOnAnyNumberOfThreads) {
  for (int threads : {1, 2, 3, 5}) {
    StepPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (int n : {0, 1, 2, 7, 1000}) {
      for (int repeat = 0; repeat < 3; ++repeat) {
        std::vector<std::atomic<int>> hits(n);
        pool.Run(n, [&](int i) { hits[i].fetch_add(1); });
        for (int i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << threads << " " << n << " " << i;
      }
    }
  }
  EXPECT_GE(StepPool::Resolve(0), 1);
  EXPECT_EQ(StepPool::Resolve(4), 4);
}

TEST(StepPool, RethrowsAPiecesExceptionAfterAllHaveRun) {
  StepPool pool(2);
  std::atomic<int> ran{0};
  EXPECT_THROW(pool.Run(10,
                        [&](int i) {
                          ran.fetch_add(1);
                          if (i == 7) throw std::runtime_error("piece 7");
                        }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 10);
  pool.Run(4, [&](int) { ran.fetch_add(1); });  // usable afterwards
  EXPECT_EQ(ran.load(), 14);
}

// Chains of n1 and n2 elements (several pieces of TrussGroup::kPieceElements each), the ends
// fixed, prestrained, a sine displacement to make them vibrate.
SceneSpec Chains(int n1, int n2) {
  SceneSpec s;
  for (int k = 0; k < 2; ++k) {
    ChainSpec c;
    c.name = std::string(1, static_cast<char>('a' + k));
    const int n = k ? n2 : n1;
    c.start = {0.0, 1e-3 * k, 0.0};
    c.end = {1e-4 * n, 1e-3 * k, 0.0};
    c.elements = n;
    c.material = {73e9, 1153.0, 0.785e-6};
    c.prestrain = 1e-3;
    s.chains.push_back(c);
    s.boundaries.push_back({c.name + ".start", {true, true, true}});
    s.boundaries.push_back({c.name + ".end", {true, true, true}});
    s.initial.push_back({InitialFieldSpec::Quantity::kDisplacement,
                         InitialFieldSpec::Shape::kSine,
                         c.name,
                         {1, 1, 1},
                         1e-6,
                         7,
                         0.0});
  }
  s.solver.duration = 1.0;
  return s;
}

struct Outcome {
  std::array<std::vector<double>, 3> u, v;
  EnergyLedger ledger;
  double ke_ie = 0.0;
};

Outcome RunOn(int threads, const SceneSpec& scene) {
  PreparedRun run = PrepareRun(scene);
  run.settings.max_steps = 400;
  run.settings.threads = threads;
  run.settings.output_interval = 1e-7;  // output steps too (they keep u_n)
  ExplicitSolver solver(run.model, run.settings);
  const RunResult r = solver.Run();
  EXPECT_EQ(r.threads, threads);
  EXPECT_EQ(r.status, RunStatus::kStepLimit);
  Outcome o;
  for (int d = 0; d < 3; ++d) {
    o.u[d] = run.model.nodes.u[d];
    o.v[d] = run.model.nodes.v[d];
  }
  o.ledger = r.ledger;
  o.ke_ie = r.kinetic_over_internal_late;
  return o;
}

TEST(StepThreads, AChainRunIsTheSameBitForBitOnOneTwoAndThreeThreads) {
  const SceneSpec scene = Chains(3 * TrussGroup::kPieceElements + 1234, 5000);
  ASSERT_GE(BuildModel(scene).trusses.at(0).num_pieces(), 4);
  const Outcome one = RunOn(1, scene);
  for (int threads : {2, 3}) {
    const Outcome many = RunOn(threads, scene);
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(one.u[d], many.u[d]) << threads << " threads, u" << d;  // exact comparison
      EXPECT_EQ(one.v[d], many.v[d]) << threads << " threads, v" << d;
    }
    EXPECT_EQ(one.ledger.internal, many.ledger.internal);
    EXPECT_EQ(one.ledger.kinetic, many.ledger.kinetic);
    EXPECT_EQ(one.ledger.external_work, many.ledger.external_work);
    EXPECT_EQ(one.ledger.balance_error, many.ledger.balance_error);
    EXPECT_EQ(one.ke_ie, many.ke_ie);
  }
  EXPECT_GT(std::abs(one.u[1][100]), 0.0);  // it moved
}

// Where a piece ends the node takes the forces of elements in two pieces: the node force there
// must be the elements' axial forces along them (as everywhere else), to round-off.
TEST(StepThreads, TheNodesBetweenPiecesGetBothElementsForces) {
  Model m = BuildModel(Chains(2 * TrussGroup::kPieceElements + 10, 10));
  for (int d = 0; d < 3; ++d)
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
      m.nodes.u[d][i] = 1e-7 * std::sin(0.37 * i + d);
  for (int d = 0; d < 3; ++d) std::fill(m.nodes.f[d].begin(), m.nodes.f[d].end(), 0.0);
  StepPool pool(2);
  m.trusses[0].AddInternalForces(m.nodes, &pool);
  const std::vector<double> N = m.trusses[0].AxialForces(m.nodes);
  double scale = 0.0;
  for (double x : N) scale = std::max(scale, std::abs(x));
  for (int e : {TrussGroup::kPieceElements, 2 * TrussGroup::kPieceElements, 5}) {
    const int a = m.trusses[0].NodeA(e);
    for (int d = 0; d < 3; ++d) {
      auto dir = [&](int el, int dd) {
        const int n0 = m.trusses[0].NodeA(el);
        double p[3], l2 = 0.0;
        for (int k = 0; k < 3; ++k) {
          p[k] = m.nodes.X[k][n0 + 1] + m.nodes.u[k][n0 + 1] - m.nodes.X[k][n0] - m.nodes.u[k][n0];
          l2 += p[k] * p[k];
        }
        return p[dd] / std::sqrt(l2);
      };
      const double expected = N[e] * dir(e, d) - N[e - 1] * dir(e - 1, d);
      EXPECT_NEAR(m.nodes.f[d][a], expected, 1e-12 * scale) << "element " << e << " dof " << d;
    }
  }
}

}  // namespace
}  // namespace stitchsim
