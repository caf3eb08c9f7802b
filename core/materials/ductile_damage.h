#ifndef STITCHSIM_CORE_MATERIALS_DUCTILE_DAMAGE_H_
#define STITCHSIM_CORE_MATERIALS_DUCTILE_DAMAGE_H_

#include <algorithm>
#include <cmath>

namespace stitchsim {

// ABAQUS-type ductile damage with fracture-energy (plastic displacement) evolution, as the
// thesis used it for Rohacell 71 RIST (Table 6.4), written as plain functions of a material
// point's equivalent plastic strain so that any plasticity model can use it.
//
// Initiation: omega_D = PEEQ / eps_D reaches 1. eps_D is a constant: the dependence on stress
// triaxiality and strain rate is not modelled (the thesis found both irrelevant and set them to
// an arbitrary 1.0).
// Evolution, after initiation, in the plastic displacement u_pl = integral L dPEEQ (L = the
// element's characteristic length [m], given per point and step):
//   kLinear:      D = u_pl / u_f, u_f = 2 G_f / sigma_y0, with sigma_y0 the (undamaged) yield
//                 stress at initiation, as ABAQUS does. The dissipated energy per unit area is
//                 then the triangle 0.5 sigma_y0 u_f = G_f (for a constant yield stress).
//   kExponential: D = 1 - exp(-integral(sigma_y du_pl) / G_f), sigma_y the current undamaged
//                 yield stress. D never reaches 1; we set D = 1 once D >= kExponentialCutoff
//                 (99 % of G_f dissipated), our choice, so that the point can fail.
// D is capped at d_max; a point with D >= d_max has failed (its element is to be deleted).
// The stress is sigma = (1 - D) sigma_bar with sigma_bar the undamaged (effective) stress.
struct DuctileDamageParameters {
  enum class Evolution { kLinear, kExponential };

  double initiation_strain = 0.0;  // eps_D: PEEQ at initiation [-], > 0
  double fracture_energy = 0.0;    // G_f [J/m^2], > 0
  Evolution evolution = Evolution::kLinear;
  double max_degradation = 1.0;  // D_max, in (0, 1]
};

inline constexpr double kExponentialCutoff = 0.99;

// Throws Error naming the parameter, its value and what is allowed.
void ValidateDuctileDamage(const DuctileDamageParameters& p);

// Damage history of one material point.
struct DamageHistory {
  double damage = 0.0;                // D [-]
  double initiation = 0.0;            // omega_D = PEEQ / eps_D [-]; >= 1 once initiated
  double plastic_displacement = 0.0;  // u_pl since initiation [m]
  double yield_at_initiation = 0.0;   // sigma_y0 [Pa], 0 before initiation
};

// Advances the damage of a point whose PEEQ went from peeq_n to peeq_n + dpeeq in this step.
// sigma_y_init: the undamaged yield stress at the PEEQ = eps_D crossing [Pa] (read only in the
// step that crosses it); sigma_y: the undamaged yield stress at the end of the step [Pa];
// length: the characteristic length L [m]. Only the part of dpeeq beyond eps_D counts, so that
// damage starts exactly at PEEQ = eps_D whatever the step.
inline void AdvanceDuctileDamage(const DuctileDamageParameters& p, double peeq_n, double dpeeq,
                                 double sigma_y_init, double sigma_y, double length,
                                 DamageHistory& h) {
  const double peeq = peeq_n + dpeeq;
  h.initiation = peeq / p.initiation_strain;
  if (peeq < p.initiation_strain) return;
  double dpost = dpeeq;  // PEEQ increment beyond initiation
  if (peeq_n < p.initiation_strain) {
    dpost = peeq - p.initiation_strain;
    h.yield_at_initiation = sigma_y_init;
  }
  const double du = length * dpost;
  h.plastic_displacement += du;
  double d;
  if (p.evolution == DuctileDamageParameters::Evolution::kLinear) {
    // D = u_pl / u_f with u_f = 2 G_f / sigma_y0.
    d = h.plastic_displacement * h.yield_at_initiation / (2.0 * p.fracture_energy);
  } else {
    // 1 - D_(n+1) = (1 - D_n) exp(-sigma_y du / G_f): the integral form, step by step.
    d = 1.0 - (1.0 - h.damage) * std::exp(-sigma_y * du / p.fracture_energy);
    if (d >= kExponentialCutoff) d = 1.0;
  }
  h.damage = std::min(std::max(d, h.damage), p.max_degradation);
}

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_MATERIALS_DUCTILE_DAMAGE_H_
