#include "verification/signal/frequency.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/base/error.h"

namespace stitchsim {
namespace {

TEST(DominantFrequency, PureToneIsRecoveredFarBelowTheBinWidth) {
  // 6.3 periods of 1234.5 Hz sampled 64 times a period, with an offset: the bin is f/6.3, the
  // least-squares fit of an exact sinusoid is limited by round-off only.
  const double f = 1234.5, h = 1.0 / (64 * f);
  std::vector<double> t, y;
  for (int i = 0; i < 403; ++i) {
    t.push_back(i * h);
    y.push_back(0.3 + 2e-9 * std::sin(2 * M_PI * f * i * h + 0.7));
  }
  const FrequencyEstimate e = DominantFrequency(t, y);
  EXPECT_NEAR(e.fit, f, 1e-8 * f);
  EXPECT_NEAR(e.fft_peak, f, 0.1 * f);  // the FFT alone is good to a fraction of a bin
  EXPECT_NEAR(e.amplitude, 2e-9, 1e-15);
}

// Without an offset the samples are exact to round-off, so the fit must be too: Brent's
// minimisation of the residual over f alone stops at about sqrt(machine epsilon) (measured 5e-9
// on the time-domain runs), the Gauss-Newton refinement reaches the samples' round-off.
TEST(DominantFrequency, PureToneToRoundOff) {
  const double f = 1234.5, h = 1.0 / (64 * f);
  std::vector<double> t, y;
  for (int i = 0; i < 403; ++i) {
    t.push_back(i * h);
    y.push_back(2e-9 * std::sin(2 * M_PI * f * i * h + 0.7));
  }
  const FrequencyEstimate e = DominantFrequency(t, y);
  EXPECT_LT(std::abs(e.fit / f - 1.0), 1e-13);
  EXPECT_LT(e.rms_residual / e.amplitude, 1e-13);
}

// A deterministic contamination (a third harmonic and a nearby tone, 1e-6 of the amplitude)
// shifts the fit; FitRelativeError bounds the shift from the fit's residual (Cauchy-Schwarz).
TEST(DominantFrequency, FitRelativeErrorBoundsACoherentContamination) {
  const double f = 200.0, h = 1.0 / (64 * f);
  for (double phase : {0.0, 0.4, 1.3, 2.9}) {
    std::vector<double> t, y;
    for (int i = 0; i < 384; ++i) {
      const double ti = i * h;
      t.push_back(ti);
      y.push_back(std::cos(2 * M_PI * f * ti + phase) + 1e-6 * std::cos(6 * M_PI * f * ti) +
                  1e-6 * std::sin(2 * M_PI * 1.3 * f * ti + phase));
    }
    const FrequencyEstimate e = DominantFrequency(t, y);
    const double bound = FitRelativeError(e);
    EXPECT_LE(std::abs(e.fit / f - 1.0), bound) << phase;
    EXPECT_GT(std::abs(e.fit / f - 1.0), 1e-3 * bound) << phase;  // the shift is not round-off
  }
}

TEST(DominantFrequency, NoisyToneWithJitteredTimes) {
  const double f = 50.0;
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  std::vector<double> t, y;
  const double h = 1.0 / (32 * f);
  for (int i = 0; i < 320; ++i) {
    const double ti = (i + jitter(rng)) * h;
    t.push_back(ti);
    y.push_back(std::cos(2 * M_PI * f * ti) + noise(rng));
  }
  const FrequencyEstimate e = DominantFrequency(t, y);
  // Cramer-Rao: sigma_f = sqrt(12) sigma / (2 pi A T sqrt(n)) = 1.5e-3 Hz (T = 0.2 s, n = 320);
  // allow 5 sigma.
  EXPECT_NEAR(e.fit, f, 7.7e-3);
}

TEST(DominantFrequency, RejectsTooFewSamples) {
  std::vector<double> t{0, 1, 2}, y{0, 1, 0};
  EXPECT_THROW(DominantFrequency(t, y), Error);
}

}  // namespace
}  // namespace stitchsim
