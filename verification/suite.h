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

// Runs the cases of the default suite named in `only` (all when empty), in the suite's order,
// and returns their rows; a case whose run stops with an error (an instability the solver
// detects, say) fails as a row of its own and the other cases still run. progress(name) is
// called before each case, stopped(name, what) when one stops.
std::vector<CheckRow> RunCases(
    const std::vector<std::string>& only,
    const std::function<void(const std::string& name)>& progress,
    const std::function<void(const std::string& name, const std::string& what)>& stopped);

// Path of a file under the project's data/ folder (STITCHSIM_DATA_DIR overrides it).
std::string DataPath(const std::string& relative);

}  // namespace stitchsim

#endif  // STITCHSIM_VERIFICATION_SUITE_H_
