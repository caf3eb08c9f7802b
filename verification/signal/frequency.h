#ifndef STITCHSIM_VERIFICATION_SIGNAL_FREQUENCY_H_
#define STITCHSIM_VERIFICATION_SIGNAL_FREQUENCY_H_

#include <vector>

namespace stitchsim {

struct FrequencyEstimate {
  double fft_peak = 0.0;      // Hann-windowed FFT peak with parabolic interpolation [Hz]
  double fit = 0.0;           // least-squares sinusoid fit seeded by fft_peak [Hz]
  double amplitude = 0.0;     // of the fitted sinusoid
  double rms_residual = 0.0;  // of the fit, same unit as the signal
};

// Dominant frequency of a signal y(t). Samples should be nearly uniform in time (the FFT uses
// the mean spacing); the fit uses the true times. The FFT step uses GSL's mixed-radix real
// transform; the fit minimises, over f within one FFT bin of the peak, the residual of
// y ~ a cos(2 pi f t) + b sin(2 pi f t) + c (Brent's method, GSL), so its accuracy is limited by
// the signal's purity, not by the bin width 1 / (t_end - t_0).
// Throws stitchsim::Error for fewer than 16 samples or non-increasing times.
FrequencyEstimate DominantFrequency(const std::vector<double>& t, const std::vector<double>& y);

}  // namespace stitchsim

#endif  // STITCHSIM_VERIFICATION_SIGNAL_FREQUENCY_H_
