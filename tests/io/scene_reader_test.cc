#include "io/scene_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/model.h"
#include "core/scene.h"

namespace stitchsim {
namespace {

using ::testing::HasSubstr;

constexpr char kSource[] = "scenes/test.toml";

// A valid scene using every table; tests modify it with With() / Without().
constexpr char kBase[] = R"([scene]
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
constexpr char kMinimal[] = R"([scene]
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
std::string With(std::string_view text, std::string_view from, std::string_view to) {
  std::string s(text);
  const std::size_t pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << "test bug: '" << from << "' not in the scene";
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

std::string Without(std::string_view text, std::string_view line) {
  return With(text, std::string(line) + "\n", "");
}

// The message of the Error that parsing text throws ("" and a failure if none is thrown).
std::string ErrorOf(const std::string& text) {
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
void ExpectMentions(const std::string& message, const std::vector<std::string>& parts) {
  EXPECT_THAT(message, HasSubstr(kSource));
  for (const std::string& p : parts) EXPECT_THAT(message, HasSubstr(p)) << "missing: " << p;
}

// --- valid scenes -----------------------------------------------------------------------------

TEST(SceneReaderTest, FullSceneInSiUnits) {
  const SceneSpec s = ParseScene(kBase, kSource);
  EXPECT_EQ(s.source, kSource);
  EXPECT_EQ(s.name, "string_table_5_5");
  EXPECT_EQ(s.description, "a yarn between two posts");

  ASSERT_EQ(s.chains.size(), 1u);
  const ChainSpec& c = s.chains[0];
  EXPECT_EQ(c.name, "yarn");
  EXPECT_DOUBLE_EQ(c.start[0], 0.0);
  EXPECT_DOUBLE_EQ(c.end[0], 0.1);  // 100 mm
  EXPECT_DOUBLE_EQ(c.end[1], 0.0);
  EXPECT_EQ(c.elements, 100);
  EXPECT_DOUBLE_EQ(c.material.area, 7.85e-7);           // 0.785 mm^2
  EXPECT_DOUBLE_EQ(c.material.youngs_modulus, 7.3e10);  // 73 GPa
  EXPECT_DOUBLE_EQ(c.material.density, 1153.0);
  EXPECT_DOUBLE_EQ(c.prestrain, 1.0e-3);

  ASSERT_EQ(s.boundaries.size(), 2u);
  EXPECT_EQ(s.boundaries[0].node_set, "yarn.start");
  EXPECT_EQ(s.boundaries[0].fixed, (std::array<bool, 3>{true, true, true}));
  EXPECT_EQ(s.boundaries[1].node_set, "yarn.end");
  EXPECT_EQ(s.boundaries[1].fixed, (std::array<bool, 3>{true, false, true}));

  ASSERT_EQ(s.prescribed.size(), 1u);
  const PrescribedSpec& p = s.prescribed[0];
  EXPECT_EQ(p.node_set, "yarn.end");
  EXPECT_EQ(p.dof, 1);
  EXPECT_DOUBLE_EQ(p.displacement, -12.16e-3);
  EXPECT_EQ(p.amplitude.shape, AmplitudeShape::kSmoothStep);
  EXPECT_DOUBLE_EQ(p.amplitude.t_start, 0.0);
  EXPECT_DOUBLE_EQ(p.amplitude.t_end, 0.1);

  ASSERT_EQ(s.loads.size(), 1u);
  EXPECT_EQ(s.loads[0].node_set, "yarn.end");
  EXPECT_DOUBLE_EQ(s.loads[0].force[0], 0.001);
  EXPECT_EQ(s.loads[0].amplitude.shape, AmplitudeShape::kConstant);

  ASSERT_EQ(s.initial.size(), 1u);
  const InitialFieldSpec& f = s.initial[0];
  EXPECT_EQ(f.quantity, InitialFieldSpec::Quantity::kDisplacement);
  EXPECT_EQ(f.shape, InitialFieldSpec::Shape::kSine);
  EXPECT_EQ(f.chain, "yarn");
  EXPECT_EQ(f.mode, 4);
  EXPECT_DOUBLE_EQ(f.direction[1], 1.0);
  EXPECT_DOUBLE_EQ(f.value, 1.0e-9);  // 1e-6 mm

  EXPECT_DOUBLE_EQ(s.gravity[1], -9.81);
  EXPECT_DOUBLE_EQ(s.damping_alpha, 0.5);

  EXPECT_DOUBLE_EQ(s.solver.duration, 0.01);
  EXPECT_DOUBLE_EQ(s.solver.safety_factor, 0.8);
  EXPECT_EQ(s.solver.dt_update_interval, 50);
  EXPECT_DOUBLE_EQ(s.solver.energy_guard, 0.02);
  EXPECT_DOUBLE_EQ(s.mass_scaling.factor, 2.0);
  EXPECT_DOUBLE_EQ(s.mass_scaling.target_dt, 1.0e-8);

  EXPECT_DOUBLE_EQ(s.output.history_interval, 1.0e-5);
  EXPECT_EQ(s.output.vtk_frames, 10);
  EXPECT_EQ(s.output.probes, (std::vector<std::string>{"yarn.12", "yarn.end"}));
}

TEST(SceneReaderTest, DefaultsApplied) {
  const SceneSpec s = ParseScene(kMinimal, kSource);
  const ExplicitSettings solver_defaults;
  const OutputSpec output_defaults;
  EXPECT_EQ(s.description, "");
  ASSERT_EQ(s.chains.size(), 1u);
  EXPECT_DOUBLE_EQ(s.chains[0].end[0], 1.0);  // integers accepted as numbers
  EXPECT_DOUBLE_EQ(s.chains[0].material.area, 1e-6);
  EXPECT_DOUBLE_EQ(s.chains[0].material.youngs_modulus, 1e9);  // Pa variant
  EXPECT_DOUBLE_EQ(s.chains[0].prestrain, 0.0);
  EXPECT_TRUE(s.boundaries.empty());
  EXPECT_TRUE(s.prescribed.empty());
  EXPECT_TRUE(s.loads.empty());
  EXPECT_TRUE(s.initial.empty());
  EXPECT_EQ(s.gravity, (Vec3{0.0, 0.0, 0.0}));
  EXPECT_DOUBLE_EQ(s.damping_alpha, 0.0);
  EXPECT_DOUBLE_EQ(s.solver.duration, 1e-3);
  EXPECT_DOUBLE_EQ(s.solver.safety_factor, 0.9);
  EXPECT_EQ(s.solver.dt_update_interval, solver_defaults.dt_update_interval);
  EXPECT_DOUBLE_EQ(s.solver.energy_guard, solver_defaults.energy_guard);
  EXPECT_DOUBLE_EQ(s.mass_scaling.factor, 1.0);
  EXPECT_DOUBLE_EQ(s.mass_scaling.target_dt, 0.0);
  EXPECT_DOUBLE_EQ(s.output.history_interval, 0.0);
  EXPECT_EQ(s.output.vtk_frames, output_defaults.vtk_frames);
  EXPECT_TRUE(s.output.probes.empty());
}

TEST(SceneReaderTest, MegapascalAndPascalModulus) {
  SceneSpec s =
      ParseScene(With(kBase, "youngs_modulus_gpa = 73.0", "youngs_modulus_mpa = 73000.0"), kSource);
  EXPECT_DOUBLE_EQ(s.chains[0].material.youngs_modulus, 7.3e10);
  s = ParseScene(With(kBase, "youngs_modulus_gpa = 73.0", "youngs_modulus_pa = 7.3e10"), kSource);
  EXPECT_DOUBLE_EQ(s.chains[0].material.youngs_modulus, 7.3e10);
}

TEST(SceneReaderTest, MetreVariants) {
  std::string text = With(kBase, "end_mm = [100.0, 0.0, 0.0]", "end_m = [0.25, 0.5, 0]");
  text = With(text, "area_mm2 = 0.785", "area_m2 = 2.0e-6");
  text = With(text, "displacement_mm = -12.16", "displacement_m = -0.02");
  text = With(text, "amplitude_mm = 1.0e-6", "amplitude_m = 3.0e-9");
  const SceneSpec s = ParseScene(text, kSource);
  EXPECT_DOUBLE_EQ(s.chains[0].end[0], 0.25);
  EXPECT_DOUBLE_EQ(s.chains[0].end[1], 0.5);
  EXPECT_DOUBLE_EQ(s.chains[0].material.area, 2.0e-6);
  EXPECT_DOUBLE_EQ(s.prescribed[0].displacement, -0.02);
  EXPECT_DOUBLE_EQ(s.initial[0].value, 3.0e-9);
}

TEST(SceneReaderTest, LoadInMillinewtonsWithRamp) {
  std::string text = With(kBase, "force_n = [0.001, 0.0, 0.0]\namplitude = \"constant\"",
                          "force_mn = [2.0, 0.0, -1.0]\namplitude = \"linear\"\nstart_s = 0.01\n"
                          "end_s = 0.03");
  const SceneSpec s = ParseScene(text, kSource);
  EXPECT_DOUBLE_EQ(s.loads[0].force[0], 2.0e-3);
  EXPECT_DOUBLE_EQ(s.loads[0].force[2], -1.0e-3);
  EXPECT_EQ(s.loads[0].amplitude.shape, AmplitudeShape::kLinear);
  EXPECT_DOUBLE_EQ(s.loads[0].amplitude.t_start, 0.01);
  EXPECT_DOUBLE_EQ(s.loads[0].amplitude.t_end, 0.03);
}

TEST(SceneReaderTest, LoadAmplitudeDefaultsToConstant) {
  const SceneSpec s = ParseScene(Without(kBase, "amplitude = \"constant\""), kSource);
  EXPECT_EQ(s.loads[0].amplitude.shape, AmplitudeShape::kConstant);
}

TEST(SceneReaderTest, VelocityPulseInitialField) {
  const std::string text = With(
      kBase, "shape = \"sine\"\nmode = 4\ndirection = [0.0, 1.0, 0.0]\namplitude_mm = 1.0e-6",
      "shape = \"half_sine_pulse\"\ndirection = [0, 0, 2]\namplitude_m_s = 0.5\nwidth_mm = 5.0");
  const SceneSpec s =
      ParseScene(With(text, "quantity = \"displacement\"", "quantity = \"velocity\""), kSource);
  const InitialFieldSpec& f = s.initial[0];
  EXPECT_EQ(f.quantity, InitialFieldSpec::Quantity::kVelocity);
  EXPECT_EQ(f.shape, InitialFieldSpec::Shape::kHalfSinePulse);
  EXPECT_DOUBLE_EQ(f.direction[2], 2.0);  // BuildModel normalises it
  EXPECT_DOUBLE_EQ(f.value, 0.5);
  EXPECT_DOUBLE_EQ(f.width, 5.0e-3);
}

TEST(SceneReaderTest, SineModeDefaultsToOne) {
  const SceneSpec s = ParseScene(Without(kBase, "mode = 4"), kSource);
  EXPECT_EQ(s.initial[0].mode, 1);
}

TEST(SceneReaderTest, ParsedSceneBuildsAModel) {
  const Model model = BuildModel(ParseScene(kBase, kSource));
  EXPECT_EQ(model.nodes.size(), 101u);
}

// --- unknown keys and tables ------------------------------------------------------------------

TEST(SceneReaderTest, UnknownKeyInChain) {
  const std::string m = ErrorOf(With(kBase, "elements = 100", "elements = 100\ncolour = \"red\""));
  ExpectMentions(m, {"[[chain]] #1 'yarn'", "unknown key 'colour'", "\"red\"", "allowed keys",
                     "area_mm2", "youngs_modulus_gpa"});
}

TEST(SceneReaderTest, UnknownKeySuggestsTheClosestAllowedKey) {
  const std::string m = ErrorOf(With(kBase, "density_kg_m3 = 1153.0", "densty_kg_m3 = 1153.0"));
  ExpectMentions(
      m, {"unknown key 'densty_kg_m3'", "1153.0", "did you mean 'density_kg_m3'?", "allowed keys"});
}

TEST(SceneReaderTest, UnknownKeyInSolver) {
  const std::string m = ErrorOf(With(kBase, "duration_s = 0.01", "duration_s = 0.01\nsteps = 10"));
  ExpectMentions(m, {"[solver]", "unknown key 'steps'", "= 10", "allowed keys", "duration_s"});
}

TEST(SceneReaderTest, UnknownTopLevelTable) {
  const std::string m = ErrorOf(std::string(kBase) + "\n[materials]\nsteel = 1\n");
  ExpectMentions(m, {"unknown table [materials]", "allowed tables", "[[chain]]", "[solver]"});
}

TEST(SceneReaderTest, ChainWrittenAsSingleTable) {
  const std::string m = ErrorOf(With(kMinimal, "[[chain]]", "[chain]"));
  ExpectMentions(m, {"'chain'", "must be an array of tables", "[[chain]]"});
}

// --- missing keys and tables ------------------------------------------------------------------

TEST(SceneReaderTest, MissingUnitCarryingKey) {
  const std::string m = ErrorOf(Without(kBase, "area_mm2 = 0.785"));
  ExpectMentions(
      m, {"[[chain]] #1 'yarn'", "missing key 'area_mm2' or 'area_m2'", "cross-section area"});
}

TEST(SceneReaderTest, MissingModulusListsAllThreeVariants) {
  const std::string m = ErrorOf(Without(kBase, "youngs_modulus_gpa = 73.0"));
  ExpectMentions(m, {"missing key 'youngs_modulus_gpa', 'youngs_modulus_mpa' or "
                     "'youngs_modulus_pa'"});
}

TEST(SceneReaderTest, MissingPlainKey) {
  const std::string m = ErrorOf(Without(kBase, "duration_s = 0.01"));
  ExpectMentions(m, {"[solver]", "missing key 'duration_s'", "> 0"});
}

TEST(SceneReaderTest, MissingRequiredTables) {
  ExpectMentions(ErrorOf(With(kMinimal, "[solver]\nduration_s = 1e-3\n", "")),
                 {"missing table [solver]"});
  ExpectMentions(ErrorOf(With(kMinimal, "[scene]\nname = \"minimal\"\n", "")),
                 {"missing table [scene]"});
  const std::string no_chain = std::string("[scene]\nname = \"x\"\n[solver]\nduration_s = 1.0\n");
  ExpectMentions(ErrorOf(no_chain), {"[[chain]]", "at least one"});
}

TEST(SceneReaderTest, MissingEndTimeOfRamp) {
  const std::string m = ErrorOf(Without(kBase, "end_s = 0.1"));
  ExpectMentions(m, {"[[prescribed]] #1", "missing key 'end_s'", "> start_s"});
}

// --- wrong types ------------------------------------------------------------------------------

TEST(SceneReaderTest, StringWhereNumberExpected) {
  const std::string m = ErrorOf(With(kBase, "area_mm2 = 0.785", "area_mm2 = \"0.785\""));
  ExpectMentions(m, {"key 'area_mm2' = \"0.785\"", "expected a number", "got a string"});
}

TEST(SceneReaderTest, FloatWhereIntegerExpected) {
  const std::string m = ErrorOf(With(kBase, "elements = 100", "elements = 100.5"));
  ExpectMentions(m, {"key 'elements' = 100.5", "expected an integer", "got a float"});
}

TEST(SceneReaderTest, ArrayOfWrongLength) {
  const std::string m = ErrorOf(With(kBase, "start_mm = [0.0, 0.0, 0.0]", "start_mm = [0.0, 0.0]"));
  ExpectMentions(m, {"key 'start_mm' = [0.0, 0.0]", "expected an array of 3 numbers", "2 entries"});
}

TEST(SceneReaderTest, NonNumberArrayEntry) {
  const std::string m =
      ErrorOf(With(kBase, "gravity_m_s2 = [0.0, -9.81, 0.0]", "gravity_m_s2 = [0.0, \"g\", 0.0]"));
  ExpectMentions(
      m, {"[body]", "key 'gravity_m_s2'", "entry 2 is a string", "expected an array of 3 numbers"});
}

TEST(SceneReaderTest, NumberWhereStringExpected) {
  const std::string m = ErrorOf(With(kBase, "name = \"yarn\"", "name = 7"));
  ExpectMentions(m, {"[[chain]] #1", "key 'name' = 7", "expected a string"});
}

// --- out-of-range values ----------------------------------------------------------------------

TEST(SceneReaderTest, NonPositiveLength) {
  const std::string m =
      ErrorOf(With(kBase, "end_mm = [100.0, 0.0, 0.0]", "end_mm = [0.0, 0.0, 0.0]"));
  ExpectMentions(m, {"[[chain]] #1 'yarn'", "key 'end_mm' = [0.0, 0.0, 0.0]", "non-positive length",
                     "must be > 0"});
}

TEST(SceneReaderTest, NonPositiveArea) {
  const std::string m = ErrorOf(With(kBase, "area_mm2 = 0.785", "area_mm2 = -0.5"));
  EXPECT_THAT(m, HasSubstr("scenes/test.toml: [[chain]] #1 'yarn': key 'area_mm2' = -0.5: "
                           "must be > 0 (cross-section area)"));
}

TEST(SceneReaderTest, NonPositiveDensity) {
  const std::string m = ErrorOf(With(kBase, "density_kg_m3 = 1153.0", "density_kg_m3 = 0.0"));
  ExpectMentions(m, {"key 'density_kg_m3' = 0.0", "must be > 0", "density"});
}

TEST(SceneReaderTest, NonPositiveModulus) {
  ExpectMentions(ErrorOf(With(kBase, "youngs_modulus_gpa = 73.0", "youngs_modulus_gpa = -73")),
                 {"key 'youngs_modulus_gpa' = -73", "must be > 0", "Young's modulus"});
  ExpectMentions(ErrorOf(With(kBase, "youngs_modulus_gpa = 73.0", "youngs_modulus_mpa = 0")),
                 {"key 'youngs_modulus_mpa' = 0", "must be > 0"});
}

TEST(SceneReaderTest, ZeroElements) {
  const std::string m = ErrorOf(With(kBase, "elements = 100", "elements = 0"));
  ExpectMentions(m, {"key 'elements' = 0", "must be >= 1"});
}

TEST(SceneReaderTest, NonFiniteNumber) {
  ExpectMentions(ErrorOf(With(kBase, "area_mm2 = 0.785", "area_mm2 = nan")),
                 {"key 'area_mm2' = nan", "finite"});
  ExpectMentions(ErrorOf(With(kBase, "end_mm = [100.0, 0.0, 0.0]", "end_mm = [inf, 0.0, 0.0]")),
                 {"key 'end_mm' = [inf, 0.0, 0.0]", "finite"});
}

TEST(SceneReaderTest, PrestrainAtMinusOne) {
  const std::string m = ErrorOf(With(kBase, "prestrain = 1.0e-3", "prestrain = -1.0"));
  ExpectMentions(m, {"key 'prestrain' = -1.0", "must be > -1"});
}

TEST(SceneReaderTest, RampEndNotAfterStart) {
  const std::string m = ErrorOf(With(kBase, "end_s = 0.1", "end_s = 0.0"));
  ExpectMentions(m, {"[[prescribed]] #1", "key 'end_s' = 0.0", "must be > start_s = 0.0"});
}

TEST(SceneReaderTest, SolverRanges) {
  ExpectMentions(ErrorOf(With(kBase, "duration_s = 0.01", "duration_s = -1")),
                 {"[solver]", "key 'duration_s' = -1", "must be > 0"});
  ExpectMentions(ErrorOf(With(kBase, "safety_factor = 0.8", "safety_factor = 0")),
                 {"key 'safety_factor' = 0", "must be > 0"});
  ExpectMentions(ErrorOf(With(kBase, "mass_scaling_factor = 2.0", "mass_scaling_factor = 0.5")),
                 {"key 'mass_scaling_factor' = 0.5", "must be >= 1"});
  ExpectMentions(ErrorOf(With(kBase, "dt_update_interval = 50", "dt_update_interval = 0")),
                 {"key 'dt_update_interval' = 0", "must be >= 1"});
  ExpectMentions(ErrorOf(With(kBase, "vtk_frames = 10", "vtk_frames = -2")),
                 {"[output]", "key 'vtk_frames' = -2", "must be >= 0"});
  // A safety factor above 1 is allowed (the solver warns).
  EXPECT_DOUBLE_EQ(ParseScene(With(kBase, "safety_factor = 0.8", "safety_factor = 1.5"), kSource)
                       .solver.safety_factor,
                   1.5);
}

// --- syntax, unit variants, enumerations, chains ----------------------------------------------

TEST(SceneReaderTest, TomlSyntaxError) {
  // Line 5 of the scene: [[chain]] is line 5, name is line 6.
  const std::string m = ErrorOf(With(kBase, "name = \"yarn\"", "name = \"yarn"));
  ExpectMentions(m, {"scenes/test.toml:6:", "TOML syntax error"});
}

TEST(SceneReaderTest, DuplicateKeyIsASyntaxError) {
  const std::string m = ErrorOf(With(kBase, "elements = 100", "elements = 100\nelements = 10"));
  ExpectMentions(m, {"scenes/test.toml:10:", "TOML syntax error", "elements"});
}

TEST(SceneReaderTest, BothUnitVariants) {
  const std::string m =
      ErrorOf(With(kBase, "area_mm2 = 0.785", "area_mm2 = 0.785\narea_m2 = 7.85e-7"));
  ExpectMentions(m, {"[[chain]] #1 'yarn'", "'area_mm2' = 0.785", "'area_m2' = 7.85e-7",
                     "both given", "exactly one of 'area_mm2' or 'area_m2'"});
}

TEST(SceneReaderTest, BadDof) {
  const std::string m = ErrorOf(With(kBase, "dof = \"y\"", "dof = \"w\""));
  ExpectMentions(m,
                 {"[[prescribed]] #1", "key 'dof' = \"w\"", "must be one of \"x\", \"y\", \"z\""});
}

TEST(SceneReaderTest, BadAmplitude) {
  const std::string m = ErrorOf(With(kBase, "amplitude = \"smooth_step\"", "amplitude = \"step\""));
  ExpectMentions(m, {"key 'amplitude' = \"step\"", "must be one of \"linear\", \"smooth_step\""});
  // "constant" is for loads only.
  ExpectMentions(ErrorOf(With(kBase, "amplitude = \"smooth_step\"", "amplitude = \"constant\"")),
                 {"[[prescribed]] #1", "key 'amplitude' = \"constant\"", "must be one of"});
}

TEST(SceneReaderTest, BadShapeAndQuantity) {
  ExpectMentions(ErrorOf(With(kBase, "shape = \"sine\"", "shape = \"square\"")),
                 {"[[initial]] #1", "key 'shape' = \"square\"",
                  "must be one of \"uniform\", \"sine\", \"half_sine_pulse\""});
  ExpectMentions(
      ErrorOf(With(kBase, "quantity = \"displacement\"", "quantity = \"acceleration\"")),
      {"key 'quantity' = \"acceleration\"", "must be one of \"displacement\", \"velocity\""});
}

TEST(SceneReaderTest, BadFixEntries) {
  ExpectMentions(ErrorOf(With(kBase, "fix = [\"x\", \"y\", \"z\"]", "fix = [\"x\", \"q\"]")),
                 {"[[boundary]] #1", "key 'fix' = [\"x\", \"q\"]", "\"q\" is not allowed",
                  "one of \"x\", \"y\", \"z\""});
  ExpectMentions(ErrorOf(With(kBase, "fix = [\"x\", \"y\", \"z\"]", "fix = [\"x\", \"x\"]")),
                 {"key 'fix'", "repeated", "distinct"});
  ExpectMentions(ErrorOf(With(kBase, "fix = [\"x\", \"y\", \"z\"]", "fix = []")),
                 {"key 'fix' = []", "non-empty"});
}

TEST(SceneReaderTest, InitialFieldOnUnknownChain) {
  const std::string m = ErrorOf(With(kBase, "chain = \"yarn\"", "chain = \"yran\""));
  ExpectMentions(
      m, {"[[initial]] #1", "key 'chain' = \"yran\"", "must name a defined chain", "\"yarn\""});
}

TEST(SceneReaderTest, ModeOnlyForSine) {
  const std::string m = ErrorOf(With(kBase, "shape = \"sine\"", "shape = \"uniform\""));
  ExpectMentions(m, {"key 'mode' = 4", "only allowed with shape = \"sine\""});
}

TEST(SceneReaderTest, VelocityAmplitudeNeedsMetresPerSecond) {
  const std::string m =
      ErrorOf(With(kBase, "quantity = \"displacement\"", "quantity = \"velocity\""));
  ExpectMentions(m, {"key 'amplitude_mm' = 1.0e-6", "only allowed with quantity = \"displacement\"",
                     "'amplitude_m_s'"});
}

TEST(SceneReaderTest, PulseNeedsPositiveWidth) {
  const std::string pulse =
      Without(With(kBase, "shape = \"sine\"", "shape = \"half_sine_pulse\""), "mode = 4");
  ExpectMentions(ErrorOf(pulse), {"missing key 'width_mm' or 'width_m'"});
  ExpectMentions(
      ErrorOf(With(pulse, "amplitude_mm = 1.0e-6", "amplitude_mm = 1.0e-6\nwidth_mm = 0")),
      {"key 'width_mm' = 0", "must be > 0"});
}

TEST(SceneReaderTest, DuplicateChainName) {
  const std::string second = R"(
[[chain]]
name = "yarn"
start_mm = [0.0, 1.0, 0.0]
end_mm = [100.0, 1.0, 0.0]
elements = 10
area_mm2 = 0.785
youngs_modulus_gpa = 73.0
density_kg_m3 = 1153.0
)";
  const std::string m = ErrorOf(std::string(kBase) + second);
  ExpectMentions(m, {"[[chain]] #2 'yarn'", "key 'name' = \"yarn\"", "[[chain]] #1", "unique"});
}

TEST(SceneReaderTest, InvalidChainName) {
  const std::string m = ErrorOf(With(kBase, "name = \"yarn\"", "name = \"my yarn\""));
  ExpectMentions(m, {"key 'name' = \"my yarn\"", "[A-Za-z0-9_]+"});
}

TEST(SceneReaderTest, NodeSetNamesAreNotCheckedHere) {
  const SceneSpec s =
      ParseScene(With(kBase, "node_set = \"yarn.start\"", "node_set = \"nope\""), kSource);
  EXPECT_EQ(s.boundaries[0].node_set, "nope");
}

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
                           "> 0 (radius of the cylinder)"));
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
                 {"[[contact]] #1", "key 'friction' = -0.1", "must be >= 0", "friction"});
  ExpectMentions(ErrorOf(With(WithRigids(), "fibre_radius_mm = 0.25",
                              "fibre_radius_mm = 0.25\nfriction = inf")),
                 {"key 'friction' = inf", "finite"});
  ExpectMentions(ErrorOf(With(WithRigids(), "fibre_radius_mm = 0.25",
                              "fibre_radius_mm = 0.25\npenalty_factor = 0")),
                 {"key 'penalty_factor' = 0", "must be > 0"});
  ExpectMentions(ErrorOf(With(WithRigids(), "fibre_radius_mm = 0.25",
                              "fibre_radius_mm = 0.25\nstick_factor = -1.0")),
                 {"key 'stick_factor' = -1.0", "must be > 0"});
}

TEST(SceneReaderTest, NonPositiveFibreRadius) {
  const std::string m =
      ErrorOf(With(WithRigids(), "fibre_radius_mm = 0.25", "fibre_radius_mm = -0.25"));
  EXPECT_THAT(m, HasSubstr("scenes/test.toml: [[contact]] #1: key 'fibre_radius_mm' = -0.25: "
                           "must be > 0 (radius of the fibre)"));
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

}  // namespace
}  // namespace stitchsim

namespace stitchsim {
namespace {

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

}  // namespace
}  // namespace stitchsim

namespace stitchsim {
namespace {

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

}  // namespace
}  // namespace stitchsim

namespace stitchsim {
namespace {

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
}  // namespace stitchsim
