#include "verification/suite.h"

#include <cstdlib>

#include "verification/cases/cases.h"

#ifndef STITCHSIM_DATA_DIR
#error "STITCHSIM_DATA_DIR must be defined by the build"
#endif

namespace stitchsim {

const std::vector<VerificationCase>& DefaultSuite() {
  static const std::vector<VerificationCase> suite = {
      {"table_5_6", "Table 5.6: n = 4 frequency of the Table 5.5 string, strains 1e-7 .. 1e-3",
       cases::RunTable56},
      {"fig_5_16", "Figure 5.16: frequency against element length, observed order",
       cases::RunFig516},
      {"energy_balance",
       "undamped prestressed string, 1e5 steps: energy balance; v_n of a free fall with a "
       "changing increment",
       cases::RunEnergyBalance},
      {"bar_wave", "axial pulse arrival at L/c in a free bar", cases::RunBarWave},
      {"capstan", "die benchmark: capstan ratio, distribution and Hooke's law", cases::RunCapstan},
      {"pull_speed", "die benchmark pulled fast and slow: the stress wave rho c v",
       cases::RunPullSpeed},
      {"bundle", "die benchmark with 7 and 19 fibres: the bundle's capstan ratio",
       cases::RunBundle},
      {"locking", "yarn pulled over a sharp edge: tension oscillation, node vs segment contact",
       cases::RunLocking},
      {"foam",
       "crushable foam through CAX4R-like elements: uniaxial, disc, hydrostatic, wave, "
       "objectivity, damage, the hoop, hourglass and bulk-viscosity terms",
       cases::RunFoam},
      {"needle",
       "blunt and sharp needle into Rohacell 71 RIST: Coulomb sliding, energy split, crushing "
       "force",
       cases::RunNeedle},
      {"cavity",
       "the foam a needle pushes aside against the quasi-static cavity expansion: plane-strain "
       "strip, a cone widening a predrilled hole",
       cases::RunCavity},
      {"contact_laws",
       "the contacts' own laws: the penalty of a chain and of a foam element at rest on a plane, "
       "Coulomb sliding of a fibre on a fibre",
       cases::RunContactLaws},
      {"implicit",
       "KINSOL static equilibrium of the same Model: point-loaded string, elastic catenary (also "
       "explicit, damped to rest)",
       cases::RunImplicit},
      {"implicit_ida",
       "IDA (BDF) quasi-static twin of the same Model: frictional die, held foam disc",
       cases::RunImplicitIda},
      {"implicit_bundle",
       "IDA quasi-static twin of the 7-fibre die bundle (fibre-fibre contact), mu = 0.3",
       cases::RunImplicitBundle},
      {"implicit_locking",
       "IDA quasi-static twin of the locking case: yarn over a sharp edge, mu = 0.3",
       cases::RunImplicitLocking},
      {"implicit_needle",
       "IDA quasi-static twin of the blunt needle into Rohacell 71 RIST, with element deletion",
       cases::RunImplicitNeedle},
  };
  return suite;
}

std::string DataPath(const std::string& relative) {
  const char* env = std::getenv("STITCHSIM_DATA_DIR");
  const std::string base = env && *env ? env : STITCHSIM_DATA_DIR;
  return base + "/" + relative;
}

}  // namespace stitchsim
