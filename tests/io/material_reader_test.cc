#include "io/material_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "core/base/error.h"
#include "io/toml_table.h"
#include "tests/io/scene_test_util.h"
#include "verification/suite.h"

namespace stitchsim {
namespace {

using ::testing::HasSubstr;

TEST(MaterialReader, ReadsTheThesisFoams) {
  // Thesis Tables 6.2 (51 WF), 6.3 and 6.4 (71 RIST), FACTS.md.
  const FoamMaterialFile wf = ReadFoamMaterial(DataPath("foam/rohacell_51wf.toml"));
  EXPECT_EQ(wf.name, "Rohacell 51 WF");
  EXPECT_DOUBLE_EQ(wf.parameters.youngs_modulus, 75e6);
  EXPECT_DOUBLE_EQ(wf.parameters.poisson_ratio, 0.0);
  EXPECT_DOUBLE_EQ(wf.parameters.density, 52.0);
  EXPECT_DOUBLE_EQ(wf.parameters.hardening.sigma_c.front(), 0.8e6);
  EXPECT_DOUBLE_EQ(wf.parameters.k, 1.0);
  EXPECT_DOUBLE_EQ(wf.parameters.kt, 0.1);
  EXPECT_DOUBLE_EQ(wf.densification_strain, 0.70);
  EXPECT_FALSE(wf.parameters.damage.has_value());
  const FoamMaterialFile rist = ReadFoamMaterial(DataPath("foam/rohacell_71rist.toml"));
  EXPECT_DOUBLE_EQ(rist.parameters.youngs_modulus, 105e6);
  EXPECT_DOUBLE_EQ(rist.parameters.hardening.sigma_c.front(), 1.6e6);
  ASSERT_TRUE(rist.parameters.damage.has_value());
  EXPECT_DOUBLE_EQ(rist.parameters.damage->initiation_strain, 1.1);
  EXPECT_DOUBLE_EQ(rist.parameters.damage->fracture_energy, 1.0);
  EXPECT_GT(rist.parameters.hardening.eps_vol_pl.size(), 10u);
  EXPECT_DOUBLE_EQ(rist.densification_exponent, 3.0);  // the generator's record
  EXPECT_GT(rist.densification_coefficient, 0.0);
}

constexpr char kFoam[] = R"([material]
name = "test foam"
model = "crushable_foam_volumetric"
youngs_modulus_mpa = 75.0
poisson_ratio = 0.0
density_kg_m3 = 52.0
initial_yield_stress_mpa = 0.8
densification_strain = 0.7
yield_ratio_k = 1.0
tension_ratio_kt = 0.1
[hardening]
table_eps_vol_pl_sigma_c_mpa = [[0.0, 0.8], [0.5, 0.9], [1.0, 2.0]]
)";

std::string ErrorOf(const std::string& text) {
  try {
    ParseFoamMaterial(text, "foam/test.toml");
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(MaterialReader, AMinimalFileReads) {
  const FoamMaterialFile f = ParseFoamMaterial(kFoam, "foam/test.toml");
  ASSERT_EQ(f.parameters.hardening.sigma_c.size(), 3u);
  EXPECT_DOUBLE_EQ(f.parameters.hardening.sigma_c[2], 2.0e6);
}

TEST(MaterialReader, BadInputNamesTheFileKeyAndValue) {
  EXPECT_THAT(ErrorOf(Replace(kFoam, "[[0.0, 0.8], [0.5, 0.9]", "[[0.0, 0.8], [0.5, 0.7]")),
              AllOf(HasSubstr("foam/test.toml"), HasSubstr("sigma_c")));
  EXPECT_THAT(ErrorOf(Replace(kFoam, "[[0.0, 0.8],", "[[0.0, 0.7],")),
              AllOf(HasSubstr("first stress"), HasSubstr("initial_yield_stress_mpa")));
  EXPECT_THAT(ErrorOf(Replace(kFoam, "[0.5, 0.9]", "[0.5]")),
              AllOf(HasSubstr("row 2"), HasSubstr("[0.5]")));
  EXPECT_THAT(ErrorOf(Replace(kFoam, "yield_ratio_k = 1.0", "yield_ratio_k = 3.5")),
              AllOf(HasSubstr("foam/test.toml"), HasSubstr("3.5")));
  EXPECT_THAT(ErrorOf(Replace(kFoam, "crushable_foam_volumetric", "hyperfoam")),
              AllOf(HasSubstr("model"), HasSubstr("hyperfoam")));
  EXPECT_THAT(ErrorOf(Replace(kFoam, "density_kg_m3 = 52.0", "density_kg_m3 = -1.0")),
              AllOf(HasSubstr("foam/test.toml"), HasSubstr("density")));
  EXPECT_THAT(ErrorOf(Replace(kFoam, "[hardening]", "[harden]")),
              AllOf(HasSubstr("harden"), HasSubstr("[hardening]")));
  EXPECT_THAT(ErrorOf(std::string(kFoam) + "[damage]\ninitiation_plastic_strain = 1.1\n"),
              HasSubstr("fracture_energy_j_m2"));
  EXPECT_THAT(ErrorOf(Replace(kFoam, "densification_strain = 0.7", "densification_strain = -5")),
              AllOf(HasSubstr("densification_strain' = -5"), HasSubstr("must be in (0, 1)")));
  EXPECT_THAT(ErrorOf(Replace(kFoam, "youngs_modulus_mpa = 75.0", "youngs_modulus_mpa = 1e-300")),
              HasSubstr("must be in 1e-6 .. 1e7 MPa"));
}

// Each plausible range just outside (refused, naming the file, the key, the value and the range)
// and just inside (read, and a valid material).
TEST(MaterialReader, PlausibleRanges) {
  using scene_test::ExpectRanges;
  ExpectRanges(
      kFoam, "foam/test.toml", ParseFoamMaterial,
      {
          {"poisson_ratio = 0.0", "poisson_ratio", "0.5", "0.4999", "must be in [0, 0.5)"},
          {"poisson_ratio = 0.0", "poisson_ratio", "-0.001", "0.0", "must be in [0, 0.5)"},
          {"yield_ratio_k = 1.0", "yield_ratio_k", "3.0", "2.999", "must be in (0, 3)"},
          {"yield_ratio_k = 1.0", "yield_ratio_k", "0.0", "0.001", "must be in (0, 3)"},
          {"tension_ratio_kt = 0.1", "tension_ratio_kt", "10.001", "10.0", "must be in 0 .. 10"},
          {"tension_ratio_kt = 0.1", "tension_ratio_kt", "-0.001", "0.0", "must be in 0 .. 10"},
          {"[hardening]", "densification_exponent", "100.001", "100.0", "must be in 0 .. 100"},
          {"[hardening]", "densification_exponent", "-0.001", "0.0", "must be in 0 .. 100"},
          {"[hardening]", "densification_coefficient_mpa", "1.001e4", "1.0e4",
           "must be in 0 .. 1e4 MPa"},
          {"[hardening]", "densification_coefficient_mpa", "-0.001", "0.0",
           "must be in 0 .. 1e4 MPa"},
          {"table_eps_vol_pl_sigma_c_mpa = [[0.0, 0.8], [0.5, 0.9], [1.0, 2.0]]",
           "table_eps_vol_pl_sigma_c_mpa", "[[0.0, 0.8], [0.5, 0.9], [10.001, 2.0]]",
           "[[0.0, 0.8], [0.5, 0.9], [10.0, 2.0]]",
           "row 3 = [10.001, 2.0]: eps_vol_pl must be in 0 .. 10"},
          {"table_eps_vol_pl_sigma_c_mpa = [[0.0, 0.8], [0.5, 0.9], [1.0, 2.0]]",
           "table_eps_vol_pl_sigma_c_mpa", "[[0.0, 0.8], [0.5, 0.9], [1.0, 1.0e4]]",
           "[[0.0, 0.8], [0.5, 0.9], [1.0, 9999.0]]",
           "row 3 = [1.0, 1.0e4]: eps_vol_pl must be in 0 .. 10 (plastic volumetric "
           "strain) and sigma_c_mpa in (0, 1e4) MPa"},
      });
  const std::string damage = std::string(kFoam) +
                             "[damage]\ninitiation_plastic_strain = 1.1\nfracture_energy_j_m2 = "
                             "1.0\n";
  ExpectRanges(
      damage, "foam/test.toml", ParseFoamMaterial,
      {
          {"initiation_plastic_strain = 1.1", "initiation_plastic_strain", "10.001", "10.0",
           "must be in (0, 10]"},
          {"initiation_plastic_strain = 1.1", "initiation_plastic_strain", "0.0", "0.001",
           "must be in (0, 10]"},
          {"fracture_energy_j_m2 = 1.0", "fracture_energy_j_m2", "1.001e7", "1.0e7",
           "must be in (0, 1e7] J/m^2"},
          {"fracture_energy_j_m2 = 1.0", "fracture_energy_j_m2", "0.0", "0.001",
           "must be in (0, 1e7] J/m^2"},
          {"fracture_energy_j_m2 = 1.0", "max_degradation", "1.001", "1.0", "must be in (0, 1]"},
          {"fracture_energy_j_m2 = 1.0", "max_degradation", "0.0", "0.001", "must be in (0, 1]"},
          {"fracture_energy_j_m2 = 1.0", "stress_triaxiality", "10.001", "10.0",
           "must be in -10 .. 10"},
          {"fracture_energy_j_m2 = 1.0", "stress_triaxiality", "-10.001", "-10.0",
           "must be in -10 .. 10"},
          {"fracture_energy_j_m2 = 1.0", "strain_rate_per_s", "1.001e8", "1.0e8",
           "must be in 0 .. 1e8 1/s"},
          {"fracture_energy_j_m2 = 1.0", "strain_rate_per_s", "-0.001", "0.0",
           "must be in 0 .. 1e8 1/s"},
      });
}

}  // namespace
}  // namespace stitchsim
