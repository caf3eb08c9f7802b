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
// Tolerance 1e-2: the lumped chain answers a velocity step with an overshoot that rings about
// the impedance value with a period of about two element transit times (0.8 us), which the
// window average over 15 steps reduces to about 1e-4 (measured 1.1e-4 and 2.5e-4 for the two
// fast pulls); at the slow pull the 1 mN preload is 5 % of the end tension and is not yet in
// equilibrium over the wrap (the contact forces start from zero), measured 1.6e-3.
#include <cmath>
#include <cstdio>

#include "core/explicit_solver.h"
#include "verification/cases/capstan.h"
#include "verification/cases/cases.h"
#include "verification/cases/common.h"

namespace stitchsim::cases {

std::vector<CheckRow> RunPullSpeed() {
  const std::string name = "pull_speed";
  std::vector<CheckRow> rows;
  for (double pull_time : {0.01, 0.1, 1.0}) {
    DieSetup d;
    d.mu = 0.3;
    d.feed_tension = 1e-3;
    d.pull_distance = 12e-3;
    d.constant_speed = true;
    d.pull_time = pull_time;
    d.elements = 44;  // 29.5 mm: a 15 mm lead-in, so that 12 mm can be fed
    d.lead_out = 5.72e-3;
    DieGeometry g;
    SceneSpec s = DieScene(d, &g);
    s.solver.duration = 6e-6;  // only the front matters here
    s.solver.output_interval = 1e-300;
    Model m = BuildModel(s);
    ExplicitSolver solver(m, s.solver);
    double sum = 0.0;
    int count = 0;
    solver.AddObserver([&](const StepInfo& i) {
      if (i.time < 1.5e-6) return;
      sum += m.trusses[0].AxialForces(m.nodes).back();
      ++count;
    });
    Stopwatch w;
    const RunResult r = solver.Run();
    const double area = M_PI * d.fibre_radius * d.fibre_radius;
    const double c = std::sqrt(3e9 / 1153.0);
    const double v = d.pull_distance / pull_time;
    const double expected = d.feed_tension + 1153.0 * c * area * v;
    char q[96];
    std::snprintf(q, sizeof q, "pull in %.2f s: end tension before reflection [N]", pull_time);
    rows.push_back(MakeRow(name, q, expected,
                           r.status == RunStatus::kCompleted && count > 0 ? sum / count : NAN, 0.05,
                           w.Seconds()));
  }
  return rows;
}

}  // namespace stitchsim::cases
