#ifndef STITCHSIM_CALIBRATION_SYNTHESIZE_H_
#define STITCHSIM_CALIBRATION_SYNTHESIZE_H_

#include <string>
#include <vector>

#include "calibration/force_curve.h"
#include "verification/needle_sim.h"

namespace stitchsim::calibration {

// A synthetic needle force curve: what the needle simulation gives at known parameters, plus
// independent Gaussian noise, for round trips of the damage fit.
struct SynthesisSpec {
  std::vector<double> params;  // eps_D, log10_G_f_J_m2, mu (the order of DefaultDamageParameters)
  double noise = 0.0;          // standard deviation of the noise [N], >= 0
  unsigned long seed = 1;      // of std::mt19937_64
  // Header lines that say who made the curve (command, commit, date), before the model's own.
  std::vector<std::string> provenance;
  std::string scene_label;  // the scene's path as the header shows it
};

struct SynthesisResult {
  ForceCurve curve;  // displacements: the simulation's sample points; the header in comments
  NeedleSimResult run;
};

// Runs `sim` at spec.params and adds the noise; the curve's header states the scene, the
// parameters, the force's window, the run's steps and deleted elements and the noise's law and
// seed.
SynthesisResult SynthesizeCurve(const NeedleSimulation& sim, const SynthesisSpec& spec);

}  // namespace stitchsim::calibration

#endif  // STITCHSIM_CALIBRATION_SYNTHESIZE_H_
