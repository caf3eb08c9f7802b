// The yarn scenes of the speed-against-error report: the string, the die and the bundle.
#include <cmath>
#include <string>
#include <vector>

#include "core/solver/explicit_solver.h"
#include "core/solver/mass_scaling.h"
#include "scenes/die.h"
#include "scenes/die_bundle.h"
#include "verification/oracles/capstan.h"
#include "verification/oracles/standing_wave.h"
#include "verification/reports/speed_vs_error.h"
#include "verification/support/common.h"
#include "verification/time_domain.h"

namespace stitchsim::reports {

namespace {

// One setting of the die scenes: elements = 30 x refine over the yarn (each fibre).
struct DieSetting {
  std::string knob, label;
  int refine = 1;
  double pull_time = 1e-2;  // [s]
  double factor = 1.0;      // fixed mass scaling
  double safety = 0.9;      // ExplicitSettings::safety_factor
};

std::string SafetyLabel(double s) { return "safety " + Num(s, 3); }

// Runs the die (fibres = 1) or the bundle (fibres = 7) and returns the point: the error of
// sum T_out / sum T_in against exp(mu alpha), NaN when the run did not complete.
SpeedPoint RunDie(const DieSetting& s, int fibres) {
  scenes::DieSetup d;
  d.mu = 0.3;
  d.elements = 30 * s.refine;
  d.element_length /= s.refine;
  d.pull_time = s.pull_time;
  scenes::DieGeometry g;
  SceneSpec sc = fibres == 1 ? scenes::DieScene(d, &g) : scenes::DieBundleScene(d, fibres, 1.05);
  sc.solver.safety_factor = s.safety;
  sc.mass_scaling = {s.factor, 0.0};
  PreparedRun run = PrepareRun(sc);
  Model& m = run.model;
  run.settings.output_interval = sc.solver.output_interval;  // no observers
  ExplicitSolver solver(m, run.settings);
  const RunResult r = solver.Run();
  double in = 0.0, out = 0.0;
  for (const TrussGroup& t : m.trusses) {
    const std::vector<double> N = t.AxialForces(m.nodes);
    in += N.front();
    out += N.back();
  }
  const double oracle = oracles::CapstanRatio(d.mu, d.alpha);
  const bool ok = r.status == RunStatus::kCompleted;
  return {s.knob, s.label, r.wall_seconds, ok ? std::abs(out / in / oracle - 1.0) : NAN,
          ok ? "KE/IE late " + Num(r.kinetic_over_internal_late, 2) : ToString(r.status)};
}

std::vector<SpeedPoint> DieSweep(const ReportContext& ctx, const std::vector<DieSetting>& set,
                                 int fibres, const std::string& name) {
  std::vector<SpeedPoint> out(set.size());
  ParallelFor(static_cast<int>(set.size()), ctx.jobs, [&](int k) {
    out[k] = RunDie(set[k], fibres);
    ctx.Progress("speed-vs-error " + name + " " + set[k].label + " (" + Num(out[k].wall, 3) +
                 " s)");
  });
  return out;
}

}  // namespace

std::vector<SpeedPoint> StringPoints(const ReportContext& ctx) {
  const SceneSpec base = cases::LoadDataScene("string_table_5_5.toml");
  const TrussMaterial& m = base.chains[0].material;
  const double L = 0.1, eps0 = base.chains[0].prestrain;
  const double T = m.youngs_modulus * m.area * eps0, mu = m.density * m.area;
  const double f1 = oracles::StringFrequency(1, L, T, mu);
  struct Setting {
    std::string knob;
    int elements;
    double safety;
  };
  std::vector<Setting> set;
  for (int n : Sweep(ctx, std::vector<int>{5, 10, 20, 40, 80, 160, 320}, 3))
    set.push_back({"element length", n, 0.9});
  for (double sf : Sweep(ctx, std::vector<double>{0.3, 0.5, 0.7, 1.0}, 1))
    set.push_back({"safety factor", 40, sf});
  std::vector<SpeedPoint> out(set.size());
  ParallelFor(static_cast<int>(set.size()), ctx.jobs, [&](int k) {
    SceneSpec s = base;
    s.chains[0].elements = set[k].elements;
    s.solver.safety_factor = set[k].safety;
    s.output.probes.clear();
    const Timer t;
    const FrequencyEstimate e = ExplicitModeFrequency(s, 1, f1);
    const std::string label =
        "N = " + std::to_string(set[k].elements) +
        (set[k].knob == "safety factor" ? ", " + SafetyLabel(set[k].safety) : "");
    out[k] = {set[k].knob, label, t.Seconds(), std::abs(e.fit / f1 - 1.0), ""};
    ctx.Progress("speed-vs-error string " + label);
  });
  return out;
}

std::vector<SpeedPoint> DiePoints(const ReportContext& ctx) {
  std::vector<DieSetting> set;
  for (int r : Sweep(ctx, std::vector<int>{1, 2, 4, 8}, 2))
    set.push_back({"element length", "N = " + std::to_string(30 * r), r, 1e-2, 1.0, 0.9});
  for (double t : Sweep(ctx, std::vector<double>{1e-3, 3e-3, 3e-2}, 1))
    set.push_back({"loading time", "N = 120, pull " + Num(t * 1e3, 3) + " ms", 4, t, 1.0, 0.9});
  for (double f : Sweep(ctx, std::vector<double>{10.0, 100.0, 1000.0}, 1))
    set.push_back({"mass scaling", "N = 120, x" + Num(f, 4), 4, 1e-2, f, 0.9});
  for (double sf : Sweep(ctx, std::vector<double>{0.5, 0.7, 1.0}, 1))
    set.push_back({"safety factor", "N = 120, " + SafetyLabel(sf), 4, 1e-2, 1.0, sf});
  return DieSweep(ctx, set, 1, "die");
}

std::vector<SpeedPoint> BundlePoints(const ReportContext& ctx) {
  std::vector<DieSetting> set;
  for (int r : Sweep(ctx, std::vector<int>{1, 2, 4}, 2))
    set.push_back({"element length", "N = " + std::to_string(30 * r), r, 1e-2, 1.0, 0.9});
  for (double t : Sweep(ctx, std::vector<double>{3e-3, 3e-2}, 1))
    set.push_back({"loading time", "N = 60, pull " + Num(t * 1e3, 3) + " ms", 2, t, 1.0, 0.9});
  for (double f : Sweep(ctx, std::vector<double>{10.0, 100.0}, 1))
    set.push_back({"mass scaling", "N = 60, x" + Num(f, 4), 2, 1e-2, f, 0.9});
  for (double sf : Sweep(ctx, std::vector<double>{0.5, 1.0}, 1))
    set.push_back({"safety factor", "N = 60, " + SafetyLabel(sf), 2, 1e-2, 1.0, sf});
  return DieSweep(ctx, set, 7, "bundle");
}

}  // namespace stitchsim::reports
