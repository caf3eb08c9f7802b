#ifndef STITCHSIM_VERIFICATION_CASES_COMMON_H_
#define STITCHSIM_VERIFICATION_CASES_COMMON_H_

#include <chrono>
#include <string>
#include <vector>

#include "core/scene.h"
#include "verification/time_domain.h"

namespace stitchsim::cases {

// Reads data/scenes/<file>.
SceneSpec LoadDataScene(const std::string& file);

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
