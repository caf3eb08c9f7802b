#ifndef STITCHSIM_CORE_SOLVER_ENERGY_H_
#define STITCHSIM_CORE_SOLVER_ENERGY_H_

#include <cmath>

namespace stitchsim {

// The energy balance of a run at one time t_n (ABAQUS names in brackets), all in [J]:
//   E_total = E_I + E_KE + E_VD + E_FD + E_C + E_AE - E_W, constant for a correct run (thesis
//   Eq. 5.2, with ABAQUS's artificial energy).
// E_I is the exact stored energy of the trusses at u_n plus the incrementally integrated work
// of the solid elements' stress (elastic + plastic, as ABAQUS's ALLIE); E_KE uses
// v_n = v_(n-1/2) + (dt_(n-1) / 2) a_n, the velocity at t_n also when the increment changes
// (the mean (v_(n-1/2) + v_(n+1/2)) / 2 when it does not); E_W and E_VD integrate the powers
// F . v_n with the trapezoidal rule over the steps, which makes the balance exact for a
// constant force on a free mass.
struct EnergyLedger {
  double internal = 0.0;    // E_I  (ALLIE): element energy, eroded elements' included
  double kinetic = 0.0;     // E_KE (ALLKE)
  double viscous = 0.0;     // E_VD (ALLVD): mass-proportional damping + bulk viscosity
  double frictional = 0.0;  // E_FD (ALLFD): from force contributors
  double contact = 0.0;     // penalty energy stored in force contributors
  double artificial = 0.0;  // E_AE (ALLAE): hourglass control work
  double eroded = 0.0;      // part of E_I held by deleted elements (for output; not summed twice)
  double external_work = 0.0;  // E_W  (ALLWK): loads, gravity, prescribed motions, supports
  double total = 0.0;          // E_total (ETOTAL) = the sum above (not eroded) minus E_W
  double balance_error = 0.0;  // E_total - E_total(t = 0)
  double largest = 0.0;        // largest |component| seen so far in the run
  // |balance_error| / largest (0 while nothing has happened).
  double relative_error() const {
    return largest > 0.0 ? (balance_error < 0 ? -balance_error : balance_error) / largest : 0.0;
  }
  // Every summed energy finite (no NaN or Inf).
  bool finite() const {
    for (double v : {internal, kinetic, viscous, frictional, contact, artificial, external_work})
      if (!std::isfinite(v)) return false;
    return true;
  }
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_SOLVER_ENERGY_H_
