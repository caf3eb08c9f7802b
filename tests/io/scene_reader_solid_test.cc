// Scene reader: the [[axisym_solid]] table (io/scene_reader_solid.cc).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "core/base/error.h"
#include "core/materials/crushable_foam.h"
#include "core/model/model.h"
#include "core/model/scene.h"
#include "io/scene_reader.h"
#include "tests/io/scene_test_util.h"
#include "verification/suite.h"

namespace stitchsim::scene_test {
namespace {

// A disc of the elastic kind (no material file needed) with the minimum of other tables.
constexpr char kDisc[] = R"([scene]
name = "disc"

[[axisym_solid]]
name = "disc"
r_outer_mm = 10.0
height_mm = 5.0
elements_r = 4
elements_z = 2
youngs_modulus_mpa = 75.0
poisson_ratio = 0.0
density_kg_m3 = 52.0

[solver]
duration_s = 1.0e-3
)";

TEST(SceneReaderSolid, ReadsAnElasticDiscAndBuildsIt) {
  const SceneSpec s = ParseScene(kDisc, kSource);
  ASSERT_EQ(s.solids.size(), 1u);
  EXPECT_DOUBLE_EQ(s.solids[0].mesh.r_outer, 10e-3);
  EXPECT_DOUBLE_EQ(s.solids[0].mesh.height, 5e-3);
  EXPECT_EQ(s.solids[0].material->name(), "linear elastic");
  const Model m = BuildModel(s);
  ASSERT_EQ(m.axisym.size(), 1u);
  EXPECT_EQ(m.axisym[0].num_elements(), 8);
  EXPECT_EQ(m.NodeSet("disc.top").size(), 5u);
  EXPECT_EQ(m.NodeSet("disc.axis").size(), 3u);
}

TEST(SceneReaderSolid, TheDataSceneReadsItsFoamFile) {
  const SceneSpec s = ReadScene(DataPath("scenes/disc_compression_51wf.toml"));
  ASSERT_EQ(s.solids.size(), 1u);
  EXPECT_EQ(s.solids[0].material->name(), "crushable foam");
  EXPECT_NE(s.solids[0].material_source.find("rohacell_51wf.toml"), std::string::npos);
  EXPECT_FALSE(s.solids[0].settings.delete_inverted);  // 51 WF has no damage
}

TEST(SceneReaderSolid, DamageOnlyWhereTheFoamHasIt) {
  // 71 RIST has damage: inverted elements are then deleted; damage = "off" drops it.
  const std::string rist = DataPath("foam/rohacell_71rist.toml");
  std::string text = With(kDisc,
                          "youngs_modulus_mpa = 75.0\npoisson_ratio = 0.0\n"
                          "density_kg_m3 = 52.0\n",
                          "material_file = \"" + rist + "\"\n");
  SceneSpec s = ParseScene(text, kSource);
  EXPECT_TRUE(s.solids[0].settings.delete_inverted);
  EXPECT_EQ(s.solids[0].material->num_state(), 8);
  const SceneSpec off =
      ParseScene(With(text, "material_file", "damage = \"off\"\nmaterial_file"), kSource);
  EXPECT_FALSE(off.solids[0].settings.delete_inverted);
  EXPECT_EQ(off.solids[0].material->num_state(), 4);
}

TEST(SceneReaderSolid, BadInputNamesTheKeyValueAndWhatIsAllowed) {
  ExpectMentions(ErrorOf(With(kDisc, "r_outer_mm = 10.0", "r_outer_mm = -1.0")),
                 {kSource, "[[axisym_solid]]", "r_outer_mm", "-1.0", "inner radius"});
  ExpectMentions(ErrorOf(With(kDisc, "elements_z = 2", "elements_z = 0")),
                 {"elements_z", "must be in 1 .. 1e4"});
  ExpectMentions(ErrorOf(With(kDisc, "elements_z = 2", "elements_z = 2\ngrading_r = 0.5")),
                 {"grading_r", "0.5", "must be in 1 .. 1e4"});
  ExpectMentions(ErrorOf(With(kDisc, "poisson_ratio = 0.0", "poisson_ratio = 0.5")),
                 {"key 'poisson_ratio' = 0.5", "Poisson", "must be in (-1, 0.5)"});
  ExpectMentions(ErrorOf(With(kDisc, "youngs_modulus_mpa = 75.0",
                              "youngs_modulus_mpa = 75.0\nmaterial_file = \"x.toml\"")),
                 {"material_file", "not both"});
  ExpectMentions(ErrorOf(With(kDisc,
                              "youngs_modulus_mpa = 75.0\npoisson_ratio = 0.0\n"
                              "density_kg_m3 = 52.0\n",
                              "material_file = \"nope.toml\"\n")),
                 {"material_file", "nope.toml", "cannot open"});
  ExpectMentions(ErrorOf(With(kDisc, "elements_z = 2", "elements_z = 2\ndamage = \"on\"")),
                 {"damage", "foam material_file only"});
  ExpectMentions(ErrorOf(With(kDisc, "elements_z = 2", "elements_z = 2\nhourglass = \"x\"")),
                 {"hourglass", "stiffness", "viscous"});
  ExpectMentions(ErrorOf(With(kDisc, "[solver]",
                              "[[chain]]\nname = \"y\"\nstart_mm = [0.0, 0.0, "
                              "0.0]\nend_mm = [1.0, 0.0, 0.0]\nelements = 1\narea_mm2 = 1.0\n"
                              "youngs_modulus_gpa = 1.0\ndensity_kg_m3 = 1.0\n\n[solver]")),
                 {"[[chain]] and [[axisym_solid]] together"});
}

TEST(SceneReaderSolid, PlausibleRanges) {
  const std::string m = "must be > 0 and at most 1e3 m";
  ExpectSceneRanges(
      kDisc,
      {
          {"r_outer_mm = 10.0", "r_outer_mm", "1.001e6", "1.0e6",
           "must be > the inner radius and at most 1e3 m (outer radius)"},
          {"r_outer_mm = 10.0", "z_bottom_mm", "-1.001e6", "-1.0e6",
           "must be in -1e3 .. 1e3 m (axial position of the bottom)"},
          {"height_mm = 5.0", "height_mm", "1.001e6", "1.0e6", m + " (height)"},
          {"elements_r = 4", "elements_r", "10001", "10000", "must be in 1 .. 1e4"},
          {"elements_z = 2", "elements_z", "10001", "10000", "must be in 1 .. 1e4"},
          {"elements_z = 2", "grading_r", "10000.5", "10000.0", "must be in 1 .. 1e4"},
          {"elements_z = 2", "grading_z", "10000.5", "10000.0", "must be in 1 .. 1e4"},
          {"elements_z = 2", "grading_z", "0.999", "1.0", "must be in 1 .. 1e4"},
          {"youngs_modulus_mpa = 75.0", "youngs_modulus_mpa", "1.001e7", "1.0e7",
           "must be in 1 Pa .. 1e13 Pa (Young's modulus)"},
          {"youngs_modulus_mpa = 75.0", "youngs_modulus_mpa", "0.999e-6", "1.0e-6",
           "must be in 1 Pa .. 1e13 Pa"},
          {"poisson_ratio = 0.0", "poisson_ratio", "0.5", "0.4999", "must be in (-1, 0.5)"},
          {"poisson_ratio = 0.0", "poisson_ratio", "-1.0", "-0.9999", "must be in (-1, 0.5)"},
          {"density_kg_m3 = 52.0", "density_kg_m3", "1.001e5", "1.0e5",
           "must be in 1 .. 1e5 kg/m^3 (density)"},
          {"density_kg_m3 = 52.0", "density_kg_m3", "0.999", "1.0", "must be in 1 .. 1e5 kg/m^3"},
          {"density_kg_m3 = 52.0", "bulk_linear", "10.001", "10.0", "must be in 0 .. 10"},
          {"density_kg_m3 = 52.0", "bulk_quadratic", "10.001", "10.0", "must be in 0 .. 10"},
          {"density_kg_m3 = 52.0", "bulk_quadratic", "-0.001", "0.0", "must be in 0 .. 10"},
      });
  // The inner radius, below an outer radius of 1e3 m.
  ExpectSceneRanges(With(kDisc, "r_outer_mm = 10.0", "r_outer_mm = 1.0e6"),
                    {{"r_outer_mm = 1.0e6", "r_inner_mm", "1.001e6", "0.999e6",
                      "must be in 0 .. 1e3 m (inner radius"}});
}

}  // namespace
}  // namespace stitchsim::scene_test

namespace stitchsim::scene_test {
namespace {

// kDisc with a needle above it, driven down at 5 m/s, and contact on every disc node.
std::string WithNeedle(const std::string& needle_keys) {
  return With(kDisc, "[solver]",
              "[[rigid]]\nname = \"needle\"\nshape = \"needle\"\n" + needle_keys +
                  "\n[[contact]]\nnode_set = \"disc.all\"\nrigid = \"needle\"\nfriction = "
                  "0.3\n\n[solver]");
}
constexpr char kCone[] =
    "tip = \"cone\"\nradius_mm = 1.5\ntip_length_mm = 6.0\ntip_y_mm = 5.5\nlength_mm = 20.0\n"
    "velocity_m_s = [0.0, -5.0, 0.0]\nramp_s = 4.0e-5\n";

TEST(SceneReaderNeedle, ReadsANeedleItsMotionAndANodeSetContact) {
  const SceneSpec s = ParseScene(WithNeedle(kCone), kSource);
  ASSERT_EQ(s.rigids.size(), 1u);
  const RigidSpec& r = s.rigids[0];
  EXPECT_EQ(r.shape, RigidSpec::Shape::kNeedle);
  EXPECT_EQ(r.needle.tip, NeedleProfile::Tip::kCone);
  EXPECT_DOUBLE_EQ(r.needle.radius, 1.5e-3);
  EXPECT_DOUBLE_EQ(r.needle.tip_length, 6e-3);
  EXPECT_DOUBLE_EQ(r.needle.tip_y, 5.5e-3);
  // Constant speed with a smooth start: D = v t_s / 2 over [0, t_s], then v for ever.
  EXPECT_EQ(r.amplitude.shape, AmplitudeShape::kSpeedRamp);
  EXPECT_DOUBLE_EQ(r.displacement[1], -0.5 * 5.0 * 4e-5);
  const double t = 1e-3;  // well after the start: travelled v (t - t_s / 2)
  EXPECT_NEAR(r.displacement[1] * r.amplitude.Value(t), -5.0 * (t - 2e-5), 1e-15);
  ASSERT_EQ(s.contacts.size(), 1u);
  EXPECT_EQ(s.contacts[0].node_set, "disc.all");
  EXPECT_DOUBLE_EQ(s.contacts[0].penalty_factor, 0.1);
  const Model m = BuildModel(s);
  EXPECT_EQ(m.contributors.size(), 1u);
  EXPECT_EQ(m.rigids.size(), 1u);
}

TEST(SceneReaderNeedle, PlausibleRanges) {
  const std::string m = "must be > 0 and at most ";
  ExpectSceneRanges(
      WithNeedle(kCone),
      {
          {"velocity_m_s = [0.0, -5.0, 0.0]", "velocity_m_s", "[0.0, -1.001e4, 0.0]",
           "[0.0, -1.0e4, 0.0]", "|v| must be in (0, 1e4] m/s"},
          {"ramp_s = 4.0e-5", "ramp_s", "1.001e6", "1.0e6", m + "1e6 s"},
          {"tip_length_mm = 6.0", "tip_length_mm", "1.001e6", "1.0e6", m + "1e3 m"},
          {"ramp_s = 4.0e-5", "fillet_mm", "1.001e4", "1.0e4", m + "10 m (radius of the fillet"},
          {"ramp_s = 4.0e-5", "tip_radius_mm", "1.001e4", "1.0e4",
           m + "10 m (radius of the rounded apex"},
          {"tip_y_mm = 5.5", "tip_y_mm", "-1.001e6", "-1.0e6", "must be in -1e3 .. 1e3 m"},
          {"length_mm = 20.0", "length_mm", "1.001e6", "1.0e6",
           m + "1e3 m (length of the needle from its tip)"},
      });
}

TEST(SceneReaderNeedle, BadNeedleInputIsRefusedWithTheReason) {
  ExpectMentions(ErrorOf(WithNeedle(With(kCone, "radius_mm = 1.5", "radius_mm = 0.0"))),
                 {"[[rigid]]", "radius_mm", "> 0"});
  ExpectMentions(ErrorOf(WithNeedle(With(kCone, "tip_length_mm = 6.0", "tip_length_mm = -1.0"))),
                 {"tip_length_mm", "> 0"});
  ExpectMentions(ErrorOf(WithNeedle(With(kCone, "ramp_s = 4.0e-5", "ramp_s = 0.0"))),
                 {"ramp_s", "> 0"});
  ExpectMentions(ErrorOf(WithNeedle(With(kCone, "[0.0, -5.0, 0.0]", "[0.0, 0.0, 0.0]"))),
                 {"velocity_m_s", "non-zero"});
  ExpectMentions(ErrorOf(WithNeedle(With(kCone, "tip = \"cone\"", "tip = \"blunt\""))),
                 {"tip_length_mm", "blunt"});
  ExpectMentions(ErrorOf(WithNeedle(With(kCone, "ramp_s = 4.0e-5",
                                         "ramp_s = 4.0e-5\n"
                                         "amplitude = \"linear\""))),
                 {"amplitude", "velocity_m_s"});
  // A needle that starts inside the disc (tip 1 mm below its top): refused when the model is
  // built (the reader does not place nodes).
  try {
    BuildModel(ParseScene(WithNeedle(With(kCone, "tip_y_mm = 5.5", "tip_y_mm = 4.0")), kSource));
    ADD_FAILURE() << "no error for a needle starting inside";
  } catch (const Error& e) {
    ExpectMentions(e.what(), {kSource, "[[contact]]", "disc.all", "inside"});
  }
  // A needle as wide as the disc, and a predrilled hole as wide as the needle.
  for (const auto& [from, to, what] :
       {std::tuple{"radius_mm = 1.5", "radius_mm = 10.0", "outer radius"},
        std::tuple{"tip = \"cone\"", "tip = \"cone\"", "predrilled hole"}}) {
    std::string text = WithNeedle(With(kCone, from, to));
    if (std::string(what) == "predrilled hole")
      text = With(text, "r_outer_mm = 10.0", "r_inner_mm = 1.5\nr_outer_mm = 10.0");
    try {
      BuildModel(ParseScene(text, kSource));
      ADD_FAILURE() << "no error for " << what;
    } catch (const Error& e) {
      ExpectMentions(e.what(), {kSource, "[[contact]]", what});
    }
  }
  // A contact on a node set names no chain and takes no yarn keys.
  ExpectMentions(ErrorOf(With(WithNeedle(kCone), "friction = 0.3",
                              "friction = 0.3\nvariant = "
                              "\"node\"")),
                 {"variant", "node-to-surface"});
}

}  // namespace
}  // namespace stitchsim::scene_test
