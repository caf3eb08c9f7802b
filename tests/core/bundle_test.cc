#include "core/model/bundle.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.h"
#include "core/model/chain_path.h"
#include "core/model/scene.h"

namespace stitchsim {
namespace {

// A yarn coming in along +x over the top of a die of radius 5 mm about z, wrapping it
// clockwise by pi/2 and leaving along -y (the die benchmark's geometry).
SceneSpec DieYarn() {
  SceneSpec s;
  s.source = "test";
  ChainSpec c;
  c.name = "yarn";
  const double r = 5.5e-3;
  c.start = {-10e-3, r, 0.0};
  c.elements = 40;
  c.material = {3e9, 1153.0, 1e-6};
  PathSegment in, wrap, out;
  in.to = {0.0, r, 0.0};
  wrap.kind = PathSegment::Kind::kArc;
  wrap.center = {0.0, 0.0, 0.0};
  wrap.axis = {0.0, 0.0, -1.0};
  wrap.angle = M_PI / 2;
  out.to = {r, -10e-3, 0.0};
  c.path = {in, wrap, out};
  s.chains.push_back(c);
  s.boundaries.push_back({"yarn.start", {true, true, true}});
  s.prescribed.push_back({"yarn.end", 0, 1e-5, {}});
  ContactSpec k;
  k.chain = "yarn";
  k.rigid = "die";
  k.fibre_radius = 0.5e-3;
  s.contacts.push_back(k);
  FibreContactSpec fc;
  fc.chains = {"yarn"};
  fc.fibre_radius = 0.1e-3;
  s.fibre_contacts.push_back(fc);
  BundleSpec b;
  b.chain = "yarn";
  b.fibres = 7;
  b.fibre_radius = 0.1e-3;
  b.spacing = 1.25;
  s.bundles.push_back(b);
  return s;
}

TEST(Bundle, HexagonCountsAndSpacing) {
  for (int n : {1, 7, 19, 37}) {
    const auto c = HexBundle(n, 1.0, 1.0);
    ASSERT_EQ(static_cast<int>(c.size()), n);
    double nearest = 1e9;  // closed packing: every neighbour one diameter away
    for (std::size_t i = 0; i < c.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        nearest = std::min(nearest, std::hypot(c[i][0] - c[j][0], c[i][1] - c[j][1]));
    if (n > 1) {
      EXPECT_NEAR(nearest, 2.0, 1e-12);
    }
  }
  EXPECT_THROW(HexBundle(8, 1.0, 1.0), Error);
}

TEST(Bundle, FibresFollowThePathAtTheirOffsetAndEverythingFansOut) {
  const SceneSpec s = ExpandBundles(DieYarn());
  ASSERT_EQ(s.chains.size(), 7u);
  const auto centres = HexBundle(7, 0.1e-3, 1.25);
  for (std::size_t k = 0; k < 7; ++k) {
    const ChainSpec& f = s.chains[k];
    EXPECT_EQ(f.name, "yarn.f" + std::to_string(k));
    EXPECT_NEAR(f.material.area, M_PI * 1e-8, 1e-20);
    // `across` along the arc's axis (0, 0, -1), `out` away from the die: on the wrap each node
    // lies at radius 5.5 mm + out and z = -across; on the lead-in at y = 5.5 mm + out.
    const double across = centres[k][0], out = centres[k][1];
    const std::vector<Vec3> p = PathPoints(f, "test");
    for (const Vec3& x : p) {
      EXPECT_NEAR(x[2], -across, 1e-15);
      const bool wrap = x[0] > 0.0 && x[1] > 0.0;
      const double d = wrap ? std::hypot(x[0], x[1]) : (x[0] <= 0.0 ? x[1] : x[0]);
      EXPECT_NEAR(d, 5.5e-3 + out, 1e-12) << k << " " << x[0] << " " << x[1];
    }
  }
  ASSERT_EQ(s.boundaries.size(), 7u);
  EXPECT_EQ(s.boundaries[3].node_set, "yarn.f3.start");
  ASSERT_EQ(s.prescribed.size(), 7u);
  EXPECT_EQ(s.prescribed[6].node_set, "yarn.f6.end");
  ASSERT_EQ(s.contacts.size(), 7u);
  EXPECT_EQ(s.contacts[2].chain, "yarn.f2");
  EXPECT_DOUBLE_EQ(s.contacts[2].fibre_radius, 0.1e-3);
  ASSERT_EQ(s.fibre_contacts[0].chains.size(), 7u);
  EXPECT_TRUE(s.bundles.empty());
}

TEST(Bundle, InnerReferencePutsTheLowestFibresOnThePath) {
  SceneSpec in = DieYarn();
  in.bundles[0].reference = BundleSpec::Reference::kInner;
  in.bundles[0].columns = true;
  const SceneSpec s = ExpandBundles(in);
  double lowest = 1e9;
  for (const ChainSpec& f : s.chains) lowest = std::min(lowest, f.start[1]);
  EXPECT_NEAR(lowest, 5.5e-3, 1e-15);
}

TEST(Bundle, StraightChainOffsetsInAPerpendicularPlane) {
  SceneSpec in = DieYarn();
  in.chains[0].path.clear();
  in.chains[0].start = {0.0, 0.0, 0.0};
  in.chains[0].end = {1e-2, 0.0, 0.0};
  const SceneSpec s = ExpandBundles(in);
  for (const ChainSpec& f : s.chains) {
    EXPECT_DOUBLE_EQ(f.start[0], 0.0);
    EXPECT_DOUBLE_EQ(f.end[0], 1e-2);
    EXPECT_NEAR(f.end[1], f.start[1], 1e-18);
    EXPECT_NEAR(f.end[2], f.start[2], 1e-18);
  }
}

TEST(Bundle, BadInputIsRefusedWithTheReason) {
  auto expect_error = [](SceneSpec s, const char* what) {
    try {
      ExpandBundles(s);
      ADD_FAILURE() << "no error for " << what;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  SceneSpec s = DieYarn();
  s.bundles[0].chain = "nope";
  expect_error(s, "no [[chain]] has that name");
  s = DieYarn();
  s.bundles[0].fibres = 6;
  expect_error(s, "fibres = 6");
  s = DieYarn();
  s.bundles[0].spacing = 0.9;
  expect_error(s, "spacing");
  s = DieYarn();
  s.bundles[0].fibre_radius = 0.0;
  expect_error(s, "fibre_radius");
  s = DieYarn();
  s.chains[0].path[1].advance = 1e-3;
  expect_error(s, "helix");
  s = DieYarn();
  s.chains[0].path[2].to = {5.5e-3, -10e-3, 1e-3};
  expect_error(s, "leaves the plane");
  s = DieYarn();
  s.chains[0].path[2].to = {10e-3, -10e-3, 0.0};
  expect_error(s, "tangentially");
}

}  // namespace
}  // namespace stitchsim
