#ifndef STITCHSIM_CORE_MATERIALS_CRUSHABLE_FOAM_H_
#define STITCHSIM_CORE_MATERIALS_CRUSHABLE_FOAM_H_

#include <optional>
#include <string>
#include <vector>

#include "core/materials/ductile_damage.h"
#include "core/materials/solid_material.h"

namespace stitchsim {

// Uniaxial compression yield stress against volumetric plastic strain, piecewise linear.
//   eps_vol_pl: volumetric plastic strain [-], compaction positive (-tr(eps_pl)); the first
//               point is 0 (the virgin foam) and the points increase strictly.
//   sigma_c:    uniaxial compression yield stress [Pa], positive, non-decreasing; sigma_c[0] is
//               the initial yield stress sigma_c0.
// Outside the table:
//   - beyond the last point the curve is EXTRAPOLATED LINEARLY with the slope of the last
//     segment (never held flat: a densifying foam must keep stiffening; tabulate far enough,
//     e.g. beyond the largest compaction expected, if the extrapolated slope is not wanted);
//   - below 0 (dilation of the virgin foam, e.g. in hydrostatic tension) sigma_c stays at
//     sigma_c0, as ABAQUS holds table data outside their range, so pc never drops below pc0.
struct HardeningCurve {
  std::vector<double> eps_vol_pl;  // [-]
  std::vector<double> sigma_c;     // [Pa]

  // sigma_c at eps [Pa], with the extrapolation above. Not for the hot loop (binary search).
  double Evaluate(double eps) const;
};

// Parameters of the ABAQUS crushable foam with volumetric hardening (*CRUSHABLE FOAM,
// HARDENING=VOLUMETRIC) plus optional ductile damage. SI units.
struct CrushableFoamParameters {
  double youngs_modulus = 0.0;  // E [Pa], > 0
  double poisson_ratio = 0.0;   // nu (elastic), in [0, 0.5)
  double density = 0.0;         // [kg/m^3], > 0
  double k = 1.0;               // sigma_c0 / pc0, in (0, 3)
  double kt = 0.1;              // pt / pc0, >= 0
  HardeningCurve hardening;     // at least 2 points
  std::optional<DuctileDamageParameters> damage;
};

// Crushable foam plasticity with volumetric hardening (ABAQUS), optionally with ductile damage.
//
// Invariants: p = -tr(sigma)/3 (compression positive), q = sqrt(1.5 s:s) (von Mises),
// s = sigma + p I.
// Yield surface, an ellipse in the p-q plane through p = -pt and p = pc:
//   F = sqrt(q^2 + alpha^2 (p - p0)^2) - B = 0,  p0 = (pc - pt)/2,  B = alpha (pc + pt)/2,
//   alpha = 3k / sqrt((3kt + k)(3 - k)); equivalently phi = q^2 + alpha^2 (p - pc)(p + pt) = 0.
// Hardening: pt = kt pc0 stays fixed (pc0 = sigma_c0 / k); pc follows the curve through the
// uniaxial compression point (p, q) = (sigma_c/3, sigma_c):
//   pc = sigma_c [sigma_c (1/alpha^2 + 1/9) + pt/3] / (pt + sigma_c/3),  sigma_c(eps_vol_pl).
// (Derived here: putting (sigma_c/3, sigma_c) into phi = 0 gives (pc - a)(a + pt) =
// sigma_c^2/alpha^2 with a = sigma_c/3; for sigma_c = sigma_c0 it returns pc0, which is how
// alpha is defined.)
// Flow: non-associated, potential G = sqrt(q^2 + 4.5 p^2), deps_pl = dlambda dG/dsigma =
// dlambda (1.5 s - 1.5 p I)/G: in uniaxial compression the plastic Poisson's ratio is 0.
//
// Return mapping (backward Euler, closest point in the metric of the flow potential): with the
// trial stress (p*, q*, s*) and the scaled multiplier mu = dlambda/G at t_(n+1), s = t s*,
// q = t q*, p = p* t / (r + (1 - r) t), where t = 1/(1 + 3 G mu) in (0, 1], r = 1.5 K / G
// (r = 1 for nu = 0: a radial return in the p-q plane). The volumetric plastic strain
// increment is 1.5/G p* (1 - t)/(r + (1 - r) t). The scalar phi(t) = 0 is solved by a Newton
// iteration kept inside a bracket (bisection when a step leaves it): phi(0) < 0 < phi(1) when
// pt > 0, so a root always exists, for any increment (there is no division by q or G, so pure
// shear, the hydrostatic axis and the tension apex p = -pt need no special case). The first
// guess is the root of the frozen-hardening quadratic in t (exact for nu = 0 without hardening).
// With kt = 0 a trial with p* <= 0 returns to the apex, the stress-free state. Convergence:
// |F|/B <= 1e-12. Points are taken in blocks of 16: a vectorised pass does the trial, the
// yield check and, for the plastic points, the guess plus 1 (nu = 0) or 2 Newton steps on the
// current table segment; a point it cannot finish to the tolerance (segment change, large
// step, dilation below eps_vol_pl = 0, kt = 0 apex, damage under way, failed) goes through the
// bracketed scalar return. Cost (bench_foam, one core): about 7-9 ns per elastic and 13-18 ns
// per plastic point and step.
//
// PEEQ: the plastic work conjugate to the uniaxial compression yield stress,
// dPEEQ = sigma : deps_pl / sigma_c (taken as ABAQUS's definition for its crushable foam
// models; we have not seen it verbatim in a stored copy of the manual). It is
// the axial plastic strain in uniaxial compression (where sigma : deps_pl = sigma_c |deps_pl_xx|)
// and, unlike the volumetric strain, it grows in shear and in hydrostatic tension too, so the
// damage initiation criterion sees every kind of plastic flow.
//
// Damage (optional, see ductile_damage.h): the yield stress sigma_y of the evolution law is
// the current uniaxial compression yield stress sigma_c(eps_vol_pl) (undamaged); sigma_y0 is
// sigma_c at initiation. The stress returned is (1 - D) sigma_bar. The undamaged stress
// sigma_bar is NOT stored in the state: it is recovered on entry as stress / (1 - D), exact to
// round-off (the same stored D is used both ways) and consistent with a stress array that the
// element rotates between steps. The stress array must therefore hold, on entry, what the
// previous Update returned (rotated or not). A failed point (D >= D_max) returns zero stress
// and is no longer updated.
//
// State per point (num_state() doubles; the first 4 always, the last 4 only with damage):
//   [0] eps_vol_pl   volumetric plastic strain, compaction positive [-]
//   [1] PEEQ         equivalent plastic strain as above [-]
//   [2] pc           current hydrostatic compression yield stress [Pa] (cached from [0])
//   [3] segment      index of the hardening-table segment holding [0] (an integer)
//   [4] D            damage variable [-]
//   [5] omega_D      damage initiation criterion PEEQ/eps_D [-] (>= 1: initiated)
//   [6] u_pl         plastic displacement since initiation [m]
//   [7] sigma_y0     yield stress at damage initiation [Pa] (0 before)
// Failed(state) is true once D >= D_max.
class CrushableFoam final : public SolidMaterial {
 public:
  enum StateIndex {
    kEpsVolPl = 0,
    kPeeq = 1,
    kPc = 2,
    kSegment = 3,
    kDamage = 4,
    kInitiation = 5,
    kPlasticDisplacement = 6,
    kYieldAtInitiation = 7
  };

  // Throws Error (naming the parameter, its value and what is allowed) for: E <= 0, nu outside
  // [0, 0.5), density <= 0, k outside (0, 3), kt < 0, a curve with fewer than 2 points,
  // unequal lengths, first eps_vol_pl not 0, eps_vol_pl not strictly increasing, sigma_c <= 0
  // or decreasing, and bad damage parameters.
  explicit CrushableFoam(const CrushableFoamParameters& p);

  std::string name() const override { return "crushable foam"; }
  double density() const override { return density_; }
  double bulk_modulus() const override { return bulk_; }
  double shear_modulus() const override { return shear_; }
  int num_state() const override { return damage_ ? 8 : 4; }
  std::vector<std::string> StateNames() const override;
  void InitState(double* state) const override;
  void Update(int n, const double* deps, const double* char_length, double* stress,
              double* state) const override;
  bool Failed(const double* state) const override {
    return damage_ && state[kDamage] >= damage_->max_degradation;
  }

  // Model quantities (for tests and output).
  double alpha() const { return alpha_; }
  double pt() const { return pt_; }
  double pc0() const { return pc0_; }
  // pc [Pa] for a uniaxial compression yield stress sigma_c [Pa].
  double PcOfSigmaC(double sigma_c) const;
  // F / B for a stress (6 components) and pc: 0 on the surface, < 0 inside.
  double NormalizedYield(const double* stress, double pc) const;

 private:
  // Points are updated in blocks: a vectorised pass (elastic trial, and a return mapping with
  // a fixed number of Newton steps on the current table segment) and, for the points it could
  // not finish (segment change, large increment, dilation of the virgin foam, kt = 0 apex,
  // damage under way, failed), the general scalar return of UpdatePoint.
  static constexpr int kBlock = 16;
  template <bool kRadial, bool kDamaged>
  void UpdateBlock(int nb, const double* deps, const double* char_length, double* stress,
                   double* state) const;
  template <bool kRadial, bool kDamaged>
  void UpdatePoint(const double* deps, double char_length, double* stress, double* state) const;

  double density_, bulk_, shear_, lambda_;
  double alpha_, alpha2_, pt_, pc0_;
  // a1 = 1/alpha^2 + 1/9, in pc = sc (a1 sc + pt/3) / (pt + sc/3) (the uniaxial point on the
  // ellipse).
  double pc_coefficient_;
  // r = 1.5 K / G, the return's ratio of the volumetric to the deviatoric stiffness (1 at nu = 0).
  double stiffness_ratio_;
  bool radial_;                            // nu == 0: r = 1
  std::vector<double> eps_, sig_, slope_;  // the table, slope_ per segment
  std::vector<double> eps_hi_;             // upper end of each segment (+inf for the last)
  int segments_;
  std::optional<DuctileDamageParameters> damage_;
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_MATERIALS_CRUSHABLE_FOAM_H_
