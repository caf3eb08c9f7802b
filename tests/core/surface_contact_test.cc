#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/base/error.h"
#include "core/contact/surface.h"
#include "core/elements/hex/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "io/material_reader.h"
#include "scenes/die.h"
#include "tests/core/surface_test_util.h"
#include "verification/suite.h"

namespace stitchsim {
namespace {

TEST(SurfaceContact, YarnPressedOnFacesSinksByTheLoadOverThePenalty) {
  // A yarn along x at height r over a plane of faces, pushed down node by node; the faces are
  // fixed and without element frequency, so k_n = penalty_factor E A / L0. Node spheres (Q = 1)
  // with 1 mN on every node: each sinks F / k_n, wherever it sits on a face (on an edge, a node
  // or inside a triangle). Capsules (Q = 4): a uniform sink delta needs on each node the sum of
  // its samples' weights times k_n delta / Q: k_n delta inside, 2.5 / 4 of it at either end
  // (samples at xi = 0, 1/4, 1/2, 3/4 of the first segment; 1/4, 1/2, 3/4 of the last and the
  // last node), so with those loads every node sinks F / k_n too.
  for (const int q : {1, 4}) {
    SceneSpec s;
    s.chains.push_back(Yarn({0.13e-3, 0.37e-3, kR}, {2.13e-3, 0.37e-3, kR}, 10));
    s.boundaries.push_back({"yarn.all", {true, true, false}});
    s.loads.push_back({"yarn.all", {0, 0, -1e-3}, {}});
    if (q == 4) {
      s.loads.push_back({"yarn.start", {0, 0, 0.375e-3}, {}});
      s.loads.push_back({"yarn.end", {0, 0, 0.375e-3}, {}});
    }
    s.solver.duration = 2e-3;
    Model m = BuildModel(s);
    const auto faces = FlatFaces(m, 6, 3, 0.4e-3, 0.0, 0.0);
    SurfaceContact::Settings cs;
    cs.yarn_radius = kR;
    cs.samples_per_segment = q;
    m.contributors.push_back(std::make_unique<SurfaceContact>(
        m, std::vector<int>{0}, std::make_shared<FixedFaces>("plane", faces), cs));
    ExplicitSolver solver(m, s.solver);
    const RunResult r = solver.Run();
    ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
    const double kn = 0.1 * 3e9 * M_PI * kR * kR / 0.2e-3;
    for (int i = q == 1 ? 1 : 0; i < (q == 1 ? 10 : 11); ++i)  // Q = 1: the ends have half EA/L0
      EXPECT_NEAR(m.nodes.u[2][i], -1e-3 / kn, 1e-2 * 1e-3 / kn) << "Q " << q << " node " << i;
    EXPECT_LT(r.ledger.relative_error(), 1e-2);
  }
}

TEST(SurfaceContact, ANodeOverAConvexEdgeIsOutside) {
  // The top (normal +z) and a side (normal -x) of a box meet at the edge x = z = 0; a yarn node
  // straight above the edge (x within round-off of 0) is outside: its gap is its height less r,
  // whichever face's triangle is taken (the side's normal is at right angles to x - q, so its
  // sign alone would be round-off, and a wrong "inside" would give -|d| - r).
  for (const double x : {0.0, -5e-20, 5e-20}) {
    SceneSpec s;
    s.chains.push_back(Yarn({x, 0.1e-3, 0.9 * kR}, {x + 1e-3, 0.1e-3, 0.9 * kR}, 2));
    Model m = BuildModel(s);
    const std::vector<std::array<int, 4>> faces = ConvexEdgeFaces(m);
    SurfaceContact::Settings cs;
    cs.yarn_radius = kR;
    cs.samples_per_segment = 1;
    SurfaceContact c(m, {0}, std::make_shared<FixedFaces>("box", faces), cs);
    EXPECT_NEAR(c.SmallestGap(m), -0.1 * kR, 1e-12 * kR) << "x = " << x;
  }
}

TEST(SurfaceContact, ASegmentAcrossAConvexEdgeIsHeldByItsCapsule) {
  // The box of ANodeOverAConvexEdgeIsOutside (top z = 0 for x in [0, 1] mm, side x = 0 below)
  // and one yarn element from (-0.3, -0.28) to (0.3, 0.32) mm in x, z: both nodes are clear of
  // the box (0.3 and 0.32 mm from it, r = 0.1 mm), its midpoint 0.02 mm above the edge. Node
  // spheres (Q = 1) do not see it; the capsule's midpoint sample (Q = 4) touches the top at the
  // edge, gap 0.02 - 0.1 mm, pushed along +z with a quarter of k_n = 0.1 E A / L0 (the faces are
  // fixed: no k_s), half of it on each node. The other samples are clear (0.15, 0.17 mm).
  SceneSpec s;
  s.chains.push_back(Yarn({-0.3e-3, 0.1e-3, -0.28e-3}, {0.3e-3, 0.1e-3, 0.32e-3}, 1));
  for (const int q : {1, 4}) {
    Model m = BuildModel(s);
    const std::vector<std::array<int, 4>> faces = ConvexEdgeFaces(m);
    SurfaceContact::Settings cs;
    cs.yarn_radius = kR;
    cs.samples_per_segment = q;
    SurfaceContact c(m, {0}, std::make_shared<FixedFaces>("box", faces), cs);
    const double gap = q == 1 ? 0.3e-3 - kR : 0.02e-3 - kR;
    EXPECT_NEAR(c.SmallestGap(m), gap, 1e-12) << "Q = " << q;
    c.AddForces(0.0, m);
    const double l0 = std::sqrt(0.72) * 1e-3;
    const double f = q == 1 ? 0.0 : 0.25 * 0.1 * 3e9 * M_PI * kR * kR / l0 * -gap;
    for (int a = 0; a < 2; ++a) {
      EXPECT_NEAR(m.nodes.f[2][a], 0.5 * f, 1e-12 * f + 1e-300) << "Q = " << q << " node " << a;
      EXPECT_NEAR(m.nodes.f[0][a], 0.0, 1e-12 * f + 1e-300) << "Q = " << q << " node " << a;
    }
  }
}

TEST(SurfaceContact, ANodeInsideAtAConcaveEdgeIsPushedAlongTheGapsGradient) {
  // A floor (z = 0, x >= 0, normal +z) and a wall (x = 0, z >= 0, normal +x) meet at a concave
  // edge; the solid is x < 0 or z < 0. A yarn node inside at (-a, y, -a) is nearest to the
  // edge, q = (0, y, 0): the gap -|d| - r has the gradient (1, 0, 1) / sqrt 2 in x, so the force
  // must point along it, not along either face's normal.
  SceneSpec s;
  const double a = 0.05 * kR;
  s.chains.push_back(Yarn({-a, 0.1e-3, -a}, {-a + 1e-3, 0.1e-3, 2e-3}, 1));
  Model m = BuildModel(s);
  const int first = static_cast<int>(m.nodes.size());
  for (const Vec3& p : std::vector<Vec3>{{0, 0, 0},
                                         {1e-3, 0, 0},
                                         {1e-3, 0.2e-3, 0},
                                         {0, 0.2e-3, 0},
                                         {0, 0, 1e-3},
                                         {0, 0.2e-3, 1e-3}})
    m.nodes.Add(p[0], p[1], p[2]);
  HoldFixed(m, first);
  const std::vector<std::array<int, 4>> faces = {
      {first, first + 1, first + 2, first + 3},   // floor, normal +z
      {first, first + 3, first + 5, first + 4}};  // wall x = 0, normal +x
  SurfaceContact::Settings cs;
  cs.yarn_radius = kR;
  cs.samples_per_segment = 1;
  SurfaceContact c(m, {0}, std::make_shared<FixedFaces>("corner", faces), cs);
  c.AddForces(0.0, m);
  const double fx = m.nodes.f[0][0], fy = m.nodes.f[1][0], fz = m.nodes.f[2][0];
  ASSERT_GT(fz, 0.0);
  EXPECT_NEAR(fx / fz, 1.0, 1e-12);
  EXPECT_NEAR(fy, 0.0, 1e-12 * fz);
}

// A yarn of 10 elements on a fixed plane of faces with penalty factor 10 (no damping), free in
// z only, Q samples a segment, held down by 1 mN a node (less 0.375 mN at either end for
// capsules, the loads whose sink is uniform: YarnPressedOnFacesSinksByTheLoadOverThePenalty) at
// its equilibrium sink F / k_n, so a small alternating motion keeps every point in contact; run
// at `safety` times the bound with the increment updated every step. Returns the run's status.
RunStatus RunOnStiffSprings(int q, double safety) {
  SceneSpec s;
  const double sink = 1e-3 / (10.0 * 3e9 * M_PI * kR * kR / 0.2e-3);
  s.chains.push_back(Yarn({0.13e-3, 0.37e-3, kR - sink}, {2.13e-3, 0.37e-3, kR - sink}, 10));
  s.boundaries.push_back({"yarn.all", {true, true, false}});
  s.loads.push_back({"yarn.all", {0, 0, -1e-3}, {}});
  if (q > 1) {
    s.loads.push_back({"yarn.start", {0, 0, 0.375e-3}, {}});
    s.loads.push_back({"yarn.end", {0, 0, 0.375e-3}, {}});
  }
  s.solver.duration = 2e-4;
  s.solver.safety_factor = safety;
  s.solver.dt_update_interval = 1;
  Model m = BuildModel(s);
  const auto faces = FlatFaces(m, 6, 3, 0.4e-3, 0.0, 0.0);
  SurfaceContact::Settings cs;
  cs.yarn_radius = kR;
  cs.penalty_factor = 10.0;
  cs.damping_ratio = 0.0;
  cs.samples_per_segment = q;
  m.contributors.push_back(std::make_unique<SurfaceContact>(
      m, std::vector<int>{0}, std::make_shared<FixedFaces>("plane", faces), cs));
  for (int i = 0; i <= 10; ++i) m.nodes.v[2][i] = (i % 2 ? 1e-5 : -1e-5);  // alternating, small
  ExplicitSolver solver(m, s.solver);
  return solver.Run().status;
}

TEST(SurfaceContact, TheStableIncrementBoundsAYarnOnStiffSprings) {
  // Node spheres (Q = 1), each node's spring ten times its elements' axial stiffness k. The
  // bound omega_A^2 + lambda_B is at the end nodes (half the mass m of the others): 4 k / m
  // (their element's own limit) + 10 k / (m / 2); the chain has no transverse stiffness without
  // tension, so its highest mode is an end node on its spring alone, 20 k / m: the true limit
  // is sqrt(24 / 20) = 1.095 times the bound. Measured: stable at 1.05 and 1.08, growing (the
  // guard stops it) at 1.10 and 1.12.
  EXPECT_EQ(RunOnStiffSprings(1, 1.05), RunStatus::kCompleted);
  EXPECT_NE(RunOnStiffSprings(1, 1.12), RunStatus::kCompleted);
}

TEST(SurfaceContact, TheStableIncrementBoundsAYarnOfCapsulesOnStiffSprings) {
  // Capsules (Q = 4 samples a segment, each with a quarter of the penalty): the samples couple
  // neighbouring nodes, and the bound sums each node's samples (weights summing to 4 inside,
  // 2.5 at the ends) over the Gershgorin rows: omega_A^2 + lambda_B = (4 + 11.58) k / m. The
  // chain's highest mode on its springs, from the 11 x 11 stiffness of the samples
  // sum (10 k / 4) w w^T with the lumped masses (computed apart, by power iteration), is
  // 10.88 k / m: the true limit is sqrt(15.58 / 10.88) = 1.197 times the bound. Measured:
  // stable at 1.20, growing (the guard stops it) at 1.21.
  EXPECT_EQ(RunOnStiffSprings(4, 1.0), RunStatus::kCompleted);
  EXPECT_EQ(RunOnStiffSprings(4, 1.15), RunStatus::kCompleted);
  EXPECT_NE(RunOnStiffSprings(4, 1.25), RunStatus::kCompleted);
}

// Faces that disappear at t_off (as if the elements under them were deleted).
class VanishingFaces final : public ContactFaces {
 public:
  VanishingFaces(std::vector<std::array<int, 4>> faces, double t_off)
      : all_(std::move(faces)), now_(all_), t_off_(t_off) {}
  void Update(const Model& model) override {
    (void)model;
    if (!gone_ && time_ >= t_off_) {
      now_.clear();
      gone_ = true;
      ++revision_;
    }
  }
  const std::vector<std::array<int, 4>>& faces() const override { return now_; }
  long revision() const override { return revision_; }
  double NodeOmega(const Model&, int) const override { return 0.0; }
  std::string name() const override { return "vanishing"; }
  double time_ = 0.0;

 private:
  std::vector<std::array<int, 4>> all_, now_;
  double t_off_;
  bool gone_ = false;
  long revision_ = 0;
};

// Sets the faces' clock before each contact evaluation.
class Clock final : public ForceContributor {
 public:
  explicit Clock(VanishingFaces* f) : f_(f) {}
  double AddForces(double t, Model&) override {
    f_->time_ = t;
    return 0.0;
  }
  std::string name() const override { return "clock"; }

 private:
  VanishingFaces* f_;
};

TEST(SurfaceContact, AYarnFallsThroughWhenItsFacesAreGone) {
  SceneSpec s;
  s.chains.push_back(Yarn({0.1e-3, 0.2e-3, kR}, {1.1e-3, 0.2e-3, kR}, 5));
  s.gravity = {0.0, 0.0, -9.81};
  s.solver.duration = 3e-3;
  Model m = BuildModel(s);
  auto faces = std::make_shared<VanishingFaces>(FlatFaces(m, 4, 2, 0.4e-3, 0.0, 0.0), 1e-3);
  SurfaceContact::Settings cs;
  cs.yarn_radius = kR;
  m.contributors.push_back(std::make_unique<Clock>(faces.get()));
  m.contributors.push_back(std::make_unique<SurfaceContact>(m, std::vector<int>{0}, faces, cs));
  ExplicitSolver solver(m, s.solver);
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  // Rested (within a sink of m g / k_n, far below a micrometre) until 1 ms, then fell freely
  // for 2 ms: v = -g 2 ms, below the plane by g (2 ms)^2 / 2 = 19.6 um.
  for (int i = 0; i <= 5; ++i) {
    EXPECT_NEAR(m.nodes.v[2][i], -9.81 * 2e-3, 2e-2 * 9.81 * 2e-3) << "node " << i;
    EXPECT_NEAR(m.nodes.u[2][i], -0.5 * 9.81 * 4e-6, 5e-2 * 0.5 * 9.81 * 4e-6) << "node " << i;
  }
}

// The die of the capstan case as a faceted cylinder (its nodes fixed) instead of the
// analytical one, with the yarn's node contact in both.
std::vector<std::array<int, 4>> FacetedCylinder(Model& m, double radius, int around, double z0,
                                                double z1) {
  // Vertices at radius / cos(pi / around), so the flats touch the circle of `radius`; the
  // faces' outward normals point away from the axis (z). Four layers of faces in z.
  const double rv = radius / std::cos(M_PI / around);
  const int first = static_cast<int>(m.nodes.size());
  for (int j = 0; j <= 4; ++j)
    for (int k = 0; k < around; ++k) {
      const double phi = 2.0 * M_PI * k / around;
      m.nodes.Add(rv * std::cos(phi), rv * std::sin(phi), z0 + j * 0.25 * (z1 - z0));
    }
  std::vector<std::array<int, 4>> faces;
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < around; ++k) {
      const int a = first + j * around + k, b = first + j * around + (k + 1) % around;
      // Counter-clockwise seen from outside: a, b along +phi, then up.
      faces.push_back({a, b, b + around, a + around});
    }
  HoldFixed(m, first);
  return faces;
}

TEST(SurfaceContact, YarnOverAFinelyFacetedDieGivesTheCapstanRatioOfTheAnalyticalDie) {
  scenes::DieSetup d;
  d.mu = 0.3;
  d.variant = ContactSpec::Variant::kNode;
  scenes::DieGeometry g;
  auto ratio = [&](bool faceted) {
    SceneSpec s = scenes::DieScene(d, &g);
    if (faceted) {
      s.contacts.clear();
      s.rigids.clear();
    }
    Model m = BuildModel(s);
    if (faceted) {
      SurfaceContact::Settings cs;
      cs.yarn_radius = d.fibre_radius;
      cs.friction = d.mu;
      cs.penalty_factor = 1.0;  // the rigid node contact's k_n = E A / L0
      cs.samples_per_segment = 1;
      m.contributors.push_back(std::make_unique<SurfaceContact>(
          m, std::vector<int>{0},
          std::make_shared<FixedFaces>("die", FacetedCylinder(m, d.die_radius, 1440, -1e-3, 1e-3)),
          cs));
    }
    ExplicitSolver solver(m, s.solver);
    const RunResult r = solver.Run();
    EXPECT_EQ(r.status, RunStatus::kCompleted) << r.message;
    const std::vector<double> n = m.trusses[0].AxialForces(m.nodes);
    return n.back() / n.front();
  };
  const double rigid = ratio(false), faceted = ratio(true);
  const double exact = std::exp(d.mu * d.alpha);
  std::fprintf(stderr, "capstan ratio: rigid %.6f, faceted %.6f, exp(mu alpha) %.6f\n", rigid,
               faceted, exact);
  // A bound, not an oracle: the facets' corners stand out of the circle by R (1 / cos(pi / N)
  // - 1), 0.19 um at N = 360 facets, the size of the penalty's sink (0.08 um) and, over the
  // wrap, about 1 % of the 20 um pull. Faceted against analytical, relative: -1.05e-2, -1.14e-2,
  // -4.7e-3, -8.2e-4 at N = 180, 360, 720, 1440 (the yarn's 0.67 mm elements span 19 facets at
  // 1440): it converges, at no clean order. The bound is twice the last.
  EXPECT_NEAR(faceted, rigid, 2e-3 * exact);
}

TEST(SurfaceContact, AYarnPressedOnAnElasticHexBlockIsCarriedByItsFaces) {
  // A yarn on the top of an elastic block of hexahedra (fixed at its bottom), every yarn node
  // pushed down by 1 mN, settled by mass-proportional damping: the contact carries the load
  // (the normal forces sum to it), the block's top dents under the yarn and the ledger closes,
  // by the yarn's samples, by the surface pass (the block's nodes against the yarn's capsules)
  // and by both.
  using Passes = SurfaceContact::Settings::Passes;
  for (const Passes passes : {Passes::kYarn, Passes::kSurface, Passes::kBoth}) {
    SceneSpec s;
    s.chains.push_back(Yarn({0.05e-3, 0.5e-3, 1e-3 + kR}, {1.95e-3, 0.5e-3, 1e-3 + kR}, 10));
    s.boundaries.push_back({"yarn.all", {true, true, false}});
    s.loads.push_back({"yarn.all", {0, 0, -1e-3}, {}});
    s.solver.duration = 1.5e-3;
    Model m = BuildModel(s);
    HexBlockSpec b;
    b.x = {0.0, 2e-3, 8, 1.0, SmallAt::kMin};
    b.y = {0.0, 1e-3, 4, 1.0, SmallAt::kMin};
    b.z = {0.0, 1e-3, 4, 1.0, SmallAt::kMin};
    const int g = AddHexMesh(m, "block", BuildHexBlock(b),
                             std::make_shared<LinearElastic>(100e6, 0.3, 1000.0), HexSettings{});
    m.AssembleMass();
    for (int d = 0; d < 3; ++d) m.Fix("block.zmin", d);
    m.damping_alpha = 5e3;
    SurfaceContact::Settings cs;
    cs.yarn_radius = kR;
    cs.passes = passes;
    m.contributors.push_back(std::make_unique<SurfaceContact>(
        m, std::vector<int>{0}, std::make_shared<HexGroupFaces>(m, g), cs));
    ExplicitSolver solver(m, s.solver);
    const RunResult r = solver.Run();
    ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
    const auto& c = static_cast<const SurfaceContact&>(*m.contributors.back());
    if (passes == Passes::kYarn) {
      EXPECT_EQ(c.active(), 41);  // 4 samples on each of 10 segments and the last node
    } else {
      EXPECT_GT(c.HistoryValues()[4], 0.0);  // surface nodes in contact
    }
    EXPECT_NEAR(c.HistoryValues()[0], 11e-3, 1e-2 * 11e-3);  // the sum of the normal forces [N]
    double dent = 0.0;
    for (int a : m.NodeSet("block.zmax")) dent = std::min(dent, m.nodes.u[2][a]);
    EXPECT_LT(dent, 0.0);
    EXPECT_LT(r.ledger.relative_error(), 1e-2);
  }
}

TEST(SurfaceContact, FacesExposedByDeletionJoinAndTheRemovedSpringsEnergyIsBooked) {
  // A straight yarn (radius 0.1 mm, its nodes held in x and y) pressed 0.45 mm down into a
  // block of Rohacell 71 RIST (2 x 1 x 1 mm, 8 x 4 x 4 hexahedra of 0.25 mm) whose ductile
  // damage starts at a PEEQ of 0.2 with G_f = 0.01 J/m^2: the layer under the yarn fails and
  // is deleted, the yarn falls free, then touches the faces the deletion exposed (the next
  // layer's tops, z = 0.75 mm), crushes that layer too and falls through it.
  SceneSpec s;
  s.chains.push_back(Yarn({-0.5e-3, 0.5e-3, 1.1e-3}, {2.5e-3, 0.5e-3, 1.1e-3}, 12));
  s.chains[0].material = {73e9, 1800.0, M_PI * kR * kR};
  s.boundaries.push_back({"yarn.all", {true, true, false}});
  s.prescribed.push_back({"yarn.all", 2, -0.45e-3, {AmplitudeShape::kSmoothStep, 0.0, 1e-3}});
  s.solver.duration = 1e-3;
  s.solver.output_interval = 1e-6;  // the observer below every microsecond
  Model m = BuildModel(s);
  CrushableFoamParameters par = ReadFoamMaterial(DataPath("foam/rohacell_71rist.toml")).parameters;
  ASSERT_TRUE(par.damage.has_value());
  par.damage->initiation_strain = 0.2;
  par.damage->fracture_energy = 0.01;
  HexBlockSpec b;
  b.x = {0.0, 2e-3, 8, 1.0, SmallAt::kMin};
  b.y = {0.0, 1e-3, 4, 1.0, SmallAt::kMin};
  b.z = {0.0, 1e-3, 4, 1.0, SmallAt::kMin};
  HexSettings hs;
  hs.delete_inverted = true;
  const int g = AddHexMesh(m, "foam", BuildHexBlock(b), std::make_shared<CrushableFoam>(par), hs);
  m.AssembleMass();
  for (int d = 0; d < 3; ++d) m.Fix("foam.zmin", d);
  SurfaceContact::Settings cs;
  cs.yarn_radius = kR;
  m.contributors.push_back(std::make_unique<SurfaceContact>(
      m, std::vector<int>{0}, std::make_shared<HexGroupFaces>(m, g), cs));
  const auto& c = static_cast<const SurfaceContact&>(*m.contributors.back());
  // Phases: 0 touching the top, 1 free after the first deletions, 2 touching again.
  int phase = 0;
  double lowest_touch = 0.0;  // the lowest yarn node while touching in phase 2 [m]
  ExplicitSolver solver(m, s.solver);
  solver.AddObserver([&](const StepInfo&) {
    const int deleted = static_cast<int>(m.hex[g].DeletedElements().size());
    if (phase == 0 && deleted > 0 && c.active() == 0) phase = 1;
    if (phase == 1 && c.active() > 0) {
      phase = 2;
      lowest_touch = 1.0;
      for (int a : m.NodeSet("yarn.all"))
        lowest_touch = std::min(lowest_touch, m.nodes.Position(a, 2));
    }
  });
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_EQ(phase, 2);
  // It touched the exposed tops of the second layer (z = 0.75 mm) first: the lowest yarn node
  // one radius above them, within the remaining column's elastic strain sigma_c0 / E x 0.75 mm
  // = 11 um (it springs back and vibrates after the first layer went; measured +2.3 um).
  EXPECT_NEAR(lowest_touch, 0.75e-3 + kR, 11e-6);
  // The springs whose faces were deleted held energy, now booked in the contact's energy; the
  // balance error stays a small part of it (without the booking, -0.13 of the largest energy,
  // the energy released; with it the error is the contact's integration error during the
  // crushing, 2.7e-2 of the largest energy, 0.17 of the released energy).
  const double released = c.HistoryValues()[3];
  EXPECT_GT(released, 0.1 * r.ledger.largest);
  EXPECT_LT(std::abs(r.ledger.balance_error), 0.3 * released);
}

TEST(SurfaceContact, RefusesBadSettingsNamingTheValue) {
  SceneSpec s;
  s.chains.push_back(Yarn({0, 0, 0}, {1e-3, 0, 0}, 2));
  Model m = BuildModel(s);
  SurfaceContact::Settings cs;
  cs.yarn_radius = -1.0;
  auto faces = std::make_shared<FixedFaces>("f", std::vector<std::array<int, 4>>{});
  try {
    SurfaceContact c(m, {0}, faces, cs);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("yarn_radius = -1"), std::string::npos) << e.what();
  }
  cs.yarn_radius = kR;
  cs.damping_ratio = 1.0;
  EXPECT_THROW(SurfaceContact(m, {0}, faces, cs), Error);
  cs.damping_ratio = 0.2;
  EXPECT_THROW(SurfaceContact(m, {3}, faces, cs), Error);
}

}  // namespace
}  // namespace stitchsim
