// stitchsim calibrate: Ceres fits against a needle force-displacement curve.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <sstream>
#include <thread>

#include "app/args.h"
#include "app/commands.h"
#include "calibration/damage_fit.h"
#include "calibration/damage_report.h"
#include "calibration/force_curve.h"
#include "calibration/law_fit.h"
#include "calibration/mpi_farm.h"
#include "calibration/report.h"
#include "calibration/synthesize.h"
#include "core/base/error.h"
#include "io/json.h"
#include "io/plot.h"

#ifndef STITCHSIM_SOURCE_DIR
#error "STITCHSIM_SOURCE_DIR must be defined by the build"
#endif

namespace stitchsim::app {

namespace {

// The needle scene the damage fit runs by default (relative to the source tree).
constexpr const char* kCalibrationScene = "data/scenes/needle_71rist_calibration.toml";

constexpr const char* kHelp =
    "usage: stitchsim calibrate --data FILE --fit law|damage [--law sharp|blunt]\n"
    "                           [--scene FILE] [--window-mm W] [--threads N] [--scan K|N=K,...]\n"
    "                           [--quiet] [--params N=V,...] [--bootstrap B] [--bootstrap-seed K]\n"
    "                           [--truth N=V,...] [--profile]\n"
    "                           [--hold N=V,...] [--free N,...] [--bounds N=LO:HI,...]\n"
    "                           [--radius-mm R] [--tip-mm L] [--thickness-mm H] [--out DIR]\n"
    "Fits a model to a needle force-displacement curve (CSV: '#' provenance lines, then a\n"
    "header naming displacement_mm (or displacement_m) and force_N) by bounded least squares\n"
    "(Ceres), and writes DIR/calibration.md (parameters, standard errors, correlation, cost),\n"
    "DIR/calibration_fit.csv and DIR/calibration.png (DIR defaults to reports).\n"
    "--fit law: the analytical needle laws (thesis Section 6.3) with lumped parameters [MPa]:\n"
    "  sharp (default): mu_sigma_N1_MPa (tip friction), mu_sigma_N2_MPa (body friction),\n"
    "    sigma_c_MPa (crushing; held at 1.6 by default: it multiplies the same function of d\n"
    "    as mu_sigma_N1, so a curve fixes only mu_sigma_N1 + (R/L) sigma_c);\n"
    "  blunt: mu_sigma_N_MPa, sigma_c_MPa, f_shear_MPa.\n"
    "  Geometry: --radius-mm (1.5), --tip-mm (6), --thickness-mm (30): the thesis's needle.\n"
    "--params sets start values, --hold fixes parameters at a value, --free fits a held one,\n"
    "--bounds sets bounds (default [0, 20] MPa).\n"
    "--fit damage: eps_D, log10_G_f_J_m2 (fitted) and mu (held) of the needle scene --scene\n"
    "  (default data/scenes/needle_71rist_calibration.toml), the simulation's force dE_W/dy\n"
    "  over --window-mm (1) at each data point: a coarse scan (--scan K values of each parameter,\n"
    "  or N=K,... for some; default eps_D 8, log10_G_f_J_m2 3, mu 4), Ceres with central\n"
    "  differences, cost slices; --threads (default: cores) runs independent simulations in\n"
    "  parallel; a progress line per simulation (--quiet). Under mpirun (mpirun -n P stitchsim\n"
    "  calibrate ...) rank 0 fits and the P - 1 others run the simulations, one each at a time\n"
    "  (--threads is then P - 1); the results are the in-process run's.\n"
    "  --bootstrap B (default 0: none; 10 for the round trips of docs/calibration.md): B refits to "
    "curves the\n"
    "  fitted model makes plus Gaussian noise of the fit's residual deviation (--bootstrap-seed\n"
    "  K, default 1): the rms of refit - fitted is the standard error that includes the\n"
    "  deletion jitter (the covariance errors do not: read those as a lower bound); B = 10 took\n"
    "  3.5 fits' time.\n"
    "  --profile: for each fitted parameter, refits of the others at the slice's grid values\n"
    "  (7 refits each: the other parameter's fitted and scan values, Brent's method between\n"
    "  the best one's neighbours, then continuation from the neighbouring points found):\n"
    "  the range the data cannot tell apart, and whether a parameter is determined, bounded\n"
    "  on one side only, or not determined.\n"
    "  --truth N=V,...: known parameters of a synthetic curve, reported against all of them.\n"
    "--synthesize FILE [--scene S] [--params eps_D=V,log10_G_f_J_m2=V,mu=V] [--d-mm 1:38:1]\n"
    "  [--noise-n SD] [--seed K]: a synthetic curve from the scene at those parameters plus\n"
    "  Gaussian noise [N], its parameters, seed and noise in the file's header.\n"
    "Exit codes: 0 fitted, 2 bad command line, 3 bad data or parameters (the message names the\n"
    "file, line, column or parameter), 1 the fit failed (no convergence, parameters not\n"
    "determined by the data, or a --profile point fits better than the fit: a local minimum;\n"
    "the report is written and the message gives the --params to refit from).";

// "a=1,b=2" -> pairs; the value part may be empty when allow_bare.
std::vector<std::pair<std::string, std::string>> SplitAssignments(const std::string& list,
                                                                  const std::string& option,
                                                                  bool allow_bare) {
  std::vector<std::pair<std::string, std::string>> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos) {
      if (!allow_bare) throw UsageError{option + ": '" + item + "' is not NAME=VALUE"};
      out.emplace_back(item, "");
    } else {
      out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    }
  }
  return out;
}

double ParseNumber(const std::string& s, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v))
    throw UsageError{what + ": '" + s + "' is not a finite number"};
  return v;
}

calibration::FitParameter& Find(std::vector<calibration::FitParameter>& ps, const std::string& name,
                                const std::string& option) {
  for (calibration::FitParameter& p : ps)
    if (p.name == name) return p;
  std::string known;
  for (const calibration::FitParameter& p : ps) known += " " + p.name;
  throw UsageError{option + ": unknown parameter '" + name + "'; this model has:" + known};
}

void ApplyParameterOptions(const ParsedArgs& a, std::vector<calibration::FitParameter>& ps) {
  for (const std::string& list : a.All("--params"))
    for (const auto& [n, v] : SplitAssignments(list, "--params", false))
      Find(ps, n, "--params").start = ParseNumber(v, "--params " + n);
  for (const std::string& list : a.All("--hold"))
    for (const auto& [n, v] : SplitAssignments(list, "--hold", true)) {
      calibration::FitParameter& p = Find(ps, n, "--hold");
      p.held = true;
      if (!v.empty()) p.start = ParseNumber(v, "--hold " + n);
    }
  for (const std::string& list : a.All("--free"))
    for (const auto& [n, v] : SplitAssignments(list, "--free", true)) {
      if (!v.empty()) throw UsageError{"--free takes names only, got '" + n + "=" + v + "'"};
      Find(ps, n, "--free").held = false;
    }
  for (const std::string& list : a.All("--bounds"))
    for (const auto& [n, v] : SplitAssignments(list, "--bounds", false)) {
      const auto colon = v.find(':');
      if (colon == std::string::npos)
        throw UsageError{"--bounds " + n + ": '" + v + "' is not LO:HI"};
      calibration::FitParameter& p = Find(ps, n, "--bounds");
      p.lower = ParseNumber(v.substr(0, colon), "--bounds " + n);
      p.upper = ParseNumber(v.substr(colon + 1), "--bounds " + n);
      if (!(p.lower < p.upper))
        throw UsageError{"--bounds " + n + ": '" + v + "': LO must be below HI"};
    }
}

// The source tree's commit when the command started (Calibrate sets it): a long fit writes its
// CSV and PNG before the report, and a rerun changes them, so asking git at the end would call
// the tree of every rerun dirty.
std::string commit_at_start;

calibration::ReportStamp Stamp(const Args& args) {
  calibration::ReportStamp s;
  s.command = "stitchsim calibrate";
  for (const std::string& a : args) s.command += " " + a;
  const Provenance p = CurrentProvenance();
  s.commit = commit_at_start.empty() ? p.commit : commit_at_start;
  s.machine = p.machine;
  s.date = p.date;
  return s;
}

// A path inside the source tree relative to it (for headers and reports that travel).
std::string Relative(const std::string& path) {
  const std::string root = std::string(STITCHSIM_SOURCE_DIR) + "/";
  return path.compare(0, root.size(), root) == 0 ? path.substr(root.size()) : path;
}

// Writes DIR/calibration_fit.csv (csv), DIR/calibration.png (the series against
// displacement_mm), DIR/calibration.md, and prints the parameter table.
void WriteOutputs(const ParsedArgs& a, const Args& args, const std::string& title,
                  const calibration::ForceCurve& data, const calibration::FitResult& fit,
                  const std::vector<std::string>& model, const std::string& csv_text,
                  const std::vector<PlotSeries>& series, const std::string& extra) {
  const std::string dir = a.Last("--out").empty() ? "reports" : a.Last("--out");
  std::filesystem::create_directories(dir);
  const std::string csv = dir + "/calibration_fit.csv", png = dir + "/calibration.png";
  WriteFileAtomic(csv, csv_text);
  PlotSpec plot;
  plot.csv = csv;
  plot.png = png;
  plot.title = title.substr(0, title.find(" to ")) + " to " +
               std::filesystem::path(data.source).filename().string();
  plot.x_label = "penetration d [mm]";
  plot.y_label = "force on the needle [N]";
  plot.x_column = "displacement_mm";
  plot.series = series;
  const std::string png_error = DrawPlot(plot);
  if (!png_error.empty())
    std::fprintf(stderr, "stitchsim calibrate: warning: %s\n", png_error.c_str());
  const std::string md = calibration::CalibrationMarkdown(
      title, Stamp(args), data, fit, model, std::filesystem::path(png).filename().string(),
      png_error, std::filesystem::path(csv).filename().string(), extra);
  WriteFileAtomic(dir + "/calibration.md", md);
  std::printf("%-18s %12s %12s %s\n", "parameter", "value", "std_error", "");
  for (const calibration::FitParameter& q : fit.parameters)
    std::printf("%-18s %12.6g %12s %s\n", q.name.c_str(), q.value,
                q.held ? "held" : ShowNumber(q.std_error).c_str(),
                q.at_bound ? "(at a bound)" : "");
  std::printf(
      "cost %.6g N^2, rms %.4g N, %d points, %d iterations (%d successful, %d rejected, %d "
      "line-search steps, %d Jacobians, %d restarts), %d evaluations, %.3g s; report "
      "%s/calibration.md\n",
      fit.cost, fit.rms, fit.points, fit.iterations, fit.successful_steps, fit.unsuccessful_steps,
      fit.line_search_steps, fit.jacobians, fit.restarts, fit.evaluations, fit.wall_s, dir.c_str());
}

int CalibrateLaw(const ParsedArgs& a, const Args& args) {
  using namespace calibration;
  const std::string law = a.Last("--law").empty() ? "sharp" : a.Last("--law");
  if (law != "sharp" && law != "blunt")
    throw UsageError{"--law: '" + law + "'; allowed: sharp, blunt"};
  const NeedleLawKind kind = law == "sharp" ? NeedleLawKind::kSharp : NeedleLawKind::kBlunt;
  NeedleLawGeometry g;
  auto mm = [&](const char* opt, double& out) {
    if (const std::string v = a.Last(opt); !v.empty()) {
      out = ParseNumber(v, opt) * 1e-3;
      if (!(out > 0.0)) throw UsageError{std::string(opt) + ": must be > 0, got " + v};
    }
  };
  mm("--radius-mm", g.radius);
  mm("--tip-mm", g.tip_length);
  mm("--thickness-mm", g.thickness);
  const ForceCurve data = ReadForceCurve(a.Last("--data"));
  std::vector<FitParameter> ps = DefaultLawParameters(kind);
  ApplyParameterOptions(a, ps);
  std::fprintf(stderr, "stitchsim calibrate: %s law, %zu points from %s ...\n", law.c_str(),
               data.displacement.size(), data.source.c_str());
  FitResult fit;
  try {
    fit = FitNeedleLaw(kind, g, data, ps);
  } catch (const Error& e) {
    // The data and parameters were accepted: a failed fit is a failed result (exit 1).
    std::fprintf(stderr, "stitchsim calibrate: fit failed: %s\n", e.what());
    return kFailed;
  }
  std::vector<double> p;
  for (const FitParameter& q : fit.parameters) p.push_back(q.value);
  std::ostringstream out;
  out << "displacement_mm,data_N,fit_N,residual_N,"
      << (kind == NeedleLawKind::kSharp ? "tip_friction_N,body_friction_N,crushing_N"
                                        : "friction_N,face_N")
      << "\n";
  for (std::size_t i = 0; i < data.displacement.size(); ++i) {
    double grad[3];
    const double f = LawForce(kind, g, p.data(), data.displacement[i], grad);
    out << ShowNumber(data.displacement[i] * 1e3) << "," << ShowNumber(data.force[i]) << ","
        << ShowNumber(f) << "," << ShowNumber(f - data.force[i]);
    if (kind == NeedleLawKind::kSharp)
      out << "," << ShowNumber(p[0] * grad[0]) << "," << ShowNumber(p[1] * grad[1]) << ","
          << ShowNumber(p[2] * grad[2]) << "\n";
    else
      out << "," << ShowNumber(p[0] * grad[0]) << "," << ShowNumber(f - p[0] * grad[0]) << "\n";
  }
  std::vector<PlotSeries> series = {{"data_N", "data", "o"}, {"fit_N", "fitted law", "-"}};
  if (kind == NeedleLawKind::kSharp)
    series.insert(series.end(), {{"tip_friction_N", "tip friction", "--"},
                                 {"body_friction_N", "body friction", "--"},
                                 {"crushing_N", "crushing", "--"}});
  else
    series.insert(series.end(), {{"friction_N", "friction", "--"}, {"face_N", "face", "--"}});
  const std::vector<std::string> model = {
      std::string(kind == NeedleLawKind::kSharp
                      ? "sharp needle law (thesis Section 6.3.2; verification/oracles/needle.h): "
                        "friction on the conical tip and on the body, crushing over the tip's "
                        "projected area"
                      : "blunt needle law (thesis Eqs. 6.4-6.6; verification/oracles/needle.h): "
                        "side friction, face crushing, shear push-out"),
      "geometry: needle radius " + ShowNumber(g.radius * 1e3) + " mm" +
          (kind == NeedleLawKind::kSharp ? ", tip length " + ShowNumber(g.tip_length * 1e3) + " mm"
                                         : "") +
          ", foam thickness " + ShowNumber(g.thickness * 1e3) + " mm",
      "least squares on the force, one residual per data point, analytic Jacobian"};
  WriteOutputs(a, args, law + " needle law fitted to " + data.source, data, fit, model, out.str(),
               series, "");
  return kOk;
}

int CalibrateDamage(const ParsedArgs& a, const Args& args) {
  using namespace calibration;
  for (const char* opt : {"--law", "--radius-mm", "--tip-mm", "--thickness-mm"})
    if (!a.Last(opt).empty())
      throw UsageError{std::string(opt) +
                       " belongs to --fit law; --fit damage takes the needle "
                       "and the foam from --scene"};
  const ForceCurve data = ReadForceCurve(a.Last("--data"));
  const std::string scene = a.Last("--scene").empty()
                                ? std::string(STITCHSIM_SOURCE_DIR) + "/" + kCalibrationScene
                                : a.Last("--scene");
  double window = 1e-3;
  if (const std::string v = a.Last("--window-mm"); !v.empty()) {
    window = ParseNumber(v, "--window-mm") * 1e-3;
    if (!(window > 0.0)) throw UsageError{"--window-mm: must be > 0, got " + v};
  }
  const NeedleSimulation sim(scene, data.displacement, window);
  const ForceModel local = [&sim](const NeedleSimParameters& p) { return sim.Run(p).force; };
  // Under mpirun: rank 0 fits, the other ranks run its simulations (calibration/mpi_farm.h).
  std::unique_ptr<MpiFarm> farm;
  if (LaunchedByMpi()) {
    farm = std::make_unique<MpiFarm>();
    if (farm->rank() > 0) {
      farm->Serve(local);
      return kOk;
    }
    if (farm->workers() < 1)
      throw UsageError{
          "under mpirun the fit needs at least 2 ranks (rank 0 fits, the others "
          "simulate); got 1"};
  }
  DamageFitOptions o;
  o.parameters = DefaultDamageParameters(sim.scene_parameters());
  ApplyParameterOptions(a, o.parameters);
  o.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (const std::string v = a.Last("--threads"); !v.empty()) {
    o.threads = static_cast<int>(ParseNumber(v, "--threads"));
    if (o.threads < 1) throw UsageError{"--threads: must be >= 1, got " + v};
  }
  if (farm) o.threads = farm->workers();  // one simulation in flight per worker rank
  // --scan K (every parameter) or --scan N=K,... (those named; the others keep the default).
  for (const std::string& list : a.All("--scan"))
    for (const auto& [n, v] : SplitAssignments(list, "--scan", true)) {
      if (!v.empty()) Find(o.parameters, n, "--scan");  // an unknown name is an error
      const std::string what = v.empty() ? "--scan" : "--scan " + n;
      const std::string text = v.empty() ? n : v;
      const double k = ParseNumber(text, what);
      if (k != std::floor(k) || k < 1 || k > 20)
        throw UsageError{what + ": values per parameter, a whole number 1 .. 20, got " + text};
      for (std::size_t i = 0; i < o.scan_points.size() && i < o.parameters.size(); ++i)
        if (v.empty() || o.parameters[i].name == n) o.scan_points[i] = static_cast<int>(k);
    }
  // Off by default: B = 10 costs about 3.5 fits (20 min on this machine for the synthetic
  // curve); the report then says that its covariance errors are a lower bound.
  o.bootstrap = 0;
  if (const std::string v = a.Last("--bootstrap"); !v.empty()) {
    o.bootstrap = static_cast<int>(ParseNumber(v, "--bootstrap"));
    if (o.bootstrap != ParseNumber(v, "--bootstrap") || o.bootstrap == 1 || o.bootstrap < 0 ||
        o.bootstrap > 1000)
      throw UsageError{"--bootstrap: replicates, 0 (none) or 2 .. 1000, got " + v};
  }
  o.profile = a.flags.count("--profile") > 0;
  if (const std::string v = a.Last("--bootstrap-seed"); !v.empty())
    o.bootstrap_seed = static_cast<unsigned long>(ParseNumber(v, "--bootstrap-seed"));
  // --truth: the parameters a synthetic curve was made with (its header says them).
  std::vector<FitParameter> truth = DefaultDamageParameters(sim.scene_parameters());
  for (FitParameter& t : truth) t.value = std::nan("");
  bool have_truth = false;
  for (const std::string& list : a.All("--truth"))
    for (const auto& [n, v] : SplitAssignments(list, "--truth", false)) {
      Find(truth, n, "--truth").value = ParseNumber(v, "--truth " + n);
      have_truth = true;
    }
  if (have_truth)
    for (FitParameter& t : truth)
      if (std::isnan(t.value)) t.value = t.start;  // not given: the scene's value
  const bool quiet = a.flags.count("--quiet") > 0;
  o.progress = [quiet](const std::string& s) {
    if (!quiet) std::fprintf(stderr, "%s\n", s.c_str());
  };
  if (farm)
    std::fprintf(stderr,
                 "stitchsim calibrate: damage fit, %zu points from %s, scene %s, simulations on "
                 "%d MPI ranks\n",
                 data.displacement.size(), data.source.c_str(), scene.c_str(), farm->workers());
  else
    std::fprintf(stderr,
                 "stitchsim calibrate: damage fit, %zu points from %s, scene %s, %d threads\n",
                 data.displacement.size(), data.source.c_str(), scene.c_str(), o.threads);
  DamageFitResult r;
  try {
    r = FitDamage(farm ? farm->Remote() : local, data, o);
  } catch (const Error& e) {
    std::fprintf(stderr, "stitchsim calibrate: fit failed: %s\n", e.what());
    return kFailed;
  }
  std::ostringstream csv;
  csv << "displacement_mm,data_N,fit_N,residual_N\n";
  for (std::size_t i = 0; i < data.displacement.size(); ++i)
    csv << ShowNumber(data.displacement[i] * 1e3) << "," << ShowNumber(data.force[i]) << ","
        << ShowNumber(r.fitted_force[i]) << "," << ShowNumber(r.fitted_force[i] - data.force[i])
        << "\n";
  const std::vector<std::string> model = {
      "needle scene `" + Relative(scene) + "` (" + sim.scene().description + ")",
      "residual: F = dE_W/dy of the run (Eq. 6.7) over a window of " + ShowNumber(window * 1e3) +
          " mm at each data displacement, minus the data",
      "central differences with steps 0.05 (eps_D), 0.1 (log10 G_f), 0.02 (mu), run in "
      "parallel; " +
          std::to_string(r.simulations) + " simulations in " + ShowNumber(r.wall_s) + " s"};
  WriteOutputs(a, args, "damage parameters fitted to " + data.source, data, r.fit, model, csv.str(),
               {{"data_N", "data", "o"}, {"fit_N", "simulation, fitted", "-"}},
               DamageReportSections(r, truth, have_truth));
  const DamageBootstrap& b = r.bootstrap;
  for (std::size_t f = 0; f < r.fit.free.size() && b.requested > 0; ++f) {
    const FitParameter& p = r.fit.parameters[r.fit.free[f]];
    std::printf(
        "%-18s bootstrap error %s (rms of refit - fitted; standard deviation %s; %zu of %d "
        "refits converged, %d simulations, %.3g s)",
        p.name.c_str(), ShowNumber(b.rms_error[f]).c_str(), ShowNumber(b.std_error[f]).c_str(),
        b.values.size(), b.requested, b.simulations, b.wall_s);
    if (b.std_error[f] == 0.0)
      std::printf("; every refit ended at one value: no spread measured");
    else if (have_truth)
      std::printf("; truth %s: %s bootstrap errors off",
                  ShowNumber(truth[r.fit.free[f]].value).c_str(),
                  ShowNumber((p.value - truth[r.fit.free[f]].value) / b.rms_error[f]).c_str());
    std::printf("\n");
  }
  for (const DamageProfile& pr : r.profiles) {
    const FitParameter& p = r.fit.parameters[pr.parameter];
    std::printf("%-18s profile: %s", p.name.c_str(), ProfileVerdict(pr, p).c_str());
    if (have_truth) {
      const double t = truth[pr.parameter].value;
      std::printf("; truth %s %s", ShowNumber(t).c_str(), pr.Holds(t) ? "inside" : "OUTSIDE");
    }
    std::printf("\n");
  }
  if (r.fit_is_local) {
    std::fprintf(stderr, "stitchsim calibrate: %s\n", LocalMinimumWarning(r).c_str());
    return kFailed;
  }
  return kOk;
}

// --synthesize FILE: a curve made by the needle scene at known parameters plus Gaussian
// noise, its provenance in the header.
int Synthesize(const ParsedArgs& a, const Args& args) {
  using namespace calibration;
  const std::string path = a.Last("--synthesize");
  const std::string scene = a.Last("--scene").empty()
                                ? std::string(STITCHSIM_SOURCE_DIR) + "/" + kCalibrationScene
                                : a.Last("--scene");
  double lo = 1.0, hi = 38.0, step = 1.0;  // [mm]
  if (const std::string v = a.Last("--d-mm"); !v.empty()) {
    const auto c1 = v.find(':'), c2 = v.rfind(':');
    if (c1 == std::string::npos || c1 == c2)
      throw UsageError{"--d-mm: '" + v + "' is not FROM:TO:STEP"};
    lo = ParseNumber(v.substr(0, c1), "--d-mm");
    hi = ParseNumber(v.substr(c1 + 1, c2 - c1 - 1), "--d-mm");
    step = ParseNumber(v.substr(c2 + 1), "--d-mm");
    if (!(step > 0.0) || !(hi > lo)) throw UsageError{"--d-mm: need TO > FROM and STEP > 0"};
  }
  CheckWritableFile(path, "--synthesize");
  double noise = 0.0;
  if (const std::string v = a.Last("--noise-n"); !v.empty()) {
    noise = ParseNumber(v, "--noise-n");
    if (noise < 0.0) throw UsageError{"--noise-n: must be >= 0, got " + v};
  }
  unsigned long seed = 1;
  if (const std::string v = a.Last("--seed"); !v.empty())
    seed = static_cast<unsigned long>(ParseNumber(v, "--seed"));
  double window = 1e-3;
  if (const std::string v = a.Last("--window-mm"); !v.empty())
    window = ParseNumber(v, "--window-mm") * 1e-3;
  std::vector<double> d;
  for (double x = lo; x <= hi + 1e-9 * step; x += step) d.push_back(x * 1e-3);
  const NeedleSimulation sim(scene, d, window);
  std::vector<FitParameter> ps = DefaultDamageParameters(sim.scene_parameters());
  ApplyParameterOptions(a, ps);
  SynthesisSpec spec;
  for (const FitParameter& q : ps) spec.params.push_back(q.start);
  spec.noise = noise;
  spec.seed = seed;
  const ReportStamp st = Stamp(args);
  spec.provenance = {
      " SYNTHETIC needle force curve made by stitchsim (not a measurement): " + st.command,
      " commit " + st.commit + ", " + st.date};
  spec.scene_label = Relative(scene);
  SynthesisResult syn = SynthesizeCurve(sim, spec);
  ForceCurve& c = syn.curve;
  c.source = path;
  const std::vector<double>& p = spec.params;
  const NeedleSimResult& r = syn.run;
  WriteForceCurve(path, c);
  std::printf("wrote %s: %zu points, eps_D %g, G_f %g J/m^2, mu %g, noise %g N (%.3g s)\n",
              path.c_str(), d.size(), p[0], std::pow(10.0, p[1]), p[2], noise, r.wall_s);
  return kOk;
}

}  // namespace

int Calibrate(const Args& args) {
  if (WantsHelp(args)) {
    std::puts(kHelp);
    return kOk;
  }
  const ParsedArgs a =
      Parse(args, {"--data",           "--fit",    "--law",       "--params",    "--hold",
                   "--free",           "--bounds", "--out",       "--radius-mm", "--tip-mm",
                   "--thickness-mm",   "--scene",  "--window-mm", "--threads",   "--scan",
                   "--synthesize",     "--d-mm",   "--noise-n",   "--seed",      "--bootstrap",
                   "--bootstrap-seed", "--truth"},
            {"--quiet", "--profile"}, false);
  commit_at_start = CurrentProvenance().commit;
  if (!a.Last("--synthesize").empty()) return Synthesize(a, args);
  CheckWritableDir(a.Last("--out").empty() ? "reports" : a.Last("--out"), "--out");
  if (a.Last("--data").empty()) throw UsageError{"--data FILE is required"};
  const std::string fit = a.Last("--fit");
  if (fit.empty()) throw UsageError{"--fit law|damage is required"};
  if (fit == "law") return CalibrateLaw(a, args);
  if (fit == "damage") return CalibrateDamage(a, args);
  throw UsageError{"--fit: '" + fit + "'; allowed: law, damage"};
}

}  // namespace stitchsim::app
