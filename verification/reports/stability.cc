// The stability report: runs the hard cases of stability.h and judges each by its expected
// outcome (the same criteria tests/verification/stability_test.cc asserts, with the reasons
// for each bound given there).
#include "verification/reports/stability.h"

#include <cmath>
#include <cstdio>
#include <functional>

namespace stitchsim::reports {

namespace {

std::string Status(const CaseRun& c) {
  std::string s = std::string(ToString(c.run.status)) + " after " + std::to_string(c.run.steps) +
                  " steps" + (c.finite_state ? "" : ", NON-FINITE state");
  return s;
}

std::string Checks(const CaseRun& c) {
  std::string s;
  for (const QuasiStaticCheck& q : c.checks)
    s += (s.empty() ? "" : ", ") + q.name + " " + Num(q.value, 3) + (q.pass ? " PASS" : " WARN");
  return s.empty() ? "none applicable" : s;
}

bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

bool Stopped(const CaseRun& c) {
  return c.run.status == RunStatus::kUnstable || c.run.status == RunStatus::kNonFinite;
}

// dt at factor x the stable limit of the Table 5.5 string: stopped near the blow-up, element named.
StabilityOutcome TimeStepOutcome(double factor) {
  const TimeStepCase t = TimeStepAboveLimit(factor);
  StabilityOutcome o;
  o.name = "dt_" + Num(factor, 3) + "x";
  o.scenario = "Table 5.5 string (N = 100, eps0 = 1e-3, mode 1), dt = " + Num(factor, 3) +
               " x the stable limit";
  o.expected =
      "kUnstable or kNonFinite within 100 steps of the blow-up (unguarded balance "
      "error >= 100 %), element named";
  o.pass = Stopped(t.guarded) && t.blow_up_step >= 0 &&
           t.guarded.run.steps <= t.blow_up_step + 100 &&
           Contains(t.guarded.run.message, "element yarn[");
  o.observed = Status(t.guarded) + "; blow-up at step " + std::to_string(t.blow_up_step) +
               "; critical element " + t.guarded.run.critical_element;
  o.wall_s = t.guarded.run.wall_seconds;
  return o;
}

// The outcome of run c of a case expected to complete with a finite state, with its balance.
StabilityOutcome CompletedAndFinite(const std::string& name, const std::string& scenario,
                                    const CaseRun& c) {
  return StabilityOutcome{name,
                          scenario,
                          "kCompleted, finite",
                          Status(c) + ", balance " + Num(c.run.ledger.relative_error(), 2),
                          c.run.status == RunStatus::kCompleted && c.finite_state,
                          c.run.wall_seconds};
}

// A stress-free slack yarn under gravity: completes, finite.
StabilityOutcome SlackChainOutcome() {
  return CompletedAndFinite("slack_chain",
                            "stress-free semicircular yarn (length 1.57 x span) under gravity, "
                            "50 ms",
                            SlackChain());
}

// A string without prestrain, moving transversely in mode 1: completes, finite.
StabilityOutcome ZeroTensionOutcome() {
  return CompletedAndFinite("zero_tension",
                            "string at prestrain 0, transverse velocity 0.1 m/s in mode 1, 2 ms",
                            ZeroTensionString());
}

// A prestrained yarn released at one end: the energy balance and the unloading wave's arrival.
StabilityOutcome SnapBackOutcome() {
  const SnapBackCase s = SnapBack();
  const double ke = s.peak_kinetic / s.strain_energy0;
  return StabilityOutcome{
      "snap_back",
      "yarn at eps0 = 1e-3 released at one end (unloading wave), 1.5 L/c",
      "kCompleted; max balance error < 1 %; peak E_KE / E_I(0) within 2 % of 1 at t within "
      "5 % of L/c",
      Status(s.r) + "; max balance " + Num(s.r.run.max_relative_error, 2) +
          "; peak E_KE / E_I(0) = " + Num(ke, 5) +
          " at t = " + Num(s.peak_kinetic_time / s.transit_time, 4) + " L/c",
      s.r.run.status == RunStatus::kCompleted && s.r.finite_state &&
          s.r.run.max_relative_error < 1e-2 && std::abs(ke - 1.0) < 0.02 &&
          std::abs(s.peak_kinetic_time / s.transit_time - 1.0) < 0.05,
      s.r.run.wall_seconds};
}

// A steel plate meshed on foam, impacted: completes, finite, a steel element critical.
StabilityOutcome SteelOnFoamOutcome() {
  const CaseRun c = SteelOnFoam();
  return StabilityOutcome{
      "steel_on_foam",
      "1 mm steel plate (210 GPa) meshed on a Rohacell 71 RIST disc, impact at 5 m/s, 0.2 ms",
      "kCompleted, finite, the critical element a steel one",
      Status(c) + "; critical " + c.run.critical_element + "; balance " +
          Num(c.run.ledger.relative_error(), 2),
      c.run.status == RunStatus::kCompleted && c.finite_state &&
          Contains(c.run.critical_element, "steel["),
      c.run.wall_seconds};
}

// A helical wrap at mu = 1: the tension against the capstan law over the last half turn.
StabilityOutcome HelixOutcome() {
  const HelixCase h = HelicalWrap(2.0);
  return StabilityOutcome{
      "helix_mu_1",
      "die benchmark, mu = 1, helical wrap of 2 turns (4 pi, 2 mm a turn), pull 0.1 %",
      "kCompleted, finite; T(theta) = T_high exp(-mu cos(psi) (alpha - theta)) within 5 % over "
      "the last half turn",
      Status(h.r) + "; T_high/T_low = " + Num(h.ratio, 4) + " (capstan " + Num(h.oracle_ratio, 4) +
          ": the slip does not reach the low end); last half turn " + Num(h.worst_near_high_end, 2),
      h.r.run.status == RunStatus::kCompleted && h.r.finite_state && h.worst_near_high_end < 0.05,
      h.r.run.wall_seconds};
}

// The die pulled with mass scaling factor: the quasi-static checks flag it from 100 x on.
StabilityOutcome MassScalingOutcome(double factor) {
  const MassScaledDie d = MassScaledDieRun(factor, 1e-3);
  const bool expect_flag = factor >= 100.0;
  return StabilityOutcome{
      "mass_scaling_" + Num(factor, 4) + "x",
      "die benchmark (pi/2, mu = 0.3) pulled over 1 ms, mass scaling " + Num(factor, 4),
      expect_flag ? "quasi-static checks flag it (WARN)" : "quasi-static checks pass",
      Status(d.r) + "; " + Checks(d.r) + "; T_high/T_low = " + Num(d.ratio, 4),
      d.r.finite_state && d.flagged == expect_flag,
      d.r.run.wall_seconds};
}

// The Table 5.5 string's free vibration over steps (kept in *vibration when given): no drift.
StabilityOutcome FreeVibrationOutcome(long vibration_steps, FreeVibrationCase* vibration) {
  const FreeVibrationCase f = FreeVibration(vibration_steps);
  if (vibration) *vibration = f;
  return StabilityOutcome{
      "free_vibration",
      "Table 5.5 string (N = 100, eps0 = 1e-3) in mode 1 for " + std::to_string(vibration_steps) +
          " steps (" + Num(vibration_steps * f.dt, 3) + " s)",
      "kStepLimit; |balance error| < 1e-5 of the vibration energy at the end (no drift)",
      Status(f.r) +
          "; |balance error| / vibration energy = " + Num(f.final_error / f.vibration_energy, 3) +
          " (largest energy: " + Num(f.max_relative, 3) + ")",
      f.r.run.status == RunStatus::kStepLimit && f.r.finite_state &&
          f.final_error < 1e-5 * f.vibration_energy,
      f.r.run.wall_seconds};
}

// A foam element without damage crushed until it inverts: stopped, the element and place named.
StabilityOutcome InvertedFoamOutcome() {
  const InvertedCase i = InvertedFoam(false);
  return StabilityOutcome{"inverted_foam",
                          "one Rohacell 71 RIST element (no damage) crushed by 2 heights",
                          "kInverted, message names foam[0], the step and (r, z)",
                          Status(i.r) + ": " + i.r.run.message,
                          i.r.run.status == RunStatus::kInverted &&
                              Contains(i.r.run.message, "element foam[0] inverted at step") &&
                              Contains(i.r.run.message, "(r, z) = ("),
                          i.r.run.wall_seconds};
}

// The same element with damage: deleted, nothing non-finite.
StabilityOutcome InvertedFoamDamageOutcome() {
  const InvertedCase i = InvertedFoam(true);
  return StabilityOutcome{
      "inverted_foam_damage",
      "the same element with the foam's ductile damage",
      "the element deleted (by damage or as inverted), no non-finite state",
      Status(i.r) + "; deleted " + std::to_string(i.deleted) + ", inversions reported " +
          std::to_string(i.inversions),
      i.deleted == 1 && i.r.finite_state && i.r.run.status != RunStatus::kNonFinite,
      i.r.run.wall_seconds};
}

// The calibration needle at 50 m/s: completes or stops with a message, never non-finite.
StabilityOutcome FastNeedleOutcome() {
  const CaseRun c = FastNeedle();
  return StabilityOutcome{
      "needle_50_m_s",
      "needle_71rist_calibration.toml at 50 m/s (ramp 4 us), 0.3 ms = 15 mm",
      "completes, or stops with a status and a message; never non-finite",
      Status(c) + "; " + Checks(c) + (c.run.message.empty() ? "" : "; " + c.run.message),
      c.finite_state && c.run.status != RunStatus::kNonFinite &&
          (c.run.status == RunStatus::kCompleted || !c.run.message.empty()),
      c.run.wall_seconds};
}

// The cases run in parallel (ctx.jobs at a time), a progress line each; one that throws fails.
std::vector<StabilityOutcome> RunCases(
    const ReportContext& ctx, const std::vector<std::function<StabilityOutcome()>>& cases) {
  std::vector<StabilityOutcome> out(cases.size());
  ParallelFor(static_cast<int>(cases.size()), ctx.jobs, [&](int k) {
    try {
      out[k] = cases[k]();
    } catch (const std::exception& e) {
      out[k].name = "case " + std::to_string(k);
      out[k].observed = std::string("threw: ") + e.what();
      out[k].pass = false;
    }
    ctx.Progress("stability " + out[k].name + ": " + (out[k].pass ? "as expected" : "NOT") + " (" +
                 Num(out[k].wall_s, 3) + " s)");
  });
  return out;
}

}  // namespace

std::vector<StabilityOutcome> StabilitySuite(const ReportContext& ctx, long vibration_steps,
                                             FreeVibrationCase* vibration) {
  std::vector<std::function<StabilityOutcome()>> cases;
  for (double factor : {1.01, 1.1, 2.0})
    cases.push_back([factor] { return TimeStepOutcome(factor); });
  cases.push_back(SlackChainOutcome);
  cases.push_back(ZeroTensionOutcome);
  cases.push_back(SnapBackOutcome);
  cases.push_back(SteelOnFoamOutcome);
  cases.push_back(HelixOutcome);
  for (double factor : {1.0, 100.0, 1000.0})
    cases.push_back([factor] { return MassScalingOutcome(factor); });
  cases.push_back(
      [vibration_steps, vibration] { return FreeVibrationOutcome(vibration_steps, vibration); });
  cases.push_back(InvertedFoamOutcome);
  cases.push_back(InvertedFoamDamageOutcome);
  cases.push_back(FastNeedleOutcome);
  return RunCases(ctx, cases);
}

bool WriteStabilityReport(const ReportContext& ctx, long vibration_steps) {
  const Timer timer;
  // The drift figure comes from the suite's own free-vibration run (1e7 steps run once).
  FreeVibrationCase f;
  const std::vector<StabilityOutcome> rows = StabilitySuite(ctx, vibration_steps, &f);
  std::vector<std::vector<std::string>> hist;
  for (const auto& [step, e] : f.history)
    hist.push_back({std::to_string(step), Num(e, 6), Num(std::log10(std::max(e, 1e-300)), 6)});
  WriteReportFile(ctx, "stability_vibration.csv",
                  CsvText({"free vibration of the Table 5.5 string in mode 1: |balance error| / "
                           "vibration energy against the step"},
                          {"step", "error_over_vibration_energy", "log10_error"}, hist));
  PlotSpec plot;
  plot.csv = "stability_vibration.csv";
  plot.png = "stability_vibration.png";
  plot.title = "free vibration: energy balance error";
  plot.x_label = "step";
  plot.y_label = "log10 |balance error| / vibration energy";
  plot.x_column = "step";
  plot.series = {{"log10_error", "balance error", "-"}};
  const std::string figure =
      Figure(ctx, plot, "energy balance error over " + std::to_string(vibration_steps) + " steps");

  bool all = true;
  std::vector<std::vector<std::string>> md, csv;
  for (const StabilityOutcome& o : rows) {
    all = all && o.pass;
    md.push_back({o.name, o.scenario, o.expected, o.observed, o.pass ? "as expected" : "**NOT**",
                  Num(o.wall_s, 3)});
    csv.push_back({o.name, o.pass ? "1" : "0", Num(o.wall_s, 4)});
  }
  WriteReportFile(ctx, "stability.csv", CsvText({}, {"case", "as_expected", "wall_s"}, csv));
  std::string s = ReportHeader(
      ctx, "Stability suite: hard cases",
      {"free-vibration steps: " + std::to_string(vibration_steps),
       "the same cases and criteria are asserted by tests/verification/stability_test.cc (with "
       "fewer free-vibration steps) and documented in verification/reports/stability.h"});
  s += std::string("**") +
       (all ? "Every case behaved as expected." : "A case did NOT behave as expected.") + "**\n\n";
  s += MdTable({"case", "scenario", "expected", "observed", "verdict", "wall (s)"}, md);
  s += "\n## Energy drift over a long free vibration\n\n";
  s += "After " + std::to_string(vibration_steps) + " steps (dt = " + Num(f.dt, 4) + " s, " +
       Num(vibration_steps * f.dt, 4) + " s simulated, wall " + Num(f.r.run.wall_seconds, 3) +
       " s): |balance error| = " + Num(f.final_error, 3) +
       " J = " + Num(f.final_error / f.vibration_energy, 3) + " of the vibration energy (" +
       Num(f.vibration_energy, 4) + " J) and " + Num(f.max_relative, 3) +
       " of the largest energy (the prestress) at worst over the run. The central-difference "
       "scheme is symplectic: its energy error oscillates at O((omega dt)^2) without a secular "
       "trend, so what the plot shows beyond that is round-off accumulation.\n\n";
  s += figure;
  s += "Notes: the die's mass-scaling flag depends on the loading time, not on the factor "
       "alone: pulled over 10 ms (800 transits) instead of 1 ms the die passes every check "
       "up to 1000x; factor k at pull time t behaves as factor 1 at t / sqrt(k). The needle at "
       "50 m/s completes but its quasi-static checks warn (the run is dynamic, as expected at "
       "ten times the speed).\n\n";
  s += "Report run time: " + Num(timer.Seconds(), 3) + " s.\n";
  WriteReportFile(ctx, "stability.md", s);
  ctx.Progress("stability: wrote " + ctx.out_dir + "/stability.md (" + Num(timer.Seconds(), 3) +
               " s)");
  return all;
}

}  // namespace stitchsim::reports
