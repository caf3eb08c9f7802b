#ifndef STITCHSIM_VERIFICATION_SUPPORT_COMMON_H_
#define STITCHSIM_VERIFICATION_SUPPORT_COMMON_H_

#include <chrono>
#include <string>
#include <vector>

#include "core/model/scene.h"
#include "verification/time_domain.h"

namespace stitchsim::cases {

// The source of the two-sided order criterion (|p - 2| / 2 <= 0.1 for a second-order quantity).
inline constexpr const char* kOrderBand =
    "the project's verification specification: a second-order quantity's observed order within "
    "1.8 .. 2.2 and its error constant within a factor 2 of its estimate";

// Reads data/scenes/<file>.
SceneSpec LoadDataScene(const std::string& file);

// The curves a case computes go to the folder in STITCHSIM_VERIFY_OUT (`stitchsim verify --out
// DIR` sets it): CaseOutputWanted() tells whether it is set; WriteCaseFile writes DIR/file
// atomically (created folders; a failure is reported on stderr, the check rows are unaffected).
bool CaseOutputWanted();
void WriteCaseFile(const std::string& file, const std::string& text);
// True once a WriteCaseFile has failed (it reports on stderr and lets the case go on).
bool CaseOutputFailed();

// The round-off of transverse mode n's frequency of a uniform chain of N segments from the
// modal eigensolver (ComputeModes), relative: a backward-stable symmetric solver errs by about
// u |A| = u lambda_max in each eigenvalue, so lambda_n by u lambda_max / lambda_n =
// u / sin^2(n pi / 2N), and f_n by half that (u = DBL_EPSILON / 2).
double ModalRoundOff(int n, int segments);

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

#endif  // STITCHSIM_VERIFICATION_SUPPORT_COMMON_H_
