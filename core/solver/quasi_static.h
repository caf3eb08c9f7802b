#ifndef STITCHSIM_CORE_SOLVER_QUASI_STATIC_H_
#define STITCHSIM_CORE_SOLVER_QUASI_STATIC_H_

#include <string>
#include <vector>

#include "core/solver/energy.h"
#include "core/solver/explicit_solver.h"

namespace stitchsim {

// The thesis's quasi-static criteria (Section 5.3.2) on a finished run: the kinetic energy
// below 5 % of the internal energy (it cites 5-10 %) over the second half of the run, the
// viscous dissipation below 10 % of the external work, and the penalty (contact) energy below
// 5 % of the internal energy (a penalty that stores much of the work is too soft), and the
// artificial (hourglass) energy of solids below 5 % of the internal energy (the usual ABAQUS
// guidance, ALLAE/ALLIE). A check whose denominator is zero is not applicable and is left out.
struct QuasiStaticCheck {
  std::string name;  // "KE/IE", "VD/W", "contact/IE", "artificial/IE"
  double value = 0.0;
  double limit = 0.0;
  bool pass = false;  // printed PASS, else WARN
};

std::vector<QuasiStaticCheck> QuasiStaticChecks(const RunResult& run);

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_SOLVER_QUASI_STATIC_H_
