#ifndef STITCHSIM_VERIFICATION_CASES_CAVITY_H_
#define STITCHSIM_VERIFICATION_CASES_CAVITY_H_

// What the three files of the cavity case share (cavity.cc: the oracle slice, the thesis cone and
// the slender cones; cavity_strip.cc: the strip; cavity_friction.cc: the slender cones with
// friction). The case, its rows and their tolerances are described in cavity.cc's header.
#include <cmath>
#include <vector>

#include "core/materials/crushable_foam.h"
#include "scenes/needle.h"
#include "verification/check.h"
#include "verification/oracles/cavity_expansion.h"

namespace stitchsim::cases::cavity {

const char* const kName = "cavity";
constexpr double kR = scenes::needle::kRadius;  // 1.5 mm
constexpr double kA0 = 0.25 * kR;               // the predrilled hole
constexpr double kB0 = 7.5e-3;                  // outer radius, fixed
constexpr double kStripHeight = 0.1e-3;
constexpr double kPushTime = 2e-3;  // the strip's smooth step [s]
constexpr double kConePenalty = 1.0;
constexpr double kSlenderMassScaling = 10.0;

struct ConeResult {
  double crushing = NAN;       // dE_I/dd over the window [N]
  double body_pressure = NAN;  // over the depth band at the end [Pa]
  double body_friction = NAN;  // the body's friction traction over the band at the end [Pa]
  // The axial friction on every contact node off the body (the tip and its fillet), averaged
  // over the last 1 mm of travel [N].
  double tip_friction = NAN;
  double sliding = NAN;         // fraction of the body nodes sliding at the end
  std::vector<double> profile;  // body pressure per 1 mm of depth at the end [Pa]
  long steps = 0;
  double wall = 0.0, ke_ie = 0.0;
};

// A cone of tip length L through the predrilled disc (friction: the contact's mu), to
// d_end = L + 5.2 mm (the body then reaches 5 mm below the top, past the band 2..4 mm), the disc
// 1.5 mm taller.
struct ConeSpec {
  int n = 4;                 // core elements over [a0, R]
  double tip_length = 6e-3;  // L [m]
  double mass_scaling = scenes::needle::kMassScaling;
  double window_lo = 0.0, window_hi = 0.0;  // d range of the crushing part [m], or none
  double friction = 0.0;                    // the contact's mu
  double body = 5.2e-3;                     // the body's length inside at the end [m]
};
constexpr double kBandLo = 2e-3, kBandHi = 4e-3;  // depth below the top [m]

// Runs one cone (cs) through the predrilled disc of the foam.
ConeResult RunCone(const CrushableFoamParameters& foam, const ConeSpec& cs);

// The plane-strain slice, the oracle of every row, with its spec and wall time.
struct PlaneSlice {
  oracles::CavityExpansionSpec spec;
  oracles::CavityExpansionResult result;
  double wall = 0.0;
  double p0 = NAN, w0 = NAN;  // p(R) [Pa] and W(R) [N]
};

// Part 1 (cavity_strip.cc): the strip at two meshes and pushed twice as slowly, its rows against
// the slice, then its order study.
void AddStripRows(const CrushableFoamParameters& foam, double sc0, const PlaneSlice& plane,
                  std::vector<CheckRow>* rows);

// The slice's radial fields at the end, a = R (cavity_strip.csv).
void WriteStripFields(const oracles::CavityExpansionResult& plane);

// Part 4: the slender cones with friction mu = 0.3; the friction on the tip and on the body
// against the slice with the wall shear.
void AddFrictionRows(const CrushableFoamParameters& foam, double sc0, std::vector<CheckRow>* rows);

}  // namespace stitchsim::cases::cavity

#endif  // STITCHSIM_VERIFICATION_CASES_CAVITY_H_
