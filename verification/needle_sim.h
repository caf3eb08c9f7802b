#ifndef STITCHSIM_VERIFICATION_NEEDLE_SIM_H_
#define STITCHSIM_VERIFICATION_NEEDLE_SIM_H_

#include <string>
#include <vector>

#include "core/model/scene.h"

namespace stitchsim {

// The parameters a damage fit varies in a needle scene.
struct NeedleSimParameters {
  double initiation_strain = 1.1;  // eps_D [-] of every foam solid's ductile damage
  double fracture_energy = 1.0;    // G_f [J/m^2]
  double friction = 0.3;           // mu of every solid-node contact
};

struct NeedleSimResult {
  std::vector<double> force;  // the energy-derived force at the sample points [N]
  // The largest force over the run (the same window, centres every 0.1 mm) and where [N, m].
  double peak_force = 0.0, peak_d = 0.0;
  long steps = 0;
  int deleted = 0;
  double wall_s = 0.0;
};

// A needle scene (one moving needle [[rigid]], foam [[axisym_solid]]s with material files and
// damage, [[contact]] of a node set with the needle) run with other damage and friction
// parameters; the force F = dE_W/dy (thesis Eq. 6.7) sampled at penetrations d [m] (depth of
// the needle's leading point, the sharp virtual apex or the blunt face, below the top of the
// highest solid), as the central difference of the external work over a window w centred on
// each d (the work recorded at every step, linearly interpolated in d). Throws Error when the
// scene is not such a scene, when the run stops early (the run's message), when the run does
// not reach max(d) + w / 2, or when a parameter is out of range (the material's own checks).
// Each run is on one thread whatever the scene's [solver] threads: the callers run several at
// once.
class NeedleSimulation {
 public:
  NeedleSimulation(const std::string& scene_path, std::vector<double> sample_d, double window);

  NeedleSimResult Run(const NeedleSimParameters& p) const;

  const SceneSpec& scene() const { return scene_; }
  const std::vector<double>& sample_d() const { return sample_d_; }
  double window() const { return window_; }
  // The parameters the scene itself has (its material file's damage, its contact friction).
  const NeedleSimParameters& scene_parameters() const { return base_; }

 private:
  SceneSpec scene_;
  std::vector<double> sample_d_;
  double window_;
  NeedleSimParameters base_;
};

}  // namespace stitchsim

#endif  // STITCHSIM_VERIFICATION_NEEDLE_SIM_H_
