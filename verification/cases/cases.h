#ifndef STITCHSIM_VERIFICATION_CASES_CASES_H_
#define STITCHSIM_VERIFICATION_CASES_CASES_H_

#include <vector>

#include "verification/check.h"

// One function per verification case (registered in cases.def); each case's source file states
// its scene, oracle and the reason for each tolerance.
namespace stitchsim::cases {

#define STITCHSIM_CASE(name, function, summary) std::vector<CheckRow> function();
#include "verification/cases/cases.def"
#undef STITCHSIM_CASE

}  // namespace stitchsim::cases

#endif  // STITCHSIM_VERIFICATION_CASES_CASES_H_
