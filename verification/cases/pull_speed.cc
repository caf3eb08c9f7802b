// Verification case pull_speed: the die benchmark pulled fast and slow (thesis Section 5.2.2,
// Figure 5.4: a pull in 0.01 s shows a stress wave, one in 1.0 s does not). Our yarn is fed
// over the die, as a yarn is in stitching: its lead-in end is free along the lead-in and held
// back by the thesis's 1 mN preload; the other end is pulled 12 mm (the thesis's 12.16 mm)
// along the lead-out at constant speed v = 12 mm / T from t = 0, for T = 0.01, 0.1 and 1.0 s.
// Oracle (d'Alembert): a velocity step v at the end of a bar launches a tension front
// sigma = rho c v (c = sqrt(E / rho) = 1613 m/s), so before any reflection returns the end
// carries T_b + rho c A v: 1.75 N, 0.175 N and 0.0175 N above the 1 mN preload, i.e. a stress
// wave of 2.2 MPa, 0.22 MPa and 0.022 MPa, which the thesis saw against a quasi-static stress
// "close to zero". The window, 1.5 to 6 us after the start, lies before the front, reflected
// where the yarn meets the die 5.7 mm away, returns (7.1 us).
// The row takes the tension the pull adds, 2 (T(v) - T(v / 2)) from a twin run at half the
// speed: before the front reaches the die the chain is linear, so the difference removes what
// does not scale with v, chiefly the preload's own state at the end (the contact forces over the
// wrap start from zero, so the 1 mN is not in equilibrium at t = 0: at the slow pull, where it is
// 5 % of the end tension, it put T - T_b off rho c A v by 1.7e-3). What is left is the lumped
// chain's answer to a velocity step, an overshoot that rings about the impedance value with a
// period of about two element transit times (0.8 us), which the window average over 15 steps
// reduces: measured 9.4e-5 at all three speeds. Its estimate: the same difference on a chain of
// half the element length (2.6e-4: the window catches the ringing at another phase, so the
// finer chain is not closer, but both lie within the difference); tolerance 3 x that.
#include <cmath>
#include <cstdio>

#include "core/solver/explicit_solver.h"
#include "scenes/die.h"
#include "verification/cases/cases.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace {

// The pulled end's mean tension over the window 1.5..6 us [N] (NaN if the run stopped).
double EndTension(double pull_time, int refine, double* wall) {
  scenes::DieSetup d;
  d.mu = 0.3;
  d.feed_tension = 1e-3;
  d.pull_distance = 12e-3;
  d.constant_speed = true;
  d.pull_time = pull_time;
  d.elements = 44 * refine;  // 29.5 mm: a 15 mm lead-in, so that 12 mm can be fed
  d.element_length /= refine;
  d.lead_out = 5.72e-3;
  scenes::DieGeometry g;
  SceneSpec s = scenes::DieScene(d, &g);
  s.solver.duration = 6e-6;  // only the front matters here
  s.solver.output_interval = 1e-300;
  PreparedRun run = PrepareRun(s);
  Model& m = run.model;
  ExplicitSolver solver(m, run.settings);
  double sum = 0.0;
  int count = 0;
  solver.AddObserver([&](const StepInfo& i) {
    if (i.time < 1.5e-6) return;
    sum += m.trusses[0].AxialForces(m.nodes).back();
    ++count;
  });
  Stopwatch w;
  const RunResult r = solver.Run();
  if (wall) *wall += w.Seconds();
  return r.status == RunStatus::kCompleted && count > 0 ? sum / count : NAN;
}

}  // namespace

std::vector<CheckRow> RunPullSpeed() {
  const std::string name = "pull_speed";
  std::vector<CheckRow> rows;
  const scenes::DieSetup d;
  const double area = M_PI * d.fibre_radius * d.fibre_radius;
  const double c = std::sqrt(3e9 / 1153.0);
  for (double pull_time : {0.01, 0.1, 1.0}) {
    double wall = 0.0;
    const double v = 12e-3 / pull_time;
    const double t1 = EndTension(pull_time, 1, &wall), t_half = EndTension(2 * pull_time, 1, &wall);
    const double f1 = EndTension(pull_time, 2, &wall), f_half = EndTension(2 * pull_time, 2, &wall);
    const double expected = 1153.0 * c * area * v;
    const double got = 2.0 * (t1 - t_half), fine = 2.0 * (f1 - f_half);
    std::fprintf(stderr,
                 "  pull in %.2f s: end tension %.6g N (v / 2: %.6g N), from the pull %.6g N, on "
                 "the chain of half the element length %.6g N; rho c A v %.6g N; T - T_b - rho "
                 "c A v %.3g of it\n",
                 pull_time, t1, t_half, got, fine, expected, (t1 - 1e-3 - expected) / expected);
    char q[128];
    std::snprintf(q, sizeof q, "pull in %.2f s: end tension from the pull, 2 (T(v) - T(v/2)) [N]",
                  pull_time);
    rows.push_back(MakeEstimatedRow(name, q, expected, got, std::abs(got - fine) / expected, wall));
  }
  return rows;
}

}  // namespace stitchsim::cases
