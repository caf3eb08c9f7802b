#ifndef STITCHSIM_TESTS_CORE_FOAM_TEST_UTIL_H_
#define STITCHSIM_TESTS_CORE_FOAM_TEST_UTIL_H_

// Shared by the foam material, damage and curve tests: the thesis's 71 RIST, a perfectly
// plastic foam, and one material point driven by strain increments.
#include <cmath>
#include <initializer_list>
#include <vector>

#include "core/materials/crushable_foam.h"
#include "core/materials/foam_curve.h"

namespace stitchsim::foam_test {

// Rohacell 71 RIST as in the thesis (Table 6.3) with the model curve of
// core/materials/foam_curve.h.
inline FoamCurveLaw Law71() {
  FoamCurveLaw law;
  law.youngs_modulus = 105e6;
  law.sigma_c0 = 1.6e6;
  law.densification_strain = 0.70;
  law.exponent = 3.0;
  return law;
}

inline CrushableFoamParameters Foam71(double nu = 0.0) {
  CrushableFoamParameters p;
  const FoamCurveLaw law = Law71();
  p.youngs_modulus = law.youngs_modulus;
  p.poisson_ratio = nu;
  p.density = 75.0;
  p.k = 1.0;
  p.kt = 0.1;
  p.hardening = FoamHardeningCurve(law, FoamDensificationCoefficient(law));
  return p;
}

// A perfectly plastic foam: sigma_c = sigma0 whatever the compaction.
inline CrushableFoamParameters FlatFoam(double sigma0 = 1e6, double e = 100e6, double nu = 0.0) {
  CrushableFoamParameters p;
  p.youngs_modulus = e;
  p.poisson_ratio = nu;
  p.density = 100.0;
  p.hardening.eps_vol_pl = {0.0, 1.0};
  p.hardening.sigma_c = {sigma0, sigma0};
  return p;
}

// One material point.
struct Point {
  const CrushableFoam& m;
  double s[6] = {0, 0, 0, 0, 0, 0};
  std::vector<double> st;
  double length = 1e-3;
  explicit Point(const CrushableFoam& mat) : m(mat), st(mat.num_state()) { m.InitState(st.data()); }
  void Step(std::initializer_list<double> d) { Step(std::vector<double>(d).data()); }
  void Step(const double* d) { m.Update(1, d, &length, s, st.data()); }
  double p() const { return -(s[0] + s[1] + s[2]) / 3.0; }
  double q() const {
    const double pp = p(), a = s[0] + pp, b = s[1] + pp, c = s[2] + pp;
    return std::sqrt(1.5 * (a * a + b * b + c * c) +
                     3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
  }
  double Yield() const { return m.NormalizedYield(s, st[CrushableFoam::kPc]); }
};

// Elastic strain of a stress increment, tensor shear components: (1+nu)/E ds - nu/E tr(ds) I.
inline void Compliance(double e, double nu, const double* ds, double* de) {
  const double tr = ds[0] + ds[1] + ds[2];
  for (int k = 0; k < 6; ++k) de[k] = (1.0 + nu) / e * ds[k] - (k < 3 ? nu / e * tr : 0.0);
}

}  // namespace stitchsim::foam_test

#endif  // STITCHSIM_TESTS_CORE_FOAM_TEST_UTIL_H_
