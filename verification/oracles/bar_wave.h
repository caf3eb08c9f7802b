#ifndef STITCHSIM_VERIFICATION_ORACLES_BAR_WAVE_H_
#define STITCHSIM_VERIFICATION_ORACLES_BAR_WAVE_H_

#include <cmath>

namespace stitchsim::oracles {

// Longitudinal wave speed of a thin elastic bar (uniaxial stress, no lateral inertia):
//   c = sqrt(E / rho).  [m/s] for E [Pa], rho [kg/m^3]
inline double BarWaveSpeed(double youngs_modulus, double density) {
  return std::sqrt(youngs_modulus / density);
}

// A velocity pulse imposed at one end of a bar reaches a point at distance s after s / c;
// at a free end the particle velocity of the reflected wave doubles (d'Alembert):
//   v_end(t) = 2 v_imposed(t - L / c).
inline double ArrivalTime(double distance, double wave_speed) { return distance / wave_speed; }

}  // namespace stitchsim::oracles

#endif  // STITCHSIM_VERIFICATION_ORACLES_BAR_WAVE_H_
