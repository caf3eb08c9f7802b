#include "io/run_checks.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/base/error.h"

namespace stitchsim {

void CheckModelFits(const SceneSpec& scene, const std::string& path) {
  double nodes = 0.0, trusses = 0.0, quads = 0.0;
  for (const ChainSpec& c : scene.chains) {
    trusses += c.elements;
    nodes += c.elements + 1.0;
  }
  for (const AxisymSolidSpec& a : scene.solids) {
    const double nr = a.mesh.elements_r, nz = a.mesh.elements_z;
    quads += nr * nz;
    nodes += (nr + 1.0) * (nz + 1.0);
  }
  const double bytes = 300.0 * nodes + 150.0 * trusses + 450.0 * quads;
  double available = 0.0;  // [bytes]; 0 = unknown
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0.0;
  std::string unit;
  while (meminfo >> key >> kib >> unit)
    if (key == "MemAvailable:") available = kib * 1024.0;
  if (available > 0.0 && bytes > 0.8 * available) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "%s: the model (%.3g nodes, %.3g truss and %.3g solid elements) needs about "
                  "%.3g GB, above 80 %% of the %.3g GB this machine has available; make the "
                  "mesh coarser",
                  path.c_str(), nodes, trusses, quads, bytes / 1e9, available / 1e9);
    throw Error(buf);
  }
}

void CheckRunLength(Model& model, const ExplicitSettings& settings, const std::string& path) {
  constexpr double kDefaultStepLimit = 1e8, kHistoryRowLimit = 1e7;
  RunResult probe;
  const double dt = ExplicitSolver(model, settings).StableTimeIncrement(&probe);
  const double steps = settings.duration / dt;
  const double limit =
      settings.max_steps > 0 ? static_cast<double>(settings.max_steps) : kDefaultStepLimit;
  char buf[500];
  if (settings.max_steps == 0 && steps > limit) {
    std::snprintf(buf, sizeof buf,
                  "%s: [solver] duration_s = %.6g s at the stable increment %.4g s (element %s) "
                  "needs about %.3g steps, above the limit of %.3g; shorten duration_s, use mass "
                  "scaling, or set [solver] max_steps to allow it",
                  path.c_str(), settings.duration, dt, probe.critical_element.c_str(), steps,
                  limit);
    throw Error(buf);
  }
  const double rows = std::min({steps, settings.duration / settings.output_interval,
                                settings.max_steps > 0 ? limit : steps});
  if (rows > kHistoryRowLimit) {
    std::snprintf(buf, sizeof buf,
                  "%s: [output] history_interval_s = %.4g s gives about %.3g history rows, above "
                  "%.3g (about 3 GB of history.csv); raise history_interval_s",
                  path.c_str(), settings.output_interval, rows, kHistoryRowLimit);
    throw Error(buf);
  }
}

}  // namespace stitchsim
