#ifndef STITCHSIM_VERIFICATION_ORACLES_STANDING_WAVE_H_
#define STITCHSIM_VERIFICATION_ORACLES_STANDING_WAVE_H_

#include <cmath>

namespace stitchsim::oracles {

// Transverse standing waves on a string of length L fixed at both ends, tension T, mass per
// unit length mu (= rho A). Thesis Eqs. 5.4-5.6:
//   f_n = n / (2 L) sqrt(T / mu).
// Valid for small transverse amplitude (tension unchanged by the motion) and no bending stiffness.
inline double StringFrequency(int n, double length, double tension, double mass_per_length) {
  return n / (2.0 * length) * std::sqrt(tension / mass_per_length);
}

// The same string as a lumped chain of N equal segments (N - 1 moving masses mu L / N, fixed
// ends), small transverse motion; the exact eigenfrequencies of that discrete system:
//   f_n = (N c / (pi L)) sin(n pi / (2 N)),  c = sqrt(T / mu),  n = 1 .. N - 1.
// (Beaded string: omega_n = 2 sqrt(T / (m a)) sin(n pi / (2 N)), m = mu a, a = L / N.)
// Its error against StringFrequency is sin(x)/x - 1 = -x^2/6 + x^4/120 - ..., x = n pi/(2N).
inline double ChainFrequency(int n, int segments, double length, double tension,
                             double mass_per_length) {
  const double c = std::sqrt(tension / mass_per_length);
  return segments * c / (M_PI * length) * std::sin(n * M_PI / (2.0 * segments));
}

// Leading term of the chain's relative dispersion error 1 - f_chain / f_string: x^2 / 6.
inline double ChainDispersionLeading(int n, int segments) {
  const double x = n * M_PI / (2.0 * segments);
  return x * x / 6.0;
}

}  // namespace stitchsim::oracles

#endif  // STITCHSIM_VERIFICATION_ORACLES_STANDING_WAVE_H_
