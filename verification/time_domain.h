#ifndef STITCHSIM_VERIFICATION_TIME_DOMAIN_H_
#define STITCHSIM_VERIFICATION_TIME_DOMAIN_H_

#include <string>
#include <vector>

#include "core/model/scene.h"
#include "verification/signal/frequency.h"

namespace stitchsim {

// Distinct transverse eigenfrequencies of the scene's model about its prestressed state,
// initial fields ignored [Hz] (ComputeModes).
std::vector<double> ModalTransverseFrequencies(const SceneSpec& scene);

// Runs the scene explicitly (without its mass scaling, like the modes above) for `duration` and
// estimates the dominant frequency of component `dof` of the displacement of the single node in
// probe_set, sampled about every sample_interval [s] (GSL FFT peak refined by a least-squares
// sinusoid fit). step, if given, receives the run's largest increment [s].
FrequencyEstimate TimeDomainFrequency(SceneSpec scene, const std::string& probe_set, int dof,
                                      double duration, double sample_interval,
                                      double* step = nullptr);

// The transverse frequency of mode n of the scene's first chain (straight, supported at both
// ends) from an explicit run: the chain starts in the exact discrete shape of mode n with
// amplitude 1e-8 of its length, perpendicular to it (the scene's own initial fields are
// replaced), the probe is the first antinode, and the run lasts `periods` periods of f_guess
// with 64 samples a period. The amplitude keeps the tension change below 1e-9 relative.
// step, if given, receives the run's largest increment [s].
FrequencyEstimate ExplicitModeFrequency(const SceneSpec& scene, int n, double f_guess,
                                        double periods = 6.0, double* step = nullptr);

}  // namespace stitchsim

#endif  // STITCHSIM_VERIFICATION_TIME_DOMAIN_H_
