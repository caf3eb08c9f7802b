// The convergence report: string frequencies, capstan ratio and needle force against the
// element length.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "scenes/die.h"
#include "verification/oracles/capstan.h"
#include "verification/oracles/standing_wave.h"
#include "verification/reports/needle_runs.h"
#include "verification/reports/reports.h"
#include "verification/support/common.h"
#include "verification/time_domain.h"

namespace stitchsim::reports {

namespace {

// String: modal frequencies of the Table 5.5 string (T = 537 mN as in fig_5_16) against
// the continuous string, N = 10 .. 320.
std::string StringSection(const ReportContext& ctx) {
  const SceneSpec base = cases::LoadDataScene("string_table_5_5.toml");
  const TrussMaterial& m = base.chains[0].material;
  const double L = 0.1, T = 0.537, mu = m.density * m.area;
  const std::vector<int> kN = Sweep(ctx, std::vector<int>{10, 20, 40, 80, 160, 320}, 3);
  std::vector<std::vector<double>> err(kN.size(), std::vector<double>(5));
  ParallelFor(static_cast<int>(kN.size()), ctx.jobs, [&](int k) {
    SceneSpec s = base;
    s.chains[0].elements = kN[k];
    s.chains[0].prestrain = T / (m.youngs_modulus * m.area);
    s.output.probes.clear();
    const std::vector<double> f = ModalTransverseFrequencies(s);
    for (int n = 1; n <= 5; ++n)
      err[k][n - 1] = 1.0 - f.at(n - 1) / oracles::StringFrequency(n, L, T, mu);
    ctx.Progress("convergence string N = " + std::to_string(kN[k]));
  });
  std::vector<std::vector<std::string>> md, csv;
  for (std::size_t k = 0; k < kN.size(); ++k) {
    const double h = L / kN[k];
    std::vector<std::string> row = {std::to_string(kN[k]), Num(h * 1e3, 4)};
    std::vector<std::string> c = {Num(h * 1e3, 6), Num(std::log10(h * 1e3), 6)};
    for (int n = 0; n < 5; ++n) {
      const double p = k ? ObservedOrder(err[k - 1][n], L / kN[k - 1], err[k][n], h) : NAN;
      row.push_back(Num(err[k][n], 3) + (k ? " (p " + Num(p, 3) + ")" : ""));
      c.push_back(Num(std::log10(err[k][n]), 6));
    }
    md.push_back(row);
    csv.push_back(c);
  }
  WriteReportFile(ctx, "convergence_string.csv",
                  CsvText({"Table 5.5 string at 537 mN: 1 - f_n / f_n,string (modal)"},
                          {"element_mm", "log10_element_mm", "log10_err_n1", "log10_err_n2",
                           "log10_err_n3", "log10_err_n4", "log10_err_n5"},
                          csv));
  PlotSpec p;
  p.csv = "convergence_string.csv";
  p.png = "convergence_string.png";
  p.title = "string frequencies against element length";
  p.x_label = "log10 element length [mm]";
  p.y_label = "log10 (1 - f_n / f_n,string)";
  p.x_column = "log10_element_mm";
  for (int n = 1; n <= 5; ++n)
    p.series.push_back({"log10_err_n" + std::to_string(n), "n = " + std::to_string(n), "o-"});
  std::string s = "## String frequencies (Table 5.5 string, T = 537 mN)\n\n";
  s += "Oracle: f_n = n / (2L) sqrt(T / (rho A)) (verification/oracles/standing_wave.h). Error "
       "1 - f_modal / f_string; p is the observed order between a row and the one above "
       "(theory: 2, the lumped chain's x^2/6 dispersion).\n\n";
  s += MdTable({"N", "element (mm)", "n = 1", "n = 2", "n = 3", "n = 4", "n = 5"}, md);
  s += "\n" + Figure(ctx, p, "string frequency error against element length (log-log)");
  return s;
}

// Largest |T_e / (T_low exp(mu theta_e)) - 1| over the elements on the wrap, theta_e the
// clockwise angle of the element's midpoint from the top of the die (centre at the origin,
// the yarn comes in over the top); elements whose midpoint lies outside 1.01 x the path radius
// are on the leads. The first and the last element on the wrap are skipped: their chords
// straddle the contact's ends, where the tension changes from the lead's to the wrap's.
double DistributionError(const Model& m, const std::vector<double>& N, double mu, double alpha,
                         double path_radius) {
  std::vector<std::pair<int, double>> wrap;  // element, theta
  for (int e = 0; e < static_cast<int>(N.size()); ++e) {
    const double x = 0.5 * (m.nodes.Position(e, 0) + m.nodes.Position(e + 1, 0));
    const double y = 0.5 * (m.nodes.Position(e, 1) + m.nodes.Position(e + 1, 1));
    const double theta = std::atan2(x, y);
    if (std::hypot(x, y) <= 1.01 * path_radius && theta > 0.0 && theta < alpha)
      wrap.emplace_back(e, theta);
  }
  double worst = 0.0;
  for (std::size_t k = 1; k + 1 < wrap.size(); ++k) {
    const auto [e, theta] = wrap[k];
    worst = std::max(worst, std::abs(N[e] / (N.front() * std::exp(mu * theta)) - 1.0));
  }
  return wrap.size() > 2 ? worst : NAN;
}

std::string CapstanSection(const ReportContext& ctx) {
  const std::vector<int> refine = Sweep(ctx, std::vector<int>{1, 2, 4, 8}, 2);
  const double mu = 0.3;
  std::vector<double> ratio(refine.size()), dist(refine.size()), wall(refine.size());
  std::vector<std::string> status(refine.size());
  // Meshes whose wrap begins and ends at a node (13 r elements on the wrap, 9 r on each lead; see
  // verification/cases/capstan.cc for why).
  std::vector<scenes::DieSetup> setups(refine.size());
  std::vector<double> kink(refine.size());  // b = a / r_p [rad]
  for (std::size_t k = 0; k < refine.size(); ++k) {
    setups[k] = scenes::AlignedDieSetup(13 * refine[k], 9 * refine[k]);
    setups[k].mu = mu;
  }
  ParallelFor(static_cast<int>(refine.size()), ctx.jobs, [&](int k) {
    const scenes::DieSetup& d = setups[k];
    scenes::DieGeometry g;
    const SceneSpec sc = scenes::DieScene(d, &g);
    PreparedRun run = PrepareRun(sc);
    run.settings.output_interval = sc.solver.output_interval;  // no observers
    const Model& m = run.model;
    ExplicitSolver solver(run.model, run.settings);
    const RunResult r = solver.Run();
    const std::vector<double> N = m.trusses[0].AxialForces(m.nodes);
    ratio[k] = N.back() / N.front();
    dist[k] = DistributionError(m, N, mu, d.alpha, g.path_radius);
    kink[k] = d.element_length / g.path_radius;
    wall[k] = r.wall_seconds;
    status[k] = ToString(r.status);
    ctx.Progress("convergence capstan N = " + std::to_string(d.elements) + " (" + Num(wall[k], 3) +
                 " s)");
  });
  const double alpha = setups[0].alpha, oracle = oracles::CapstanRatio(mu, alpha);
  std::vector<std::vector<std::string>> md, csv;
  for (std::size_t k = 0; k < refine.size(); ++k) {
    const double h = setups[k].element_length, e = ratio[k] / oracle - 1.0;
    const double derived = oracles::SegmentCapstanRatio(mu, alpha, kink[k]) / oracle - 1.0;
    double p = NAN, pd = NAN;
    if (k) {
      const double hp = setups[k - 1].element_length;
      p = ObservedOrder(std::abs(ratio[k - 1] / oracle - 1.0), hp, std::abs(e), h);
      pd = ObservedOrder(dist[k - 1], hp, dist[k], h);
    }
    md.push_back({std::to_string(setups[k].elements), Num(h * 1e3, 4), Num(ratio[k], 7), Num(e, 3),
                  Num(p, 3), Num(derived, 3), Num(dist[k], 3), Num(pd, 3), status[k],
                  Num(wall[k], 3)});
    csv.push_back({Num(std::log10(h * 1e3), 6), Num(std::log10(std::abs(e)), 6),
                   Num(std::log10(std::abs(derived)), 6), Num(std::log10(dist[k]), 6)});
  }
  WriteReportFile(ctx, "convergence_capstan.csv",
                  CsvText({"die benchmark, mu = 0.3, alpha = pi/2: |ratio / exp(mu alpha) - 1| "
                           "and max over the wrap |T / (T_low exp(mu theta)) - 1|"},
                          {"log10_element_mm", "log10_error", "log10_derived_error",
                           "log10_distribution_error"},
                          csv));
  PlotSpec p;
  p.csv = "convergence_capstan.csv";
  p.png = "convergence_capstan.png";
  p.title = "capstan ratio and T(theta) error against element length";
  p.x_label = "log10 element length [mm]";
  p.y_label = "log10 relative error";
  p.x_column = "log10_element_mm";
  p.series = {
      {"log10_error", "ratio T_high/T_low vs exp(mu alpha)", "o-"},
      {"log10_derived_error", "derived: exp((alpha/b) asinh(mu sin b)) vs exp(mu alpha)", "--"},
      {"log10_distribution_error", "max over the wrap of T(theta) vs T_low exp(mu theta)", "s-"}};
  std::string s =
      "## Capstan ratio and distribution (die benchmark, one fibre, mu = 0.3, "
      "alpha = pi/2)\n\n";
  s += "Oracle exp(mu alpha) = " + Num(oracle, 7) +
       " (verification/oracles/capstan.h); segment contact, pull 0.1 % over 10 ms, on meshes "
       "whose wrap begins and ends at a node (13 r elements on the wrap, 9 r on each lead). "
       "Ratio error signed; derived: the mesh error of the segment contact's chord polygon, "
       "exp((alpha / b) asinh(mu sin b)) / exp(mu alpha) - 1 with b = a / r_p (second order, "
       "-mu (1 + mu^2) alpha b^2 / 6; oracles::SegmentCapstanRatio), without the wrap's ends. "
       "Distribution: the largest |T_e / (T_low exp(mu theta_e)) - 1| over the elements on the "
       "wrap, theta_e the angle of the element's midpoint from the start of the wrap, T_low the "
       "lead-in tension; the first and last element on the wrap (chords across the contact's "
       "ends) are left out. Observed orders between a row and the one above.\n\n";
  s += MdTable({"N", "element (mm)", "T_high/T_low", "ratio error", "order", "derived error",
                "T(theta) error", "order", "status", "wall (s)"},
               md);
  s += "\n" + Figure(ctx, p,
                     "capstan ratio and distribution error against element length "
                     "(log-log)");
  return s;
}

// RMS over d = 5 .. 35 mm of F(d) - F_ref(d) [N] (NaN where a curve has no value).
double RmsDifference(const std::vector<double>& f, const std::vector<double>& ref) {
  double sum = 0.0;
  for (std::size_t k = 0; k < ref.size(); ++k) sum += (f.at(k) - ref[k]) * (f.at(k) - ref[k]);
  return std::sqrt(sum / ref.size());
}

std::string NeedleSection(const ReportContext& ctx) {
  std::vector<NeedleMesh> meshes = {
      {20, 5, 40}, {24, 6, 48}, {30, 8, 60}, {45, 12, 90}, {60, 16, 120}};
  for (NeedleMesh& m : meshes) m = Sized(ctx, m);
  const std::size_t finest = meshes.size() - 1;
  std::vector<NeedleRun> runs(meshes.size());
  // The finest (slowest) first, so that the two cores stay busy.
  ParallelFor(static_cast<int>(meshes.size()), ctx.jobs, [&](int i) {
    const int k = static_cast<int>(finest) - i;
    runs[k] = RunNeedle(meshes[k], 1.0);
    ctx.Progress("convergence needle " + std::to_string(meshes[k].elements_r) + "/" +
                 std::to_string(meshes[k].elements_z) + ": peak " + Num(runs[k].peak_force, 4) +
                 " N (" + Num(runs[k].wall_s, 3) + " s)");
  });
  const std::vector<double>& ref = runs[finest].curve;
  const double ref_rms = RmsDifference(ref, std::vector<double>(ref.size(), 0.0));
  std::vector<std::vector<std::string>> md, csv;
  std::vector<double> rms(meshes.size());
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const NeedleMesh& m = meshes[k];
    rms[k] = RmsDifference(runs[k].curve, ref);
    const double p = k && k < finest ? ObservedOrder(rms[k - 1], 1.5 / meshes[k - 1].elements_core,
                                                     rms[k], 1.5 / m.elements_core)
                                     : NAN;
    md.push_back(
        {std::to_string(m.elements_r) + " (" + std::to_string(m.elements_core) + " core) x " +
             std::to_string(m.elements_z),
         Num(1.5 / m.elements_core, 3), Num(runs[k].peak_force, 5), Num(runs[k].peak_d * 1e3, 4),
         Num(runs[k].force_29_5, 5),
         k == finest ? "(reference)" : Num(rms[k], 3) + " (" + Num(rms[k] / ref_rms, 2) + ")",
         Num(p, 3), runs[k].status, std::to_string(runs[k].steps), Num(runs[k].wall_s, 3)});
    csv.push_back(
        {Num(1.5 / m.elements_core, 6), Num(runs[k].peak_force, 6), Num(runs[k].force_29_5, 6)});
  }
  WriteReportFile(ctx, "convergence_needle.csv",
                  CsvText({"needle_71rist.toml, force from the energy balance over 1 mm windows"},
                          {"core_element_mm", "peak_force_N", "force_29_5mm_N"}, csv));
  PlotSpec p;
  p.csv = "convergence_needle.csv";
  p.png = "convergence_needle.png";
  p.title = "needle force against foam element size";
  p.x_label = "core element size [mm]";
  p.y_label = "force [N]";
  p.x_column = "core_element_mm";
  p.series = {{"peak_force_N", "peak force", "o-"}, {"force_29_5mm_N", "F at 29.5 mm", "s-"}};
  // The curves F(d), one column per mesh.
  std::vector<std::string> head = {"d_mm"};
  for (const NeedleMesh& m : meshes) head.push_back("F_" + std::to_string(m.elements_r));
  std::vector<std::vector<std::string>> curves;
  for (int i = 0; i < kCurvePoints; ++i) {
    std::vector<std::string> row = {Num((kCurveFirst + i * kCurveStep) * 1e3, 6)};
    for (const NeedleRun& r : runs) row.push_back(Num(r.curve.at(i), 6));
    curves.push_back(row);
  }
  WriteReportFile(
      ctx, "convergence_needle_curve.csv",
      CsvText({"needle_71rist.toml: F(d) [N] per foam mesh (radial elements)"}, head, curves));
  PlotSpec pc;
  pc.csv = "convergence_needle_curve.csv";
  pc.png = "convergence_needle_curve.png";
  pc.title = "needle force curve F(d) per foam mesh";
  pc.x_label = "penetration d [mm]";
  pc.y_label = "F [N]";
  pc.x_column = "d_mm";
  for (std::size_t k = 0; k < meshes.size(); ++k)
    pc.series.push_back(
        {head[k + 1],
         std::to_string(meshes[k].elements_r) + " x " + std::to_string(meshes[k].elements_z), "-"});
  // Richardson on the meshes in the ratio 1.5 (20, 30, 45 radially; the core 5, 8, 12 is
  // 1.6, 1.5).
  std::string s = "## Needle force (data/scenes/needle_71rist.toml) against the foam mesh\n\n";
  s += "No oracle: the force F = dE_W/dd (thesis Eq. 6.7, 1 mm windows); Richardson "
       "extrapolation on the meshes " +
       Label(meshes[0]) + ", " + Label(meshes[2]) + ", " + Label(meshes[3]) +
       " (ratio about 1.5). The force curve: RMS of "
       "F(d) - F_finest(d) over d = 5 .. 35 mm (every 0.5 mm) against the finest mesh (" +
       std::to_string(meshes[finest].elements_r) + " x " +
       std::to_string(meshes[finest].elements_z) +
       "), in N and, in brackets, relative to the "
       "finest curve's RMS (" +
       Num(ref_rms, 4) +
       " N); its observed order (between a row and "
       "the one above, core element sizes) is biased upwards near the finest mesh, which is "
       "itself not converged.\n\n";
  s += MdTable({"mesh (r x z)", "core element (mm)", "peak F (N)", "at d (mm)", "F(29.5 mm) (N)",
                "RMS F(d) diff. (N)", "order", "status", "steps", "wall (s)"},
               md);
  for (int q = 0; q < 2; ++q) {
    auto f = [&](int k) { return q ? runs[k].force_29_5 : runs[k].peak_force; };
    const Richardson r = Extrapolate(f(0), f(2), f(3), 1.5);
    s += std::string("\n- ") + (q ? "F at 29.5 mm" : "peak force") + ": ";
    if (r.monotone)
      s += "extrapolated " + Num(r.extrapolated, 5) + " N, estimated order " + Num(r.order, 3) +
           "; the " + Label(meshes[3]) + " mesh " + Num(std::abs(f(3) / r.extrapolated - 1.0), 2) +
           " from it";
    else
      s += "the sequence " + Num(f(0), 5) + ", " + Num(f(2), 5) + ", " + Num(f(3), 5) +
           " N is not monotone with shrinking differences: no Richardson estimate (spread " +
           Num((std::max({f(0), f(1), f(2), f(3), f(4)}) -
                std::min({f(0), f(1), f(2), f(3), f(4)})) /
                   f(4),
               3) +
           " of the finest)";
    s += "; finest two meshes " + Num(f(3), 5) + " and " + Num(f(4), 5) + " N (" +
         Num(f(3) / f(4) - 1.0, 2) + ")";
  }
  s += "\n\n" + Figure(ctx, p, "needle force against the foam element size");
  s += Figure(ctx, pc, "needle force curve F(d) per foam mesh");
  return s;
}

// The needle force whatever the foam's element: the default scene on three meshes (ratio about
// 1.5) for each element formulation, against the criterion that the peak force and F(29.5 mm)
// agree within 5 % over all of them.
std::string ElementSection(const ReportContext& ctx) {
  constexpr double kCriterion = 0.05;
  const std::vector<NeedleMesh> meshes = {Sized(ctx, {20, 5, 40}), Sized(ctx, {30, 8, 60}),
                                          Sized(ctx, {45, 12, 90})};
  NeedleElement stiff, viscous, full;
  stiff.stiffness = 0.05;
  viscous.viscous = true;
  full.full = true;
  const std::vector<NeedleElement> elements = {NeedleElement{}, stiff, viscous, full};
  const int nm = static_cast<int>(meshes.size()), n = nm * static_cast<int>(elements.size());
  std::vector<NeedleRun> runs(n);
  // The finest meshes first, so that the two cores stay busy.
  ParallelFor(n, ctx.jobs, [&](int i) {
    const int mesh = nm - 1 - i % nm, element = i / nm, k = element * nm + mesh;
    runs[k] = RunNeedle(meshes[mesh], 1.0, {}, elements[element]);
    ctx.Progress("convergence needle element " + Label(elements[element]) + ", " +
                 Label(meshes[mesh]) + ": peak " + Num(runs[k].peak_force, 4) + " N (" +
                 Num(runs[k].wall_s, 3) + " s)");
  });
  const NeedleRun& ref = runs[1];  // the scene's own element and mesh
  std::vector<std::vector<std::string>> md;
  double worst_peak = 0.0, worst_29 = 0.0;
  for (std::size_t e = 0; e < elements.size(); ++e) {
    for (int m = 0; m < nm; ++m) {
      const NeedleRun& r = runs[e * nm + m];
      const double dp = r.peak_force / ref.peak_force - 1.0;
      const double d29 = r.force_29_5 / ref.force_29_5 - 1.0;
      worst_peak = std::max(worst_peak, std::abs(dp));
      worst_29 = std::max(worst_29, std::abs(d29));
      md.push_back({Label(elements[e]), Label(meshes[m]),
                    Num(r.peak_force, 4) + " (" + Num(100.0 * dp, 2) + " %)",
                    Num(r.peak_d * 1e3, 3),
                    Num(r.force_29_5, 4) + " (" + Num(100.0 * d29, 2) + " %)", Num(r.dt_min, 3),
                    r.status, Num(r.wall_s, 3)});
    }
    auto f = [&](int m, bool peak) {
      const NeedleRun& r = runs[e * nm + m];
      return peak ? r.peak_force : r.force_29_5;
    };
    for (bool peak : {true, false}) {
      const Richardson x = Extrapolate(f(0, peak), f(1, peak), f(2, peak), 1.5);
      // An order outside [1, 3] is not the asymptotic range of these elements (1 to 2 expected).
      md.back().push_back(!x.monotone ? "not monotone"
                          : x.order < 1.0 || x.order > 3.0
                              ? "order " + Num(x.order, 2) + " outside [1, 3]: none"
                              : Num(x.extrapolated, 4) + " N (order " + Num(x.order, 2) + ")");
    }
  }
  for (auto& row : md) row.resize(10);
  const bool holds = worst_peak <= kCriterion && worst_29 <= kCriterion;
  std::string s = "## Needle force against the foam element\n\n";
  s += "The scene data/scenes/needle_71rist.toml (mass scaling 1) with each element formulation "
       "of the foam on three meshes. In brackets the relative difference from the scene's own "
       "element and mesh (" +
       Label(elements[0]) + ", " + Label(meshes[1]) +
       "); Richardson extrapolation (ratio 1.5) where the three meshes are monotone with "
       "shrinking differences. Criterion (a user's: one answer whatever the element): every "
       "peak force and F(29.5 mm) within " +
       Num(100.0 * kCriterion, 2) + " % of the scene's. Largest differences: peak " +
       Num(100.0 * worst_peak, 3) + " %, F(29.5 mm) " + Num(100.0 * worst_29, 3) +
       " %: " + (holds ? "holds" : "does NOT hold") + ".\n\n";
  s += MdTable({"element", "mesh (r x z)", "peak F (N)", "at d (mm)", "F(29.5 mm) (N)",
                "dt_min (s)", "status", "wall (s)", "Richardson, peak", "Richardson, F(29.5 mm)"},
               md);
  return s + "\n";
}

}  // namespace

void WriteConvergenceReport(const ReportContext& ctx) {
  const Timer timer;
  const int capstan_last = ctx.quick ? 62 : 248;
  const NeedleMesh coarse = Sized(ctx, {20, 5, 40}), fine = Sized(ctx, {60, 16, 120});
  std::string s =
      ReportHeader(ctx, "Convergence on element length",
                   {"string: modal analysis, N = 10 .. " + std::string(ctx.quick ? "40" : "320"),
                    "capstan: explicit, 31 .. " + std::to_string(capstan_last) + " elements",
                    "needle: explicit, five foam meshes (" + Label(coarse) + " .. " + Label(fine) +
                        "), mass scaling 1"});
  s += StringSection(ctx);
  s += CapstanSection(ctx);
  s += NeedleSection(ctx);
  s += ElementSection(ctx);
  s += "Report run time: " + Num(timer.Seconds(), 3) + " s.\n";
  WriteReportFile(ctx, "convergence.md", s);
  ctx.Progress("convergence: wrote " + ctx.out_dir + "/convergence.md (" + Num(timer.Seconds(), 3) +
               " s)");
}

}  // namespace stitchsim::reports
