#include "verification/suite.h"

#include <cmath>
#include <cstdlib>
#include <exception>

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

std::vector<CheckRow> RunCases(
    const std::vector<std::string>& only,
    const std::function<void(const std::string& name)>& progress,
    const std::function<void(const std::string& name, const std::string& what)>& stopped) {
  std::vector<CheckRow> rows;
  for (const VerificationCase& c : DefaultSuite()) {
    bool run = only.empty();
    for (const std::string& name : only) run = run || c.name == name;
    if (!run) continue;
    progress(c.name);
    std::vector<CheckRow> r;
    try {
      r = c.run();
    } catch (const std::exception& e) {
      stopped(c.name, e.what());
      r.push_back(
          MakeRow(c.name, std::string("the case stopped: ") + e.what(), 0.0, NAN, 0.0, 0.0));
    }
    rows.insert(rows.end(), r.begin(), r.end());
  }
  return rows;
}

std::string DataPath(const std::string& relative) {
  const char* env = std::getenv("STITCHSIM_DATA_DIR");
  const std::string base = env && *env ? env : STITCHSIM_DATA_DIR;
  return base + "/" + relative;
}

}  // namespace stitchsim
