#ifndef STITCHSIM_CORE_BASE_ERROR_H_
#define STITCHSIM_CORE_BASE_ERROR_H_

#include <cstdio>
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

// A number for messages: 6 significant digits, exponent form when needed ("1.5e-06").
inline std::string ShowNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Text from an input file for messages: printable ASCII as it is, any other byte as \xNN, cut
// to max characters (with "...") so a binary file's bytes never reach the terminal raw.
inline std::string ShowText(const std::string& s, std::size_t max = 60) {
  std::string out;
  for (const unsigned char c : s) {
    if (out.size() >= max) {
      out += "...";
      break;
    }
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    }
  }
  return out;
}

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_BASE_ERROR_H_
