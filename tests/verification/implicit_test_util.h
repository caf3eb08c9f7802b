#ifndef STITCHSIM_TESTS_VERIFICATION_IMPLICIT_TEST_UTIL_H_
#define STITCHSIM_TESTS_VERIFICATION_IMPLICIT_TEST_UTIL_H_

#include <functional>
#include <string>

#include "core/base/error.h"

namespace stitchsim::testing_util {

// The message of the Error that f throws ("" when it throws none).
inline std::string ErrorText(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace stitchsim::testing_util

#endif  // STITCHSIM_TESTS_VERIFICATION_IMPLICIT_TEST_UTIL_H_
