#include "verification/reports/needle_runs.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <future>
#include <map>
#include <mutex>
#include <sstream>
#include <tuple>
#include <vector>

#include "core/base/error.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "core/solver/mass_scaling.h"
#include "io/scene_reader.h"

#ifndef STITCHSIM_DATA_DIR
#error "STITCHSIM_DATA_DIR must be defined by the build"
#endif

namespace stitchsim::reports {

namespace {

void Replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw Error("needle_71rist.toml: expected '" + from + "'");
  text.replace(at, from.size(), to);
}

NeedleRun Simulate(const NeedleMesh& mesh, double factor, const NeedleLoading& loading,
                   const NeedleElement& element) {
  const std::string path = std::string(STITCHSIM_DATA_DIR) + "/scenes/needle_71rist.toml";
  std::ifstream in(path);
  if (!in) throw Error("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  Replace(text, "elements_r = 30", "elements_r = " + std::to_string(mesh.elements_r));
  Replace(text, "elements_core = 8", "elements_core = " + std::to_string(mesh.elements_core));
  Replace(text, "elements_z = 60", "elements_z = " + std::to_string(mesh.elements_z));
  const NeedleElement scene_default;
  if (element.full || element.viscous || element.stiffness != scene_default.stiffness ||
      element.viscosity != scene_default.viscosity) {
    char el[200];
    std::snprintf(el, sizeof el,
                  "elements_z = %d\nintegration = \"%s\"\nhourglass = \"%s\"\n"
                  "hourglass_stiffness = %.17g\nhourglass_viscosity = %.17g",
                  mesh.elements_z, element.full ? "full" : "reduced",
                  element.viscous ? "viscous" : "stiffness", element.stiffness, element.viscosity);
    Replace(text, "elements_z = " + std::to_string(mesh.elements_z), el);
  }
  // The same travel at another speed: v (t_end - ramp / 2) = 5 m/s (8.1 ms - ramp / 2).
  const double v = loading.speed, ramp = 4e-5, start = 0.5e-3;  // speed, ramp, tip height
  const double t_end = 5.0 * (8.1e-3 - 0.5 * ramp) / v + 0.5 * ramp;
  char ms[160];
  std::snprintf(ms, sizeof ms,
                "duration_s = %.17g\nsafety_factor = %.17g\nmass_scaling_factor = %.17g", t_end,
                loading.safety_factor, factor);
  Replace(text, "duration_s = 8.1e-3", ms);
  char vel[96];
  std::snprintf(vel, sizeof vel, "velocity_m_s = [0.0, %.17g, 0.0]", -v);
  Replace(text, "velocity_m_s = [0.0, -5.0, 0.0]", vel);
  // Parsed with the original path as its name: the material file stays relative to it.
  const SceneSpec sc = ParseScene(text, path);
  PreparedRun run = PrepareRun(sc);
  Model& m = run.model;
  ExplicitSettings& s = run.settings;
  s.output_interval = 1e-6;  // 5 um of travel
  std::vector<double> d, w;
  NeedleRun out;
  ExplicitSolver solver(m, s);
  solver.AddObserver([&](const StepInfo& i) {
    // Travel of the needle: v (t - t_s / 2) after its smooth start (exact from t_s on).
    const double depth = v * std::max(0.0, i.time - 0.5 * ramp) - start;
    d.push_back(depth);
    w.push_back(i.ledger->external_work);
    if (depth > 0.5e-3 && i.ledger->internal > 0.0)
      out.ke_ie_max = std::max(out.ke_ie_max, i.ledger->kinetic / i.ledger->internal);
  });
  const RunResult r = solver.Run();
  out.status = ToString(r.status);
  out.dt_min = r.dt_min;
  out.wall_s = r.wall_seconds;
  out.steps = r.steps;
  // F(d) = (W(d + h) - W(d - h)) / 2h, h = 0.5 mm, W interpolated linearly in d.
  auto work_at = [&](double x) -> double {
    const auto it = std::lower_bound(d.begin(), d.end(), x);
    if (it == d.begin() || it == d.end()) return std::nan("");
    const std::size_t k = it - d.begin();
    const double a = (x - d[k - 1]) / (d[k] - d[k - 1]);
    return w[k - 1] + a * (w[k] - w[k - 1]);
  };
  const double h = 0.5e-3;
  auto force = [&](double x) { return (work_at(x + h) - work_at(x - h)) / (2.0 * h); };
  for (double x = 1e-3; x <= 38e-3; x += 1e-4) {
    const double f = force(x);
    if (std::isfinite(f) && f > out.peak_force) out.peak_force = f, out.peak_d = x;
  }
  out.force_29_5 = force(29.5e-3);
  for (int k = 0; k < kCurvePoints; ++k) out.curve.push_back(force(kCurveFirst + k * kCurveStep));
  return out;
}

}  // namespace

NeedleMesh Sized(const ReportContext& ctx, NeedleMesh m) {
  if (!ctx.quick) return m;
  m.elements_r = (m.elements_r + 1) / 2;
  m.elements_core = std::max(2, (m.elements_core + 1) / 2);
  m.elements_z = (m.elements_z + 1) / 2;
  return m;
}

std::string Label(const NeedleMesh& m) {
  return std::to_string(m.elements_r) + " (" + std::to_string(m.elements_core) + " core) x " +
         std::to_string(m.elements_z);
}

std::string Label(const NeedleElement& e) {
  if (e.full) return "full integration";
  if (e.viscous) return "one point, hourglass viscosity " + Num(e.viscosity, 3);
  return "one point, hourglass stiffness " + Num(e.stiffness, 3);
}

NeedleRun RunNeedle(const NeedleMesh& mesh, double factor, const NeedleLoading& loading,
                    const NeedleElement& element) {
  using Key = std::tuple<int, int, int, double, double, double, bool, bool, double, double>;
  static std::mutex m;
  static std::map<Key, std::shared_future<NeedleRun>> runs;
  const Key key{mesh.elements_r,   mesh.elements_core,    mesh.elements_z, factor,
                loading.speed,     loading.safety_factor, element.full,    element.viscous,
                element.stiffness, element.viscosity};
  std::promise<NeedleRun> mine;
  std::shared_future<NeedleRun> result;
  bool first = false;
  {
    std::lock_guard<std::mutex> lock(m);
    auto it = runs.find(key);
    if (it == runs.end()) {
      it = runs.emplace(key, mine.get_future().share()).first;
      first = true;
    }
    result = it->second;
  }
  if (!first) return result.get();  // waits (outside the lock) for a run in progress
  try {
    mine.set_value(Simulate(mesh, factor, loading, element));
  } catch (...) {
    mine.set_exception(std::current_exception());
  }
  return result.get();
}

}  // namespace stitchsim::reports
