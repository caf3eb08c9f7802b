// Shared by the surface contact tests: a yarn, fixed nodes, fixed faces.
#ifndef STITCHSIM_TESTS_CORE_SURFACE_TEST_UTIL_H_
#define STITCHSIM_TESTS_CORE_SURFACE_TEST_UTIL_H_

#include <array>
#include <cmath>
#include <vector>

#include "core/model/model.h"
#include "core/model/scene.h"

namespace stitchsim {

constexpr double kR = 0.1e-3;  // yarn radius [m]

inline ChainSpec Yarn(Vec3 start, Vec3 end, int elements) {
  ChainSpec c;
  c.name = "yarn";
  c.start = start;
  c.end = end;
  c.elements = elements;
  c.material = {3e9, 1153.0, M_PI * kR * kR};
  return c;
}

// Nodes first.. of the model held fixed (all three DOFs), with a mass of 1 kg (the solver wants
// every node to have one).
inline void HoldFixed(Model& m, int first) {
  for (int a = first; a < static_cast<int>(m.nodes.size()); ++a) {
    m.nodes.mass[a] = 1.0;
    m.nodes.inv_mass[a] = 1.0;
    for (int d = 0; d < 3; ++d) {
      ConstrainedDof c;
      c.node = a;
      c.dof = d;
      m.constraints.push_back(c);
    }
  }
}

// A grid of nx x ny fixed square faces of side h in the plane z = 0, normals +z.
inline std::vector<std::array<int, 4>> FlatFaces(Model& m, int nx, int ny, double h, double x0,
                                                 double y0) {
  const int first = static_cast<int>(m.nodes.size());
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.nodes.Add(x0 + i * h, y0 + j * h, 0.0);
  auto node = [&](int i, int j) { return first + j * (nx + 1) + i; };
  std::vector<std::array<int, 4>> faces;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      faces.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)});
  HoldFixed(m, first);
  return faces;
}

// Two fixed faces of a box meeting at the convex edge x = z = 0 (along y): the top, x in
// [0, 1] mm at z = 0 (normal +z), and the side, z in [-1, 0] mm at x = 0 (normal -x, listed
// first); y in [0, 0.2] mm.
inline std::vector<std::array<int, 4>> ConvexEdgeFaces(Model& m) {
  const int first = static_cast<int>(m.nodes.size());
  for (const Vec3& p : std::vector<Vec3>{{0, 0, 0},
                                         {1e-3, 0, 0},
                                         {1e-3, 0.2e-3, 0},
                                         {0, 0.2e-3, 0},
                                         {0, 0, -1e-3},
                                         {0, 0.2e-3, -1e-3}})
    m.nodes.Add(p[0], p[1], p[2]);
  HoldFixed(m, first);
  return {{first + 4, first, first + 3, first + 5}, {first, first + 1, first + 2, first + 3}};
}

}  // namespace stitchsim

#endif  // STITCHSIM_TESTS_CORE_SURFACE_TEST_UTIL_H_
