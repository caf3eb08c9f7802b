// Verification case bar_wave (data/scenes/bar_pulse.toml): a smooth-step axial push of the start
// node of a free 100 mm bar of 200 trusses. Oracle (d'Alembert): the velocity pulse
// v(t) = u0/t_p * s'(t/t_p) travels at c = sqrt(E/rho) and doubles at the free far end, whose
// velocity therefore peaks at L/c + t_p/2 with the value 2 * 1.875 u0/t_p.
// Both rows' errors come from the lumped chain's dispersion (its group velocity falls below c
// only for wavelengths near the element length; the pulse is 20 elements long, and the
// dispersion spreads it, lowering the peak by 1.0 % here); the bar is run again with twice the
// elements for the estimates, which the code states at the rows.
#include "verification/oracles/bar_wave.h"

#include <algorithm>
#include <cmath>

#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "verification/cases/cases.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace {

struct Peak {
  double t = NAN, v = NAN, wall = 0.0;
};

// The far-end velocity peak of the scene with `factor` times its elements (a parabola through
// the three samples around the largest).
Peak FarEndPeak(SceneSpec s, int factor) {
  s.chains.at(0).elements *= factor;
  s.solver.output_interval = 1e-300;  // below any increment: the observer sees every step
  PreparedRun run = PrepareRun(s);
  const int probe = run.model.NodeSet("bar.end").at(0);
  std::vector<double> t, v;
  ExplicitSolver every_step(run.model, run.settings);
  every_step.AddObserver([&](const StepInfo& i) {
    t.push_back(i.time);
    v.push_back((*i.velocity)[0][probe]);
  });
  Stopwatch w;
  const RunResult r = every_step.Run();
  Peak out;
  out.wall = w.Seconds();
  if (r.status != RunStatus::kCompleted || t.size() < 3) return out;
  const std::size_t k = std::max_element(v.begin(), v.end()) - v.begin();
  out.t = t[k];
  out.v = v[k];
  if (k > 0 && k + 1 < v.size()) {
    const double h = t[k + 1] - t[k - 1];
    const double a = v[k - 1], b = v[k], cc = v[k + 1];
    const double den = a - 2.0 * b + cc;
    if (den < 0.0) {
      const double d = 0.5 * (a - cc) / den;
      out.t = t[k] + d * 0.5 * h;
      out.v = b - 0.25 * (a - cc) * d;
    }
  }
  return out;
}

}  // namespace

std::vector<CheckRow> RunBarWave() {
  const std::string name = "bar_wave";
  const SceneSpec s = LoadDataScene("bar_pulse.toml");
  const ChainSpec& chain = s.chains.at(0);
  const double L = std::abs(chain.end[0] - chain.start[0]);
  const double c = oracles::BarWaveSpeed(chain.material.youngs_modulus, chain.material.density);
  const PrescribedSpec& push = s.prescribed.at(0);
  const double tp = push.amplitude.t_end - push.amplitude.t_start;
  const Peak run = FarEndPeak(s, 1), fine = FarEndPeak(s, 2);
  const double expected_t = oracles::ArrivalTime(L, c) + push.amplitude.t_start + 0.5 * tp;
  const double expected_v = 2.0 * 1.875 * push.displacement / tp;
  // Both errors come from the chain's dispersion. The arrival time is second order in the
  // element length (its change from 200 to 400 elements is 3/4 of the 200-element error), so
  // the row takes Richardson's (4 t_400 - t_200) / 3, whose estimate is that change over 12
  // (the next order, a quarter of what is left) plus the parabola's resolution of the peak, a
  // tenth of the fine run's increment. A factor 1.01 on E (c 0.5 % faster) moves it by 4.9e-3,
  // against 2e-5 unmutated. The peak velocity does not fall at order 2 (1.0 % to 0.04 %): its
  // estimate is 4/3 of its change, on the safe side.
  const double dt_fine = 0.9 * (L / chain.elements / 2.0) / c;
  const double t_extrapolated = (4.0 * fine.t - run.t) / 3.0;
  const double est_t = std::abs(run.t - fine.t) / 12.0 / expected_t + 0.1 * dt_fine / expected_t;
  const double est_v = 4.0 / 3.0 * std::abs(run.v - fine.v) / expected_v + 1e-12;
  std::fprintf(stderr,
               "  far end: peak at %.6g s (%.6g with twice the elements, extrapolated %.6g), "
               "%.6g m/s (%.6g)\n",
               run.t, fine.t, t_extrapolated, run.v, fine.v);
  std::vector<CheckRow> rows;
  rows.push_back(MakeEstimatedRow(name,
                                  "far-end velocity peak time [s], 200 and 400 elements, "
                                  "Richardson",
                                  expected_t, t_extrapolated, est_t, run.wall + fine.wall));
  rows.push_back(MakeEstimatedRow(name, "far-end peak velocity [m/s] (free-end doubling)",
                                  expected_v, run.v, est_v, 0.0));
  return rows;
}

}  // namespace stitchsim::cases
