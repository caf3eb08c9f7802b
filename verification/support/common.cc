#include "verification/support/common.h"

#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/base/error.h"
#include "io/json.h"
#include "io/scene_reader.h"
#include "verification/suite.h"

namespace stitchsim::cases {

SceneSpec LoadDataScene(const std::string& file) { return ReadScene(DataPath("scenes/" + file)); }

double ModalRoundOff(int n, int segments) {
  const double s = std::sin(n * M_PI / (2.0 * segments));
  return 0.5 * (0.5 * DBL_EPSILON) / (s * s);
}

namespace {
std::atomic<bool> case_output_failed{false};
}  // namespace

bool CaseOutputWanted() {
  const char* dir = std::getenv("STITCHSIM_VERIFY_OUT");
  return dir && *dir;
}

void WriteCaseFile(const std::string& file, const std::string& text) {
  if (!CaseOutputWanted()) return;
  const std::string path = std::string(std::getenv("STITCHSIM_VERIFY_OUT")) + "/" + file;
  try {
    WriteFileAtomic(path, text);
  } catch (const Error& e) {
    std::fprintf(stderr, "  could not write %s: %s\n", path.c_str(), e.what());
    case_output_failed = true;
  }
}

bool CaseOutputFailed() { return case_output_failed; }

}  // namespace stitchsim::cases
