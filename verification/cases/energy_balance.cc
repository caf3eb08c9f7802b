// Verification case energy_balance: the Table 5.5 string at prestrain 1e-3, 100 elements,
// fixed ends, started in mode 1 with a 0.1 mm transverse amplitude (large enough that the
// motion stretches the string and feeds its axial modes: a geometrically nonlinear test), run
// undamped for 1e5 explicit steps. Nothing does work on it, so E_I + E_KE must stay constant.
// Oracle: energy conservation. Tolerance 1e-6 of the largest energy (the figure):
// central differences do not conserve E_I(u_n) + E_KE(v_n) exactly but keep its error bounded
// and oscillating at O((omega dt)^2) of the energy in each mode; mode 1 has omega dt = 8.9e-4.
// The largest energy is the prestress energy (2.9e-3 J), 200 times the vibration energy, so a
// second row measures the error against the peak kinetic energy (the vibration energy,
// 1.4e-5 J) with tolerance 1e-5: the mode-1 bound (omega dt)^2/4 = 2e-7, plus the axial modes
// that the stretching feeds, whose omega dt is up to 1.8 but whose energy is a small fraction.
#include <algorithm>
#include <cmath>

#include "core/explicit_solver.h"
#include "verification/cases/cases.h"
#include "verification/cases/common.h"

namespace stitchsim::cases {

std::vector<CheckRow> RunEnergyBalance() {
  const std::string name = "energy_balance";
  SceneSpec s = LoadDataScene("string_table_5_5.toml");
  s.chains[0].prestrain = 1e-3;
  s.initial.at(0).mode = 1;
  s.initial.at(0).value = 1e-4;  // [m]
  Model model = BuildModel(s);
  ExplicitSettings settings = s.solver;
  settings.duration = 1.0;  // long: the step limit ends the run
  settings.max_steps = 100000;
  settings.output_interval = 1e-5;  // ~ 1/80 of the mode-1 period, for the peak kinetic energy
  Stopwatch w;
  ExplicitSolver solver(model, settings);
  double peak_kinetic = 0.0, worst_abs = 0.0;
  solver.AddObserver([&](const StepInfo& i) {
    peak_kinetic = std::max(peak_kinetic, i.ledger->kinetic);
    worst_abs = std::max(worst_abs, std::abs(i.ledger->balance_error));
  });
  const RunResult r = solver.Run();
  const double wall = w.Seconds();
  std::vector<CheckRow> rows;
  rows.push_back(MakeRow(
      name, "steps run (status must be step-limit)", 100000.0,
      r.status == RunStatus::kStepLimit ? static_cast<double>(r.steps + 1) : -1.0, 0.0, wall));
  rows.push_back(MakeCriterionRow(name, "max |balance error| / largest energy, 1e5 steps",
                                  r.max_relative_error, 1e-6,
                                  "the project's ledger specification: 1e-6", 0.0));
  rows.push_back(MakeRow(name, "max |balance error| / peak kinetic energy (sampled)", 0.0,
                         worst_abs / peak_kinetic, 1e-5, 0.0, 1.0));
  return rows;
}

}  // namespace stitchsim::cases
