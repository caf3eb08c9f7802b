#include "io/scene_reader.h"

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
#include "tests/io/scene_test_util.h"

namespace stitchsim::scene_test {
namespace {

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
                           "must be in 1e-14 .. 1 m^2 (cross-section area"));
}

TEST(SceneReaderTest, NonPositiveDensity) {
  const std::string m = ErrorOf(With(kBase, "density_kg_m3 = 1153.0", "density_kg_m3 = 0.0"));
  ExpectMentions(m, {"key 'density_kg_m3' = 0.0", "must be in 1 .. 1e5 kg/m^3", "density"});
}

TEST(SceneReaderTest, NonPositiveModulus) {
  ExpectMentions(
      ErrorOf(With(kBase, "youngs_modulus_gpa = 73.0", "youngs_modulus_gpa = -73")),
      {"key 'youngs_modulus_gpa' = -73", "must be in 1 Pa .. 1e13 Pa", "Young's modulus"});
  ExpectMentions(ErrorOf(With(kBase, "youngs_modulus_gpa = 73.0", "youngs_modulus_mpa = 0")),
                 {"key 'youngs_modulus_mpa' = 0", "must be in 1 Pa .. 1e13 Pa"});
  // Implausibly small or large, though positive.
  ExpectMentions(ErrorOf(With(kBase, "youngs_modulus_gpa = 73.0", "youngs_modulus_gpa = 1e-300")),
                 {"key 'youngs_modulus_gpa' = 1e-300", "must be in 1 Pa .. 1e13 Pa"});
}

TEST(SceneReaderTest, ZeroElements) {
  const std::string m = ErrorOf(With(kBase, "elements = 100", "elements = 0"));
  ExpectMentions(m, {"key 'elements' = 0", "must be in 1 .. 1e8"});
}

TEST(SceneReaderTest, NonFiniteNumber) {
  ExpectMentions(ErrorOf(With(kBase, "area_mm2 = 0.785", "area_mm2 = nan")),
                 {"key 'area_mm2' = nan", "finite"});
  ExpectMentions(ErrorOf(With(kBase, "end_mm = [100.0, 0.0, 0.0]", "end_mm = [inf, 0.0, 0.0]")),
                 {"key 'end_mm' = [inf, 0.0, 0.0]", "finite"});
}

TEST(SceneReaderTest, PrestrainAtMinusOne) {
  const std::string m = ErrorOf(With(kBase, "prestrain = 1.0e-3", "prestrain = -1.0"));
  ExpectMentions(m, {"key 'prestrain' = -1.0", "must be in (-1, 1)"});
}

TEST(SceneReaderTest, RampEndNotAfterStart) {
  const std::string m = ErrorOf(With(kBase, "end_s = 0.1", "end_s = 0.0"));
  ExpectMentions(m, {"[[prescribed]] #1", "key 'end_s' = 0.0", "must be > start_s = 0.0"});
}

TEST(SceneReaderTest, SolverRanges) {
  ExpectMentions(ErrorOf(With(kBase, "duration_s = 0.01", "duration_s = -1")),
                 {"[solver]", "key 'duration_s' = -1", "must be > 0"});
  ExpectMentions(ErrorOf(With(kBase, "safety_factor = 0.8", "safety_factor = 0")),
                 {"key 'safety_factor' = 0", "must be in (0, 10]"});
  ExpectMentions(ErrorOf(With(kBase, "safety_factor = 0.8", "safety_factor = 1e300")),
                 {"key 'safety_factor' = 1e300", "must be in (0, 10]"});
  ExpectMentions(ErrorOf(With(kBase, "mass_scaling_factor = 2.0", "mass_scaling_factor = 0.5")),
                 {"key 'mass_scaling_factor' = 0.5", "must be in 1 .. 1e8"});
  ExpectMentions(ErrorOf(With(kBase, "mass_scaling_factor = 2.0", "mass_scaling_factor = 1e9")),
                 {"key 'mass_scaling_factor' = 1e9", "must be in 1 .. 1e8"});
  ExpectMentions(ErrorOf(With(kBase, "dt_update_interval = 50", "dt_update_interval = 0")),
                 {"key 'dt_update_interval' = 0", "must be in 1 .. 1e8"});
  ExpectMentions(ErrorOf(With(kBase, "vtk_frames = 10", "vtk_frames = -2")),
                 {"[output]", "key 'vtk_frames' = -2", "must be in 0 .. 1e5"});
  // A safety factor above 1 is allowed (the solver warns).
  EXPECT_DOUBLE_EQ(ParseScene(With(kBase, "safety_factor = 0.8", "safety_factor = 1.5"), kSource)
                       .solver.safety_factor,
                   1.5);
}

// Each plausible range just outside (refused, naming the file, the key, the value and the range)
// and just inside (read).
TEST(SceneReaderTest, PlausibleRangesOfTheGeneralTables) {
  ExpectSceneRanges(
      kBase,
      {
          {"start_mm = [0.0, 0.0, 0.0]", "start_mm", "[0.0, 1.001e6, 0.0]", "[0.0, 1.0e6, 0.0]",
           "entries must be in -1e3 .. 1e3 m (start point of the chain"},
          {"end_mm = [100.0, 0.0, 0.0]", "end_mm", "[-1.001e6, 0.0, 0.0]", "[-1.0e6, 0.0, 0.0]",
           "entries must be in -1e3 .. 1e3 m (end point of the chain"},
          {"elements = 100", "elements", "100000001", "100000000", "must be in 1 .. 1e8"},
          {"displacement_mm = -12.16", "displacement_mm", "-1.001e6", "-1.0e6",
           "must be in -1e3 .. 1e3 m (final prescribed displacement)"},
          {"end_s = 0.1", "end_s", "1.001e6", "1.0e6", "must be in (start_s, 1e6] s"},
          {"force_n = [0.001, 0.0, 0.0]", "force_n", "[0.0, 0.0, -1.001e9]", "[0.0, 0.0, -1.0e9]",
           "|F| must be in 0 .. 1e9 N"},
          {"amplitude = \"constant\"", "start_s", "1.001e6", "1.0e6",
           "must be in 0 .. 1e6 s (start time"},
          {"amplitude = \"constant\"", "start_s", "-1.0e-9", "0.0", "must be in 0 .. 1e6 s"},
          {"amplitude = \"constant\"", "end_s", "1.001e6", "1.0e6",
           "must be in 0 .. 1e6 s (unused by amplitude = \"constant\")"},
          {"mode = 4", "mode", "100", "99",
           "must be >= 1 and < the elements of chain \"yarn\" = 100"},
          {"mode = 4", "mode", "0", "1", "must be >= 1"},
          {"direction = [0.0, 1.0, 0.0]", "direction", "[0.0, 1.001e6, 0.0]", "[0.0, 1.0e6, 0.0]",
           "must be a non-zero vector of length 1e-6 .. 1e6"},
          {"direction = [0.0, 1.0, 0.0]", "direction", "[0.0, 0.999e-6, 0.0]",
           "[0.0, 1.001e-6, 0.0]", "must be a non-zero vector of length 1e-6 .. 1e6"},
          {"amplitude_mm = 1.0e-6", "amplitude_mm", "1.001e6", "-1.0e6",
           "must be in -1e3 .. 1e3 m (amplitude of the initial displacement)"},
          {"gravity_m_s2 = [0.0, -9.81, 0.0]", "gravity_m_s2", "[0.0, -1.001e7, 0.0]",
           "[0.0, -1.0e7, 0.0]", "|g| must be in 0 .. 1e7 m/s^2"},
          {"dt_update_interval = 50", "dt_update_interval", "100000001", "100000000",
           "must be in 1 .. 1e8"},
          {"energy_guard = 0.02", "max_steps", "1000000001", "1000000000", "must be in 0 .. 1e9"},
          {"energy_guard = 0.02", "max_steps", "-1", "0", "must be in 0 .. 1e9"},
          {"mass_scaling_target_dt_s = 1.0e-8", "mass_scaling_target_dt_s", "1.001", "1.0",
           "must be in 0 .. 1 s"},
          {"history_interval_s = 1.0e-5", "history_interval_s", "1.001e6", "1.0e6",
           "must be in 0 .. 1e6 s"},
          {"history_interval_s = 1.0e-5", "history_interval_s", "-1.0e-9", "0.0",
           "must be in 0 .. 1e6 s"},
          {"vtk_frames = 10", "vtk_frames", "100001", "100000", "must be in 0 .. 1e5"},
      });
  // A velocity pulse: its amplitude in m/s and its width.
  const std::string pulse = With(
      With(kBase, "shape = \"sine\"\nmode = 4\ndirection = [0.0, 1.0, 0.0]\namplitude_mm = 1.0e-6",
           "shape = \"half_sine_pulse\"\namplitude_m_s = 0.5\nwidth_mm = 5.0"),
      "quantity = \"displacement\"", "quantity = \"velocity\"");
  ExpectSceneRanges(pulse, {
                               {"amplitude_m_s = 0.5", "amplitude_m_s", "-1.001e4", "1.0e4",
                                "must be in -1e4 .. 1e4 m/s (amplitude of the initial velocity)"},
                               {"width_mm = 5.0", "width_mm", "1.001e6", "1.0e6",
                                "must be > 0 and at most 1e3 m (width of the half-sine pulse)"},
                           });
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

}  // namespace
}  // namespace stitchsim::scene_test
