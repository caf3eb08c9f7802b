#ifndef STITCHSIM_CORE_SOLVER_MASS_SCALING_H_
#define STITCHSIM_CORE_SOLVER_MASS_SCALING_H_

#include "core/model/model.h"

namespace stitchsim {

// Fixed mass scaling, applied once before a run (ABAQUS *FIXED MASS SCALING):
//   factor:    every element's density is multiplied by factor (>= 1), so dt_e grows by
//              sqrt(factor);
//   target_dt: then every element whose stable increment dt_e (before the safety factor) is
//              below target_dt gets its density multiplied by (target_dt / dt_e)^2, so its
//              dt_e becomes target_dt (TYPE = BELOW MIN).
// Both act on truss, axisymmetric and hexahedron solid groups (density_scale per element); a
// solid's dt_e is proportional to 1/sqrt(density) at rest (bulk viscosity's xi is then b1), as
// before a run.
struct MassScalingSettings {
  double factor = 1.0;     // [-]
  double target_dt = 0.0;  // [s]; 0 = off
};

struct MassScalingReport {
  double mass_before = 0.0;     // [kg]
  double mass_after = 0.0;      // [kg]
  double added_mass = 0.0;      // [kg]
  double added_fraction = 0.0;  // added / before [-]
  int elements_scaled = 0;
  double dt_min_before = 0.0;  // smallest element dt_e before scaling [s]
  double dt_min_after = 0.0;   // and after [s]
};

// Scales the element densities of model and reassembles the lumped mass.
MassScalingReport ApplyMassScaling(Model& model, const MassScalingSettings& settings);

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_SOLVER_MASS_SCALING_H_
