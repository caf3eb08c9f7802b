// The model hardening curves of data/foam/ (core/materials/foam_curve.h) and the data files against
// their generator.
#include "core/materials/foam_curve.h"

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/materials/crushable_foam.h"
#include "tests/core/foam_test_util.h"
#include "verification/suite.h"

namespace stitchsim::foam_test {
namespace {

// ---------------------------------------------------------------------------------------------
// The model curves of data/foam/

TEST(FoamCurve, EfficiencyPeaksAtTheDensificationStrain) {
  // Independent check of the B solve: eta(e) = integral_0^e s / s(e) on a fine grid (trapezoid,
  // 1e5 intervals) peaks within one grid cell of e_d = 0.70 (the grid cell 1e-4 bounds it).
  const FoamCurveLaw law = Law71();
  const double b = FoamDensificationCoefficient(law);
  const int n = 100000;
  double w = 0.0, best = 0.0, arg = 0.0, prev = 0.0;
  for (int i = 1; i < n; ++i) {
    const double e = 0.99 * i / n, s = FoamEngineeringStress(law, b, e);
    w += 0.5 * (prev + s) * 0.99 / n;
    prev = s;
    if (e > 0.1 && w / s > best) {
      best = w / s;
      arg = e;
    }
  }
  EXPECT_NEAR(arg, 0.70, 2e-4);
}

// The foam file's table against the generator, to the printed digits (6 decimals: a half unit
// 5e-7, plus slack for a compiler's last-bit differences).
void CheckFoamFile(const std::string& file, bool damage) {
  const toml::table t = toml::parse_file(DataPath("foam/" + file));
  FoamCurveLaw law;
  law.youngs_modulus = t["material"]["youngs_modulus_mpa"].value<double>().value() * 1e6;
  law.sigma_c0 = t["material"]["initial_yield_stress_mpa"].value<double>().value() * 1e6;
  law.densification_strain = t["material"]["densification_strain"].value<double>().value();
  law.exponent = t["hardening"]["densification_exponent"].value<double>().value();
  const double b = FoamDensificationCoefficient(law);
  EXPECT_NEAR(t["hardening"]["densification_coefficient_mpa"].value<double>().value(), b * 1e-6,
              5.1e-10);
  const HardeningCurve gen = FoamHardeningCurve(law, b);
  const toml::array& rows = *t["hardening"]["table_eps_vol_pl_sigma_c_mpa"].as_array();
  ASSERT_EQ(rows.size(), gen.eps_vol_pl.size());
  CrushableFoamParameters p;
  p.youngs_modulus = law.youngs_modulus;
  p.density = t["material"]["density_kg_m3"].value<double>().value();
  p.k = t["material"]["yield_ratio_k"].value<double>().value();
  p.kt = t["material"]["tension_ratio_kt"].value<double>().value();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const toml::array& row = *rows[i].as_array();
    const double eps = row[0].value<double>().value(), sig = row[1].value<double>().value();
    EXPECT_NEAR(eps, gen.eps_vol_pl[i], 5.1e-7) << file << " row " << i;
    EXPECT_NEAR(sig, gen.sigma_c[i] * 1e-6, 5.1e-7) << file << " row " << i;
    p.hardening.eps_vol_pl.push_back(eps);
    p.hardening.sigma_c.push_back(sig * 1e6);
  }
  EXPECT_EQ(t.contains("damage"), damage);
  EXPECT_NO_THROW(CrushableFoam{p}) << file;  // the printed table is a valid curve
}

TEST(FoamCurve, DataFilesMatchTheGenerator) {
  CheckFoamFile("rohacell_51wf.toml", false);
  CheckFoamFile("rohacell_71rist.toml", true);
}

}  // namespace
}  // namespace stitchsim::foam_test
