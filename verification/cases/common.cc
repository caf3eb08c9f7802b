#include "verification/cases/common.h"

#include "core/error.h"
#include "core/explicit_solver.h"
#include "core/modal.h"
#include "io/scene_reader.h"
#include "verification/suite.h"

namespace stitchsim::cases {

SceneSpec LoadDataScene(const std::string& file) { return ReadScene(DataPath("scenes/" + file)); }

std::vector<double> ModalTransverseFrequencies(const SceneSpec& scene) {
  SceneSpec s = scene;
  s.initial.clear();  // modes about the prestressed, undisplaced state
  const Model model = BuildModel(s);
  return ComputeModes(model).transverse_frequencies;
}

FrequencyEstimate TimeDomainFrequency(SceneSpec scene, const std::string& probe_set, int dof,
                                      double duration, double sample_interval) {
  Model model = BuildModel(scene);
  const std::vector<int>& probe = model.NodeSet(probe_set);
  if (probe.size() != 1) throw Error("time-domain frequency: probe set must hold one node");
  scene.solver.duration = duration;
  scene.solver.output_interval = sample_interval;
  ExplicitSolver solver(model, scene.solver);
  std::vector<double> t, y;
  const int node = probe[0];
  solver.AddObserver([&](const StepInfo& s) {
    t.push_back(s.time);
    y.push_back(model.nodes.u[dof][node]);
  });
  const RunResult r = solver.Run();
  if (r.status != RunStatus::kCompleted)
    throw Error("time-domain frequency run stopped: " + r.message);
  return DominantFrequency(t, y);
}

}  // namespace stitchsim::cases
