#include "scenes/die_bundle.h"

#include <cmath>
#include <string>

#include "core/base/error.h"
#include "core/model/bundle.h"

namespace stitchsim::scenes {

SceneSpec DieBundleScene(const DieSetup& setup, int fibres, double spacing, bool stacked) {
  int rings = -1;
  for (int k = 0; k <= 3; ++k)
    if (1 + 3 * k * (k + 1) == fibres) rings = k;
  if (rings < 0)
    throw Error("a hexagonal bundle has 1, 7, 19 or 37 fibres, not " + std::to_string(fibres));
  const double rf = setup.fibre_radius / (2 * rings + 1);
  DieSetup one = setup;
  one.fibre_radius = rf;
  DieGeometry g;
  SceneSpec s = DieScene(one, &g);  // the path of a fibre whose centre is at the bundle bottom
  s.name = "die_bundle_";
  s.name += std::to_string(fibres);
  // Clamped on the lead-in, pulled on the lead-out (DieScene's), free in z: the bundle spreads
  // along the die.
  s.boundaries = {{"yarn.start", {true, true, true}}};
  BundleSpec b;
  b.chain = "yarn";
  b.fibres = fibres;
  b.fibre_radius = rf;
  b.spacing = spacing;
  b.columns = stacked;
  b.reference = BundleSpec::Reference::kInner;  // resting on the die
  s.bundles.push_back(b);
  if (fibres > 1) {
    FibreContactSpec fc;
    fc.chains = {"yarn"};
    fc.fibre_radius = rf;
    fc.friction = setup.mu;
    s.fibre_contacts.push_back(fc);
  }
  return s;
}

}  // namespace stitchsim::scenes
