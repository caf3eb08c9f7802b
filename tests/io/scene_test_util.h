#ifndef STITCHSIM_TESTS_IO_SCENE_TEST_UTIL_H_
#define STITCHSIM_TESTS_IO_SCENE_TEST_UTIL_H_

// Shared by the scene reader tests: a valid base scene and helpers to edit it and to read the
// error a scene text raises.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.h"
#include "io/scene_reader.h"

namespace stitchsim::scene_test {

using ::testing::HasSubstr;

inline constexpr char kSource[] = "scenes/test.toml";

// A valid scene using every table; tests modify it with With() / Without().
inline constexpr char kBase[] = R"([scene]
name = "string_table_5_5"
description = "a yarn between two posts"

[[chain]]
name = "yarn"
start_mm = [0.0, 0.0, 0.0]
end_mm = [100.0, 0.0, 0.0]
elements = 100
area_mm2 = 0.785
youngs_modulus_gpa = 73.0
density_kg_m3 = 1153.0
prestrain = 1.0e-3

[[boundary]]
node_set = "yarn.start"
fix = ["x", "y", "z"]

[[boundary]]
node_set = "yarn.end"
fix = ["z", "x"]

[[prescribed]]
node_set = "yarn.end"
dof = "y"
displacement_mm = -12.16
amplitude = "smooth_step"
start_s = 0.0
end_s = 0.1

[[load]]
node_set = "yarn.end"
force_n = [0.001, 0.0, 0.0]
amplitude = "constant"

[[initial]]
quantity = "displacement"
chain = "yarn"
shape = "sine"
mode = 4
direction = [0.0, 1.0, 0.0]
amplitude_mm = 1.0e-6

[body]
gravity_m_s2 = [0.0, -9.81, 0.0]
damping_alpha_1_s = 0.5

[solver]
duration_s = 0.01
safety_factor = 0.8
dt_update_interval = 50
energy_guard = 0.02
mass_scaling_factor = 2.0
mass_scaling_target_dt_s = 1.0e-8

[output]
history_interval_s = 1.0e-5
vtk_frames = 10
probes = ["yarn.12", "yarn.end"]
)";

// The smallest valid scene: everything optional left out.
inline constexpr char kMinimal[] = R"([scene]
name = "minimal"

[[chain]]
name = "a"
start_m = [0, 0, 0]
end_m = [1, 0, 0]
elements = 2
area_m2 = 1e-6
youngs_modulus_pa = 1e9
density_kg_m3 = 1000

[solver]
duration_s = 1e-3
)";

// text with the first occurrence of from replaced by to (from must occur).
inline std::string With(std::string_view text, std::string_view from, std::string_view to) {
  std::string s(text);
  const std::size_t pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << "test bug: '" << from << "' not in the scene";
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

inline std::string Without(std::string_view text, std::string_view line) {
  return With(text, std::string(line) + "\n", "");
}

// The message of the Error that parsing text throws ("" and a failure if none is thrown).
inline std::string ErrorOf(const std::string& text) {
  try {
    ParseScene(text, kSource);
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw a non-Error exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no Error thrown for:\n" << text;
  return "";
}

// Every part must occur in the message.
inline void ExpectMentions(const std::string& message, const std::vector<std::string>& parts) {
  EXPECT_THAT(message, HasSubstr(kSource));
  for (const std::string& p : parts) EXPECT_THAT(message, HasSubstr(p)) << "missing: " << p;
}

// One key's plausible range, for table-driven tests: the text with `key = outside` must be
// refused with an error "<file>: ...key '<key>' = <outside>: <range>...", and the text with
// `key = inside` must read. The key's line replaces `anchor` when anchor is that key's line
// ("elements = 100"), else it is added after anchor (a line of the same table).
struct RangeCase {
  std::string anchor, key, outside, inside, range;
};

// text with the case's key set to value.
inline std::string WithValue(std::string_view text, const RangeCase& c, const std::string& value) {
  const std::string line = c.key + " = " + value;
  return With(text, c.anchor,
              c.anchor.rfind(c.key + " = ", 0) == 0 ? line : c.anchor + "\n" + line);
}

// Every case on text, read by parse(text, source), which throws Error.
template <class Parse>
void ExpectRanges(std::string_view text, const std::string& source, Parse parse,
                  const std::vector<RangeCase>& cases) {
  for (const RangeCase& c : cases) {
    try {
      parse(WithValue(text, c, c.outside), source);
      ADD_FAILURE() << "no Error for " << c.key << " = " << c.outside;
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr(source + ": ")) << c.key << " = " << c.outside;
      EXPECT_THAT(e.what(), HasSubstr("key '" + c.key + "' = " + c.outside + ": " + c.range));
    }
    try {
      parse(WithValue(text, c, c.inside), source);
    } catch (const Error& e) {
      ADD_FAILURE() << c.key << " = " << c.inside << " refused: " << e.what();
    }
  }
}

// ExpectRanges for a scene text, read by ParseScene as kSource.
inline void ExpectSceneRanges(std::string_view text, const std::vector<RangeCase>& cases) {
  ExpectRanges(text, kSource, ParseScene, cases);
}

}  // namespace stitchsim::scene_test

#endif  // STITCHSIM_TESTS_IO_SCENE_TEST_UTIL_H_
