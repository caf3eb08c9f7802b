#ifndef STITCHSIM_VERIFICATION_REPORTS_NEEDLE_RUNS_H_
#define STITCHSIM_VERIFICATION_REPORTS_NEEDLE_RUNS_H_

#include <string>
#include <vector>

#include "verification/reports/report_util.h"

namespace stitchsim::reports {

// One run of data/scenes/needle_71rist.toml with the foam mesh and the mass scaling changed.
struct NeedleMesh {
  int elements_r = 30, elements_core = 8, elements_z = 60;
};

// The mesh a report runs: m, or with ctx.quick every count halved (rounded up; the core at
// least 2 elements), so a quick run costs about 1/8 of the full one.
NeedleMesh Sized(const ReportContext& ctx, NeedleMesh m);

// "30 (8 core) x 60".
std::string Label(const NeedleMesh& m);

// The loading knobs of the speed-against-error report: the needle's speed (the scene's 5 m/s;
// the run's duration scales so that it travels as far) and the time-step safety factor.
struct NeedleLoading {
  double speed = 5.0;          // [m/s]
  double safety_factor = 0.9;  // the solver's default
};

// The foam's element formulation of a run ([[axisym_solid]] integration, hourglass,
// hourglass_stiffness, hourglass_viscosity; docs/scenes.md): the default is the scene's.
struct NeedleElement {
  bool full = false;         // "full" integration (2 x 2 Gauss, no hourglass control)
  bool viscous = false;      // hourglass = "viscous" (reduced integration only)
  double stiffness = 0.005;  // hourglass_stiffness (the stiffness form)
  double viscosity = 0.1;    // hourglass_viscosity (the viscous form)
};

// "one point, hourglass stiffness 0.005", "full integration", ...
std::string Label(const NeedleElement& e);

struct NeedleRun {
  double peak_force = 0.0;  // largest F = dE_W/dd over 1 mm windows (thesis Eq. 6.7) [N]
  double peak_d = 0.0;      // where [m]
  double force_29_5 = 0.0;  // F at d = 29.5 mm [N]
  // F at d = kCurveFirst + k kCurveStep, k = 0 .. kCurvePoints - 1 (5 .. 35 mm) [N].
  std::vector<double> curve;
  double dt_min = 0.0;     // [s]
  double ke_ie_max = 0.0;  // largest E_KE / E_I after 1 mm of travel
  double wall_s = 0.0;
  long steps = 0;
  std::string status;
};

inline constexpr double kCurveFirst = 5e-3, kCurveStep = 0.5e-3;  // [m]
inline constexpr int kCurvePoints = 61;                           // up to 35 mm

// Runs once per (mesh, factor, loading, element) in the process: a later call with the same
// arguments (from another report of `report all`) returns the first run's result, its wall time
// included. Safe to call from several threads.
NeedleRun RunNeedle(const NeedleMesh& mesh, double mass_scaling_factor,
                    const NeedleLoading& loading = {}, const NeedleElement& element = {});

}  // namespace stitchsim::reports

#endif  // STITCHSIM_VERIFICATION_REPORTS_NEEDLE_RUNS_H_
