#ifndef STITCHSIM_IO_MATERIAL_READER_H_
#define STITCHSIM_IO_MATERIAL_READER_H_

#include <string>
#include <string_view>

#include "core/materials/crushable_foam.h"

namespace stitchsim {

// Foam material files (data/foam/*.toml, described in data/foam/README.md), TOML with units in
// the key names:
//   [material]  name, model = "crushable_foam_volumetric", youngs_modulus_mpa, poisson_ratio,
//               density_kg_m3, initial_yield_stress_mpa, densification_strain, yield_ratio_k,
//               tension_ratio_kt
//   [damage]    (optional) initiation_plastic_strain, fracture_energy_j_m2,
//               evolution = "linear" | "exponential", max_degradation, and the not-modelled
//               stress_triaxiality, strain_rate_per_s (read and kept for the record only)
//   [hardening] law, densification_exponent, densification_coefficient_mpa (the generator's
//               record), table_eps_vol_pl_sigma_c_mpa = [[eps_vol_pl, sigma_c in MPa], ...]
// The table's first stress must equal initial_yield_stress_mpa (to 1e-9 relative). Every error
// names the file, the table, the key, the value and what is allowed; the material's own checks
// (CrushableFoam's constructor) are run here too, so a file that reads is a valid material.
struct FoamMaterialFile {
  std::string name;
  CrushableFoamParameters parameters;
  double densification_strain = 0.0;  // e_d [-], for reference
  // The model law the table was generated from (data/foam/README.md), 0 when not recorded.
  double densification_exponent = 0.0;     // n [-]
  double densification_coefficient = 0.0;  // B [Pa]
};

FoamMaterialFile ReadFoamMaterial(const std::string& path);
FoamMaterialFile ParseFoamMaterial(std::string_view toml_text, const std::string& source_name);

}  // namespace stitchsim

#endif  // STITCHSIM_IO_MATERIAL_READER_H_
