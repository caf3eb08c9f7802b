#ifndef STITCHSIM_CORE_MODEL_SCENE_H_
#define STITCHSIM_CORE_MODEL_SCENE_H_

#include <array>
#include <string>
#include <vector>

#include "core/contact/needle_surface.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/elements/hex/mesh.h"
#include "core/model/amplitude.h"
#include "core/model/bundle.h"
#include "core/model/model.h"
#include "core/solver/explicit_solver.h"
#include "core/solver/mass_scaling.h"

namespace stitchsim {

// A scene as plain data, SI units: what io/scene_reader fills from a TOML file and what
// verification cases build or modify in code. BuildModel turns it into a Model.
using Vec3 = std::array<double, 3>;

// One piece of a chain's path, continuing from where the previous piece (or start) ended:
//   kLine: a straight line to `to`;
//   kArc:  a circular arc about the line through `center` along `axis` (normalised by the
//          builder), turning by `angle` > 0 by the right-hand rule; its radius is the distance
//          of the current point from that line. With `advance` != 0 it is a helix: the point
//          also moves by `advance` along the axis, in proportion to the angle turned.
struct PathSegment {
  enum class Kind { kLine, kArc };
  Kind kind = Kind::kLine;
  Vec3 to{0.0, 0.0, 0.0};      // [m], kLine
  Vec3 center{0.0, 0.0, 0.0};  // [m], kArc
  Vec3 axis{0.0, 0.0, 1.0};    // kArc
  double angle = 0.0;          // [rad], kArc
  double advance = 0.0;        // [m], kArc: axial advance over the whole arc (a helix)
};

// A chain of truss elements of equal length along its path (the meshed, prestrained state):
// straight from start to end when path is empty, else along the path from start.
// Node sets "<name>.start", "<name>.end", "<name>.all", "<name>.interior" and "<name>.<i>"
// (node i along the chain, 0 = start) are defined.
struct ChainSpec {
  std::string name;
  Vec3 start{0.0, 0.0, 0.0};  // [m]
  Vec3 end{0.0, 0.0, 0.0};    // [m], when path is empty
  std::vector<PathSegment> path;
  int elements = 0;
  TrussMaterial material;  // E [Pa], rho [kg/m^3], A [m^2]
  double prestrain = 0.0;  // eps0: each element's stress-free length is its length / (1 + eps0)
};

struct BoundarySpec {
  std::string node_set;
  std::array<bool, 3> fixed{false, false, false};  // x, y, z
};

struct PrescribedSpec {
  std::string node_set;
  int dof = 0;                // 0 = x, 1 = y, 2 = z
  double displacement = 0.0;  // final value u [m], reached at amplitude.t_end
  Amplitude amplitude;
};

struct LoadSpec {
  std::string node_set;
  Vec3 force{0.0, 0.0, 0.0};  // [N] on each node of the set
  Amplitude amplitude;
};

// An initial displacement or velocity field on one chain, along direction (normalised here):
//   kUniform:      value everywhere;
//   kSine:         value * sin(mode * pi * s / L), s the distance from the chain start
//                  (the exact discrete mode shape of a uniform fixed-fixed chain);
//   kHalfSinePulse: value * sin(pi * s / width) for s < width, 0 beyond.
struct InitialFieldSpec {
  enum class Quantity { kDisplacement, kVelocity };
  enum class Shape { kUniform, kSine, kHalfSinePulse };
  Quantity quantity = Quantity::kDisplacement;
  Shape shape = Shape::kUniform;
  std::string chain;
  Vec3 direction{0.0, 1.0, 0.0};
  double value = 0.0;  // amplitude [m] or [m/s]
  int mode = 1;        // kSine
  double width = 0.0;  // kHalfSinePulse [m]
};

// An analytical rigid surface. Its reference point moves by u(t) = displacement * a(t).
//   kPlane:    through `point` with unit `normal` (normalised by the builder) pointing to the
//              free side;
//   kCylinder: the die: radius `radius` about the segment axis_start -> axis_end, with rounded
//              (hemispherical) ends, so that it has no edge.
//   kNeedle:   a needle revolved about the y axis, pointing down (core/contact/needle_surface.h):
//   the
//              axisymmetric solids' axis, so it enters a foam disc along it.
// A constant-speed motion (a needle driven at v) is displacement = velocity t_s / 2 with the
// amplitude kSpeedRamp over [0, t_s] (a smooth start, then speed v for ever).
struct RigidSpec {
  enum class Shape { kPlane, kCylinder, kNeedle };
  std::string name;
  Shape shape = Shape::kPlane;
  Vec3 point{0.0, 0.0, 0.0};         // [m], kPlane
  Vec3 normal{0.0, 1.0, 0.0};        // kPlane
  Vec3 axis_start{0.0, 0.0, 0.0};    // [m], kCylinder
  Vec3 axis_end{0.0, 0.0, 0.0};      // [m], kCylinder
  double radius = 0.0;               // [m], kCylinder, > 0
  NeedleProfile needle;              // kNeedle
  Vec3 displacement{0.0, 0.0, 0.0};  // [m]
  Amplitude amplitude;
};

// Contact of one chain with one rigid surface (see core/contact/rigid.h):
//   kNode:    a sphere of the fibre radius on every node;
//   kSegment: a capsule on every truss segment, sampled by samples_per_segment spheres.
// Penalty k_n = penalty_factor * max_e E A / L0_e of the chain; friction: Coulomb with an
// elastic stick stiffness k_t = stick_factor * k_n.
// With node_set instead of chain: the nodes of an axisymmetric solid's node set against the
// surface (core/contact/solid.h: node-to-surface, per-node penalty k = penalty_factor m omega^2
// from the node's mass and its elements' frequency; use penalty_factor 0.1 there). Every node of
// the set is checked, so surfaces exposed by element deletion are in contact.
struct ContactSpec {
  enum class Variant { kNode, kSegment };
  std::string chain;
  std::string node_set;  // a solid's node set (instead of chain)
  std::string rigid;
  Variant variant = Variant::kSegment;
  double fibre_radius = 0.0;    // [m], > 0
  double friction = 0.0;        // Coulomb coefficient mu, >= 0
  double penalty_factor = 1.0;  // > 0
  double stick_factor = 1.0;    // > 0
  double damping_ratio = 0.2;   // normal contact damping, fraction of critical, >= 0
  int samples_per_segment = 4;  // kSegment: capsule samples per segment, 1 .. 64
};

// Contact among the fibres (chains) listed, and of each with itself (core/contact/fibre.h).
struct FibreContactSpec {
  std::vector<std::string> chains;
  double fibre_radius = 0.0;    // [m], > 0
  double friction = 0.0;        // >= 0
  double penalty_factor = 0.1;  // > 0: k_n = factor * max E A / L0
  double stick_factor = 1.0;    // > 0
  double damping_ratio = 0.2;   // >= 0
};

// An axisymmetric solid (a foam disc, say): a structured r-z mesh of CAX4R-like quads of one
// material (core/elements/axisymmetric/mesh.h, core/elements/axisymmetric/quad.h). Node dof 0 is r,
// dof 1 is z; its node sets are "<name>.axis" (or ".inner"), ".outer", ".bottom", ".top", ".all",
// and u_r = 0 is imposed on the axis. Quantities are for the full 360 degrees (a reaction is the
// whole ring's).
struct AxisymSolidSpec {
  AxisymMeshSpec mesh;
  AxisymQuadSettings settings;
  std::shared_ptr<const SolidMaterial> material;
  std::string material_source;  // file the material came from (for messages and output)
};

// A 3D solid of 8-node hexahedra ([[solid]]): one of the structured meshes of
// core/elements/hex/mesh.h, one material, HexGroup settings. Its node sets are "<name>.<set>"
// for the mesh's sets (a block: xmin, xmax, ymin, ymax, zmin, zmax; a block with a hole: also
// hole; a tube: inner, outer, zmin, zmax; a quarter cylinder: outer, xmin, ymin, zmin, zmax;
// always all).
struct HexSolidSpec {
  enum class Shape { kBlock, kHoleBlock, kTube, kQuarterCylinder };
  std::string name;
  Shape shape = Shape::kBlock;
  HexBlockSpec block;
  HexHoleBlockSpec hole_block;
  HexTubeSpec tube;
  HexCylinderSpec cylinder;
  HexSettings settings;
  std::shared_ptr<const SolidMaterial> material;
  std::string material_source;  // file the material came from (for messages and output)
};

// Yarn on a deformable solid ([[surface_contact]]): the nodes of the chains against the
// boundary faces of a [[solid]] (core/contact/surface.h).
struct SurfaceContactSpec {
  std::vector<std::string> chains;
  std::string solid;
  double yarn_radius = 0.0;     // [m], >= 0
  double friction = 0.0;        // >= 0
  double penalty_factor = 0.1;  // > 0
  double stick_factor = 1.0;    // > 0
  double damping_ratio = 0.2;   // [0, 1)
  int samples_per_segment = 4;  // capsule samples per yarn segment, 1 .. 64 (1: the nodes)
  // yarn: the yarn's samples against the faces; surface: the faces' nodes against the yarn's
  // capsules; both.
  enum class Passes { kYarn, kSurface, kBoth } passes = Passes::kYarn;
};

struct OutputSpec {
  double history_interval = 0.0;    // [s]; 0 = every 1/1000 of the duration
  int vtk_frames = 20;              // VTK snapshots over the run (plus t = 0); 0 = none
  std::vector<std::string> probes;  // node sets whose nodes' u and v go into history.csv
};

struct SceneSpec {
  std::string source;  // file it came from (for messages)
  std::string name;
  std::string description;
  std::vector<ChainSpec> chains;
  std::vector<BoundarySpec> boundaries;
  std::vector<PrescribedSpec> prescribed;
  std::vector<LoadSpec> loads;
  std::vector<InitialFieldSpec> initial;
  std::vector<RigidSpec> rigids;
  std::vector<ContactSpec> contacts;
  std::vector<FibreContactSpec> fibre_contacts;
  std::vector<BundleSpec> bundles;  // expanded into fibres by BuildModel (core/model/bundle.h)
  std::vector<AxisymSolidSpec> solids;
  std::vector<HexSolidSpec> hex_solids;
  std::vector<SurfaceContactSpec> surface_contacts;
  Vec3 gravity{0.0, 0.0, 0.0};  // [m/s^2]
  double damping_alpha = 0.0;   // mass-proportional damping [1/s]
  ExplicitSettings solver;      // duration, safety factor, guard
  MassScalingSettings mass_scaling;
  OutputSpec output;
};

// Builds the model (nodes, chains, node sets, constraints, loads, initial fields, lumped mass).
// Mass scaling is not applied here (see ApplyMassScaling). Throws Error naming the scene file
// for references to unknown chains or node sets.
Model BuildModel(const SceneSpec& scene);

// A model made ready to run, the one way to an ExplicitSolver: the model, its mass scaled (the
// report of ApplyMassScaling) and the solver's settings. A caller may add to the model or
// change the settings (progress, stop flag) before it constructs the solver:
//   PreparedRun run = PrepareRun(scene);
//   ExplicitSolver solver(run.model, run.settings);
// A model built only for an implicit solve or for inspection (modes, a kernel) needs no
// PreparedRun: BuildModel alone is right there.
struct PreparedRun {
  Model model;
  MassScalingReport mass;
  ExplicitSettings settings;
};

// From a scene: the model built (BuildModel), its mass scaled as scene.mass_scaling says, and
// the settings scene.solver, whose observers' interval is scene.solver.output_interval when a
// caller has set it, else scene.output's history_interval, or a thousandth of the duration when
// that is 0.
PreparedRun PrepareRun(const SceneSpec& scene);

// From a model built by other means (an axisymmetric mesh added in code, say): its mass scaled
// as `mass` says (the default scales nothing: ApplyMassScaling then only reassembles the lumped
// mass from the elements, which leaves it as it was) and the settings as they are, with no
// default output interval.
PreparedRun PrepareRun(Model model, const MassScalingSettings& mass, ExplicitSettings settings);

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_MODEL_SCENE_H_
