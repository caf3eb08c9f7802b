#ifndef STITCHSIM_CORE_MATERIALS_FOAM_CURVE_H_
#define STITCHSIM_CORE_MATERIALS_FOAM_CURVE_H_

#include <vector>

#include "core/materials/crushable_foam.h"

namespace stitchsim {

// Model hardening curves for foams known only by datasheet values (E, sigma_c0, densification
// strain e_d). The thesis shows its curves only as figures (6.6, 6.12), so data/foam/ holds
// curves built with this law: MODEL curves, not measurements. See data/foam/README.md.
//
// Law: the phenomenological law of Avalle, Belingardi and Montanini (2001, Int. J. Impact Eng.
// 25, 455-472), s(e) = A [1 - exp(-(E/A) e (1 - e)^m)] + B (e / (1 - e))^n, engineering stress s
// and strain e as compression magnitudes, used with a sharp yield: the first (elastic-plateau
// transition) term is taken in its plateau limit A = sigma_c0 beyond the elastic range, since
// the crushable foam model has its own linear elasticity and an initial yield at sigma_c0.
//   e <= e_y:  s = E ln(1/(1 - e))  (linear elastic in true strain; e_y = 1 - exp(-A/E))
//   e >  e_y:  s = A + B (e / (1 - e))^n
// B is chosen so that the energy-absorption efficiency eta(e) = (1/s(e)) integral_0^e s de,
// whose maximum defines the onset of densification (Avalle et al. 2001; Li, Magkiriadis and
// Harrigan 2006, J. Cell. Plast. 42, 371-392), peaks at e = e_d.
struct FoamCurveLaw {
  double youngs_modulus = 0.0;        // E [Pa]
  double sigma_c0 = 0.0;              // A = plateau = initial yield stress [Pa]
  double densification_strain = 0.0;  // e_d, engineering [-], in (e_y, 1)
  double exponent = 3.0;              // n [-], > 0
};

// Engineering yield strain e_y = 1 - exp(-sigma_c0 / E) [-].
double FoamYieldStrain(const FoamCurveLaw& law);

// s(e) [Pa] for a densification coefficient b [Pa] and an engineering strain e in [0, 1).
double FoamEngineeringStress(const FoamCurveLaw& law, double b, double e);

// The B [Pa] that puts the efficiency maximum at e_d (the positive root of a quadratic in B;
// the integral of (e/(1-e))^n by composite Simpson, 4000 intervals). Throws Error for a law
// whose parameters are out of range.
double FoamDensificationCoefficient(const FoamCurveLaw& law);

// The engineering strains of the table rows: e_y, then 0.025, 0.050, ..., 0.850.
std::vector<double> FoamTableStrains(const FoamCurveLaw& law);

// The hardening table by thesis Eqs. 6.2-6.3 (magnitudes): sigma_c = s(e) (plastic Poisson's
// ratio 0, so true and engineering stress agree), eps_pl = ln(1/(1 - e)) - sigma_c0/E, which in
// uniaxial compression with zero plastic Poisson's ratio is the volumetric plastic strain. The
// first row is (0, sigma_c0) exactly (the law gives sigma_c0 (1 + O(1e-7)) there).
HardeningCurve FoamHardeningCurve(const FoamCurveLaw& law, double b);

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_MATERIALS_FOAM_CURVE_H_
