#include "verification/suite.h"

#include <cstdlib>

#include "verification/cases/cases.h"

#ifndef STITCHSIM_DATA_DIR
#error "STITCHSIM_DATA_DIR must be defined by the build"
#endif

namespace stitchsim {

const std::vector<VerificationCase>& DefaultSuite() {
  static const std::vector<VerificationCase> suite = {
#define STITCHSIM_CASE(name, function, summary) {#name, summary, cases::function},
#include "verification/cases/cases.def"
#undef STITCHSIM_CASE
  };
  return suite;
}

std::string DataPath(const std::string& relative) {
  const char* env = std::getenv("STITCHSIM_DATA_DIR");
  const std::string base = env && *env ? env : STITCHSIM_DATA_DIR;
  return base + "/" + relative;
}

}  // namespace stitchsim
