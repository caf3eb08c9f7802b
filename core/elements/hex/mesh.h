#ifndef STITCHSIM_CORE_ELEMENTS_HEX_MESH_H_
#define STITCHSIM_CORE_ELEMENTS_HEX_MESH_H_

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/elements/hex/hex.h"

namespace stitchsim {

// Structured meshes of 8-node hexahedra, geometry only (SI units): node coordinates, element
// connectivity, and node and face sets by name. Which element group and material the elements
// get is the caller's choice; node and element indices are local to the mesh (0-based).
//
// Node order of an element: ABAQUS C3D8 (and VTK_HEXAHEDRON): nodes 0-3 the face zeta = -1
// counter-clockwise seen from zeta > 0, nodes 4-7 above them at zeta = +1; the map from
// (xi, eta, zeta) to x has a positive Jacobian for every element these functions make.
//
// Faces, each given with its nodes ordered counter-clockwise seen from outside (the right-hand
// normal points out of the element); ABAQUS's face labels in brackets:
//   0 (S1) zeta = -1: 0 3 2 1     1 (S2) zeta = +1: 4 5 6 7
//   2 (S3) eta = -1:  0 1 5 4     3 (S4) xi = +1:   1 2 6 5
//   4 (S5) eta = +1:  2 3 7 6     5 (S6) xi = -1:   3 0 4 7
inline constexpr std::array<std::array<int, 4>, 6> kHexFaceNodes{{
    {0, 3, 2, 1},
    {4, 5, 6, 7},
    {0, 1, 5, 4},
    {1, 2, 6, 5},
    {2, 3, 7, 6},
    {3, 0, 4, 7},
}};

struct HexFace {
  int element = 0;
  int face = 0;  // 0..5, see kHexFaceNodes
  bool operator==(const HexFace& o) const { return element == o.element && face == o.face; }
};

struct HexMesh {
  std::vector<std::array<double, 3>> x;      // node coordinates [m]
  std::vector<std::array<int, 8>> elements;  // node indices, C3D8 order
  // Named boundary node and face sets (see each mesher), and the node set "all".
  std::map<std::string, std::vector<int>> node_sets;
  std::map<std::string, std::vector<HexFace>> face_sets;

  int num_nodes() const { return static_cast<int>(x.size()); }
  int num_elements() const { return static_cast<int>(elements.size()); }
  // The nodes of face f of element e, outward ordered (global mesh indices).
  std::array<int, 4> FaceNodes(int e, int f) const;
};

// Which end of a graded line gets the smallest elements.
enum class SmallAt { kMin, kMax, kCentre };

// One axis of a structured block: n elements from lo to hi, sizes growing geometrically from
// the small end by the ratio grading = largest / smallest (1 = uniform). kCentre grades both
// halves towards the middle (n even, grading over each half).
struct HexAxis {
  double lo = 0.0, hi = 0.0;  // [m], hi > lo
  int elements = 1;           // >= 1 (even with kCentre)
  double grading = 1.0;       // >= 1
  SmallAt small_at = SmallAt::kMin;
};

// The box [x.lo, x.hi] x [y.lo, y.hi] x [z.lo, z.hi]; element (i, j, k) = (k ny + j) nx + i,
// node (i, j, k) = (k (ny + 1) + j) (nx + 1) + i. Face sets "xmin", "xmax", "ymin", "ymax",
// "zmin" (bottom), "zmax" (top), with the node sets of the same names and "all". A quarter
// model of a body symmetric about x = 0 and y = 0 is the box from 0 with its symmetry
// conditions on "xmin" and "ymin" (u_x = 0 and u_y = 0). Throws Error naming `name`, the key,
// the value and what is allowed for a bad spec.
struct HexBlockSpec {
  std::string name = "block";  // for messages
  HexAxis x, y, z;
};
HexMesh BuildHexBlock(const HexBlockSpec& spec);

// A square block with a cylindrical hole along z through its centre (predrilled foam), meshed
// as an O-grid: the block [-a, a]^2 x [z_bottom, z_bottom + height] around the hole of radius
// r0 on the z axis, or its quarter x, y >= 0 (quarter = true). Around the hole each quarter has
// elements_around (even, >= 2) elements: on the hole the nodes are at equal angles, on the
// block's sides equally spaced, the two meeting at the diagonal; radially straight lines with
// elements_radial elements graded from the hole (smallest there) to the side; axially
// elements_z graded with the smallest at the top (where a needle enters), as the axisymmetric
// mesher does. The hole's surface is made of flat facets (chords of the circle at the nodes),
// so the meshed hole is the inscribed polygon: its radius error is r0 (1 - cos(pi / (4 n))),
// n = elements_around, second order in 1 / n.
// Node (k, i, j): k around (counter-clockwise from +x), i outward from the hole, j up.
// Face and node sets: "hole", "zmin", "zmax", "xmax", "ymax", and "xmin", "ymin": with quarter
// the symmetry planes x = 0 and y = 0, otherwise the sides x = -a and y = -a; "all" nodes.
struct HexHoleBlockSpec {
  std::string name = "block";
  double half_width = 0.0;   // a [m]
  double hole_radius = 0.0;  // r0 [m], 0 < r0 < a
  double z_bottom = 0.0;     // [m]
  double height = 0.0;       // [m], > 0
  int elements_around = 4;   // per quarter, even, >= 2
  int elements_radial = 1;   // >= 1
  int elements_z = 1;        // >= 1
  double grading_radial = 1.0;
  double grading_z = 1.0;
  bool quarter = false;
};
HexMesh BuildHexHoleBlock(const HexHoleBlockSpec& spec);

// A tube (hollow cylinder) about the z axis: radii r_inner < r_outer, z from z_bottom up by
// height; `around` elements around the whole circumference (>= 3), elements_radial graded by
// grading_radial with the smallest at the outer surface when small_outside (where a yarn wraps
// it), else at the inner one; elements_z uniform. The surfaces are flat facets between the
// nodes, which sit on the circles: the meshed outer surface is the inscribed polygon.
// Node (k, i, j) = (j (around) + k) (nr + 1) + i: k around from +x counter-clockwise, i outward.
// Face and node sets "inner", "outer", "zmin", "zmax"; "all" nodes.
struct HexTubeSpec {
  std::string name = "tube";
  double r_inner = 0.0, r_outer = 0.0;  // [m], 0 < r_inner < r_outer
  double z_bottom = 0.0, height = 0.0;  // [m], height > 0
  int around = 8;                       // >= 3
  int elements_radial = 1;              // >= 1
  int elements_z = 1;                   // >= 1
  double grading_radial = 1.0;          // >= 1
  bool small_outside = true;
};
HexMesh BuildHexTube(const HexTubeSpec& spec);

// A quarter of a solid cylinder about the z axis (x, y >= 0: a disc or a rod, the quarter model
// of a body symmetric about the planes x = 0 and y = 0), as a "butterfly" O-grid: a square core
// [0, c]^2 of (n / 2) x (n / 2) elements, c = core_fraction R, and a ring of elements_radial
// elements from the core's sides (x = c and y = c, equally spaced) to the circle (equal angles),
// n = elements_around (even, >= 2) along the quarter circle; elements_z graded with the
// smallest at the top. The curved surface is flat facets (the inscribed polygon).
// With ring_radius r_m > 0 the ring has a circle of nodes at r_m (a mesh line at a needle's
// radius): the core's side is then c = core_fraction r_m, elements_ring straight elements go
// from the core's sides to that circle (equally spaced) and elements_radial radial ones from it
// to the surface, graded by grading_radial with the smallest at r_m.
// Face and node sets "outer" (the curved surface), "xmin" (the plane x = 0), "ymin" (y = 0),
// "zmin", "zmax"; "all" nodes.
struct HexCylinderSpec {
  std::string name = "cylinder";
  double radius = 0.0;          // R [m], > 0
  double z_bottom = 0.0;        // [m]
  double height = 0.0;          // [m], > 0
  double core_fraction = 0.5;   // c / R, in (0, 1 / sqrt 2)
  int elements_around = 4;      // along the quarter circle, even, >= 2
  int elements_radial = 1;      // >= 1
  int elements_z = 1;           // >= 1
  double grading_z = 1.0;       // >= 1
  double ring_radius = 0.0;     // r_m [m]: 0 (no ring) or in (0, R)
  int elements_ring = 1;        // >= 1, with a ring: core's sides to r_m
  double grading_radial = 1.0;  // >= 1, with a ring: r_m to R
};
HexMesh BuildHexQuarterCylinder(const HexCylinderSpec& spec);

// The faces that belong to one element only (the mesh's boundary), in element then face
// order; with `alive` (one flag per element, nonzero = present) only the alive elements count,
// so the faces that deleted neighbours expose are included.
std::vector<HexFace> ExteriorFaces(const HexMesh& mesh,
                                   const std::vector<unsigned char>* alive = nullptr);

// Exact volume of element e (the 2 x 2 x 2 Gauss rule integrates the trilinear map's Jacobian
// exactly) [m^3], and its smallest corner Jacobian determinant (of the eight corners) [m^3]
// times 8, the volume of a parallelepiped spanned there (positive for a valid element).
double HexVolume(const HexMesh& mesh, int e);
double HexMinCornerJacobian(const HexMesh& mesh, int e);

struct Model;

// Appends the mesh's nodes to model.nodes and one HexGroup named `name` over its elements to
// model.hex, and defines the node sets "<name>.<set>" for each of the mesh's node sets
// ("<name>.all" among them). Does not assemble the mass (Model::AssembleMass). Returns the
// group's index; the mesh's node a is model node first_node + a (*first_node if not null).
// Throws Error if a group of that name exists, or for an element the group refuses.
int AddHexMesh(Model& model, const std::string& name, const HexMesh& mesh,
               std::shared_ptr<const SolidMaterial> material, const HexSettings& settings,
               int* first_node = nullptr);

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_ELEMENTS_HEX_MESH_H_
