#ifndef STITCHSIM_VERIFICATION_SUITE_H_
#define STITCHSIM_VERIFICATION_SUITE_H_

#include <functional>
#include <string>
#include <vector>

#include "verification/check.h"

namespace stitchsim {

// A verification case: one scene, the quantities compared, their oracles and tolerances (each
// case's source file states why each tolerance is what it is).
struct VerificationCase {
  std::string name;
  std::string summary;
  std::function<std::vector<CheckRow>()> run;
};

// The default suite that `stitchsim verify` runs, in order.
const std::vector<VerificationCase>& DefaultSuite();

// Path of a file under the project's data/ folder (STITCHSIM_DATA_DIR overrides it).
std::string DataPath(const std::string& relative);

}  // namespace stitchsim

#endif  // STITCHSIM_VERIFICATION_SUITE_H_
