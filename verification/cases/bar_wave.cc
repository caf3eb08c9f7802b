// Verification case bar_wave (data/scenes/bar_pulse.toml): a smooth-step axial push of the start
// node of a free 100 mm bar of 200 trusses. Oracle (d'Alembert): the velocity pulse
// v(t) = u0/t_p * s'(t/t_p) travels at c = sqrt(E/rho) and doubles at the free far end, whose
// velocity therefore peaks at L/c + t_p/2 with the value 2 * 1.875 u0/t_p.
// Tolerances:
//  - arrival (peak) time within one element transit time L_e/c, as the issue asks: the lumped
//    chain's group velocity falls below c only for wavelengths near the element length, and
//    the pulse is 20 elements long.
//  - peak far-end velocity within 5 %: the chain's dispersion spreads the pulse as it travels
//    (its short-wave content lags), which lowers the peak by about 1 % here (measured 1.0 %);
//    5 % bounds it with a margin.
#include "verification/oracles/bar_wave.h"

#include <algorithm>
#include <cmath>

#include "core/explicit_solver.h"
#include "verification/cases/cases.h"
#include "verification/cases/common.h"

namespace stitchsim::cases {

std::vector<CheckRow> RunBarWave() {
  const std::string name = "bar_wave";
  SceneSpec s = LoadDataScene("bar_pulse.toml");
  const ChainSpec& chain = s.chains.at(0);
  const double L = std::abs(chain.end[0] - chain.start[0]);
  const double c = oracles::BarWaveSpeed(chain.material.youngs_modulus, chain.material.density);
  const double le = L / chain.elements;
  const PrescribedSpec& push = s.prescribed.at(0);
  const double tp = push.amplitude.t_end - push.amplitude.t_start;
  Model model = BuildModel(s);
  const int probe = model.NodeSet("bar.end").at(0);
  ExplicitSettings settings = s.solver;
  settings.output_interval = 1e-300;  // below any increment: the observer sees every step
  std::vector<double> t, v;
  ExplicitSolver every_step(model, settings);
  every_step.AddObserver([&](const StepInfo& i) {
    t.push_back(i.time);
    v.push_back((*i.velocity)[0][probe]);
  });
  Stopwatch w;
  const RunResult r = every_step.Run();
  const double wall = w.Seconds();
  std::vector<CheckRow> rows;
  if (r.status != RunStatus::kCompleted || t.size() < 3) {
    rows.push_back(MakeRow(name, "run completed", 1.0, 0.0, 0.0, wall));
    return rows;
  }
  const std::size_t k = std::max_element(v.begin(), v.end()) - v.begin();
  double t_peak = t[k], v_peak = v[k];
  if (k > 0 && k + 1 < v.size()) {  // parabola through the three samples around the maximum
    const double h = t[k + 1] - t[k - 1];
    const double a = v[k - 1], b = v[k], cc = v[k + 1];
    const double den = a - 2.0 * b + cc;
    if (den < 0.0) {
      const double d = 0.5 * (a - cc) / den;
      t_peak = t[k] + d * 0.5 * h;
      v_peak = b - 0.25 * (a - cc) * d;
    }
  }
  const double expected_t = oracles::ArrivalTime(L, c) + push.amplitude.t_start + 0.5 * tp;
  rows.push_back(MakeRow(name, "far-end velocity peak time [s]", expected_t, t_peak,
                         (le / c) / expected_t, wall));
  const double expected_v = 2.0 * 1.875 * push.displacement / tp;
  rows.push_back(MakeRow(name, "far-end peak velocity [m/s] (free-end doubling)", expected_v,
                         v_peak, 0.05, 0.0));
  return rows;
}

}  // namespace stitchsim::cases
