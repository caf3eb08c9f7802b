// The mass-scaling report: the needle study of the thesis's Table 6.5 and the die benchmark
// against the fixed mass-scaling factor.
#include <cmath>
#include <cstdio>

#include "verification/oracles/capstan.h"
#include "verification/reports/needle_runs.h"
#include "verification/reports/reports.h"
#include "verification/reports/stability.h"

namespace stitchsim::reports {

namespace {

std::vector<double> DieFactors(const ReportContext& ctx) {
  return Sweep(ctx, std::vector<double>{1.0, 10.0, 100.0, 1000.0, 1e4, 1e5}, 3);
}

std::string NeedleSection(const ReportContext& ctx) {
  const std::vector<double> factors = {1.0, 2.0, 5.0, 10.0, 40.0 / 3.0};
  std::vector<NeedleRun> runs(factors.size());
  ParallelFor(static_cast<int>(factors.size()), ctx.jobs, [&](int k) {
    runs[k] = RunNeedle(Sized(ctx, NeedleMesh{}), factors[k]);
    ctx.Progress("mass-scaling needle x" + Num(factors[k], 4) + ": peak " +
                 Num(runs[k].peak_force, 4) + " N (" + Num(runs[k].wall_s, 3) + " s)");
  });
  std::vector<std::vector<std::string>> md, csv;
  for (std::size_t k = 0; k < factors.size(); ++k) {
    const NeedleRun& r = runs[k];
    const bool ok = r.ke_ie_max <= 0.05;
    md.push_back({Num(factors[k], 4), Num(75.0 * factors[k], 4), Num(r.dt_min, 3),
                  Num(r.peak_force, 4), Num(r.peak_force / runs[0].peak_force - 1.0, 2),
                  Num(r.force_29_5, 4), Num(r.wall_s, 3), Num(r.wall_s / runs[0].wall_s, 3),
                  Num(100.0 * r.ke_ie_max, 3) + " %" + (ok ? "" : " **(fails 5 %)**"), r.status});
    csv.push_back({Num(factors[k], 6), Num(r.dt_min, 6), Num(r.peak_force, 6),
                   Num(r.wall_s / runs[0].wall_s, 6), Num(r.ke_ie_max, 6)});
  }
  WriteReportFile(ctx, "mass-scaling_needle.csv",
                  CsvText({"needle_71rist.toml against the fixed mass-scaling factor"},
                          {"factor", "dt_min_s", "peak_force_N", "norm_wall", "ke_ie_max"}, csv));
  PlotSpec p;
  p.csv = "mass-scaling_needle.csv";
  p.png = "mass-scaling_needle.png";
  p.title = "needle: run time and KE/IE against the mass-scaling factor";
  p.x_label = "mass-scaling factor";
  p.y_label = "normalised wall time, KE/IE";
  p.x_column = "factor";
  p.series = {{"norm_wall", "wall time / unscaled", "o-"}, {"ke_ie_max", "max KE/IE", "s-"}};
  std::string s = "## Needle (Table 6.5 study, data/scenes/needle_71rist.toml)\n\n";
  s += "Foam mesh " + Label(Sized(ctx, NeedleMesh{})) +
       "; foam density 75 kg/m^3 times the factor ([solver] mass_scaling_factor); force from "
       "the energy balance over 1 mm windows; KE/IE after 0.5 mm of penetration; the "
       "quasi-static limit is KE/IE <= 5 % (core/solver/quasi_static.h).\n\n";
  s += MdTable({"factor", "density (kg/m^3)", "dt_min (s)", "peak F (N)", "vs unscaled",
                "F(29.5 mm) (N)", "wall (s)", "norm. wall", "max KE/IE", "status"},
               md);
  s += "\n" + Figure(ctx, p, "needle mass-scaling study");
  return s;
}

std::string DieSection(const ReportContext& ctx) {
  const std::vector<double> factors = DieFactors(ctx);
  const double pull_time = 1e-2;
  std::vector<MassScaledDie> runs(factors.size());
  ParallelFor(static_cast<int>(factors.size()), ctx.jobs, [&](int k) {
    runs[k] = MassScaledDieRun(factors[k], pull_time);
    ctx.Progress("mass-scaling die x" + Num(factors[k], 4) + " (" +
                 Num(runs[k].r.run.wall_seconds, 3) + " s)");
  });
  const double oracle = oracles::CapstanRatio(0.3, M_PI / 2.0);
  std::vector<std::vector<std::string>> md, csv;
  double first_fail = NAN;
  for (std::size_t k = 0; k < factors.size(); ++k) {
    const MassScaledDie& d = runs[k];
    double ke_ie = NAN;
    for (const QuasiStaticCheck& q : d.r.checks)
      if (q.name == "KE/IE") ke_ie = q.value;
    if (d.flagged && std::isnan(first_fail)) first_fail = factors[k];
    md.push_back({Num(factors[k], 4), Num(d.r.run.dt_min, 3), Num(ke_ie, 3), Num(d.ratio, 6),
                  Num(d.ratio / runs[0].ratio - 1.0, 3), Num(d.ratio / oracle - 1.0, 3),
                  Num(d.r.run.wall_seconds, 3), d.flagged ? "**WARN**" : "pass"});
    csv.push_back({Num(std::log10(factors[k]), 6),
                   Num(std::log10(std::abs(d.ratio / runs[0].ratio - 1.0) + 1e-12), 6),
                   Num(std::log10(ke_ie), 6)});
  }
  WriteReportFile(ctx, "mass-scaling_die.csv",
                  CsvText({"die benchmark (pi/2, mu = 0.3, 30 elements, pull 10 ms)"},
                          {"log10_factor", "log10_ratio_change", "log10_ke_ie"}, csv));
  PlotSpec p;
  p.csv = "mass-scaling_die.csv";
  p.png = "mass-scaling_die.png";
  p.title = "die: ratio change and KE/IE against the mass-scaling factor";
  p.x_label = "log10 factor";
  p.y_label = "log10";
  p.x_column = "log10_factor";
  p.series = {{"log10_ratio_change", "|ratio / unscaled - 1|", "o-"},
              {"log10_ke_ie", "KE/IE (limit log10 0.05 = -1.3)", "s-"}};
  std::string s = "## Die benchmark (one fibre, pi/2, mu = 0.3, pull 0.1 % over 10 ms)\n\n";
  s += "Force error = the ratio T_high/T_low against the unscaled run (and against exp(mu "
       "alpha) = " +
       Num(oracle, 6) + "). ";
  s += std::isnan(first_fail)
           ? std::string("No factor here fails the quasi-static checks.\n\n")
           : "The quasi-static checks first fail at factor **" + Num(first_fail, 4) + "**.\n\n";
  s += MdTable({"factor", "dt_min (s)", "KE/IE", "T_high/T_low", "vs unscaled", "vs capstan",
                "wall (s)", "quasi-static"},
               md);
  s += "\n" + Figure(ctx, p, "die mass-scaling study");
  return s;
}

}  // namespace

void WriteMassScalingReport(const ReportContext& ctx) {
  const Timer timer;
  std::string s = ReportHeader(
      ctx, "Mass scaling",
      {"needle: factors 1, 2, 5, 10, 13.33 (Table 6.5), foam mesh " + Label(Sized(ctx, {})),
       "die: factors " + List(DieFactors(ctx)) + ", pull time 10 ms"});
  s += NeedleSection(ctx);
  s += DieSection(ctx);
  s += "Report run time: " + Num(timer.Seconds(), 3) + " s.\n";
  WriteReportFile(ctx, "mass-scaling.md", s);
  ctx.Progress("mass-scaling: wrote " + ctx.out_dir + "/mass-scaling.md (" +
               Num(timer.Seconds(), 3) + " s)");
}

}  // namespace stitchsim::reports
