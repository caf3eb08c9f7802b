// Scene reader: the [[solid]] (3D hexahedra) and [[surface_contact]] tables
// (io/scene_reader_solid.cc, io/scene_reader_contact.cc).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/base/error.h"
#include "core/contact/surface.h"
#include "core/model/model.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "io/scene_reader.h"
#include "tests/io/scene_test_util.h"

namespace stitchsim::scene_test {
namespace {

// A yarn over an elastic block, a block with a hole and a tube.
constexpr char kHex[] = R"([scene]
name = "hex"

[[chain]]
name = "yarn"
start_mm = [0.0, 0.5, 1.2]
end_mm = [2.0, 0.5, 1.2]
elements = 4
area_mm2 = 0.1257
youngs_modulus_gpa = 3.0
density_kg_m3 = 1153.0

[[solid]]
name = "block"
shape = "block"
origin_mm = [0.0, 0.0, 0.0]
size_mm = [2.0, 1.0, 1.0]
elements_x = 4
elements_y = 2
elements_z = 2
grading_z = 2.0
small_z = "max"
youngs_modulus_mpa = 100.0
poisson_ratio = 0.3
density_kg_m3 = 100.0

[[solid]]
name = "holed"
shape = "hole_block"
half_width_mm = 5.0
hole_radius_mm = 1.5
z_bottom_mm = -30.0
height_mm = 30.0
elements_around = 4
elements_radial = 3
elements_z = 5
symmetry = "quarter"
integration = "full"
youngs_modulus_mpa = 100.0
poisson_ratio = 0.3
density_kg_m3 = 100.0

[[solid]]
name = "tube"
shape = "tube"
r_inner_mm = 20.0
r_outer_mm = 25.0
z_bottom_mm = 10.0
height_mm = 2.0
elements_around = 36
elements_radial = 2
elements_z = 1
youngs_modulus_mpa = 100.0
poisson_ratio = 0.3
density_kg_m3 = 100.0

[[boundary]]
node_set = "block.zmin"
fix = ["x", "y", "z"]

[[surface_contact]]
chains = ["yarn"]
solid = "block"
yarn_radius_mm = 0.2
friction = 0.3

[solver]
duration_s = 1.0e-4
)";

// The error ParseScene gives for `text` with `from` replaced by `to` ("no error" if none).
std::string ParseError(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    ParseScene(text, kSource);
  } catch (const Error& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

TEST(SceneReaderHex, ReadsTheThreeShapesAndAYarnOnABlockAndBuildsThem) {
  const SceneSpec s = ParseScene(kHex, kSource);
  ASSERT_EQ(s.hex_solids.size(), 3u);
  EXPECT_EQ(s.hex_solids[0].shape, HexSolidSpec::Shape::kBlock);
  EXPECT_DOUBLE_EQ(s.hex_solids[0].block.x.hi, 2e-3);
  EXPECT_EQ(s.hex_solids[0].block.z.small_at, SmallAt::kMax);
  EXPECT_TRUE(s.hex_solids[1].hole_block.quarter);
  EXPECT_EQ(s.hex_solids[1].settings.integration, HexIntegration::kFull);
  EXPECT_EQ(s.hex_solids[2].tube.around, 36);
  ASSERT_EQ(s.surface_contacts.size(), 1u);
  EXPECT_DOUBLE_EQ(s.surface_contacts[0].yarn_radius, 0.2e-3);
  EXPECT_EQ(s.surface_contacts[0].samples_per_segment, 4);  // the capsule by default
  EXPECT_EQ(s.surface_contacts[0].passes, SurfaceContactSpec::Passes::kYarn);  // by default
  std::string both = kHex;
  both.insert(both.find("friction = 0.3"), "passes = \"both\"\n");
  EXPECT_EQ(ParseScene(both, kSource).surface_contacts[0].passes,
            SurfaceContactSpec::Passes::kBoth);
  const Model m = BuildModel(s);
  ASSERT_EQ(m.hex.size(), 3u);
  EXPECT_EQ(m.hex[0].num_elements(), 16);
  EXPECT_EQ(m.hex[1].num_elements(), 4 * 3 * 5);
  EXPECT_EQ(m.hex[2].num_elements(), 36 * 2);
  EXPECT_EQ(m.NodeSet("block.zmin").size(), 15u);
  EXPECT_EQ(m.NodeSet("holed.hole").size(), 5u * 6u);
  EXPECT_EQ(m.NodeSet("tube.outer").size(), 36u * 2u);
  ASSERT_EQ(m.contributors.size(), 1u);
  EXPECT_NE(dynamic_cast<const SurfaceContact*>(m.contributors[0].get()), nullptr);
}

TEST(SceneReaderHex, ReadsAQuarterCylinder) {
  constexpr char kDisc[] = R"([scene]
name = "disc"

[[solid]]
name = "disc"
shape = "quarter_cylinder"
radius_mm = 10.0
height_mm = 10.0
core_fraction = 0.4
elements_around = 6
elements_radial = 4
elements_z = 5
youngs_modulus_mpa = 100.0
poisson_ratio = 0.0
density_kg_m3 = 52.0

[solver]
duration_s = 1.0e-3
)";
  const SceneSpec s = ParseScene(kDisc, kSource);
  ASSERT_EQ(s.hex_solids.size(), 1u);
  EXPECT_EQ(s.hex_solids[0].shape, HexSolidSpec::Shape::kQuarterCylinder);
  EXPECT_DOUBLE_EQ(s.hex_solids[0].cylinder.core_fraction, 0.4);
  const Model m = BuildModel(s);
  EXPECT_EQ(m.hex[0].num_elements(), (3 * 3 + 6 * 4) * 5);
  EXPECT_EQ(m.NodeSet("disc.outer").size(), 7u * 6u);
  std::string odd = kDisc;
  odd.replace(odd.find("elements_around = 6"), 19, "elements_around = 5");
  try {
    ParseScene(odd, kSource);
    ADD_FAILURE() << "an odd elements_around was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("must be even"));
  }
}

TEST(SceneReaderHex, ReadsAQuarterCylinderWithARingAndANeedleAlongZ) {
  constexpr char kQuarter[] = R"([scene]
name = "quarter"

[[solid]]
name = "foam"
shape = "quarter_cylinder"
radius_mm = 20.0
height_mm = 30.0
elements_around = 4
ring_radius_mm = 1.5
elements_ring = 2
elements_radial = 3
grading_radial = 10.0
elements_z = 2
youngs_modulus_mpa = 100.0
poisson_ratio = 0.0
density_kg_m3 = 52.0

[[rigid]]
name = "needle"
shape = "needle"
axis = "z"
tip = "cone"
radius_mm = 1.5
tip_length_mm = 6.0
tip_z_mm = 30.5
length_mm = 60.0
velocity_m_s = [0.0, 0.0, -5.0]
ramp_s = 4.0e-5

[[contact]]
node_set = "foam.all"
rigid = "needle"

[solver]
duration_s = 1.0e-3
)";
  const SceneSpec s = ParseScene(kQuarter, kSource);
  ASSERT_EQ(s.hex_solids.size(), 1u);
  EXPECT_DOUBLE_EQ(s.hex_solids[0].cylinder.ring_radius, 1.5e-3);
  EXPECT_EQ(s.hex_solids[0].cylinder.elements_ring, 2);
  EXPECT_DOUBLE_EQ(s.hex_solids[0].cylinder.grading_radial, 10.0);
  ASSERT_EQ(s.rigids.size(), 1u);
  EXPECT_EQ(s.rigids[0].needle.axis, NeedleProfile::Axis::kZ);
  EXPECT_DOUBLE_EQ(s.rigids[0].needle.tip_y, 30.5e-3);
  const Model m = BuildModel(s);
  EXPECT_EQ(m.hex[0].num_elements(), (2 * 2 + 4 * (2 + 3)) * 2);
  auto error = [&](const std::string& from, const std::string& to) {
    return ParseError(kQuarter, from, to);
  };
  EXPECT_THAT(error("tip_z_mm = 30.5", "tip_y_mm = 30.5"),
              HasSubstr("the needle's axis is z: its lowest point is tip_z_mm"));
  EXPECT_THAT(error("axis = \"z\"\n", ""), HasSubstr("tip_z_mm"));
  EXPECT_THAT(error("axis = \"z\"", "axis = \"x\""), HasSubstr("axis"));
  EXPECT_THAT(error("ring_radius_mm = 1.5", "ring_radius_mm = 20.0"),
              HasSubstr("below the radius"));
  EXPECT_THAT(error("ring_radius_mm = 1.5\n", ""), HasSubstr("only allowed with ring_radius_mm"));
}

TEST(SceneReaderHex, BadInputNamesTheKeyValueAndWhatIsAllowed) {
  auto error = [&](const std::string& from, const std::string& to) {
    return ParseError(kHex, from, to);
  };
  EXPECT_THAT(error("shape = \"block\"", "shape = \"sphere\""), HasSubstr("shape"));
  EXPECT_THAT(error("elements_around = 4", "elements_around = 3"),
              HasSubstr("must be even (the two sides of a quarter meet at its diagonal)"));
  EXPECT_THAT(error("hole_radius_mm = 1.5", "hole_radius_mm = 6.0"),
              HasSubstr("below the half width"));
  EXPECT_THAT(error("elements_z = 2\ngrading_z = 2.0\nsmall_z = \"max\"",
                    "elements_z = 3\ngrading_z = 2.0\nsmall_z = \"centre\""),
              HasSubstr("must be even when the smallest elements are at the centre"));
  // A key of another shape.
  EXPECT_THAT(error("grading_z = 2.0", "grading_z = 2.0\nhole_radius_mm = 1.0"),
              HasSubstr("hole_radius_mm"));
  EXPECT_THAT(error("solid = \"block\"", "solid = \"nope\""), HasSubstr("nope"));
  EXPECT_THAT(error("yarn_radius_mm = 0.2", "yarn_radius_mm = -0.2"), HasSubstr("yarn_radius_mm"));
  EXPECT_THAT(error("friction = 0.3", "friction = 0.3\nsamples_per_segment = 0"),
              HasSubstr("'samples_per_segment' = 0: must be an integer 1 .. 64"));
  EXPECT_THAT(error("friction = 0.3", "friction = 0.3\npasses = \"sideways\""),
              ::testing::AllOf(HasSubstr("passes"), HasSubstr("\"surface\"")));
  // The yarn starting inside the block.
  EXPECT_THAT(error("start_mm = [0.0, 0.5, 1.2]\nend_mm = [2.0, 0.5, 1.2]",
                    "start_mm = [0.0, 0.5, 1.1]\nend_mm = [2.0, 0.5, 1.1]"),
              HasSubstr("no error"));  // the reader does not build; BuildModel refuses it
  std::string inside = kHex;
  inside.replace(inside.find("[0.0, 0.5, 1.2]"), 15, "[0.0, 0.5, 1.1]");
  inside.replace(inside.find("[2.0, 0.5, 1.2]"), 15, "[2.0, 0.5, 1.1]");
  try {
    BuildModel(ParseScene(inside, kSource));
    ADD_FAILURE() << "a yarn inside the block was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("the yarn starts 0.1 mm inside the solid"));
  }
}

TEST(SceneReaderHex, ARigidPlatePressesAHexBlockThroughItsNodes) {
  // An elastic cube of 1 mm (nu = 0, E = 100 MPa, held laterally) on a frictionless floor, a
  // rigid plate on its top moved down 10 um in 1 ms (1000 transits of the cube's wave:
  // quasi-static): uniaxial strain, the rate-form elastic stress E |ln(1 - delta / H)| (the
  // Jaumann rate integrates to the log strain), 1.00503 N on the plate, less the contact's sink,
  // p h / (2 f E delta) = 0.25 % at penalty_factor 100 (the solid contact's estimate, h =
  // 0.5 mm).
  constexpr char kPlate[] = R"([scene]
name = "plate"

[[solid]]
name = "cube"
shape = "block"
origin_mm = [0.0, 0.0, 0.0]
size_mm = [1.0, 1.0, 1.0]
elements_x = 2
elements_y = 2
elements_z = 2
youngs_modulus_mpa = 100.0
poisson_ratio = 0.0
density_kg_m3 = 100.0

[[boundary]]
node_set = "cube.zmin"
fix = ["z"]

[[rigid]]
name = "plate"
shape = "plane"
point_mm = [0.0, 0.0, 1.0]
normal = [0.0, 0.0, -1.0]
displacement_mm = [0.0, 0.0, -0.01]
amplitude = "smooth_step"
start_s = 0.0
end_s = 1.0e-3

[[contact]]
node_set = "cube.zmax"
rigid = "plate"
penalty_factor = 100.0

[solver]
duration_s = 1.2e-3
)";
  const SceneSpec s = ParseScene(kPlate, kSource);
  Model m = BuildModel(s);
  m.Fix("cube.all", 0);  // no lateral motion is needed at nu = 0: hold x and y
  m.Fix("cube.all", 1);
  ExplicitSolver solver(m, s.solver);
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  const std::vector<std::string> names = m.contributors[0]->HistoryNames();
  const std::vector<double> values = m.contributors[0]->HistoryValues();
  double fz = 0.0;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i].find("rigid_fz") != std::string::npos) fz = values[i];
  const double expected = 100.0 * -std::log(1.0 - 0.01);  // E A = 100 N times the log strain
  EXPECT_LT(fz, expected);                                // the sink only lowers it
  EXPECT_GT(fz, expected * (1.0 - 2 * 0.0025));           // a bound: twice the sink estimate
  EXPECT_LT(r.ledger.relative_error(), 1e-2);
}

}  // namespace
}  // namespace stitchsim::scene_test
