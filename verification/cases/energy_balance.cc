// Verification case energy_balance: the Table 5.5 string at prestrain 1e-3, 100 elements,
// fixed ends, started in mode 1 with a 0.1 mm transverse amplitude (large enough that the
// motion stretches the string and feeds its axial modes: a geometrically nonlinear test), run
// undamped for 1e5 explicit steps. Nothing does work on it, so E_I + E_KE must stay constant.
// Oracle: energy conservation. Tolerance 1e-6 of the largest energy (the figure):
// central differences do not conserve E_I(u_n) + E_KE(v_n) exactly but keep its error bounded
// and oscillating at O((omega dt)^2) of the energy in each mode; mode 1 has omega dt = 8.9e-4.
// The largest energy is the prestress energy (2.9e-3 J), 200 times the vibration energy, so a
// second row measures the error against the peak kinetic energy (the vibration energy,
// 1.4e-5 J), an O((omega dt)^2) error (the mode-1 bound (omega dt)^2/4 = 2e-7, plus the axial
// modes that the stretching feeds, whose omega dt is up to 1.8 but whose energy is a small
// fraction): its estimate is 4/3 of its change when the same time is run at half the
// increment (measured 6.89e-7 and 1.73e-7: the factor 4 of second order).
//
// A second scene tests the velocity at whole steps, v_n, which the ledger's kinetic energy and
// the output use, when the increment changes from step to step: a free two-node chain falls
// under gravity beside a second chain that a prescribed end compresses by 40 % (its stable
// increment L/c shrinks by about 0.1 % a step). The falling chain keeps its length, so its
// nodes feel gravity alone, and central differences integrate a constant acceleration
// exactly whatever the increments: v_(n+1/2) = g t_(n+1/2) and v_n = v_(n-1/2) + g dt_(n-1)/2
// = g t_n. Oracle: v_n = g t_n (t_n the sum of the increments); estimate: round-off, 4 N eps
// relative after N steps (t_n and v_n each carry one rounding a step).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "verification/cases/cases.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace {

void FreeFallRow(const std::string& name, std::vector<CheckRow>& rows) {
  TrussMaterial steel;
  steel.youngs_modulus = 200e9;
  steel.density = 7850.0;
  steel.area = 1e-6;
  SceneSpec s;
  s.name = "free_fall";
  s.chains.push_back({"falling", {0.0, 0.0, 0.0}, {10e-3, 0.0, 0.0}, {}, 1, steel, 0.0});
  s.chains.push_back({"compressed", {0.0, 1.0, 0.0}, {10e-3, 1.0, 0.0}, {}, 1, steel, 0.0});
  s.boundaries.push_back({"compressed.start", {true, true, true}});
  s.boundaries.push_back({"compressed.end", {false, true, true}});
  s.prescribed.push_back({"compressed.end", 0, -4e-3, {AmplitudeShape::kLinear, 0.0, 1e-3}});
  s.gravity = {0.0, -9.81, 0.0};
  s.solver.duration = 1e-3;
  s.solver.output_interval = 1e-300;  // every step
  PreparedRun run = PrepareRun(s);
  const int node = run.model.NodeSet("falling.end").at(0);
  ExplicitSolver solver(run.model, run.settings);
  double worst = 0.0, t = 0.0;
  long steps = 0;
  solver.AddObserver([&](const StepInfo& i) {
    if (i.step > 0) {
      const double v = -(*i.velocity)[1][node];
      worst = std::max(worst, std::abs(v / (9.81 * i.time) - 1.0));
    }
    t = i.time;
    steps = i.step;
  });
  Stopwatch w;
  const RunResult r = solver.Run();
  const bool ok = r.status == RunStatus::kCompleted && r.dt_min < 0.7 * r.dt_max;
  std::fprintf(stderr, "  free fall: %ld steps to t = %.3g s, dt %.4g .. %.4g s, worst %.3g\n",
               steps, t, r.dt_min, r.dt_max, worst);
  rows.push_back(MakeEstimatedRow(
      name, "free fall, increment shrinking: max |v_n / (g t_n) - 1| (v_n at whole steps)", 0.0,
      ok ? worst : NAN, 4.0 * static_cast<double>(steps) * 1.1e-16, w.Seconds(), 1.0));
}

}  // namespace

struct StringRun {
  RunResult r;
  double peak_kinetic = 0.0, worst_abs = 0.0, wall = 0.0;
};

// The string for `steps` steps at the safety factor times the stable increment.
StringRun RunString(long steps, double safety) {
  SceneSpec s = LoadDataScene("string_table_5_5.toml");
  s.chains[0].prestrain = 1e-3;
  s.initial.at(0).mode = 1;
  s.initial.at(0).value = 1e-4;  // [m]
  s.solver.duration = 1.0;       // long: the step limit ends the run
  s.solver.max_steps = steps;
  s.solver.safety_factor *= safety;
  s.solver.output_interval = 1e-5;  // ~ 1/80 of the mode-1 period, for the peak kinetic energy
  PreparedRun run = PrepareRun(s);
  Stopwatch w;
  ExplicitSolver solver(run.model, run.settings);
  StringRun out;
  solver.AddObserver([&](const StepInfo& i) {
    out.peak_kinetic = std::max(out.peak_kinetic, i.ledger->kinetic);
    out.worst_abs = std::max(out.worst_abs, std::abs(i.ledger->balance_error));
  });
  out.r = solver.Run();
  out.wall = w.Seconds();
  return out;
}

std::vector<CheckRow> RunEnergyBalance() {
  const std::string name = "energy_balance";
  const StringRun run = RunString(100000, 1.0);
  // The same simulated time at half the increment: the balance error of central differences is
  // O((omega dt)^2), so |e(dt) - e(dt/2)| is 3/4 of e(dt): its estimate is 4/3 of the change.
  const StringRun half = RunString(200000, 0.5);
  const double e = run.worst_abs / run.peak_kinetic, e_half = half.worst_abs / half.peak_kinetic;
  std::fprintf(stderr, "  string: balance / peak KE %.3g, at half the increment %.3g\n", e, e_half);
  std::vector<CheckRow> rows;
  rows.push_back(MakeExactRow(
      name, "steps run (status must be step-limit)", 100000.0,
      run.r.status == RunStatus::kStepLimit ? static_cast<double>(run.r.steps + 1) : -1.0,
      run.wall));
  rows.push_back(MakeCriterionRow(name, "max |balance error| / largest energy, 1e5 steps",
                                  run.r.max_relative_error, 1e-6,
                                  "the project's ledger specification: 1e-6", 0.0));
  rows.push_back(MakeEstimatedRow(name, "max |balance error| / peak kinetic energy (sampled)", 0.0,
                                  e, 4.0 / 3.0 * std::abs(e - e_half) + 1e-12, half.wall, 1.0));
  FreeFallRow(name, rows);
  return rows;
}

}  // namespace stitchsim::cases
