// The axisymmetric quads on threads (core/elements/axisymmetric/quad.h, "Threads"): a foam disc
// with damage and element deletion, a rigid needle pushing in, gives the same u, v, stresses,
// deleted set, inversions and energy ledger bit for bit in pieces on 1, 2 and 3 threads as in
// one piece; and the nodes between pieces get every element's force.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/base/error.h"
#include "core/contact/solid.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "io/material_reader.h"
#include "scenes/needle.h"
#include "verification/suite.h"

namespace stitchsim {
namespace {

// Rohacell 71 RIST with its damage made to fail early (eps_D 0.15, G_f 0.05 J/m^2), so that a
// blunt needle deletes elements within a few hundred steps.
CrushableFoamParameters FragileFoam() {
  CrushableFoamParameters foam = ReadFoamMaterial(DataPath("foam/rohacell_71rist.toml")).parameters;
  foam.damage->initiation_strain = 0.15;
  foam.damage->fracture_energy = 0.05;
  return foam;
}

struct Outcome {
  std::array<std::vector<double>, 3> u, v;
  std::vector<double> stress, state;
  std::vector<int> deleted;
  std::vector<InversionEvent> inversions;
  EnergyLedger ledger;
  SolidEnergies energies;
  int pieces = 0, deferred = 0;
  RunStatus status = RunStatus::kCompleted;
};

// The blunt needle at `speed` into a nr x nz disc of height 4 mm for `steps` steps.
Outcome NeedleRun(int threads, int piece_elements, AxisymIntegration integration, int steps,
                  int nr = 24, int nz = 20, double speed = 40.0) {
  scenes::needle::NeedleSetup setup = scenes::needle::Blunt();
  setup.mesh = scenes::needle::Disc(4e-3, nz, 2.0, nr);
  setup.element.piece_elements = piece_elements;
  setup.element.integration = integration;
  Model m;
  const scenes::needle::Scene scene = scenes::needle::Build(FragileFoam(), setup, speed, m);
  ExplicitSettings es;
  es.duration = scene.duration;
  es.max_steps = steps;
  es.threads = threads;
  es.output_interval = 1e-300;  // every step
  PreparedRun run = PrepareRun(std::move(m), {}, es);
  ExplicitSolver solver(run.model, run.settings);
  const RunResult r = solver.Run();
  EXPECT_EQ(r.threads, threads);
  Outcome o;
  o.status = r.status;
  for (int d = 0; d < 3; ++d) {
    o.u[d] = run.model.nodes.u[d];
    o.v[d] = run.model.nodes.v[d];
  }
  const AxisymQuadGroup& g = run.model.axisym.at(0);
  for (int e = 0; e < g.num_elements(); ++e)
    for (int p = 0; p < g.num_points(); ++p) {
      o.stress.insert(o.stress.end(), g.point_stress(e, p), g.point_stress(e, p) + 4);
      o.state.insert(o.state.end(), g.point_state(e, p), g.point_state(e, p) + g.num_state());
    }
  o.deleted = g.DeletedElements();
  o.inversions = g.inversions();
  o.ledger = r.ledger;
  o.energies = g.energies();
  o.pieces = g.num_pieces();
  o.deferred = g.num_deferred();
  return o;
}

void ExpectSame(const Outcome& a, const Outcome& b, const char* what) {
  EXPECT_EQ(a.status, b.status) << what;
  for (int d = 0; d < 3; ++d) {
    EXPECT_EQ(a.u[d], b.u[d]) << what << ", u" << d;  // exact comparisons
    EXPECT_EQ(a.v[d], b.v[d]) << what << ", v" << d;
  }
  EXPECT_EQ(a.stress, b.stress) << what;
  EXPECT_EQ(a.state, b.state) << what;
  EXPECT_EQ(a.deleted, b.deleted) << what;
  ASSERT_EQ(a.inversions.size(), b.inversions.size()) << what;
  for (std::size_t i = 0; i < a.inversions.size(); ++i) {
    EXPECT_EQ(a.inversions[i].element, b.inversions[i].element) << what;
    EXPECT_EQ(a.inversions[i].time, b.inversions[i].time) << what;
    EXPECT_EQ(a.inversions[i].r, b.inversions[i].r) << what;
    EXPECT_EQ(a.inversions[i].z, b.inversions[i].z) << what;
    EXPECT_EQ(a.inversions[i].area, b.inversions[i].area) << what;
    EXPECT_EQ(a.inversions[i].deleted, b.inversions[i].deleted) << what;
  }
  const EnergyLedger &p = a.ledger, &q = b.ledger;
  EXPECT_EQ(p.internal, q.internal) << what;
  EXPECT_EQ(p.kinetic, q.kinetic) << what;
  EXPECT_EQ(p.external_work, q.external_work) << what;
  EXPECT_EQ(p.frictional, q.frictional) << what;
  EXPECT_EQ(p.viscous, q.viscous) << what;
  EXPECT_EQ(p.artificial, q.artificial) << what;
  EXPECT_EQ(p.contact, q.contact) << what;
  EXPECT_EQ(p.eroded, q.eroded) << what;
  EXPECT_EQ(p.balance_error, q.balance_error) << what;
  EXPECT_EQ(p.total, q.total) << what;
  EXPECT_EQ(a.energies.internal, b.energies.internal) << what;
  EXPECT_EQ(a.energies.artificial, b.energies.artificial) << what;
  EXPECT_EQ(a.energies.viscous, b.energies.viscous) << what;
  EXPECT_EQ(a.energies.eroded, b.energies.eroded) << what;
}

class AxisymThreads : public ::testing::TestWithParam<AxisymIntegration> {};

// One piece (the default 4096 elements) on one thread is the reference; pieces of 128 elements
// (4 of them) on 1, 2 and 3 threads must give its bits.
// A deferred contribution dropped or added out of element order, an event replayed out of
// order, or a tile's energy summed in another order, each shows here.
TEST_P(AxisymThreads, ANeedleRunWithDeletionIsTheSameBitForBitInPiecesOnAnyThreads) {
  const int steps = GetParam() == AxisymIntegration::kFull ? 900 : 1200;
  const Outcome one = NeedleRun(1, 4096, GetParam(), steps);
  ASSERT_EQ(one.pieces, 1);
  EXPECT_EQ(one.deferred, 0);
  ASSERT_GT(one.deleted.size(), 0u) << "no element deleted: the test would not cover deletion";
  double moved = 0.0;
  for (double x : one.u[1]) moved = std::max(moved, std::abs(x));
  EXPECT_GT(moved, 1e-5);
  for (int threads : {1, 2, 3}) {
    const Outcome many = NeedleRun(threads, 128, GetParam(), steps);
    EXPECT_EQ(many.pieces, 4);
    EXPECT_GT(many.deferred, 0);
    ExpectSame(one, many, threads == 1 ? "1 thread" : threads == 2 ? "2 threads" : "3 threads");
  }
  RecordProperty("deleted", static_cast<int>(one.deleted.size()));
}

INSTANTIATE_TEST_SUITE_P(Integration, AxisymThreads,
                         ::testing::Values(AxisymIntegration::kReduced, AxisymIntegration::kFull));

// The needle's contact on every node of a 400 x 24 disc (10025 nodes: two pieces of its broad
// phase, SolidNodeContact::kBroadPiece) and three element pieces, the needle at 200 m/s so that
// it is in the foam within the run: the same bits on 1, 2 and 3 threads.
TEST(AxisymThreadsContact, TheNeedlesBroadPhaseInPiecesIsTheSameBitForBit) {
  const Outcome one = NeedleRun(1, 4096, AxisymIntegration::kReduced, 300, 400, 24, 200.0);
  ASSERT_EQ(one.pieces, 3);
  ASSERT_GT(one.u[0].size(), static_cast<std::size_t>(SolidNodeContact::kBroadPiece));
  EXPECT_GT(one.ledger.contact + one.ledger.frictional, 0.0) << "the needle must touch the foam";
  for (int threads : {2, 3})
    ExpectSame(one, NeedleRun(threads, 4096, AxisymIntegration::kReduced, 300, 400, 24, 200.0),
               threads == 2 ? "2 threads" : "3 threads");
}

// A disc in a general deformation (both kernels): one force pass in pieces of 128 on two
// threads gives the nodal forces of one piece exactly, the stable increment too.
TEST(AxisymThreadsForces, TheNodesBetweenPiecesGetEveryElementsForceInElementOrder) {
  for (AxisymIntegration integration : {AxisymIntegration::kReduced, AxisymIntegration::kFull}) {
    std::array<std::vector<double>, 2> f;
    std::array<StableIncrement, 2> dt;
    std::array<SolidEnergies, 2> energies;
    for (int k = 0; k < 2; ++k) {
      Model m;
      AxisymMeshSpec s;
      s.r_outer = 5e-3;
      s.height = 4e-3;
      s.elements_r = 23;
      s.elements_z = 21;  // 483 elements: 4 pieces of 128, the last one partial
      s.grading_r = 3.0;
      AxisymQuadSettings qs;
      qs.integration = integration;
      qs.piece_elements = k ? 128 : 4096;
      AddAxisymMesh(m, s, std::make_shared<CrushableFoam>(FragileFoam()), qs);
      m.AssembleMass();
      for (std::size_t i = 0; i < m.nodes.size(); ++i) {
        const double r = m.nodes.X[0][i], z = m.nodes.X[1][i];
        m.nodes.u[0][i] = 2e-3 * r * std::sin(700.0 * z);
        m.nodes.u[1][i] = -0.02 * z + 1e-3 * r * std::cos(500.0 * r);
      }
      StepPool pool(2);
      AxisymQuadGroup& g = m.axisym[0];
      g.AddInternalForces(m.nodes, 1e-7, true, &pool);
      for (std::size_t i = 0; i < m.nodes.size(); ++i) m.nodes.u[1][i] *= 1.01;
      for (int d = 0; d < 3; ++d) std::fill(m.nodes.f[d].begin(), m.nodes.f[d].end(), 0.0);
      energies[k] = g.AddInternalForces(m.nodes, 2e-7, true, &pool);
      EXPECT_EQ(g.num_pieces(), k ? 4 : 1);
      if (k) {
        EXPECT_GT(g.num_deferred(), 3 * 23);  // a row of nodes at each boundary at least
      }
      f[k] = m.nodes.f[0];
      f[k].insert(f[k].end(), m.nodes.f[1].begin(), m.nodes.f[1].end());
      dt[k] = g.ComputeStableIncrement(m.nodes, &pool);
    }
    EXPECT_EQ(f[0], f[1]);
    EXPECT_EQ(dt[0].dt, dt[1].dt);
    EXPECT_EQ(dt[0].element, dt[1].element);
    EXPECT_EQ(energies[0].internal, energies[1].internal);
    EXPECT_EQ(energies[0].artificial, energies[1].artificial);
    EXPECT_EQ(energies[0].viscous, energies[1].viscous);
  }
}

TEST(AxisymThreadsForces, APieceSizeThatIsNotWholeTilesIsRefused) {
  AxisymQuadSettings qs;
  qs.piece_elements = 100;
  const auto foam = std::make_shared<CrushableFoam>(FragileFoam());
  EXPECT_THROW(AxisymQuadGroup g("g", foam, qs), Error);
}

}  // namespace
}  // namespace stitchsim
