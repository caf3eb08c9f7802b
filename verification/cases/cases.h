#ifndef STITCHSIM_VERIFICATION_CASES_CASES_H_
#define STITCHSIM_VERIFICATION_CASES_CASES_H_

#include <vector>

#include "verification/check.h"

// One function per verification case; each case's source file states its scene, oracle and
// the reason for each tolerance.
namespace stitchsim::cases {

std::vector<CheckRow> RunTable56();          // cases/table_5_6.cc
std::vector<CheckRow> RunFig516();           // cases/fig_5_16.cc
std::vector<CheckRow> RunEnergyBalance();    // cases/energy_balance.cc
std::vector<CheckRow> RunBarWave();          // cases/bar_wave.cc
std::vector<CheckRow> RunCapstan();          // cases/capstan.cc
std::vector<CheckRow> RunPullSpeed();        // cases/pull_speed.cc
std::vector<CheckRow> RunBundle();           // cases/bundle_case.cc
std::vector<CheckRow> RunLocking();          // cases/locking.cc
std::vector<CheckRow> RunFoam();             // cases/foam.cc
std::vector<CheckRow> RunNeedle();           // cases/needle.cc
std::vector<CheckRow> RunCavity();           // cases/cavity.cc
std::vector<CheckRow> RunContactLaws();      // cases/contact_laws.cc
std::vector<CheckRow> RunImplicit();         // cases/implicit.cc
std::vector<CheckRow> RunImplicitIda();      // cases/implicit_ida.cc
std::vector<CheckRow> RunImplicitBundle();   // cases/implicit_bundle.cc
std::vector<CheckRow> RunImplicitLocking();  // cases/implicit_locking.cc
std::vector<CheckRow> RunImplicitNeedle();   // cases/implicit_needle.cc

}  // namespace stitchsim::cases

#endif  // STITCHSIM_VERIFICATION_CASES_CASES_H_
