#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/base/error.h"
#include "core/contact/fibre.h"
#include "core/model/scene.h"
#include "scenes/die_bundle.h"
#include "tests/verification/implicit_test_util.h"
#include "verification/implicit/ida_quasistatic.h"
#include "verification/implicit/kinsol_static.h"
#include "verification/implicit/static_problem.h"

namespace stitchsim {
namespace {

using testing_util::ErrorText;

Model BundleModel(double mu) {
  scenes::DieSetup d;
  d.mu = mu;
  return BuildModel(scenes::DieBundleScene(d, 7, 1.05));
}

// With fibre contact the unknowns are interleaved by station: 7 fibres x 3 DOFs = 21 per
// station, so a truss element couples unknowns 21 + 2 apart and a contact between neighbouring
// fibres a few stations apart; in model order (fibre after fibre, 31 nodes each) a contact of
// the first and the last fibre would be ~6 x 93 apart, the whole matrix.
TEST(StaticProblem, InterleavesABundleSoFibreContactStaysInANarrowBand) {
  Model m = BundleModel(0.0);
  const StaticProblem p(m);
  EXPECT_GT(p.contact_bandwidth(), 2 * 7 * 3);  // pairs of neighbouring fibres are seen
  EXPECT_LT(p.bandwidth(), 4 * 7 * 3);          // within two stations
  EXPECT_LT(4 * p.bandwidth(), p.size());
  // Consecutive unknowns of one station belong to different fibres.
  EXPECT_NE(p.node_of(0), p.node_of(3));
  EXPECT_EQ(p.dof_of(0), p.dof_of(3));
}

// The band is geometric: every node-segment pair within reach at construction. A DOF's
// perturbation must change the residual only within it (checked at the initial state, where the
// bundle rests on the die with its fibre gaps open, after pressing it by a pull so contacts act).
TEST(StaticProblem, ResidualCouplingStaysWithinTheBand) {
  Model m = BundleModel(0.0);
  StaticProblem p(m);
  const int n = p.size();
  std::vector<double> x(n), r0(n), r1(n);
  p.GetState(x.data());
  const double t = 0.01;  // the end of the pull: the die and fibre contacts are active
  ASSERT_TRUE(p.Residual(t, 1.0, x.data(), r0.data()));
  int outside = 0;
  for (int j = 0; j < n; j += 7) {
    std::vector<double> xp = x;
    xp[j] += 1e-7;  // 1.5e-4 of an element: no contact opens or closes far away
    ASSERT_TRUE(p.Residual(t, 1.0, xp.data(), r1.data()));
    for (int i = 0; i < n; ++i)
      if (std::abs(i - j) > p.bandwidth() && r1[i] != r0[i]) ++outside;
  }
  EXPECT_EQ(outside, 0);
}

// Only the fibre contact frictional (the die contacts at mu = 0, which SolveStatic would
// otherwise refuse first, implicit_test.cc).
TEST(SolveStatic, RefusesFrictionalFibreContact) {
  scenes::DieSetup d;
  d.mu = 0.3;
  SceneSpec spec = scenes::DieBundleScene(d, 7, 1.05);
  for (ContactSpec& c : spec.contacts) c.friction = 0.0;
  ASSERT_EQ(spec.fibre_contacts.size(), 1u);
  ASSERT_EQ(spec.fibre_contacts[0].friction, 0.3);
  Model m = BuildModel(spec);
  StaticSettings s;
  s.time = 0.01;
  s.jacobian = StaticSettings::Jacobian::kBandDifference;
  const std::string what = ErrorText([&] { SolveStatic(m, s); });
  EXPECT_NE(what.find("contributor 'fibre contact' has friction mu = 0.3"), std::string::npos)
      << what;
}

// The frictionless bundle has slack fibres (see cases/implicit_bundle.cc): the static problem
// is singular, KINSOL's line search stalls, and that is an error naming KINSOL, the load step,
// the time and the residual, not a returned last iterate.
TEST(SolveStatic, SlackFrictionlessBundleIsAnErrorNotALastIterate) {
  Model m = BundleModel(0.0);
  StaticSettings s;
  s.time = 0.01;
  s.load_steps = 10;
  s.jacobian = StaticSettings::Jacobian::kBandDifference;
  const std::string what = ErrorText([&] { SolveStatic(m, s); });
  EXPECT_NE(what.find("KINSOL: KINSol returned"), std::string::npos) << what;
  EXPECT_NE(what.find("load step"), std::string::npos) << what;
  EXPECT_NE(what.find("residual max |r| = "), std::string::npos) << what;
}

// IDA takes fibre contact (its history copied and restored around trial evaluations) and
// integrates the bundle's first 0.5 ms of its 10 ms pull (the smooth step at 1e-2 %).
TEST(SolveIda, IntegratesABundleWithFibreContact) {
  Model m = BundleModel(0.3);
  IdaSettings s;
  s.time = 5e-4;
  s.rtol = 1e-6;
  s.atol_u = 1e-11;
  const IdaResult r = SolveIda(m, s);
  EXPECT_GT(r.steps, 0);
  EXPECT_EQ(r.bandwidth, 2 * StaticProblem(m).bandwidth() + 1);
  for (const TrussGroup& g : m.trusses)
    for (double t : g.AxialForces(m.nodes)) EXPECT_TRUE(std::isfinite(t));
}

TEST(SolveIda, RefusesBadNewtonSettings) {
  Model m = BundleModel(0.3);
  IdaSettings s;
  s.jacobian_cj_change = 1.0;
  EXPECT_NE(ErrorText([&] { SolveIda(m, s); }).find("jacobian_cj_change = 1; allowed: [0, 1)"),
            std::string::npos);
  s = IdaSettings{};
  s.newton_convergence_coefficient = 0.0;
  EXPECT_NE(ErrorText([&] { SolveIda(m, s); }).find("newton_convergence_coefficient = 0"),
            std::string::npos);
  s = IdaSettings{};
  s.max_convergence_failures = 0;
  EXPECT_NE(ErrorText([&] { SolveIda(m, s); }).find("max_convergence_failures = 0"),
            std::string::npos);
}

}  // namespace
}  // namespace stitchsim
