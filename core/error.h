#ifndef STITCHSIM_CORE_ERROR_H_
#define STITCHSIM_CORE_ERROR_H_

#include <stdexcept>
#include <string>

namespace stitchsim {

// Anything a user can get wrong (a scene key, a setting, a command-line value) is reported by
// throwing Error with a message that names the file, the key, the value and what is allowed.
// Internal invariants are debug asserts instead.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_ERROR_H_
