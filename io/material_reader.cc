#include "io/material_reader.h"

#include <toml++/toml.h>

#include <cmath>
#include <string>

#include "core/base/error.h"
#include "io/toml_table.h"

namespace stitchsim {

namespace {

const toml::table& RequiredTable(const std::string& file, const toml::table& root, const char* name,
                                 const char* what) {
  const toml::table* t = root.get_as<toml::table>(name);
  if (t == nullptr)
    throw Error(file + ": missing table [" + name + "] (" + what + "; see data/foam/README.md)");
  return *t;
}

HardeningCurve ReadTable(const Source& src, Table& t) {
  const char* key = "table_eps_vol_pl_sigma_c_mpa";
  const toml::node* n = t.Take(key);
  if (n == nullptr)
    t.Fail(std::string("missing key '") + key +
           "' (the hardening table: [[eps_vol_pl, sigma_c in MPa], ...])");
  const toml::array* rows = n->as_array();
  if (rows == nullptr) t.WrongType(key, *n, "an array of [eps_vol_pl, sigma_c_mpa] pairs");
  HardeningCurve c;
  for (std::size_t i = 0; i < rows->size(); ++i) {
    const toml::array* row = (*rows)[i].as_array();
    std::optional<double> e, s;
    if (row && row->size() == 2) {
      e = (*row)[0].value<double>();
      s = (*row)[1].value<double>();
    }
    if (!e || !s || !std::isfinite(*e) || !std::isfinite(*s))
      t.FailKey(key, "row " + std::to_string(i + 1) + " = " + src.Show((*rows)[i]) +
                         ": every row must be a pair of finite numbers [eps_vol_pl, sigma_c_mpa]");
    // Plausible ranges, as for [material]; the order of the rows is checked by CrushableFoam.
    if (!(*e >= 0.0 && *e <= 10.0 && *s > 0.0 && *s < 1e4))
      t.FailKey(key, "row " + std::to_string(i + 1) + " = " + src.Show((*rows)[i]) +
                         ": eps_vol_pl must be in 0 .. 10 (plastic volumetric strain) and "
                         "sigma_c_mpa in (0, 1e4) MPa (compression yield stress)");
    c.eps_vol_pl.push_back(*e);
    c.sigma_c.push_back(*s * 1e6);
  }
  return c;
}

}  // namespace

FoamMaterialFile ParseFoamMaterial(std::string_view toml_text, const std::string& source_name) {
  const toml::table root = ParseTomlText(toml_text, source_name);
  const Source src(toml_text, source_name);
  for (auto&& [k, v] : root) {
    const std::string_view key = k.str();
    if (key != "material" && key != "damage" && key != "hardening")
      throw Error(source_name + ": top level: unknown key or table '" + std::string(key) +
                  "'; allowed tables: [material], [damage], [hardening]");
  }
  FoamMaterialFile out;
  CrushableFoamParameters& p = out.parameters;
  double sigma_c0 = 0.0;
  {
    Table t(
        src, RequiredTable(source_name, root, "material", "the foam's elastic constants"),
        "[material]",
        {"name", "model", "youngs_modulus_mpa", "poisson_ratio", "density_kg_m3",
         "initial_yield_stress_mpa", "densification_strain", "yield_ratio_k", "tension_ratio_kt"});
    out.name = t.RequiredString("name", "the foam's name");
    t.RequiredEnum("model", {"crushable_foam_volumetric"}, "the material model");
    p.youngs_modulus = 1e6 * t.RequiredNumber("youngs_modulus_mpa", "Young's modulus [MPa]");
    p.poisson_ratio = t.RequiredNumber("poisson_ratio", "elastic Poisson's ratio");
    p.density = t.RequiredNumber("density_kg_m3", "density [kg/m^3]");
    sigma_c0 = 1e6 * t.RequiredNumber("initial_yield_stress_mpa",
                                      "initial uniaxial compression yield stress sigma_c0 [MPa]");
    out.densification_strain = t.RequiredNumber("densification_strain", "e_d, engineering [-]");
    p.k = t.RequiredNumber("yield_ratio_k", "k = sigma_c0 / pc0");
    p.kt = t.RequiredNumber("tension_ratio_kt", "kt = pt / pc0");
    // Plausible ranges, and the model's own limits (k in (0, 3), ...) with the key named;
    // CrushableFoam checks these again.
    t.Require(p.youngs_modulus >= 1.0 && p.youngs_modulus <= 1e13, "youngs_modulus_mpa",
              "must be in 1e-6 .. 1e7 MPa (Young's modulus)");
    t.Require(p.poisson_ratio >= 0.0 && p.poisson_ratio < 0.5, "poisson_ratio",
              "must be in [0, 0.5) (elastic Poisson's ratio of the crushable foam model)");
    t.Require(p.k > 0.0 && p.k < 3.0, "yield_ratio_k",
              "must be in (0, 3) (k = sigma_c0 / pc0, the crushable foam model's limit)");
    t.Require(p.kt >= 0.0 && p.kt <= 10.0, "tension_ratio_kt",
              "must be in 0 .. 10 (kt = pt / pc0, hydrostatic tension over compression yield)");
    t.Require(p.density >= 1.0 && p.density <= 1e5, "density_kg_m3",
              "must be in 1 .. 1e5 kg/m^3 (density)");
    t.Require(sigma_c0 > 0.0 && sigma_c0 < 1e10, "initial_yield_stress_mpa",
              "must be in (0, 1e4) MPa (initial yield stress)");
    t.Require(out.densification_strain > 0.0 && out.densification_strain < 1.0,
              "densification_strain", "must be in (0, 1) (an engineering strain)");
    t.Finish();
  }
  if (const toml::table* d = root.get_as<toml::table>("damage")) {
    Table t(src, *d, "[damage]",
            {"initiation_plastic_strain", "stress_triaxiality", "strain_rate_per_s",
             "fracture_energy_j_m2", "evolution", "max_degradation"});
    DuctileDamageParameters dp;
    dp.initiation_strain =
        t.RequiredNumber("initiation_plastic_strain", "eps_D, the PEEQ at damage initiation");
    dp.fracture_energy = t.RequiredNumber("fracture_energy_j_m2", "G_f [J/m^2]");
    t.Require(dp.initiation_strain > 0.0 && dp.initiation_strain <= 10.0,
              "initiation_plastic_strain",
              "must be in (0, 10] (eps_D, the equivalent plastic strain at damage initiation)");
    t.Require(dp.fracture_energy > 0.0 && dp.fracture_energy <= 1e7, "fracture_energy_j_m2",
              "must be in (0, 1e7] J/m^2 (G_f, fracture energy per unit area)");
    dp.evolution = t.Enum("evolution", {"linear", "exponential"}).value_or(0) == 1
                       ? DuctileDamageParameters::Evolution::kExponential
                       : DuctileDamageParameters::Evolution::kLinear;
    dp.max_degradation = t.Number("max_degradation").value_or(dp.max_degradation);
    t.Require(dp.max_degradation > 0.0 && dp.max_degradation <= 1.0, "max_degradation",
              "must be in (0, 1] (D_max; the element is deleted at D_max)");
    // For the record: not modelled (data/foam/README.md), but read and range checked.
    const double triaxiality = t.Number("stress_triaxiality").value_or(0.0);
    t.Require(triaxiality >= -10.0 && triaxiality <= 10.0, "stress_triaxiality",
              "must be in -10 .. 10 (stress triaxiality -p / q; recorded, not modelled)");
    const double rate = t.Number("strain_rate_per_s").value_or(0.0);
    t.Require(rate >= 0.0 && rate <= 1e8, "strain_rate_per_s",
              "must be in 0 .. 1e8 1/s (equivalent plastic strain rate; recorded, not modelled)");
    t.Finish();
    p.damage = dp;
  }
  {
    Table t(src, RequiredTable(source_name, root, "hardening", "the hardening table"),
            "[hardening]",
            {"law", "densification_exponent", "densification_coefficient_mpa",
             "table_eps_vol_pl_sigma_c_mpa"});
    t.String("law");  // the generator's record
    out.densification_exponent = t.Number("densification_exponent").value_or(0.0);
    t.Require(out.densification_exponent >= 0.0 && out.densification_exponent <= 100.0,
              "densification_exponent",
              "must be in 0 .. 100 (n of the hardening law; 0 = not recorded)");
    out.densification_coefficient = 1e6 * t.Number("densification_coefficient_mpa").value_or(0.0);
    t.Require(out.densification_coefficient >= 0.0 && out.densification_coefficient <= 1e10,
              "densification_coefficient_mpa",
              "must be in 0 .. 1e4 MPa (B of the hardening law; 0 = not recorded)");
    p.hardening = ReadTable(src, t);
    if (!p.hardening.sigma_c.empty() &&
        std::abs(p.hardening.sigma_c[0] - sigma_c0) > 1e-9 * sigma_c0)
      t.FailKey("table_eps_vol_pl_sigma_c_mpa",
                "its first stress " + std::to_string(p.hardening.sigma_c[0] * 1e-6) +
                    " MPa must equal [material] initial_yield_stress_mpa = " +
                    std::to_string(sigma_c0 * 1e-6) + " MPa");
    t.Finish();
  }
  try {
    const CrushableFoam check(p);
  } catch (const Error& e) {
    throw Error(source_name + ": " + e.what());
  }
  return out;
}

FoamMaterialFile ReadFoamMaterial(const std::string& path) {
  return ParseFoamMaterial(ReadTextFile(path, "material file"), path);
}

}  // namespace stitchsim
