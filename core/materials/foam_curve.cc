#include "core/materials/foam_curve.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/base/error.h"

namespace stitchsim {
namespace {

// (e / (1 - e))^n and its integral over [a, b] (composite Simpson).
double Densification(double n, double e) { return std::exp(n * std::log(e / (1.0 - e))); }

double IntegralOfDensification(double n, double a, double b) {
  constexpr int kIntervals = 4000;
  const double h = (b - a) / kIntervals;
  double sum = Densification(n, a) + Densification(n, b);
  for (int i = 1; i < kIntervals; ++i) sum += (i % 2 ? 4.0 : 2.0) * Densification(n, a + i * h);
  return sum * h / 3.0;
}

void Check(const FoamCurveLaw& law) {
  if (!(law.youngs_modulus > 0.0))
    throw Error("foam curve: E = " + ShowNumber(law.youngs_modulus) + " Pa must be > 0");
  if (!(law.sigma_c0 > 0.0))
    throw Error("foam curve: sigma_c0 = " + ShowNumber(law.sigma_c0) + " Pa must be > 0");
  if (!(law.exponent > 0.0))
    throw Error("foam curve: exponent n = " + ShowNumber(law.exponent) + " must be > 0");
  const double ey = FoamYieldStrain(law);
  if (!(law.densification_strain > ey && law.densification_strain < 1.0))
    throw Error("foam curve: densification strain e_d = " + ShowNumber(law.densification_strain) +
                " must lie in (e_y, 1) = (" + ShowNumber(ey) + ", 1)");
}

}  // namespace

double FoamYieldStrain(const FoamCurveLaw& law) {
  return 1.0 - std::exp(-law.sigma_c0 / law.youngs_modulus);
}

double FoamEngineeringStress(const FoamCurveLaw& law, double b, double e) {
  if (e <= FoamYieldStrain(law)) return law.youngs_modulus * std::log(1.0 / (1.0 - e));
  return law.sigma_c0 + b * Densification(law.exponent, e);
}

double FoamDensificationCoefficient(const FoamCurveLaw& law) {
  Check(law);
  const double a = law.sigma_c0, n = law.exponent, ed = law.densification_strain;
  const double ey = FoamYieldStrain(law);
  // eta' = 0 at e_d: s^2 = s' W with s = A + B g, s' = B g', W = W0 + B I.
  const double g = Densification(n, ed);
  const double dg = n * g / (ed * (1.0 - ed));
  // W0: the elastic part, integral_0^ey E ln(1/(1-e)) de, plus the plateau A (e_d - e_y).
  const double w0 = law.youngs_modulus * ((1.0 - ey) * std::log(1.0 - ey) + ey) + a * (ed - ey);
  const double ig = IntegralOfDensification(n, ey, ed);
  // (g^2 - g' I) B^2 + (2 A g - g' W0) B + A^2 = 0; with a negative leading coefficient one
  // root is positive: B = 2 A^2 / (-(2 A g - g' W0) + sqrt(disc)).
  const double qa = g * g - dg * ig, qb = 2.0 * a * g - dg * w0, qc = a * a;
  if (!(qa < 0.0))
    throw Error("foam curve: no densification coefficient puts the efficiency maximum at e_d = " +
                ShowNumber(ed) + " for n = " + ShowNumber(n));
  return 2.0 * qc / (-qb + std::sqrt(qb * qb - 4.0 * qa * qc));
}

std::vector<double> FoamTableStrains(const FoamCurveLaw& law) {
  std::vector<double> e = {FoamYieldStrain(law)};
  for (int j = 1; j <= 34; ++j)
    if (0.025 * j > e.front()) e.push_back(0.025 * j);
  return e;
}

HardeningCurve FoamHardeningCurve(const FoamCurveLaw& law, double b) {
  Check(law);
  HardeningCurve c;
  const std::vector<double> strains = FoamTableStrains(law);
  for (std::size_t j = 0; j < strains.size(); ++j) {
    if (j == 0) {
      c.eps_vol_pl.push_back(0.0);
      c.sigma_c.push_back(law.sigma_c0);
      continue;
    }
    const double e = strains[j];
    c.eps_vol_pl.push_back(std::log(1.0 / (1.0 - e)) - law.sigma_c0 / law.youngs_modulus);
    c.sigma_c.push_back(FoamEngineeringStress(law, b, e));
  }
  return c;
}

}  // namespace stitchsim
