#include "verification/time_domain.h"

#include <cmath>

#include "core/base/error.h"
#include "core/solver/explicit_solver.h"
#include "core/solver/modal.h"

namespace stitchsim {

std::vector<double> ModalTransverseFrequencies(const SceneSpec& scene) {
  SceneSpec s = scene;
  s.initial.clear();  // modes about the prestressed, undisplaced state
  const Model model = BuildModel(s);
  return ComputeModes(model).transverse_frequencies;
}

FrequencyEstimate TimeDomainFrequency(SceneSpec scene, const std::string& probe_set, int dof,
                                      double duration, double sample_interval, double* step) {
  scene.solver.duration = duration;
  scene.solver.output_interval = sample_interval;
  scene.mass_scaling = {};  // the unscaled model, whose modes ModalTransverseFrequencies gives
  PreparedRun run = PrepareRun(scene);
  const Model& model = run.model;
  const std::vector<int>& probe = model.NodeSet(probe_set);
  if (probe.size() != 1) throw Error("time-domain frequency: probe set must hold one node");
  ExplicitSolver solver(run.model, run.settings);
  std::vector<double> t, y;
  const int node = probe[0];
  solver.AddObserver([&](const StepInfo& s) {
    t.push_back(s.time);
    y.push_back(model.nodes.u[dof][node]);
  });
  const RunResult r = solver.Run();
  if (r.status != RunStatus::kCompleted)
    throw Error("time-domain frequency run stopped: " + r.message);
  if (step) *step = r.dt_max;
  return DominantFrequency(t, y);
}

FrequencyEstimate ExplicitModeFrequency(const SceneSpec& scene, int n, double f_guess,
                                        double periods, double* step) {
  if (scene.chains.empty()) throw Error("explicit mode frequency: the scene has no chain");
  const ChainSpec& c = scene.chains[0];
  const Vec3 t{c.end[0] - c.start[0], c.end[1] - c.start[1], c.end[2] - c.start[2]};
  const double length = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  // Transverse direction: the axis least aligned with the chain, made normal to it.
  int axis = 0;
  for (int d = 1; d < 3; ++d)
    if (std::abs(t[d]) < std::abs(t[axis])) axis = d;
  Vec3 dir{0.0, 0.0, 0.0};
  dir[axis] = 1.0;
  const double along = t[axis] / (length * length);
  for (int d = 0; d < 3; ++d) dir[d] -= along * t[d];
  SceneSpec s = scene;
  s.initial = {{InitialFieldSpec::Quantity::kDisplacement, InitialFieldSpec::Shape::kSine, c.name,
                dir, 1e-8 * length, n, 0.0}};
  const int antinode = std::max(1, static_cast<int>(std::lround(c.elements / (2.0 * n))));
  const std::string probe = c.name + "." + std::to_string(antinode);
  // The probe moves along dir; read the component of dir with the largest share.
  int dof = 0;
  for (int d = 1; d < 3; ++d)
    if (std::abs(dir[d]) > std::abs(dir[dof])) dof = d;
  const double period = 1.0 / f_guess;
  return TimeDomainFrequency(s, probe, dof, periods * period, period / 64.0, step);
}

}  // namespace stitchsim
