#include "calibration/synthesize.h"

#include <cmath>
#include <random>

#include "calibration/damage_fit.h"
#include "core/base/error.h"

namespace stitchsim::calibration {

SynthesisResult SynthesizeCurve(const NeedleSimulation& sim, const SynthesisSpec& spec) {
  if (spec.params.size() != 3)
    throw Error("SynthesizeCurve: 3 parameters expected (eps_D, log10_G_f_J_m2, mu), got " +
                std::to_string(spec.params.size()));
  if (!(spec.noise >= 0.0))
    throw Error("SynthesizeCurve: the noise must be >= 0, got " + ShowNumber(spec.noise));
  const std::vector<double>& p = spec.params;
  SynthesisResult out;
  out.run = sim.Run(ToSimParameters(p));
  ForceCurve& c = out.curve;
  c.displacement = sim.sample_d();
  c.comments = spec.provenance;
  c.comments.push_back(" scene " + spec.scene_label + " (" + sim.scene().description + ")");
  c.comments.push_back(" parameters: eps_D " + ShowNumber(p[0]) + ", G_f " +
                       ShowNumber(std::pow(10.0, p[1])) + " J/m^2 (log10_G_f_J_m2 " +
                       ShowNumber(p[1]) + "), mu " + ShowNumber(p[2]));
  c.comments.push_back(" force: dE_W/dy over a " + ShowNumber(sim.window() * 1e3) +
                       " mm window at each displacement; " + std::to_string(out.run.steps) +
                       " steps, " + std::to_string(out.run.deleted) + " deleted elements");
  c.comments.push_back(" noise: independent Gaussian, standard deviation " +
                       ShowNumber(spec.noise) + " N, std::mt19937_64 seed " +
                       std::to_string(spec.seed) + " with std::normal_distribution (libstdc++)");
  std::mt19937_64 rng(spec.seed);
  std::normal_distribution<double> e(0.0, 1.0);
  for (double f : out.run.force) c.force.push_back(f + spec.noise * e(rng));
  return out;
}

}  // namespace stitchsim::calibration
