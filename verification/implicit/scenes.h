#ifndef STITCHSIM_VERIFICATION_IMPLICIT_SCENES_H_
#define STITCHSIM_VERIFICATION_IMPLICIT_SCENES_H_

#include "core/model/scene.h"

namespace stitchsim::implicit {

// The Table 5.5 string (data/scenes/string_table_5_5.toml: L = 100 mm, E = 73 GPa,
// A = 0.785 mm^2, fixed ends) at rest (its initial mode shape removed), with a transverse point
// load (0, -load, 0) on its middle node, ramped linearly over t in [0, 1] s.
struct PointLoadedString {
  double load = 10.0;       // [N], on node elements / 2 along -y
  double prestrain = 1e-3;  // eps0: T = E A eps0 = 57.3 N
  int elements = 100;       // even
};
SceneSpec PointLoadedStringScene(const PointLoadedString& setup);

// Exact equilibrium of that string (the same discrete system: every element of a half carries
// the same tension and no load acts between the supports and the middle, so each half is one
// straight line of equal elements): the middle deflection d solves
//   2 N(d) d / sqrt(a^2 + d^2) = P,  N(d) = E A (sqrt(a^2 + d^2) / a0 - 1),
// a = L / 2 the half span, a0 = a / (1 + eps0) its stress-free length; node j of the left half
// then sits at (j a / (N/2), -d j / (N/2)): u_x = 0, u_y = -d j / (N/2). Solved by bisection
// (the left side grows monotonically with d when eps0 >= 0) to round-off. [m]
double PointLoadedStringDeflection(double half_span, double half_rest_length, double ea,
                                   double load);

// A soft elastic cord (A = 1 cm^2, E = 0.2 MPa: E A = 20 N; rho = 1000 kg/m^3: weight
// w = 0.98 N/m of unstretched length) of unstretched length 1 m, meshed straight along x from
// A = (0, 0, 0) with prestrain eps0 (taut), pinned at A, its end B pinned too and moved (a
// prescribed displacement, linear over t in [0, 1] s) to (span, 0, height); gravity
// (0, 0, -9.81). At t = 1 it hangs as an elastic catenary in the x-z plane with strains of a
// few per cent, so the E A terms of the closed form matter.
struct HangingCord {
  int elements = 20;
  double length = 1.0;          // unstretched [m]
  double span = 0.8;            // [m]
  double height = 0.2;          // B above A [m]
  double prestrain = 0.05;      // of the straight start
  double youngs_modulus = 2e5;  // [Pa]
  double area = 1e-4;           // [m^2]
  double density = 1000.0;      // [kg/m^3] of the meshed (prestrained) state
};
SceneSpec HangingCordScene(const HangingCord& setup);

// A spring-mass with Coulomb friction, to check the IDA adapter's history (path-dependent
// quasi-static solve) against a closed form. One truss element of length L along x (E A / L =
// stiffness), node 0 clamped, node 1 free along x only (y, z held), both resting on a rigid
// plane y = -r_f (node contact, fibre radius r_f, gap 0 at the start). Phase 1, t in [0, 1] s:
// the plane rises by press = N / k_n (smooth step), so node 1 is pressed with the normal force
// N (k_n = E A / L, the penalty of RigidContact; y held, so N stays); the slip force is
// F_s = mu N and the stick stiffness k_t = k_n. Phase 2, [1, 2] s: a point load on node 1 along
// +x rises to peak_factor F_s (smooth step); phase 3, [2, 3] s: a second load of -peak_factor F_s
// takes it back to zero. Periods of the mass on its springs ~1e-3 s, a thousand times shorter
// than each phase: quasi-static.
struct FrictionSpringMass {
  double length = 0.1;        // L [m]
  double stiffness = 1000.0;  // k = E A / L [N/m]
  double mass = 5e-5;         // lumped mass of node 1 [kg] (rho A L / 2)
  double normal = 0.1;        // N [N]
  double mu = 0.5;
  double fibre_radius = 1e-3;  // [m]
  double peak_factor = 3.0;    // peak load / F_s, in (2, 4) for the closed form below
};
SceneSpec FrictionSpringMassScene(const FrictionSpringMass& setup);

// The quasi-static closed form of node 1's displacement u_1 [m] under the load F (spring k to
// the clamp, in series-parallel with the friction: the stick spring k_t = k holds f_t = k u_st
// until |f_t| = F_s, then the node slips with f_t = +-F_s):
//   loading, F <= 2 F_s:   u_1 = F / (2 k)                    (k + k_t, sticking)
//   loading, F > 2 F_s:    u_1 = (F - F_s) / k                (sliding; u_max at the peak)
//   unloading from P:      u_1 = u_max - (P - F) / (2 k)      (sticks again: f_t falls
//                          elastically; for P < 4 F_s it never reaches -F_s)
// so at F = 0 after the peak P = peak_factor F_s: u_1 = (P - 2 F_s) / (2 k), with the locked-in
// friction force f_t = -(P - 2 F_s) / 2; the energy dissipated is F_s (P - 2 F_s) / k (slip
// (P - 2 F_s) / k at the force F_s). A model without history would return to u_1 = 0.
struct FrictionSpringMassState {
  double u1 = 0.0;          // [m]
  double dissipated = 0.0;  // [J]
};
FrictionSpringMassState FrictionSpringMassOracle(const FrictionSpringMass& setup, double t);

}  // namespace stitchsim::implicit

#endif  // STITCHSIM_VERIFICATION_IMPLICIT_SCENES_H_
