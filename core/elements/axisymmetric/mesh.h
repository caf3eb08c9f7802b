#ifndef STITCHSIM_CORE_ELEMENTS_AXISYMMETRIC_MESH_H_
#define STITCHSIM_CORE_ELEMENTS_AXISYMMETRIC_MESH_H_

#include <memory>
#include <string>
#include <vector>

#include "core/elements/axisymmetric/quad.h"
#include "core/model/model.h"

namespace stitchsim {

// A structured r-z mesh of the rectangle [r_inner, r_outer] x [z_bottom, z_bottom + height]
// (a solid cylinder when r_inner = 0, a hollow one otherwise), SI units.
// Grading is geometric: element sizes h_i = h_0 q^i with q = grading^(1/(n-1)), so grading is
// the ratio of the largest to the smallest element size (1 = uniform); radially the smallest
// elements sit at r_inner (the axis, where a needle enters), axially at the top z_bottom +
// height (the surface it enters through).
struct AxisymMeshSpec {
  std::string name = "foam";
  double r_inner = 0.0;    // r0 [m], >= 0
  double r_outer = 0.0;    // R [m], > r0
  double z_bottom = 0.0;   // [m]
  double height = 0.0;     // H [m], > 0
  int elements_r = 1;      // nr >= 1
  int elements_z = 1;      // nz >= 1
  double grading_r = 1.0;  // largest / smallest radial size, >= 1
  double grading_z = 1.0;  // largest / smallest axial size, >= 1
  // Optional core (a needle's radius, say: thesis Figure 6.23, a mesh line where the needle's
  // wall will be): when r_core > 0, elements_core uniform elements span [r_inner, r_core] and
  // the other elements_r - elements_core (>= 1) are graded from r_core (smallest there) to
  // r_outer; grading_r then applies to that outer part only.
  double r_core = 0.0;    // [m], 0 = no core, else r_inner < r_core < r_outer
  int elements_core = 0;  // 1 <= elements_core < elements_r when r_core > 0
};

struct AxisymMesh {
  int group = -1;            // index into model.axisym
  int first_node = 0;        // node (i, j) = first_node + j (nr + 1) + i, i along r, j along z
  int nodes_r = 0;           // nr + 1
  int nodes_z = 0;           // nz + 1
  std::vector<double> r, z;  // the node coordinates of the lines [m]
};

// Appends the mesh's nodes to model.nodes and one AxisymQuadGroup named spec.name (element
// (i, j) = j nr + i, nodes counter-clockwise) to model.axisym, and defines the node sets
// "<name>.axis" (r = 0; only when r_inner = 0) or "<name>.inner" (r = r_inner > 0), ".outer",
// ".bottom", ".top" and ".all". On the axis u_r = 0 is imposed (constraint label
// "<name>.axis.x"), as symmetry requires. Does not assemble the mass (Model::AssembleMass).
// Throws Error naming the key and value for a bad spec.
AxisymMesh AddAxisymMesh(Model& model, const AxisymMeshSpec& spec,
                         std::shared_ptr<const SolidMaterial> material,
                         const AxisymQuadSettings& settings = {});

// The n + 1 graded coordinates from a to b (smallest size at a when small_at_start, else at
// b), grading as above.
std::vector<double> GradedLine(double a, double b, int n, double grading, bool small_at_start);

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_ELEMENTS_AXISYMMETRIC_MESH_H_
