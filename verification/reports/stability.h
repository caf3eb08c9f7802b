#ifndef STITCHSIM_VERIFICATION_REPORTS_STABILITY_H_
#define STITCHSIM_VERIFICATION_REPORTS_STABILITY_H_

#include <string>
#include <utility>
#include <vector>

#include "core/solver/explicit_solver.h"
#include "core/solver/quasi_static.h"
#include "verification/reports/report_util.h"

namespace stitchsim::reports {

// The hard cases of the stability report. Each function builds its scene, runs it and returns
// what the test (tests/verification/stability_test.cc) asserts and the report lists. The
// expected outcome of each is in its comment; StabilitySuite checks the same criteria.

// A finished run, with whether every node's u and v is finite at its end.
struct CaseRun {
  RunResult run;
  bool finite_state = true;
  std::vector<QuasiStaticCheck> checks;
};

// The Table 5.5 string (N = 100, prestrain 1e-3, mode 1 at 1e-4 m) with dt = factor x the
// stable limit, at most 20000 steps. Expected: stopped (kUnstable or kNonFinite) within 100
// steps of the blow-up, which is the first step at which the same run without the guard has a
// balance error of 100 % of the largest energy; the message names the element (yarn[...]).
struct TimeStepCase {
  CaseRun guarded;
  long blow_up_step = -1;  // -1: the unguarded run never blew up
};
TimeStepCase TimeStepAboveLimit(double factor);

// A yarn hanging slack (a semicircle of length pi/2 x the span, stress-free) between two fixed
// supports 0.1 m apart, released under gravity, 50 ms. Expected: completes, finite.
CaseRun SlackChain();

// A string at zero tension (prestrain 0) between fixed ends, given a transverse velocity of
// 0.1 m/s in the shape of mode 1: no transverse stiffness until it stretches. 2 ms. Expected:
// completes, finite.
CaseRun ZeroTensionString();

// A 0.1 m yarn at prestrain 1e-3, fixed at x = 0 and released at x = L at t = 0: an unloading
// wave runs to the fixed end; at t = L/c the whole bar moves at c eps0 unstrained, so its
// kinetic energy equals the initial strain energy. Run to 1.5 L/c.
struct SnapBackCase {
  CaseRun r;
  double strain_energy0 = 0.0;     // E_I at t = 0 [J]
  double peak_kinetic = 0.0;       // largest E_KE over the run [J]
  double transit_time = 0.0;       // L / c [s]
  double peak_kinetic_time = 0.0;  // [s]
};
SnapBackCase SnapBack();

// A steel plate (E = 210 GPa, 1 mm) meshed onto the top of a Rohacell 71 RIST disc
// (r = h = 10 mm, crushable foam), hitting it at 5 m/s, 0.2 ms: a stiffness ratio of 2800.
// Expected: completes, finite, the critical element a steel one.
CaseRun SteelOnFoam();

// The die benchmark with mu = 1 over a helical wrap of `turns` turns advancing 2 mm a turn,
// pulled by 0.1 % of its length over 10 ms. Expected: completes, finite; the tension ratio is
// reported against exp(mu alpha cos psi) (the slip may not reach the low end).
struct HelixCase {
  CaseRun r;
  double ratio = 0.0;         // T_high / T_low
  double oracle_ratio = 0.0;  // capstan with the helix angle
  // Largest |T_e / (T_high exp(-mu (alpha - theta_e))) - 1| over the last half turn.
  double worst_near_high_end = 0.0;
};
HelixCase HelicalWrap(double turns);

// The one-fibre die benchmark (pi/2, mu = 0.3, 30 elements) pulled over pull_time with fixed
// mass scaling `factor`. Expected (for pull_time 1 ms = 80 axial transits): the quasi-static
// checks pass unscaled and fail (KE/IE) at 100x and more.
struct MassScaledDie {
  CaseRun r;
  double ratio = 0.0;  // T_high / T_low
  bool flagged = false;
};
MassScaledDie MassScaledDieRun(double factor, double pull_time);

// The Table 5.5 string (N = 100, prestrain 1e-3) in free vibration in mode 1 (1e-4 m) for
// `steps` steps. Expected: no drift: |balance error| stays at the round-off of the ledger.
struct FreeVibrationCase {
  CaseRun r;
  double vibration_energy = 0.0;  // E_KE + E_I - prestress energy at t = 0 [J]
  double final_error = 0.0;       // |balance error| at the end [J]
  double max_relative = 0.0;      // largest |balance error| / largest energy over the run
  double dt = 0.0;                // [s]
  // |balance error| / vibration energy at about 100 evenly spaced steps (step, value).
  std::vector<std::pair<long, double>> history;
};
FreeVibrationCase FreeVibration(long steps);

// One Rohacell 71 RIST element (1 x 1 mm at the axis) crushed by two heights in 5 us. Without
// damage: kInverted, the message naming foam[0], the step and the position. With damage: the
// element is deleted with a warning naming it.
struct InvertedCase {
  CaseRun r;
  int inversions = 0;
  int deleted = 0;
};
InvertedCase InvertedFoam(bool damage);

// data/scenes/needle_71rist_calibration.toml at 50 m/s (ramp 4 us), 0.3 ms (15 mm of travel).
// Expected: completes or stops with a status and message, never non-finite.
CaseRun FastNeedle();

// One row of the report.
struct StabilityOutcome {
  std::string name, scenario, expected, observed;
  bool pass = false;
  double wall_s = 0.0;
};

// Runs every case above (in parallel, ctx.jobs) and judges it by its expected outcome.
// vibration_steps: steps of the free-vibration case (the report runs 1e7); when `vibration`
// is given, that run is also returned there (for the drift figure, so it runs once).
std::vector<StabilityOutcome> StabilitySuite(const ReportContext& ctx, long vibration_steps,
                                             FreeVibrationCase* vibration = nullptr);

// Writes ctx.out_dir/stability.md and stability.csv; returns true when every outcome passed.
bool WriteStabilityReport(const ReportContext& ctx, long vibration_steps);

}  // namespace stitchsim::reports

#endif  // STITCHSIM_VERIFICATION_REPORTS_STABILITY_H_
