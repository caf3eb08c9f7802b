#ifndef STITCHSIM_SCENES_DIE_BUNDLE_H_
#define STITCHSIM_SCENES_DIE_BUNDLE_H_

#include <vector>

#include "core/model/scene.h"
#include "scenes/die.h"

namespace stitchsim::scenes {

// On the wrap a polygonal fibre's chords sag inwards by a^2 / (8 R) (10 um for a = 0.67 mm at
// 5.5 mm), so touching fibres would overlap there: closed packing uses spacing 1.05.
// The die benchmark (DieScene geometry) with the yarn as a bundle of fibres of radius
// R / (2 rings + 1), R = setup.fibre_radius (closed hexagonal packing fills a yarn of radius R,
// the thesis's 19 fibres of 0.2 mm in a 1 mm yarn); every fibre follows the yarn's path at its
// offset, touches the die (segment contact) and the other fibres ([[fibre_contact]]), is
// clamped on the lead-in and pulled on the lead-out like the one-fibre yarn. Built as a
// [[bundle]] of the one-fibre die scene's yarn (core/model/bundle.h), resting on the die; fibres
// "yarn.f0" ...
// stacked: the hexagon turned by 90 degrees, so that its fibres stand in columns straight on top
// of each other away from the die (the thesis's "stacked" packing that snagged); otherwise its
// rows lie along the die and each row sits in the grooves of the one below.
SceneSpec DieBundleScene(const DieSetup& setup, int fibres, double spacing, bool stacked = false);

}  // namespace stitchsim::scenes

#endif  // STITCHSIM_SCENES_DIE_BUNDLE_H_
