#include <gtest/gtest.h>

#include <cmath>

#include "core/model/model.h"
#include "core/model/scene.h"
#include "scenes/die.h"

namespace stitchsim {
namespace {

// The node positions of a die scene's yarn [m].
Vec3 Node(const Model& m, int i) { return {m.nodes.X[0][i], m.nodes.X[1][i], m.nodes.X[2][i]}; }

// AlignedDieSetup: the wrap's first and last points are nodes (lead_elements and
// lead_elements + arc_elements), on the circle r_p at the angles 0 and alpha, and every chord
// of the wrap is tangent to the contact circle r_c at its midpoint.
void ExpectAligned(int arc, int lead, double alpha, double advance) {
  const scenes::DieSetup d = scenes::AlignedDieSetup(arc, lead, alpha, advance);
  EXPECT_EQ(d.elements, arc + 2 * lead);
  scenes::DieGeometry g;
  const Model m = BuildModel(scenes::DieScene(d, &g));
  const double rp = g.path_radius, rc = d.die_radius + d.fibre_radius;
  const Vec3 first = Node(m, lead), last = Node(m, lead + arc);
  const double tol = 1e-12 * rp;
  EXPECT_NEAR(first[0], 0.0, tol);
  EXPECT_NEAR(first[1], rp, tol);
  EXPECT_NEAR(first[2], 0.0, tol);
  EXPECT_NEAR(last[0], rp * std::sin(alpha), tol);
  EXPECT_NEAR(last[1], rp * std::cos(alpha), tol);
  EXPECT_NEAR(last[2], -advance, tol);
  for (int k = lead; k < lead + arc; ++k) {
    const Vec3 p = Node(m, k), q = Node(m, k + 1);
    const double mx = 0.5 * (p[0] + q[0]), my = 0.5 * (p[1] + q[1]);
    // Planar: exact; on the helix DieScene's r_p (from the chord's length, not its angle) leaves
    // the midpoint above r_c by (1 - cos^2 psi) of the sag, r_c (a / 2 r_p)^2 / 2.
    const double sag = 0.5 * rc * std::pow(0.5 * d.element_length / rp, 2);
    EXPECT_NEAR(std::hypot(mx, my), rc, advance == 0.0 ? tol : 0.01 * sag) << k;
  }
}

TEST(AlignedDieSetup, TheWrapBeginsAndEndsAtANodeAndItsChordsTouchTheDie) {
  ExpectAligned(13, 9, M_PI / 2, 0.0);
  ExpectAligned(52, 36, M_PI / 2, 0.0);
  ExpectAligned(26, 9, M_PI, 0.0);
  ExpectAligned(39, 9, 1.5 * M_PI, 2e-3);
}

}  // namespace
}  // namespace stitchsim
