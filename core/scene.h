#ifndef STITCHSIM_CORE_SCENE_H_
#define STITCHSIM_CORE_SCENE_H_

#include <array>
#include <string>
#include <vector>

#include "core/amplitude.h"
#include "core/explicit_solver.h"
#include "core/mass_scaling.h"
#include "core/model.h"

namespace stitchsim {

// A scene as plain data, SI units: what io/scene_reader fills from a TOML file and what
// verification cases build or modify in code. BuildModel turns it into a Model.
using Vec3 = std::array<double, 3>;

// A straight chain of equal truss elements from start to end (the meshed, prestrained state).
// Node sets "<name>.start", "<name>.end", "<name>.all", "<name>.interior" and "<name>.<i>"
// (node i along the chain, 0 = start) are defined.
struct ChainSpec {
  std::string name;
  Vec3 start{0.0, 0.0, 0.0};  // [m]
  Vec3 end{0.0, 0.0, 0.0};    // [m]
  int elements = 0;
  TrussMaterial material;  // E [Pa], rho [kg/m^3], A [m^2]
  double prestrain = 0.0;  // eps0: the stress-free length is |end - start| / (1 + eps0)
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

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_SCENE_H_
