#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.h"
#include "core/contact/fibre.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"

namespace stitchsim {
namespace {

constexpr double kRf = 0.1e-3;  // fibre radius [m]

ChainSpec Fibre(const std::string& name, Vec3 start, Vec3 end, int elements) {
  ChainSpec c;
  c.name = name;
  c.start = start;
  c.end = end;
  c.elements = elements;
  c.material = {3e9, 1153.0, M_PI * kRf * kRf};
  return c;
}

FibreContactSpec Contact(std::vector<std::string> chains, double mu) {
  FibreContactSpec f;
  f.chains = std::move(chains);
  f.fibre_radius = kRf;
  f.friction = mu;
  return f;
}

TEST(FibreContact, TwoFibresPressedTogetherOverlapByTheLoadOverTwicePenalty) {
  // Two parallel fibres touching (centre lines 2 r_f apart), every node of each pushed towards
  // the other by 1 mN. Each node of A touches B's polyline and each of B touches A's: two
  // penalty springs in parallel, so the overlap is F / (2 k_n).
  SceneSpec s;
  s.chains.push_back(Fibre("a", {0, 0, 0}, {4e-3, 0, 0}, 20));
  s.chains.push_back(Fibre("b", {0, 2 * kRf, 0}, {4e-3, 2 * kRf, 0}, 20));
  s.boundaries.push_back({"a.all", {true, false, true}});
  s.boundaries.push_back({"b.all", {true, false, true}});
  s.loads.push_back({"a.all", {0, 1e-3, 0}, {}});
  s.loads.push_back({"b.all", {0, -1e-3, 0}, {}});
  s.fibre_contacts.push_back(Contact({"a", "b"}, 0.0));
  s.solver.duration = 2e-3;
  Model m = BuildModel(s);
  const double kn = static_cast<const FibreContact&>(*m.contributors[0]).normal_stiffness();
  ExplicitSolver solver(m, s.solver);
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  const double overlap = m.nodes.u[1][10] - m.nodes.u[1][21 + 10];
  EXPECT_NEAR(overlap, 1e-3 / (2 * kn), 1e-2 * 1e-3 / (2 * kn));  // settled by contact damping
}

TEST(FibreContact, CrossingFibresBounceAndTheLedgerCloses) {
  // Fibre a (along x) flies at 0.5 m/s into fibre b (along z), both free, frictionless.
  SceneSpec s;
  s.chains.push_back(Fibre("a", {-2e-3, 0, 0}, {2e-3, 0, 0}, 20));
  s.chains.push_back(Fibre("b", {0, 2.2 * kRf, -2e-3}, {0, 2.2 * kRf, 2e-3}, 20));
  s.initial.push_back({InitialFieldSpec::Quantity::kVelocity,
                       InitialFieldSpec::Shape::kUniform,
                       "a",
                       {0, 1, 0},
                       0.5,
                       1,
                       0.0});
  s.fibre_contacts.push_back(Contact({"a", "b"}, 0.0));
  s.fibre_contacts.back().damping_ratio = 0.0;
  s.solver.duration = 4e-4;
  Model m = BuildModel(s);
  ExplicitSolver solver(m, s.solver);
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  // b was hit: it moves up; a was slowed.
  EXPECT_GT(m.nodes.v[1][21 + 10], 0.05);
  EXPECT_LT(m.nodes.v[1][10], 0.5);
  // Conservative contact: the balance closes to the O((omega dt)^2) impact error of the
  // integrator on the penalty springs (as for a rigid surface: about 1e-3 undamped).
  EXPECT_LT(r.ledger.relative_error(), 1e-2);
}

TEST(FibreContact, AStraightFibreDoesNotTouchItselfButAHelixOfSmallPitchDoes) {
  SceneSpec straight;
  straight.chains.push_back(Fibre("a", {0, 0, 0}, {4e-3, 0, 0}, 40));  // a = 0.1 mm < 2 r_f
  straight.fibre_contacts.push_back(Contact({"a"}, 0.3));
  Model m = BuildModel(straight);
  m.contributors[0]->AddForces(0.0, m);
  EXPECT_EQ(m.contributors[0]->HistoryValues()[1], 0.0);

  // A helix of radius 1 mm whose pitch equals the fibre diameter: neighbouring turns touch;
  // squeezed along its axis, they press on each other (self-contact, no other fibre).
  SceneSpec helix;
  ChainSpec c = Fibre("h", {0, 1e-3, 0}, {0, 0, 0}, 200);
  PathSegment turn;
  turn.kind = PathSegment::Kind::kArc;
  turn.axis = {0, 0, 1};
  turn.angle = 3 * 2 * M_PI;
  turn.advance = 3 * 2.0 * kRf;
  c.path = {turn};
  helix.chains.push_back(c);
  helix.fibre_contacts.push_back(Contact({"h"}, 0.0));
  Model mh = BuildModel(helix);
  for (int i = 0; i <= 200; ++i) mh.nodes.u[2][i] = -0.02 * kRf * i / 200.0;  // squeeze 1 %
  const double stored = mh.contributors[0]->AddForces(0.0, mh);
  EXPECT_GT(mh.contributors[0]->HistoryValues()[1], 50.0);
  EXPECT_GT(stored, 0.0);

  turn.advance = 3 * 1.8 * kRf;  // pitch below the diameter: the turns overlap at the start
  c.path = {turn};
  helix.chains = {c};
  EXPECT_THROW(BuildModel(helix), Error);
}

}  // namespace
}  // namespace stitchsim
