#ifndef STITCHSIM_VERIFICATION_SIGNAL_FREQUENCY_H_
#define STITCHSIM_VERIFICATION_SIGNAL_FREQUENCY_H_

#include <vector>

namespace stitchsim {

struct FrequencyEstimate {
  double fft_peak = 0.0;      // Hann-windowed FFT peak with parabolic interpolation [Hz]
  double fit = 0.0;           // least-squares sinusoid fit seeded by fft_peak [Hz]
  double amplitude = 0.0;     // of the fitted sinusoid
  double rms_residual = 0.0;  // of the fit, same unit as the signal
  int samples = 0;            // N
  double span = 0.0;          // t_end - t_0 [s]
};

// The error of the fitted frequency that the fit's own residual implies, relative: the residual
// of a simulated signal is deterministic (harmonics, other modes), not noise, so no 1/sqrt(N)
// averaging is assumed. A contamination c shifts the least-squares omega by <c, g> / |g|^2,
// g the model's omega-derivative made orthogonal to the cosine, sine and constant columns,
// |g|^2 = a^2 N T^2 / 24 for N uniform samples over the span T; with |c| = sqrt(N) sigma
// (sigma the residual's rms, a the amplitude) Cauchy-Schwarz bounds it by sqrt(24) sigma / (a T),
// i.e. |df / f| <= (sqrt(6) / pi) (sigma / a) / (f T). (White noise would give 1 / sqrt(2 N) of
// that bound, the Cramer-Rao bound sqrt(12 / N) sigma / (a T) of Rife and Boorstyn 1974.) NaN
// without a fit.
double FitRelativeError(const FrequencyEstimate& e);

// Dominant frequency of a signal y(t). Samples should be nearly uniform in time (the FFT uses
// the mean spacing); the fit uses the true times. The FFT step uses GSL's mixed-radix real
// transform; the fit minimises, over f within one FFT bin of the peak, the residual of
// y ~ a cos(2 pi f t) + b sin(2 pi f t) + c (Brent's method, GSL), then refines f with a, b, c
// jointly by Gauss-Newton (QR of the Jacobian: Brent on the residual alone locates its minimum
// only to about sqrt(machine epsilon)), so its accuracy is limited by
// the signal's purity, not by the bin width 1 / (t_end - t_0).
// Throws stitchsim::Error for fewer than 16 samples or non-increasing times.
FrequencyEstimate DominantFrequency(const std::vector<double>& t, const std::vector<double>& y);

}  // namespace stitchsim

#endif  // STITCHSIM_VERIFICATION_SIGNAL_FREQUENCY_H_
