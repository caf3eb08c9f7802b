// Scene reader tests of a chain's geometry: [[chain.path]] (lines, arcs, helices) and [[bundle]]
// (io/scene_reader_contact.cc).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.h"
#include "core/model/model.h"
#include "core/model/scene.h"
#include "io/scene_reader.h"
#include "io/toml_table.h"
#include "tests/io/scene_test_util.h"
#include "verification/suite.h"

namespace stitchsim::scene_test {
namespace {

// --- chain paths ------------------------------------------------------------------------------

// kBase with the chain's end point replaced by a path of the given [[chain.path]] pieces.
std::string WithPath(std::string_view pieces) {
  return With(Without(kBase, "end_mm = [100.0, 0.0, 0.0]"), "prestrain = 1.0e-3\n",
              "prestrain = 1.0e-3\n" + std::string(pieces));
}

// From the start (0, 0, 0): along x to (50, 0, 0) mm, a half turn about z through (50, 10, 0) mm
// to (50, 20, 0) mm, back along -x to (0, 20, 0) mm.
constexpr char kLineArcLine[] = R"(
[[chain.path]]
line_to_mm = [50.0, 0.0, 0.0]

[[chain.path]]
arc_center_mm = [50.0, 10.0, 0.0]
arc_axis = [0.0, 0.0, 1.0]
arc_angle_deg = 180.0

[[chain.path]]
line_to_mm = [0.0, 20.0, 0.0]
)";

TEST(SceneReaderTest, ChainPathInSiUnits) {
  const SceneSpec s = ParseScene(WithPath(kLineArcLine), kSource);
  ASSERT_EQ(s.chains.size(), 1u);
  const std::vector<PathSegment>& path = s.chains[0].path;
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path[0].kind, PathSegment::Kind::kLine);
  EXPECT_DOUBLE_EQ(path[0].to[0], 0.05);
  EXPECT_DOUBLE_EQ(path[0].to[1], 0.0);
  EXPECT_EQ(path[1].kind, PathSegment::Kind::kArc);
  EXPECT_DOUBLE_EQ(path[1].center[0], 0.05);
  EXPECT_DOUBLE_EQ(path[1].center[1], 0.01);
  EXPECT_DOUBLE_EQ(path[1].center[2], 0.0);
  EXPECT_EQ(path[1].axis, (Vec3{0.0, 0.0, 1.0}));
  EXPECT_DOUBLE_EQ(path[1].angle, std::numbers::pi);  // 180 deg
  EXPECT_EQ(path[2].kind, PathSegment::Kind::kLine);
  EXPECT_DOUBLE_EQ(path[2].to[0], 0.0);
  EXPECT_DOUBLE_EQ(path[2].to[1], 0.02);
  EXPECT_EQ(s.chains[0].elements, 100);  // the rest of the chain is read as before
  EXPECT_DOUBLE_EQ(s.chains[0].material.area, 7.85e-7);
}

TEST(SceneReaderTest, ChainPathInMetresAndRadians) {
  const SceneSpec s = ParseScene(WithPath(R"(
[[chain.path]]
arc_center_m = [0.0, 0.01, 0.0]
arc_axis = [0, 0, -2]
arc_angle_rad = 1.5
)"),
                                 kSource);
  ASSERT_EQ(s.chains[0].path.size(), 1u);
  const PathSegment& arc = s.chains[0].path[0];
  EXPECT_EQ(arc.kind, PathSegment::Kind::kArc);
  EXPECT_DOUBLE_EQ(arc.center[1], 0.01);
  EXPECT_EQ(arc.axis, (Vec3{0.0, 0.0, -2.0}));  // the builder normalises it
  EXPECT_DOUBLE_EQ(arc.angle, 1.5);
}

TEST(SceneReaderTest, ChainWithBothEndAndPath) {
  const std::string m = ErrorOf(
      With(kBase, "prestrain = 1.0e-3\n", "prestrain = 1.0e-3\n" + std::string(kLineArcLine)));
  ExpectMentions(m, {"[[chain]] #1 'yarn'", "key 'end_mm' = [100.0, 0.0, 0.0]",
                     "'end_mm' or 'end_m'", "[[chain.path]]", "exactly one", "not both"});
}

TEST(SceneReaderTest, ChainWithNeitherEndNorPath) {
  const std::string m = ErrorOf(Without(kBase, "end_mm = [100.0, 0.0, 0.0]"));
  ExpectMentions(m, {"[[chain]] #1 'yarn'", "missing key 'end_mm' or 'end_m' or [[chain.path]]",
                     "exactly one"});
  // An empty path is no path.
  ExpectMentions(ErrorOf(With(kBase, "end_mm = [100.0, 0.0, 0.0]", "path = []")),
                 {"key 'path' = []", "non-empty", "'end_mm' or 'end_m'"});
  ExpectMentions(ErrorOf(WithPath("[chain.path]\nline_to_mm = [50.0, 0.0, 0.0]\n")),
                 {"[[chain]] #1 'yarn'", "key 'path' is a table, written [chain.path]",
                  "must be an array of tables, written [[chain.path]]"});
}

TEST(SceneReaderTest, PathPieceMixingLineAndArc) {
  const std::string m = ErrorOf(WithPath(R"(
[[chain.path]]
line_to_mm = [50.0, 0.0, 0.0]
arc_angle_deg = 90.0
)"));
  ExpectMentions(m, {"[[chain]] #1 'yarn': [[chain.path]] #1", "key 'arc_angle_deg' = 90.0",
                     "not allowed together with 'line_to_mm' = [50.0, 0.0, 0.0]", "either a line",
                     "or an arc", "not both"});
  // Neither kind.
  ExpectMentions(ErrorOf(WithPath(kLineArcLine + std::string("\n[[chain.path]]\n"))),
                 {"[[chain.path]] #4", "missing keys",
                  "either a line, with 'line_to_mm' or "
                  "'line_to_m', or an arc"});
}

TEST(SceneReaderTest, ArcAngleRange) {
  const std::string arc = WithPath(kLineArcLine);
  ExpectMentions(ErrorOf(With(arc, "arc_angle_deg = 180.0", "arc_angle_deg = 0.0")),
                 {"[[chain]] #1 'yarn': [[chain.path]] #2", "key 'arc_angle_deg' = 0.0",
                  "must be > 0 and <= 3600"});
  ExpectMentions(ErrorOf(With(arc, "arc_angle_deg = 180.0", "arc_angle_deg = 3600.5")),
                 {"key 'arc_angle_deg' = 3600.5", "must be > 0 and <= 3600"});
  ExpectMentions(ErrorOf(With(arc, "arc_angle_deg = 180.0", "arc_angle_rad = -1")),
                 {"key 'arc_angle_rad' = -1", "must be > 0 and <= 20 pi"});
  EXPECT_EQ(ParseScene(With(arc, "arc_angle_deg = 180.0", "arc_angle_deg = 3600"), kSource)
                .chains[0]
                .path.size(),
            3u);
}

TEST(SceneReaderTest, ArcWithZeroRadius) {
  // After the first line the path is at (50, 0, 0) mm, on the x axis through the origin.
  const std::string m = ErrorOf(WithPath(R"(
[[chain.path]]
line_to_mm = [50.0, 0.0, 0.0]

[[chain.path]]
arc_center_mm = [0.0, 0.0, 0.0]
arc_axis = [1.0, 0.0, 0.0]
arc_angle_deg = 90.0
)"));
  ExpectMentions(m, {"[[chain]] #1 'yarn': [[chain.path]] #2",
                     "key 'arc_center_mm' = [0.0, 0.0, 0.0]", "zero radius", "[50, 0, 0] mm",
                     "the end of [[chain.path]] #1", "lies on its axis", "must be > 0"});
  // A skewed axis through the start point.
  ExpectMentions(ErrorOf(WithPath(R"(
[[chain.path]]
arc_center_m = [0.1, 0.2, 0.3]
arc_axis = [1.0, 2.0, 3.0]
arc_angle_deg = 45.0
)")),
                 {"key 'arc_center_m'", "zero radius", "the chain start 'start_mm'"});
}

TEST(SceneReaderTest, ZeroLengthLineAfterAnArc) {
  // The half turn ends at (50, 20, 0) mm: walked, up to rounding.
  const std::string m = ErrorOf(With(WithPath(kLineArcLine), "line_to_mm = [0.0, 20.0, 0.0]",
                                     "line_to_mm = [50.0, 20.0, 0.0]"));
  ExpectMentions(m, {"[[chain.path]] #3", "key 'line_to_mm' = [50.0, 20.0, 0.0]",
                     "zero-length line", "[50, 20, 0] mm", "must have length > 0"});
  ExpectMentions(
      ErrorOf(WithPath("[[chain.path]]\nline_to_m = [0, 0, 0]\n")),
      {"[[chain.path]] #1", "key 'line_to_m' = [0, 0, 0]", "zero-length line", "the chain start"});
}

TEST(SceneReaderTest, PathPieceKeysAreChecked) {
  ExpectMentions(ErrorOf(With(WithPath(kLineArcLine), "arc_axis = [0.0, 0.0, 1.0]",
                              "arc_axis = [0.0, 0.0, 0.0]")),
                 {"key 'arc_axis' = [0.0, 0.0, 0.0]", "non-zero vector"});
  ExpectMentions(ErrorOf(Without(WithPath(kLineArcLine), "arc_axis = [0.0, 0.0, 1.0]")),
                 {"[[chain.path]] #2", "missing key 'arc_axis'"});
  ExpectMentions(ErrorOf(With(WithPath(kLineArcLine), "arc_axis", "arc_axle")),
                 {"[[chain.path]] #2", "unknown key 'arc_axle'", "did you mean 'arc_axis'?"});
}

TEST(SceneReaderTest, PlausibleRangesOfPathPieces) {
  const std::string point = "entries must be in -1e3 .. 1e3 m";
  const std::string direction = "must be a non-zero vector of length 1e-6 .. 1e6";
  ExpectSceneRanges(
      WithPath(kLineArcLine),
      {
          {"line_to_mm = [50.0, 0.0, 0.0]", "line_to_mm", "[1.001e6, 0.0, 0.0]",
           "[1.0e6, 0.0, 0.0]", point + " (end point of the line"},
          {"arc_center_mm = [50.0, 10.0, 0.0]", "arc_center_mm", "[50.0, 10.0, 1.001e6]",
           "[50.0, 10.0, 1.0e6]", point + " (a point on the axis of the arc"},
          {"arc_axis = [0.0, 0.0, 1.0]", "arc_axis", "[0.0, 0.0, 1.001e6]", "[0.0, 0.0, 1.0e6]",
           direction + " (direction of the axis of the arc"},
          {"arc_axis = [0.0, 0.0, 1.0]", "arc_axis", "[0.0, 0.0, 0.999e-6]", "[0.0, 0.0, 1.001e-6]",
           direction},
          {"arc_angle_deg = 180.0", "arc_advance_mm", "-1.001e6", "-1.0e6",
           "must be in -1e3 .. 1e3 m (advance along the axis"},
      });
}

TEST(SceneReaderHelix, ArcAdvanceMakesAHelix) {
  const SceneSpec s = ParseScene(R"(
[scene]
name = "h"
[[chain]]
name = "yarn"
start_mm = [0.0, 5.0, 0.0]
elements = 40
area_mm2 = 0.785
youngs_modulus_gpa = 3.0
density_kg_m3 = 1153.0
[[chain.path]]
arc_center_mm = [0.0, 0.0, 0.0]
arc_axis = [0.0, 0.0, -1.0]
arc_angle_deg = 270.0
arc_advance_mm = 2.0
[solver]
duration_s = 1.0
)",
                                 "h.toml");
  ASSERT_EQ(s.chains[0].path.size(), 1u);
  EXPECT_DOUBLE_EQ(s.chains[0].path[0].advance, 2e-3);
  EXPECT_NEAR(s.chains[0].path[0].angle, 1.5 * M_PI, 1e-15);
}

// --- [[bundle]] ---------------------------------------------------------------------------------

constexpr char kBundle[] = "[[bundle]]\nchain = \"yarn\"\nfibres = 7\nfibre_radius_mm = 0.1\n";

TEST(SceneReaderBundle, ReadsTheKeysAndDefaults) {
  const SceneSpec s = ParseScene(std::string(kBase) + kBundle, kSource);
  ASSERT_EQ(s.bundles.size(), 1u);
  EXPECT_EQ(s.bundles[0].chain, "yarn");
  EXPECT_EQ(s.bundles[0].fibres, 7);
  EXPECT_DOUBLE_EQ(s.bundles[0].fibre_radius, 1e-4);
  EXPECT_DOUBLE_EQ(s.bundles[0].spacing, 1.05);
  EXPECT_FALSE(s.bundles[0].columns);
  EXPECT_EQ(s.bundles[0].reference, BundleSpec::Reference::kCentre);
  const SceneSpec t = ParseScene(std::string(kBase) + kBundle +
                                     "spacing = 1.25\npacking = \"columns\"\nreference = "
                                     "\"inner\"\n",
                                 kSource);
  EXPECT_DOUBLE_EQ(t.bundles[0].spacing, 1.25);
  EXPECT_TRUE(t.bundles[0].columns);
  EXPECT_EQ(t.bundles[0].reference, BundleSpec::Reference::kInner);
}

TEST(SceneReaderBundle, BadValuesNameTheKeyAndWhatIsAllowed) {
  ExpectMentions(ErrorOf(std::string(kBase) + With(kBundle, "fibres = 7", "fibres = 6")),
                 {kSource, "[[bundle]]", "fibres", "6", "1, 7, 19 or 37"});
  ExpectMentions(ErrorOf(std::string(kBase) + kBundle + "spacing = 0.9\n"),
                 {"spacing", "0.9", "must be in 1 .. 10"});
  ExpectSceneRanges(std::string(kBase) + kBundle,
                    {{"fibres = 7", "spacing", "10.001", "10.0", "must be in 1 .. 10"}});
  ExpectMentions(ErrorOf(std::string(kBase) + kBundle + "packing = \"square\"\n"),
                 {"packing", "square", "rows", "columns"});
  ExpectMentions(ErrorOf(std::string(kBase) + With(kBundle, "\"yarn\"", "\"rope\"")),
                 {"chain", "rope"});
  ExpectMentions(ErrorOf(std::string(kBase) + With(kBundle, "0.1", "-0.1")),
                 {"fibre_radius_mm", "-0.1", "> 0"});
  ExpectMentions(ErrorOf(std::string(kBase) + kBundle + kBundle), {"duplicate bundle", "yarn"});
}

// Inputs are bounded before they are read: a device or pipe is refused without reading it, a
// file above the size limit without reading past the limit.
TEST(SceneReaderInput, DevicesAndOversizedFilesAreRefused) {
  try {
    ReadScene("/dev/zero");
    FAIL() << "/dev/zero was read";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("not a regular file"));
  }
  const std::string big = ::testing::TempDir() + "/stitchsim_big_scene.toml";
  {
    std::ofstream f(big);
    f << std::string(kMaxInputBytes + 10, '#');
  }
  try {
    ReadScene(big);
    FAIL() << "an oversized scene was read";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("larger than 16 MiB"));
  }
  std::filesystem::remove(big);
}

TEST(SceneReaderBundle, TheDataSceneBuildsSevenFibresWithTheirContacts) {
  const SceneSpec s = ReadScene(DataPath("scenes/die_bundle_7.toml"));
  const Model m = BuildModel(s);
  ASSERT_EQ(m.trusses.size(), 7u);
  EXPECT_EQ(m.trusses[6].name(), "yarn.f6");
  // Seven die contacts and one fibre contact.
  EXPECT_EQ(m.contributors.size(), 8u);
  // Clamp (3 DOFs) + pulled end (x fixed, y prescribed) on every fibre.
  EXPECT_EQ(m.constraints.size(), 7u * 5u);
}

}  // namespace
}  // namespace stitchsim::scene_test
