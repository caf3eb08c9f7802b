#include "verification/needle_sim.h"

#include <algorithm>
#include <cmath>

#include "core/base/error.h"
#include "core/contact/needle_surface.h"
#include "core/materials/crushable_foam.h"
#include "core/model/bundle.h"
#include "core/solver/explicit_solver.h"
#include "core/solver/mass_scaling.h"
#include "io/material_reader.h"
#include "io/scene_reader.h"

namespace stitchsim {

namespace {

const NeedleSurface* FindNeedle(const Model& m, const std::string& source) {
  const NeedleSurface* found = nullptr;
  for (const auto& r : m.rigids)
    if (const auto* n = dynamic_cast<const NeedleSurface*>(r.get())) {
      if (found) throw Error(source + ": a needle scene for calibration has one needle, not more");
      found = n;
    }
  if (!found) throw Error(source + ": no [[rigid]] with shape = \"needle\"");
  return found;
}

}  // namespace

NeedleSimulation::NeedleSimulation(const std::string& scene_path, std::vector<double> sample_d,
                                   double window)
    : scene_(ExpandBundles(ReadScene(scene_path))),
      sample_d_(std::move(sample_d)),
      window_(window) {
  const std::string& src = scene_.source;
  if (scene_.solids.empty()) throw Error(src + ": no [[axisym_solid]] (the foam)");
  bool damage = false;
  for (const AxisymSolidSpec& s : scene_.solids) {
    if (s.material_source.empty()) continue;
    const FoamMaterialFile f = ReadFoamMaterial(s.material_source);
    if (!f.parameters.damage) continue;
    if (!damage) {
      base_.initiation_strain = f.parameters.damage->initiation_strain;
      base_.fracture_energy = f.parameters.damage->fracture_energy;
    }
    damage = true;
  }
  if (!damage)
    throw Error(src +
                ": no foam solid with ductile damage (a material_file with [damage] and "
                "damage = \"on\"): nothing for a damage fit to vary");
  bool contact = false;
  for (const ContactSpec& c : scene_.contacts)
    if (!c.node_set.empty()) {
      base_.friction = c.friction;
      contact = true;
    }
  if (!contact) throw Error(src + ": no [[contact]] of a solid node set with the needle");
  if (!(window_ > 0.0)) throw Error("needle simulation: the smoothing window must be > 0");
  if (sample_d_.empty()) throw Error("needle simulation: no sample points");
  Model probe = BuildModel(scene_);  // checks the scene once, here
  FindNeedle(probe, src);
}

NeedleSimResult NeedleSimulation::Run(const NeedleSimParameters& p) const {
  SceneSpec scene = scene_;
  for (AxisymSolidSpec& s : scene.solids) {
    if (s.material_source.empty()) continue;
    FoamMaterialFile f = ReadFoamMaterial(s.material_source);
    if (!f.parameters.damage) continue;
    f.parameters.damage->initiation_strain = p.initiation_strain;
    f.parameters.damage->fracture_energy = p.fracture_energy;
    s.material = std::make_shared<CrushableFoam>(f.parameters);  // checks the values
  }
  if (!(p.friction >= 0.0))
    throw Error("needle simulation: friction " + ShowNumber(p.friction) + " must be >= 0");
  for (ContactSpec& c : scene.contacts)
    if (!c.node_set.empty()) c.friction = p.friction;
  PreparedRun run = PrepareRun(scene);
  Model& model = run.model;
  const NeedleSurface* needle = FindNeedle(model, scene.source);
  double top = -INFINITY;
  for (const AxisymSolidSpec& s : scene.solids)
    top = std::max(top, s.mesh.z_bottom + s.mesh.height);
  const bool blunt = needle->profile().tip == NeedleProfile::Tip::kBlunt;
  const double gap = (blunt ? needle->y_low() : needle->apex_y()) - top;

  ExplicitSettings& settings = run.settings;
  settings.output_interval = 1e-300;  // observe every step: the work is differentiated in d
  settings.progress = nullptr;
  // One thread: the callers run several simulations at once (a fit's parallel loops, MPI
  // ranks); the result is the same bit for bit on any thread count.
  settings.threads = 1;
  std::vector<double> d, work;
  d.reserve(1 << 17);
  work.reserve(1 << 17);
  ExplicitSolver solver(model, settings);
  solver.AddObserver([&](const StepInfo& s) {
    const RigidSurface::Vec u = needle->Offset(s.time);
    const double travel = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    if (!d.empty() && travel <= d.back() + gap) return;  // keep d strictly increasing
    d.push_back(travel - gap);
    work.push_back(s.ledger->external_work);
  });
  const RunResult r = solver.Run();
  if (r.status != RunStatus::kCompleted)
    throw Error(scene.source + ": the needle run with eps_D " + ShowNumber(p.initiation_strain) +
                ", G_f " + ShowNumber(p.fracture_energy) + " J/m^2, mu " + ShowNumber(p.friction) +
                " stopped: " + r.message);
  const double need = *std::max_element(sample_d_.begin(), sample_d_.end()) + 0.5 * window_;
  if (d.size() < 2 || d.back() < need)
    throw Error(
        scene.source + ": the needle reaches d = " + ShowNumber(d.empty() ? 0.0 : d.back() * 1e3) +
        " mm, the samples need " + ShowNumber(need * 1e3) + " mm: lengthen [solver] duration_s");
  auto work_at = [&](double x) {
    if (x <= d.front()) return work.front();
    const auto it = std::lower_bound(d.begin(), d.end(), x);
    const std::size_t k = static_cast<std::size_t>(it - d.begin());
    const double f = (x - d[k - 1]) / (d[k] - d[k - 1]);
    return work[k - 1] + f * (work[k] - work[k - 1]);
  };
  NeedleSimResult out;
  for (double x : sample_d_)
    out.force.push_back((work_at(x + 0.5 * window_) - work_at(x - 0.5 * window_)) / window_);
  for (double x = 0.5 * window_; x <= d.back() - 0.5 * window_; x += 1e-4) {
    const double f = (work_at(x + 0.5 * window_) - work_at(x - 0.5 * window_)) / window_;
    if (f > out.peak_force) {
      out.peak_force = f;
      out.peak_d = x;
    }
  }
  out.steps = r.steps;
  for (const AxisymQuadGroup& g : model.axisym) out.deleted += g.num_deleted();
  out.wall_s = r.wall_seconds;
  return out;
}

}  // namespace stitchsim
