#ifndef STITCHSIM_VERIFICATION_CASES_COMMON_H_
#define STITCHSIM_VERIFICATION_CASES_COMMON_H_

#include <chrono>
#include <string>
#include <vector>

#include "core/scene.h"
#include "verification/signal/frequency.h"

namespace stitchsim::cases {

// Reads data/scenes/<file>.
SceneSpec LoadDataScene(const std::string& file);

// Distinct transverse eigenfrequencies of the scene's model about its initial state [Hz].
std::vector<double> ModalTransverseFrequencies(const SceneSpec& scene);

// Runs the scene explicitly for `duration` and estimates the dominant frequency of the dof
// component of the displacement of the (single) node in probe_set, sampled about every
// sample_interval [s].
FrequencyEstimate TimeDomainFrequency(SceneSpec scene, const std::string& probe_set, int dof,
                                      double duration, double sample_interval);

class Stopwatch {
 public:
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void Restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace stitchsim::cases

#endif  // STITCHSIM_VERIFICATION_CASES_COMMON_H_
