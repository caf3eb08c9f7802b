// Scene reader tests of the contact tables: [[rigid]], [[contact]], [[fibre_contact]], and
// reading files (io/scene_reader_contact.cc, io/scene_reader.cc).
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
#include "io/material_reader.h"
#include "io/scene_reader.h"
#include "tests/io/scene_test_util.h"
#include "verification/suite.h"

namespace stitchsim::scene_test {
namespace {

// --- rigid surfaces and contacts --------------------------------------------------------------

constexpr char kRigids[] = R"(
[[rigid]]
name = "floor"
shape = "plane"
point_mm = [0.0, -5.0, 0.0]
normal = [0.0, 2.0, 0.0]

[[rigid]]
name = "die"
shape = "cylinder"
axis_start_mm = [50.0, 10.0, -5.0]
axis_end_mm = [50.0, 10.0, 5.0]
radius_mm = 4.0

[[contact]]
chain = "yarn"
rigid = "die"
fibre_radius_mm = 0.25
)";

std::string WithRigids() { return std::string(kBase) + kRigids; }

TEST(SceneReaderTest, RigidPlaneAndCylinderWithDefaults) {
  const SceneSpec s = ParseScene(WithRigids(), kSource);
  ASSERT_EQ(s.rigids.size(), 2u);
  const RigidSpec& plane = s.rigids[0];
  EXPECT_EQ(plane.name, "floor");
  EXPECT_EQ(plane.shape, RigidSpec::Shape::kPlane);
  EXPECT_DOUBLE_EQ(plane.point[1], -5.0e-3);
  EXPECT_EQ(plane.normal, (Vec3{0.0, 2.0, 0.0}));  // the builder normalises it
  EXPECT_EQ(plane.displacement, (Vec3{0.0, 0.0, 0.0}));
  EXPECT_EQ(plane.amplitude.shape, AmplitudeShape::kConstant);  // does not move

  const RigidSpec& die = s.rigids[1];
  EXPECT_EQ(die.name, "die");
  EXPECT_EQ(die.shape, RigidSpec::Shape::kCylinder);
  EXPECT_DOUBLE_EQ(die.axis_start[0], 0.05);
  EXPECT_DOUBLE_EQ(die.axis_start[2], -5.0e-3);
  EXPECT_DOUBLE_EQ(die.axis_end[2], 5.0e-3);
  EXPECT_DOUBLE_EQ(die.radius, 4.0e-3);
  EXPECT_EQ(die.displacement, (Vec3{0.0, 0.0, 0.0}));
  EXPECT_TRUE(ParseScene(kBase, kSource).rigids.empty());
}

TEST(SceneReaderTest, SphereAndMetreVariants) {
  std::string text =
      With(WithRigids(), "axis_end_mm = [50.0, 10.0, 5.0]", "axis_end_m = [0.05, 0.01, -0.005]");
  text = With(text, "radius_mm = 4.0", "radius_m = 0.002");
  text = With(text, "point_mm = [0.0, -5.0, 0.0]", "point_m = [0.0, -0.5, 0.0]");
  const SceneSpec s = ParseScene(text, kSource);
  EXPECT_DOUBLE_EQ(s.rigids[0].point[1], -0.5);
  EXPECT_DOUBLE_EQ(s.rigids[1].axis_end[2], -0.005);  // = axis_start: a sphere
  EXPECT_DOUBLE_EQ(s.rigids[1].radius, 0.002);
}

TEST(SceneReaderTest, MovingRigid) {
  const SceneSpec s = ParseScene(
      With(WithRigids(), "radius_mm = 4.0",
           "radius_mm = 4.0\ndisplacement_mm = [0.0, -8.0, 0.0]\namplitude = \"smooth_step\"\n"
           "start_s = 0.002\nend_s = 0.008"),
      kSource);
  const RigidSpec& die = s.rigids[1];
  EXPECT_DOUBLE_EQ(die.displacement[0], 0.0);
  EXPECT_DOUBLE_EQ(die.displacement[1], -8.0e-3);
  EXPECT_EQ(die.amplitude.shape, AmplitudeShape::kSmoothStep);
  EXPECT_DOUBLE_EQ(die.amplitude.t_start, 0.002);
  EXPECT_DOUBLE_EQ(die.amplitude.t_end, 0.008);
}

TEST(SceneReaderTest, RigidMotionKeysAreChecked) {
  const std::string moving =
      With(WithRigids(), "radius_mm = 4.0", "radius_mm = 4.0\ndisplacement_m = [0.0, -0.008, 0.0]");
  ExpectMentions(ErrorOf(moving), {"[[rigid]] #2 'die'", "missing key 'amplitude'",
                                   "non-zero 'displacement_m'", "\"linear\", \"smooth_step\""});
  ExpectMentions(
      ErrorOf(With(moving, "]\n\n[[contact]]", "]\namplitude = \"linear\"\n\n[[contact]]")),
      {"[[rigid]] #2 'die'", "missing key 'end_s'", "> start_s"});
  ExpectMentions(
      ErrorOf(With(moving, "]\n\n[[contact]]", "]\namplitude = \"constant\"\n\n[[contact]]")),
      {"key 'amplitude' = \"constant\"", "must be one of \"linear\", \"smooth_step\""});
  ExpectMentions(ErrorOf(With(WithRigids(), "radius_mm = 4.0", "radius_mm = 4.0\nend_s = 0.1")),
                 {"[[rigid]] #2 'die'", "key 'end_s' = 0.1", "only allowed with key 'amplitude'"});
}

TEST(SceneReaderTest, UnknownRigidShape) {
  const std::string m = ErrorOf(With(WithRigids(), "shape = \"cylinder\"", "shape = \"cone\""));
  ExpectMentions(m, {"[[rigid]] #2 'die'", "key 'shape' = \"cone\"",
                     "must be one of \"plane\", \"cylinder\""});
  ExpectMentions(ErrorOf(Without(WithRigids(), "shape = \"plane\"")),
                 {"[[rigid]] #1 'floor'", "missing key 'shape'", "\"plane\", \"cylinder\""});
}

TEST(SceneReaderTest, RadiusOnAPlane) {
  const std::string m = ErrorOf(
      With(WithRigids(), "normal = [0.0, 2.0, 0.0]", "normal = [0.0, 2.0, 0.0]\nradius_mm = 1"));
  ExpectMentions(
      m, {"[[rigid]] #1 'floor'", "key 'radius_mm' = 1", "only allowed with shape = \"cylinder\"",
          "a plane has 'point_mm' or 'point_m' "
          "and 'normal'"});
  // And a plane key on a cylinder.
  ExpectMentions(
      ErrorOf(With(WithRigids(), "radius_mm = 4.0", "radius_mm = 4.0\nnormal = [1, 0, 0]")),
      {"[[rigid]] #2 'die'", "key 'normal' = [1, 0, 0]", "only allowed with shape = \"plane\""});
}

TEST(SceneReaderTest, NonPositiveCylinderRadius) {
  const std::string m = ErrorOf(With(WithRigids(), "radius_mm = 4.0", "radius_mm = 0.0"));
  EXPECT_THAT(m, HasSubstr("scenes/test.toml: [[rigid]] #2 'die': key 'radius_mm' = 0.0: must be "
                           "> 0 and at most 10 m (radius of the cylinder)"));
  ExpectMentions(ErrorOf(With(WithRigids(), "radius_mm = 4.0", "radius_mm = 4e4")),
                 {"key 'radius_mm' = 4e4", "at most 10 m"});
  ExpectMentions(ErrorOf(Without(WithRigids(), "radius_mm = 4.0")),
                 {"[[rigid]] #2 'die'", "missing key 'radius_mm' or 'radius_m'"});
}

TEST(SceneReaderTest, ZeroPlaneNormal) {
  const std::string m =
      ErrorOf(With(WithRigids(), "normal = [0.0, 2.0, 0.0]", "normal = [0.0, 0.0, 0.0]"));
  ExpectMentions(m, {"[[rigid]] #1 'floor'", "key 'normal' = [0.0, 0.0, 0.0]", "non-zero vector"});
}

TEST(SceneReaderTest, DuplicateRigidName) {
  const std::string m = ErrorOf(With(WithRigids(), "name = \"die\"", "name = \"floor\""));
  ExpectMentions(m,
                 {"[[rigid]] #2 'floor'", "key 'name' = \"floor\"", "also [[rigid]] #1", "unique"});
  ExpectMentions(ErrorOf(With(WithRigids(), "name = \"die\"", "name = \"the die\"")),
                 {"key 'name' = \"the die\"", "[A-Za-z0-9_]+"});
}

TEST(SceneReaderTest, ContactWithDefaults) {
  const SceneSpec s = ParseScene(WithRigids(), kSource);
  ASSERT_EQ(s.contacts.size(), 1u);
  const ContactSpec& c = s.contacts[0];
  EXPECT_EQ(c.chain, "yarn");
  EXPECT_EQ(c.rigid, "die");
  EXPECT_EQ(c.variant, ContactSpec::Variant::kSegment);
  EXPECT_DOUBLE_EQ(c.fibre_radius, 2.5e-4);
  EXPECT_DOUBLE_EQ(c.friction, 0.0);
  EXPECT_DOUBLE_EQ(c.penalty_factor, 1.0);
  EXPECT_DOUBLE_EQ(c.stick_factor, 1.0);
}

TEST(SceneReaderTest, ContactWithAllKeys) {
  const SceneSpec s = ParseScene(WithRigids() + R"(
[[contact]]
chain = "yarn"
rigid = "floor"
variant = "node"
fibre_radius_m = 3.0e-4
friction = 0.3
penalty_factor = 10
stick_factor = 0.5
)",
                                 kSource);
  ASSERT_EQ(s.contacts.size(), 2u);
  const ContactSpec& c = s.contacts[1];
  EXPECT_EQ(c.chain, "yarn");
  EXPECT_EQ(c.rigid, "floor");
  EXPECT_EQ(c.variant, ContactSpec::Variant::kNode);
  EXPECT_DOUBLE_EQ(c.fibre_radius, 3.0e-4);
  EXPECT_DOUBLE_EQ(c.friction, 0.3);
  EXPECT_DOUBLE_EQ(c.penalty_factor, 10.0);
  EXPECT_DOUBLE_EQ(c.stick_factor, 0.5);
}

TEST(SceneReaderTest, ContactOnUnknownChain) {
  const std::string m =
      ErrorOf(With(WithRigids(), "chain = \"yarn\"\nrigid", "chain = \"yran\"\nrigid"));
  ExpectMentions(
      m, {"[[contact]] #1", "key 'chain' = \"yran\"", "must name a defined chain", "\"yarn\""});
}

TEST(SceneReaderTest, ContactWithUnknownRigid) {
  const std::string m = ErrorOf(With(WithRigids(), "rigid = \"die\"", "rigid = \"dye\""));
  ExpectMentions(m, {"[[contact]] #1", "key 'rigid' = \"dye\"", "must name a defined rigid",
                     "\"floor\", \"die\""});
  // No [[rigid]] at all.
  ExpectMentions(ErrorOf(std::string(kBase) + "\n[[contact]]\nchain = \"yarn\"\nrigid = \"die\"\n"
                                              "fibre_radius_mm = 0.25\n"),
                 {"[[contact]] #1", "key 'rigid' = \"die\"", "no [[rigid]] is defined"});
}

TEST(SceneReaderTest, ContactRanges) {
  ExpectMentions(ErrorOf(With(WithRigids(), "fibre_radius_mm = 0.25",
                              "fibre_radius_mm = 0.25\nfriction = -0.1")),
                 {"[[contact]] #1", "key 'friction' = -0.1", "must be in 0 .. 10", "friction"});
  ExpectMentions(ErrorOf(With(WithRigids(), "fibre_radius_mm = 0.25",
                              "fibre_radius_mm = 0.25\nfriction = 1e10")),
                 {"key 'friction' = 1e10", "must be in 0 .. 10"});
  ExpectMentions(ErrorOf(With(WithRigids(), "fibre_radius_mm = 0.25",
                              "fibre_radius_mm = 0.25\nfriction = inf")),
                 {"key 'friction' = inf", "finite"});
  ExpectMentions(ErrorOf(With(WithRigids(), "fibre_radius_mm = 0.25",
                              "fibre_radius_mm = 0.25\npenalty_factor = 0")),
                 {"key 'penalty_factor' = 0", "must be in (0, 1e6]"});
  ExpectMentions(ErrorOf(With(WithRigids(), "fibre_radius_mm = 0.25",
                              "fibre_radius_mm = 0.25\npenalty_factor = 1e7")),
                 {"key 'penalty_factor' = 1e7", "must be in (0, 1e6]"});
  ExpectMentions(ErrorOf(With(WithRigids(), "fibre_radius_mm = 0.25",
                              "fibre_radius_mm = 0.25\nstick_factor = -1.0")),
                 {"key 'stick_factor' = -1.0", "must be in (0, 1e6]"});
}

TEST(SceneReaderTest, PlausibleRangesOfRigidSurfaces) {
  const std::string point = "entries must be in -1e3 .. 1e3 m";
  const std::string direction = "must be a non-zero vector of length 1e-6 .. 1e6";
  ExpectSceneRanges(
      WithRigids(),
      {
          {"point_mm = [0.0, -5.0, 0.0]", "point_mm", "[0.0, -1.001e6, 0.0]", "[0.0, -1.0e6, 0.0]",
           point + " (a point of the plane"},
          {"normal = [0.0, 2.0, 0.0]", "normal", "[0.0, 1.001e6, 0.0]", "[0.0, 1.0e6, 0.0]",
           direction + " (normal of the plane"},
          {"normal = [0.0, 2.0, 0.0]", "normal", "[0.0, 0.999e-6, 0.0]", "[0.0, 1.001e-6, 0.0]",
           direction},
          {"axis_start_mm = [50.0, 10.0, -5.0]", "axis_start_mm", "[50.0, 10.0, -1.001e6]",
           "[50.0, 10.0, -1.0e6]", point + " (start point of the axis"},
          {"axis_end_mm = [50.0, 10.0, 5.0]", "axis_end_mm", "[50.0, 10.0, 1.001e6]",
           "[50.0, 10.0, 1.0e6]", point + " (end point of the axis"},
      });
  const std::string moving = With(WithRigids(), "radius_mm = 4.0",
                                  "radius_mm = 4.0\ndisplacement_mm = [0.0, -8.0, 0.0]\n"
                                  "amplitude = \"linear\"\nend_s = 0.01");
  ExpectSceneRanges(
      moving, {
                  {"displacement_mm = [0.0, -8.0, 0.0]", "displacement_mm", "[0.0, -1.001e6, 0.0]",
                   "[0.0, -1.0e6, 0.0]", "|u| must be in 0 .. 1e3 m (final displacement"},
                  {"end_s = 0.01", "end_s", "1.001e6", "1.0e6", "must be in (start_s, 1e6] s"},
              });
}

TEST(SceneReaderTest, NonPositiveFibreRadius) {
  const std::string m =
      ErrorOf(With(WithRigids(), "fibre_radius_mm = 0.25", "fibre_radius_mm = -0.25"));
  EXPECT_THAT(m, HasSubstr("scenes/test.toml: [[contact]] #1: key 'fibre_radius_mm' = -0.25: "
                           "must be > 0 and at most 0.1 m (radius of the fibre)"));
  ExpectMentions(ErrorOf(With(WithRigids(), "fibre_radius_mm = 0.25", "fibre_radius_mm = 1e6")),
                 {"key 'fibre_radius_mm' = 1e6", "at most 0.1 m"});
  ExpectMentions(ErrorOf(Without(WithRigids(), "fibre_radius_mm = 0.25")),
                 {"[[contact]] #1", "missing key 'fibre_radius_mm' or 'fibre_radius_m'"});
}

TEST(SceneReaderTest, BadContactVariant) {
  const std::string m = ErrorOf(
      With(WithRigids(), "fibre_radius_mm = 0.25", "fibre_radius_mm = 0.25\nvariant = \"edge\""));
  ExpectMentions(
      m, {"[[contact]] #1", "key 'variant' = \"edge\"", "must be one of \"segment\", \"node\""});
}

TEST(SceneReaderTest, DuplicateContact) {
  const std::string m = ErrorOf(
      WithRigids() + "\n[[contact]]\nchain = \"yarn\"\nrigid = \"die\"\nfibre_radius_mm = 0.3\n");
  ExpectMentions(m, {"[[contact]] #2", "key 'rigid' = \"die\"", "duplicate contact",
                     "[[contact]] #1", "(chain, rigid) pair"});
}

TEST(SceneReaderTest, RigidAndContactAreListedTables) {
  const std::string m = ErrorOf(std::string(kBase) + "\n[[rigids]]\nname = \"x\"\n");
  ExpectMentions(m,
                 {"unknown table [[rigids]]", "did you mean 'rigid'?", "[[rigid]]", "[[contact]]"});
}

// --- files ------------------------------------------------------------------------------------

TEST(SceneReaderTest, MissingFileNamesThePath) {
  const std::string path = "/nonexistent/dir/scene_reader_test.toml";
  try {
    ReadScene(path);
    FAIL() << "no Error thrown";
  } catch (const Error& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr(path));
    EXPECT_THAT(std::string(e.what()), HasSubstr("cannot open"));
  }
}

TEST(SceneReaderTest, ReadsAFile) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "stitchsim_scene_reader_test.toml";
  {
    std::ofstream out(path);
    out << kBase;
  }
  const SceneSpec s = ReadScene(path.string());
  EXPECT_EQ(s.source, path.string());
  EXPECT_EQ(s.name, "string_table_5_5");
  std::filesystem::remove(path);

  // Errors in a file name the file.
  {
    std::ofstream out(path);
    out << With(kBase, "elements = 100", "elements = 0");
  }
  try {
    ReadScene(path.string());
    ADD_FAILURE() << "no Error thrown";
  } catch (const Error& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr(path.string() + ": [[chain]] #1 'yarn'"));
  }
  std::filesystem::remove(path);
}

// The plausible ranges refuse none of the shipped inputs.
TEST(SceneReaderTest, EveryShippedSceneAndFoamFileReads) {
  int scenes = 0, foams = 0;
  for (const auto& e : std::filesystem::directory_iterator(DataPath("scenes")))
    if (e.path().extension() == ".toml") {
      EXPECT_NO_THROW(ReadScene(e.path().string())) << e.path();
      ++scenes;
    }
  for (const auto& e : std::filesystem::directory_iterator(DataPath("foam")))
    if (e.path().extension() == ".toml") {
      EXPECT_NO_THROW(ReadFoamMaterial(e.path().string())) << e.path();
      ++foams;
    }
  EXPECT_GE(scenes, 5);
  EXPECT_GE(foams, 2);
}

TEST(SceneReaderContactDamping, DefaultAndRange) {
  const std::string base = R"(
[scene]
name = "d"
[[chain]]
name = "yarn"
start_mm = [0.0, 1.0, 0.0]
end_mm = [10.0, 1.0, 0.0]
elements = 4
area_mm2 = 0.785
youngs_modulus_gpa = 3.0
density_kg_m3 = 1153.0
[[rigid]]
name = "floor"
shape = "plane"
point_mm = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]
[[contact]]
chain = "yarn"
rigid = "floor"
fibre_radius_mm = 0.5
)";
  EXPECT_DOUBLE_EQ(
      ParseScene(base + "[solver]\nduration_s = 1.0\n", "d.toml").contacts[0].damping_ratio, 0.2);
  try {
    ParseScene(base + "damping_ratio = 1.5\n[solver]\nduration_s = 1.0\n", "d.toml");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("d.toml"), std::string::npos) << m;
    EXPECT_NE(m.find("damping_ratio"), std::string::npos) << m;
    EXPECT_NE(m.find("< 1"), std::string::npos) << m;
  }
}

const char* kTwoFibres = R"(
[scene]
name = "f"
[[chain]]
name = "a"
start_mm = [0.0, 0.0, 0.0]
end_mm = [4.0, 0.0, 0.0]
elements = 10
area_mm2 = 0.0314
youngs_modulus_gpa = 3.0
density_kg_m3 = 1153.0
[[chain]]
name = "b"
start_mm = [0.0, 0.2, 0.0]
end_mm = [4.0, 0.2, 0.0]
elements = 10
area_mm2 = 0.0314
youngs_modulus_gpa = 3.0
density_kg_m3 = 1153.0
[solver]
duration_s = 1.0
)";

TEST(SceneReaderFibreContact, ReadsTheChainsAndDefaults) {
  const SceneSpec s = ParseScene(std::string(kTwoFibres) +
                                     "[[fibre_contact]]\nchains = [\"a\", \"b\"]\n"
                                     "fibre_radius_mm = 0.1\nfriction = 0.3\n",
                                 "f.toml");
  ASSERT_EQ(s.fibre_contacts.size(), 1u);
  EXPECT_EQ(s.fibre_contacts[0].chains.size(), 2u);
  EXPECT_DOUBLE_EQ(s.fibre_contacts[0].fibre_radius, 1e-4);
  EXPECT_DOUBLE_EQ(s.fibre_contacts[0].penalty_factor, 0.1);
}

TEST(SceneReaderFibreContact, UnknownChainIsAnError) {
  try {
    ParseScene(std::string(kTwoFibres) +
                   "[[fibre_contact]]\nchains = [\"a\", \"c\"]\nfibre_radius_mm = 0.1\n",
               "f.toml");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("f.toml"), std::string::npos) << m;
    EXPECT_NE(m.find("chains"), std::string::npos) << m;
    EXPECT_NE(m.find("\"c\""), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace stitchsim::scene_test
