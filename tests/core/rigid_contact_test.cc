#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.h"
#include "core/contact/rigid.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"

namespace stitchsim {
namespace {

// A 20 mm yarn (30 elements, fibre radius 0.5 mm, E = 3 GPa) lying on the plane y = 0, each
// node pressed down by 0.1 N, then pulled 0.1 mm along x at one end (smooth step, 0.01 s).
SceneSpec YarnOnFloor(ContactSpec::Variant variant, double mu) {
  SceneSpec s;
  ChainSpec c;
  c.name = "yarn";
  c.start = {0.0, 0.5e-3, 0.0};
  c.end = {20e-3, 0.5e-3, 0.0};
  c.elements = 30;
  c.material = {3e9, 1153.0, M_PI * 0.25e-6};
  s.chains.push_back(c);
  s.boundaries.push_back({"yarn.all", {false, false, true}});
  RigidSpec floor;
  floor.name = "floor";
  floor.shape = RigidSpec::Shape::kPlane;
  s.rigids.push_back(floor);
  ContactSpec k;
  k.chain = "yarn";
  k.rigid = "floor";
  k.variant = variant;
  k.fibre_radius = 0.5e-3;
  k.friction = mu;
  s.contacts.push_back(k);
  s.loads.push_back({"yarn.all", {0.0, -0.1, 0.0}, {}});
  s.prescribed.push_back({"yarn.end", 0, 1e-4, {AmplitudeShape::kSmoothStep, 0.0, 0.01}});
  s.solver.duration = 0.01;
  return s;
}

TEST(RigidContact, SlidingYarnCarriesMuTimesTheNormalLoad) {
  // Full sliding: element j carries the friction of the nodes 0 .. j ahead of it,
  // mu (j + 1) 0.1 N; the last element (j = 29) mu 30 0.1 N (the pulled node's own friction
  // goes to its support).
  for (auto variant : {ContactSpec::Variant::kNode, ContactSpec::Variant::kSegment}) {
    Model m = BuildModel(YarnOnFloor(variant, 0.3));
    ExplicitSolver solver(m, YarnOnFloor(variant, 0.3).solver);
    const RunResult r = solver.Run();
    ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
    const std::vector<double> N = m.trusses[0].AxialForces(m.nodes);
    // Quasi-static and regularisation error: the stick slip limit mu f_n / k_t = 8.5e-9 m is
    // 1e-4 of the 0.1 mm slide; the sliding inertia m a is 1e-7 of the friction.
    EXPECT_NEAR(N.back(), 0.3 * 30 * 0.1, 1e-3 * 0.9);
    EXPECT_NEAR(N[15], 0.3 * 16 * 0.1, 1e-3 * 0.48);
    // The ledger closes with friction, contact damping and the penalty energy booked.
    EXPECT_GT(r.ledger.frictional, 0.9 * 0.9 * 1e-4);
    EXPECT_LT(r.ledger.relative_error(), 1e-3);
  }
}

TEST(RigidContact, RestingYarnPenetratesByTheLoadOverThePenaltyStiffness) {
  SceneSpec s = YarnOnFloor(ContactSpec::Variant::kNode, 0.0);
  s.prescribed.clear();
  // The load is ramped in (smooth step over 0.2 ms): applied at once on the penalty springs it
  // would be an impact, which the ledger tracks only to O((omega dt)^2) (5.7 % of the largest
  // energy here, above the end-of-run energy check).
  s.loads[0].amplitude = {AmplitudeShape::kSmoothStep, 0.0, 0.2e-3};
  s.solver.duration = 2e-3;  // contact damping 0.2 settles the nodes in ~50 periods
  Model m = BuildModel(s);
  const double kn = static_cast<const RigidContact&>(*m.contributors[0]).normal_stiffness();
  ExplicitSolver solver(m, s.solver);
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_LT(r.ledger.relative_error(), 1e-6);
  EXPECT_NEAR(m.nodes.u[1][10], -0.1 / kn, 1e-3 * 0.1 / kn);
  EXPECT_NEAR(kn, 3e9 * M_PI * 0.25e-6 / (20e-3 / 30), 1e-6 * kn);
}

TEST(RigidContact, AYarnStartingInsideTheSurfaceIsRejected) {
  SceneSpec s = YarnOnFloor(ContactSpec::Variant::kSegment, 0.3);
  s.chains[0].start[1] = s.chains[0].end[1] = 0.4e-3;  // 0.1 mm into the floor
  try {
    BuildModel(s);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("starts 0.1 mm inside the surface"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace stitchsim

namespace stitchsim {
namespace {

TEST(RigidContact, AMovingSurfaceDoesTheWorkTheLedgerBooks) {
  // A plane rises 0.2 mm (smooth step over 1 ms) under a free, resting yarn with friction and
  // throws it up: the work of the plane on the yarn must equal what the yarn gains plus what
  // contact dissipates (the balance error of the ledger, relative to the largest energy).
  SceneSpec s = YarnOnFloor(ContactSpec::Variant::kSegment, 0.3);
  s.loads.clear();
  s.prescribed.clear();
  s.boundaries.clear();
  s.chains[0].end = {20e-3, 1.5e-3, 0.0};  // tilted: touches first at the start node
  s.rigids[0].displacement = {0.0, 0.2e-3, 0.0};
  s.rigids[0].amplitude = {AmplitudeShape::kSmoothStep, 0.0, 1e-3};
  s.solver.duration = 1.5e-3;
  Model m = BuildModel(s);
  ExplicitSolver solver(m, s.solver);
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_GT(r.ledger.external_work, 0.0);
  EXPECT_GT(r.ledger.kinetic, 0.1 * r.ledger.external_work);
  // The final balance (the maximum over the run is dominated by the first touch, where relative
  // errors are large on energies of 1e-15 J). Tolerance 2e-2: the throw is an impact on the
  // penalty springs at omega dt up to 0.8, whose energy central differences track to
  // O((omega dt)^2 / 8) ~ 8 %, and what the springs hold when the yarn leaves the plane stays in
  // the balance; measured 1.1e-3 without contact damping, 2.3e-3 at 0.05, 1.0e-2 at the default
  // 0.2 (the damped impact is shorter and harder).
  EXPECT_LT(r.ledger.relative_error(), 2e-2);
}

}  // namespace
}  // namespace stitchsim
