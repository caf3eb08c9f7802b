#ifndef STITCHSIM_SCENES_DIE_H_
#define STITCHSIM_SCENES_DIE_H_

#include <vector>

#include "core/model/scene.h"

namespace stitchsim::scenes {

// The die benchmark's geometry in code (thesis Section 5.2 one-fibre settings): a rigid die of
// radius 5 mm (a capsule along z), a yarn of fibre radius 0.5 mm, E = 3 GPa,
// rho = 1153 kg/m^3, that comes in horizontally over the top of the die, wraps it clockwise
// by alpha and leaves along the tangent; clamped at the lead-in end, pulled out along the
// lead-out by delta with a smooth step over pull_time, z fixed (planar). With helix_advance
// != 0 the wrap is a helix that advances that much along the die axis (-z) over alpha, the
// leads follow its end tangents and z is free (a 3D wrap).
struct DieSetup {
  double alpha = 1.5707963267948966;  // wrap angle [rad]
  double mu = 0.3;
  int elements = 30;                // over the whole yarn
  double element_length = 0.67e-3;  // [m]
  double die_radius = 5e-3;         // [m]
  double fibre_radius = 0.5e-3;     // [m]
  double strain = 1e-3;             // delta = strain * yarn length
  double pull_time = 0.01;          // [s]
  ContactSpec::Variant variant = ContactSpec::Variant::kSegment;
  double helix_advance = 0.0;  // [m]
  // Yarn feed instead of a clamp: the lead-in end is free along the lead-in and held back by
  // this force (and the whole yarn prestressed by it, the thesis's preload) [N]; 0 = clamped.
  double feed_tension = 0.0;
  double pull_distance = 0.0;   // [m]; 0 = strain * length
  bool constant_speed = false;  // linear pull from t = 0 (a velocity step) instead of smooth
  double lead_out = 0.0;        // [m]; 0 = the two leads equal
};

// Geometry that the oracle needs, from the same numbers.
struct DieGeometry {
  double path_radius = 0.0;  // radius of the yarn's meshed arc [m]
  double lead_in = 0.0;      // [m]
  double lead_out = 0.0;     // [m]
  double length = 0.0;       // total yarn length [m]
  double delta = 0.0;        // pull [m]
  double helix_angle = 0.0;  // of the helix to the circumferential direction [rad]
};

SceneSpec DieScene(const DieSetup& setup, DieGeometry* geometry);

// A segment-contact die mesh whose wrap begins and ends at a node: arc_elements on the wrap
// alpha (advancing `advance` along the die, a helix, when != 0) and lead_elements on each lead,
// all of one length a = hypot(r_p alpha, advance) / arc_elements with r_p = r_c / cos(a / 2 r_p)
// (DieScene's chords tangent to the die); mu and the rest as DieSetup's defaults. With the
// default leads' split (each half of what the wrap leaves) the wrap's ends fall inside an
// element at a phase that changes with the mesh.
DieSetup AlignedDieSetup(int arc_elements, int lead_elements, double alpha = 1.5707963267948966,
                         double advance = 0.0);

}  // namespace stitchsim::scenes

#endif  // STITCHSIM_SCENES_DIE_H_
