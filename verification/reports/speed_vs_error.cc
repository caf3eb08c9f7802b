// The speed-against-error report: wall time against error for each scene and knob, the Pareto
// front, and the cheapest setting that meets 1 % and 5 %.
// The scenes' runs: speed_vs_error_yarn.cc and speed_vs_error_foam.cc.
#include "verification/reports/speed_vs_error.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "verification/reports/reports.h"

namespace stitchsim::reports {

namespace {

// Writes the scene's CSV and PNG; returns its markdown section and adds the cheapest rows.
std::string Scene(const ReportContext& ctx, const std::string& name, const std::string& what,
                  std::vector<SpeedPoint> pts, std::vector<std::vector<std::string>>* cheapest) {
  std::sort(pts.begin(), pts.end(),
            [](const SpeedPoint& a, const SpeedPoint& b) { return a.wall < b.wall; });
  std::vector<const SpeedPoint*> front;
  double best = INFINITY;
  for (const SpeedPoint& p : pts)
    if (p.error < best) best = p.error, front.push_back(&p);
  std::vector<std::string> knobs;
  for (const SpeedPoint& p : pts)
    if (std::find(knobs.begin(), knobs.end(), p.knob) == knobs.end()) knobs.push_back(p.knob);
  std::vector<std::string> head = {"log10_wall_s"};
  for (std::size_t k = 0; k < knobs.size(); ++k) head.push_back("knob" + std::to_string(k));
  head.push_back("pareto");
  std::vector<std::vector<std::string>> csv, md;
  auto lg = [](double e) { return Num(std::log10(std::max(e, 1e-16)), 6); };
  for (const SpeedPoint& p : pts) {
    const bool on_front = std::find(front.begin(), front.end(), &p) != front.end();
    md.push_back(
        {p.knob, p.setting, Num(p.wall, 3), Num(p.error, 3), on_front ? "yes" : "", p.note});
    if (!std::isfinite(p.error)) continue;  // a failed run: in the table, not on the plot
    std::vector<std::string> row = {Num(std::log10(p.wall), 6)};
    for (const std::string& k : knobs) row.push_back(k == p.knob ? lg(p.error) : "");
    row.push_back("");
    csv.push_back(row);
  }
  for (const SpeedPoint* p : front) {  // the front as a line, after the points (blank elsewhere)
    std::vector<std::string> row = {Num(std::log10(p->wall), 6)};
    for (std::size_t k = 0; k < knobs.size(); ++k) row.push_back("");
    row.push_back(lg(p->error));
    csv.push_back(row);
  }
  const std::string file = "speed-vs-error_" + name;
  WriteReportFile(ctx, file + ".csv", CsvText({what + ": wall time against error"}, head, csv));
  PlotSpec plot;
  plot.csv = file + ".csv";
  plot.png = file + ".png";
  plot.title = name + ": wall time against error";
  plot.x_label = "log10 wall time [s]";
  plot.y_label = "log10 relative error";
  plot.x_column = "log10_wall_s";
  for (std::size_t k = 0; k < knobs.size(); ++k)
    plot.series.push_back({"knob" + std::to_string(k), knobs[k], "o"});
  plot.series.push_back({"pareto", "Pareto front", "k-"});
  for (double target : {0.01, 0.05}) {
    const SpeedPoint* c = nullptr;
    for (const SpeedPoint& p : pts)
      if (p.error <= target && (!c || p.wall < c->wall)) c = &p;
    cheapest->push_back({name, Num(100 * target, 2) + " %",
                         c ? c->knob + ": " + c->setting : "none (no setting run meets it)",
                         c ? Num(c->wall, 3) : "", c ? Num(c->error, 3) : ""});
  }
  std::string s = "## " + name + "\n\n" + what + "\n\n";
  s += MdTable({"knob", "setting", "wall (s)", "error", "Pareto", "note"}, md);
  s += "\n" + Figure(ctx, plot, name + ": wall time against error, Pareto front");
  return s;
}

}  // namespace

void WriteSpeedVsErrorReport(const ReportContext& ctx) {
  const Timer timer;
  std::vector<std::vector<std::string>> cheapest;
  std::string body;
  body += Scene(ctx, "string",
                "Table 5.5 string (prestrain 1e-3): mode-1 frequency from an explicit run (FFT + "
                "fit over 6 periods) against the continuous string; knobs: element length and "
                "the time-step safety factor (N = 40). No loading-time or mass-scaling knob: a "
                "free vibration has no loading, and mass scaling changes the measured frequency "
                "itself (f ~ 1 / sqrt(mass)), it cannot trade accuracy for speed. Wall time: the "
                "whole run and its FFT.",
                StringPoints(ctx), &cheapest);
  body += Scene(ctx, "die",
                "Die benchmark (one fibre, pi/2, mu = 0.3): T_high/T_low against exp(mu alpha); "
                "knobs: element length (pull 10 ms), loading time, mass scaling and the "
                "time-step safety factor (N = 120).",
                DiePoints(ctx), &cheapest);
  body += Scene(ctx, "bundle",
                "The die with a bundle of 7 fibres (scenes/die_bundle.h: closed "
                "hexagonal packing, 5 % clearance, mu = 0.3 on the die and between fibres): "
                "sum T_out / sum T_in against exp(mu alpha) (the forces between fibres are "
                "internal to the bundle); knobs: elements per fibre (pull 10 ms), loading time, "
                "mass scaling and the safety factor (N = 60 per fibre).",
                BundlePoints(ctx), &cheapest);
  body += Scene(ctx, "disc",
                "Rohacell 51 WF disc (r = h = 10 mm, graded 2, as data/scenes/"
                "disc_compression_51wf.toml) compressed 80 % and held laterally (u_r = 0, the "
                "set-up of verification/cases/foam.cc): the largest |s / oracle - 1| at e = 0.1, "
                ".., 0.8 of the top reaction over pi R^2 against the uniaxial response of the "
                "material's table. The held disc's exact solution is homogeneous, so the mesh "
                "enters only through the bulk viscosity (a pressure proportional to the element "
                "size and the strain rate); the other knobs change the inertia. (The "
                "laterally free disc of the scene bifurcates after yield and departs from the "
                "oracle by 3-8 %, see verification/cases/foam.cc: no setting verifies it.)",
                DiscPoints(ctx), &cheapest);
  std::string needle_reference;
  std::vector<SpeedPoint> needle = NeedlePoints(ctx, &needle_reference);
  body += Scene(ctx, "needle",
                "data/scenes/needle_71rist.toml (Rohacell 71 RIST, 5 m/s): no oracle; the "
                "force F(29.5 mm) (energy balance, 1 mm window) against the finest unscaled "
                "mesh's, " +
                    needle_reference +
                    ". F at 29.5 mm is used rather than the peak because it has converged "
                    "better (see convergence.md). Knobs: the foam mesh (radial (core) x axial "
                    "elements), mass scaling on the finest and on the default 30 x 60 mesh, the "
                    "loading time (the needle at 10 and 20 m/s over the same travel) and the "
                    "time-step safety factor (0.5, 0.7; 0.9 is the mesh row) on the default "
                    "mesh; a run's error on a coarser mesh therefore includes that mesh's error.",
                needle, &cheapest);
  std::string s = ReportHeader(
      ctx, "Speed against error",
      {"scenes: string, die, bundle (7 fibres), disc (held), needle",
       "knobs: element length, loading time, mass scaling, time-step safety factor "
       "(ExplicitSettings::safety_factor, default 0.9); not every knob on every scene (the "
       "needle: mesh and mass scaling only; the string: mesh and safety factor)",
       "wall time: the solver's own timer; runs of a sweep share the machine's cores, so a "
       "run's wall time includes contention from the run beside it"});
  s += "## Cheapest setting that meets each target\n\n";
  s += "Over the settings run (a sweep, not an optimisation): the one with the smallest wall "
       "time whose error is at most the target. Wall times below about 0.05 s are mostly "
       "noise.\n\n";
  s += MdTable({"scene", "target", "cheapest setting", "wall (s)", "error"}, cheapest);
  s += "\n" + body;
  s += "Report run time: " + Num(timer.Seconds(), 3) + " s.\n";
  WriteReportFile(ctx, "speed-vs-error.md", s);
  std::vector<std::vector<std::string>> quoted = cheapest;  // settings hold commas
  for (auto& row : quoted) row[2] = "\"" + row[2] + "\"";
  WriteReportFile(ctx, "speed-vs-error_cheapest.csv",
                  CsvText({"cheapest setting that meets each error target"},
                          {"scene", "target", "setting", "wall_s", "error"}, quoted));
  ctx.Progress("speed-vs-error: wrote " + ctx.out_dir + "/speed-vs-error.md (" +
               Num(timer.Seconds(), 3) + " s)");
}

}  // namespace stitchsim::reports
