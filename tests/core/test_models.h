#ifndef STITCHSIM_TESTS_CORE_TEST_MODELS_H_
#define STITCHSIM_TESTS_CORE_TEST_MODELS_H_

#include "core/model/scene.h"

namespace stitchsim::testing {

// The Table 5.5 string in code: L = 100 mm, E = 73 GPa, rho = 1153 kg/m^3, A = 0.785 mm^2,
// along x, both ends fixed (all three DOFs), prestrain eps.
inline SceneSpec StringScene(int elements, double prestrain) {
  SceneSpec s;
  s.name = "test_string";
  ChainSpec c;
  c.name = "yarn";
  c.end = {0.1, 0.0, 0.0};
  c.elements = elements;
  c.material = {73e9, 1153.0, 0.785e-6};
  c.prestrain = prestrain;
  s.chains.push_back(c);
  s.boundaries.push_back({"yarn.start", {true, true, true}});
  s.boundaries.push_back({"yarn.end", {true, true, true}});
  s.solver.duration = 1e-3;
  return s;
}

// A transverse (y) initial displacement in the exact discrete shape of mode `mode` [m].
inline InitialFieldSpec SineDisplacement(int mode, double amplitude) {
  return {InitialFieldSpec::Quantity::kDisplacement,
          InitialFieldSpec::Shape::kSine,
          "yarn",
          {0.0, 1.0, 0.0},
          amplitude,
          mode,
          0.0};
}

}  // namespace stitchsim::testing

#endif  // STITCHSIM_TESTS_CORE_TEST_MODELS_H_
