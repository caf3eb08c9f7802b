#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "core/base/error.h"
#include "core/elements/hex/mesh.h"

namespace stitchsim {
namespace {

using ::testing::HasSubstr;

double Volume(const HexMesh& m) {
  double v = 0.0;
  for (int e = 0; e < m.num_elements(); ++e) v += HexVolume(m, e);
  return v;
}

// Every element valid, and every exterior face in exactly one named face set.
void ExpectValidWithCompleteFaceSets(const HexMesh& m) {
  for (int e = 0; e < m.num_elements(); ++e)
    ASSERT_GT(HexMinCornerJacobian(m, e), 0.0) << "element " << e;
  std::vector<std::pair<int, int>> named;
  for (const auto& [name, faces] : m.face_sets)
    for (const HexFace& f : faces) named.push_back({f.element, f.face});
  std::sort(named.begin(), named.end());
  EXPECT_EQ(std::adjacent_find(named.begin(), named.end()), named.end()) << "a face in two sets";
  std::vector<std::pair<int, int>> exterior;
  for (const HexFace& f : ExteriorFaces(m)) exterior.push_back({f.element, f.face});
  EXPECT_EQ(named, exterior);
}

// The outward normal of a face (the right-hand normal of its node order) points away from its
// element's centroid.
void ExpectOutwardFaces(const HexMesh& m) {
  for (const auto& [name, faces] : m.face_sets)
    for (const HexFace& f : faces) {
      std::array<double, 3> c{0, 0, 0}, fc{0, 0, 0};
      for (int a : m.elements[f.element])
        for (int i = 0; i < 3; ++i) c[i] += m.x[a][i] / 8;
      const std::array<int, 4> n = m.FaceNodes(f.element, f.face);
      for (int a : n)
        for (int i = 0; i < 3; ++i) fc[i] += m.x[a][i] / 4;
      std::array<double, 3> d1, d2;
      for (int i = 0; i < 3; ++i) {
        d1[i] = m.x[n[2]][i] - m.x[n[0]][i];
        d2[i] = m.x[n[3]][i] - m.x[n[1]][i];
      }
      const std::array<double, 3> normal{d1[1] * d2[2] - d1[2] * d2[1],
                                         d1[2] * d2[0] - d1[0] * d2[2],
                                         d1[0] * d2[1] - d1[1] * d2[0]};
      double dot = 0.0;
      for (int i = 0; i < 3; ++i) dot += normal[i] * (fc[i] - c[i]);
      EXPECT_GT(dot, 0.0) << name << " element " << f.element << " face " << f.face;
    }
}

TEST(HexMesh, BlockHasTheBoxVolumeGradingAndNamedBoundaries) {
  HexBlockSpec s;
  s.x = {0.0, 2e-3, 4, 3.0, SmallAt::kMin};
  s.y = {-1e-3, 1e-3, 6, 2.0, SmallAt::kCentre};
  s.z = {0.0, 3e-3, 5, 4.0, SmallAt::kMax};
  const HexMesh m = BuildHexBlock(s);
  EXPECT_EQ(m.num_nodes(), 5 * 7 * 6);
  EXPECT_EQ(m.num_elements(), 4 * 6 * 5);
  // Round-off: about one unit of 1e-16 per element summed.
  EXPECT_NEAR(Volume(m), 2e-3 * 2e-3 * 3e-3, m.num_elements() * 1e-16 * 12e-9);
  ExpectValidWithCompleteFaceSets(m);
  ExpectOutwardFaces(m);
  // Grading: the sizes of the x line (node (i, 0, 0) = i) grow from x = 0 by the ratio 3.
  EXPECT_NEAR((m.x[4][0] - m.x[3][0]) / (m.x[1][0] - m.x[0][0]), 3.0, 1e-12);
  // Centre grading: the y sizes (node (0, j, 0) = 5 j) are smallest at y = 0, symmetric.
  const double h_mid = m.x[5 * 4][1] - m.x[5 * 3][1], h_end = m.x[5 * 1][1] - m.x[0][1];
  EXPECT_NEAR(h_end / h_mid, 2.0, 1e-12);
  EXPECT_NEAR(m.x[5 * 3][1], 0.0, 1e-18);
  // Top smallest.
  const int layer = 5 * 7;
  EXPECT_NEAR((m.x[layer][2] - m.x[0][2]) / (m.x[5 * layer][2] - m.x[4 * layer][2]), 4.0, 1e-12);
  for (int a : m.node_sets.at("xmin")) EXPECT_EQ(m.x[a][0], 0.0);
  for (int a : m.node_sets.at("zmax")) EXPECT_EQ(m.x[a][2], 3e-3);
  EXPECT_EQ(m.node_sets.at("zmax").size(), 5u * 7u);
  EXPECT_EQ(m.node_sets.at("all").size(), static_cast<size_t>(m.num_nodes()));
}

TEST(HexMesh, HoleBlockIsTheSquareLessTheInscribedPolygon) {
  for (const bool quarter : {true, false}) {
    HexHoleBlockSpec s;
    s.half_width = 10e-3;
    s.hole_radius = 1.5e-3;
    s.z_bottom = -30e-3;
    s.height = 30e-3;
    s.elements_around = 6;
    s.elements_radial = 5;
    s.elements_z = 4;
    s.grading_radial = 5.0;
    s.grading_z = 2.0;
    s.quarter = quarter;
    const HexMesh m = BuildHexHoleBlock(s);
    const int quarters = quarter ? 1 : 4;
    EXPECT_EQ(m.num_elements(), quarters * 6 * 5 * 4);
    EXPECT_EQ(m.num_nodes(), (quarter ? 7 : 24) * 6 * 5);
    // Flat faces: exact volume = height (square - the inscribed polygon of 4 n sides).
    const double a = s.half_width, r0 = s.hole_radius, n = quarters * 6;
    const double polygon = n * 0.5 * r0 * r0 * std::sin(0.5 * std::numbers::pi / 6);
    const double square = quarter ? a * a : 4 * a * a;
    EXPECT_NEAR(Volume(m), s.height * (square - polygon),
                m.num_elements() * 1e-16 * s.height * square);
    ExpectValidWithCompleteFaceSets(m);
    ExpectOutwardFaces(m);
    for (int p : m.node_sets.at("hole")) EXPECT_NEAR(std::hypot(m.x[p][0], m.x[p][1]), r0, 1e-15);
    for (int p : m.node_sets.at("xmax")) EXPECT_EQ(m.x[p][0], a);
    for (int p : m.node_sets.at("ymax")) EXPECT_EQ(m.x[p][1], a);
    const double side_min = quarter ? 0.0 : -a;
    for (int p : m.node_sets.at("xmin")) EXPECT_NEAR(m.x[p][0], side_min, 1e-18);
    for (int p : m.node_sets.at("ymin")) EXPECT_NEAR(m.x[p][1], side_min, 1e-18);
    for (int p : m.node_sets.at("zmax")) EXPECT_EQ(m.x[p][2], 0.0);
    // The radial sizes at the hole and at the side (along theta = 0: nodes 0..5) are graded 5.
    EXPECT_NEAR((m.x[5][0] - m.x[4][0]) / (m.x[1][0] - m.x[0][0]), 5.0, 1e-9);
  }
}

TEST(HexMesh, TubeIsTheAnnulusOfInscribedPolygons) {
  HexTubeSpec s;
  s.r_inner = 2e-3;
  s.r_outer = 5e-3;
  s.z_bottom = -1e-3;
  s.height = 2e-3;
  s.around = 36;
  s.elements_radial = 4;
  s.elements_z = 3;
  s.grading_radial = 3.0;
  const HexMesh m = BuildHexTube(s);
  EXPECT_EQ(m.num_elements(), 36 * 4 * 3);
  EXPECT_EQ(m.num_nodes(), 36 * 5 * 4);
  const double polygon = 0.5 * 36 * std::sin(2 * std::numbers::pi / 36);  // per unit r^2
  EXPECT_NEAR(Volume(m), s.height * polygon * (25e-6 - 4e-6),
              m.num_elements() * 1e-16 * s.height * 25e-6 * polygon);
  ExpectValidWithCompleteFaceSets(m);
  ExpectOutwardFaces(m);
  for (int p : m.node_sets.at("outer")) EXPECT_NEAR(std::hypot(m.x[p][0], m.x[p][1]), 5e-3, 1e-15);
  for (int p : m.node_sets.at("inner")) EXPECT_NEAR(std::hypot(m.x[p][0], m.x[p][1]), 2e-3, 1e-15);
  // Smallest radial elements outside: node (0, i, 0) = i.
  EXPECT_NEAR((m.x[1][0] - m.x[0][0]) / (m.x[4][0] - m.x[3][0]), 3.0, 1e-9);
}

TEST(HexMesh, QuarterCylinderIsTheQuarterOfTheInscribedPolygon) {
  HexCylinderSpec s;
  s.radius = 10e-3;
  s.z_bottom = 0.0;
  s.height = 10e-3;
  s.elements_around = 8;
  s.elements_radial = 3;
  s.elements_z = 4;
  s.grading_z = 2.0;
  const HexMesh m = BuildHexQuarterCylinder(s);
  EXPECT_EQ(m.num_elements(), (4 * 4 + 8 * 3) * 4);
  EXPECT_EQ(m.num_nodes(), (25 + 9 * 3) * 5);
  // Flat faces: the volume is the height times a quarter of the inscribed 32-gon.
  const double polygon = 8 * 0.5 * s.radius * s.radius * std::sin(0.5 * std::numbers::pi / 8);
  EXPECT_NEAR(Volume(m), s.height * polygon, m.num_elements() * 1e-16 * s.height * polygon);
  ExpectValidWithCompleteFaceSets(m);
  ExpectOutwardFaces(m);
  for (int p : m.node_sets.at("outer"))
    EXPECT_NEAR(std::hypot(m.x[p][0], m.x[p][1]), s.radius, 1e-15);
  for (int p : m.node_sets.at("xmin")) EXPECT_EQ(m.x[p][0], 0.0);
  for (int p : m.node_sets.at("ymin")) EXPECT_EQ(m.x[p][1], 0.0);
  for (int p : m.node_sets.at("zmax")) EXPECT_EQ(m.x[p][2], 10e-3);
  EXPECT_THROW(BuildHexQuarterCylinder([] {
                 HexCylinderSpec b;
                 b.radius = 1.0;
                 b.height = 1.0;
                 b.core_fraction = 0.8;
                 return b;
               }()),
               Error);
}

TEST(HexMesh, QuarterCylinderWithARingHasACircleOfNodesAtTheRingRadius) {
  HexCylinderSpec s;
  s.radius = 20e-3;
  s.height = 5e-3;
  s.elements_around = 12;
  s.elements_radial = 6;
  s.elements_z = 3;
  s.ring_radius = 1.5e-3;
  s.elements_ring = 4;
  s.grading_radial = 10.0;
  const HexMesh m = BuildHexQuarterCylinder(s);
  EXPECT_EQ(m.num_elements(), (6 * 6 + 12 * (4 + 6)) * 3);
  EXPECT_EQ(m.num_nodes(), (49 + 13 * (4 + 6)) * 4);
  const double polygon = 12 * 0.5 * s.radius * s.radius * std::sin(0.5 * std::numbers::pi / 12);
  EXPECT_NEAR(Volume(m), s.height * polygon, m.num_elements() * 1e-16 * s.height * polygon);
  ExpectValidWithCompleteFaceSets(m);
  ExpectOutwardFaces(m);
  // Layer 0: the ring's nodes follow the core's 49, ray k has i = 1 .. 10 at 49 + 10 k + i - 1.
  const double pi = std::numbers::pi;
  for (int k = 0; k <= 12; ++k) {
    const std::array<double, 3>& on_ring = m.x[49 + 10 * k + 3];
    EXPECT_NEAR(std::hypot(on_ring[0], on_ring[1]), 1.5e-3, 1e-18);
    EXPECT_NEAR(std::atan2(on_ring[1], on_ring[0]), 0.5 * pi * k / 12, 1e-14);
    // Outside the ring radial, graded: the last element 10 times the first.
    auto r = [&](int i) {
      return std::hypot(m.x[49 + 10 * k + i - 1][0], m.x[49 + 10 * k + i - 1][1]);
    };
    EXPECT_NEAR((r(10) - r(9)) / (r(5) - r(4)), 10.0, 1e-9);
    EXPECT_NEAR(r(10), s.radius, 1e-17);
  }
  EXPECT_THROW(BuildHexQuarterCylinder([&] {
                 HexCylinderSpec b = s;
                 b.ring_radius = 25e-3;
                 return b;
               }()),
               Error);
}

TEST(HexMesh, DeletedElementsExposeTheirNeighboursFaces) {
  HexBlockSpec s;
  s.x = {0.0, 1.0, 3, 1.0, SmallAt::kMin};
  s.y = {0.0, 1.0, 3, 1.0, SmallAt::kMin};
  s.z = {0.0, 1.0, 3, 1.0, SmallAt::kMin};
  const HexMesh m = BuildHexBlock(s);
  EXPECT_EQ(ExteriorFaces(m).size(), 6u * 9u);
  std::vector<unsigned char> alive(m.num_elements(), 1);
  alive[13] = 0;  // the centre element: its six neighbours' faces towards it are exposed
  const std::vector<HexFace> faces = ExteriorFaces(m, &alive);
  EXPECT_EQ(faces.size(), 6u * 9u + 6u);
  for (const HexFace& f : faces) EXPECT_NE(f.element, 13);
}

TEST(HexMesh, RefusesBadSpecsNamingTheKeyAndValue) {
  HexBlockSpec s;
  s.name = "core";
  s.x = {0.0, 1.0, 2, 1.0, SmallAt::kMin};
  s.y = {0.0, 1.0, 2, 1.0, SmallAt::kMin};
  s.z = {0.0, -1.0, 2, 1.0, SmallAt::kMin};
  try {
    BuildHexBlock(s);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("hex block 'core'"));
    EXPECT_THAT(e.what(), HasSubstr("z.hi = -1"));
  }
  s.z = {0.0, 1.0, 3, 1.0, SmallAt::kCentre};
  EXPECT_THROW(BuildHexBlock(s), Error);
  HexHoleBlockSpec h;
  h.half_width = 1.0;
  h.hole_radius = 2.0;
  try {
    BuildHexHoleBlock(h);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("hole_radius = 2"));
  }
  h.hole_radius = 0.5;
  h.height = 1.0;
  h.elements_around = 3;
  EXPECT_THROW(BuildHexHoleBlock(h), Error);
}

}  // namespace
}  // namespace stitchsim
