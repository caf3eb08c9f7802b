// The foam scenes of the speed-against-error report: the held disc and the needle.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "core/solver/mass_scaling.h"
#include "io/material_reader.h"
#include "verification/oracles/foam_uniaxial.h"
#include "verification/reports/needle_runs.h"
#include "verification/reports/speed_vs_error.h"
#include "verification/suite.h"

namespace stitchsim::reports {

namespace {

struct DiscSetting {
  std::string knob, label;
  int elements = 8;       // elements_r = elements_z
  double t_load = 10e-3;  // smooth step to 80 % [s]
  double factor = 1.0;    // fixed mass scaling
  double safety = 0.9;    // ExplicitSettings::safety_factor
};

// The held disc of verification/cases/foam.cc (section 2): Rohacell 51 WF without damage,
// r = h = 10 mm graded 2 towards the axis and the top, u_r = 0 everywhere (a frictionless die),
// bottom u_z = 0, top u_z = -0.8 h by a smooth step. Its exact solution is the homogeneous
// uniaxial one, so the reaction over pi R^2 meets the oracle on any mesh; what the knobs change
// is the inertia and the bulk viscosity (the loading rate). Error: max |s / oracle - 1| at the
// first steps past e = 0.1, 0.2, .., 0.8.
SpeedPoint RunHeldDisc(const DiscSetting& c, const CrushableFoamParameters& par) {
  Model m;
  AxisymMeshSpec spec;
  spec.name = "disc";
  spec.r_outer = spec.height = 10e-3;
  spec.elements_r = spec.elements_z = c.elements;
  spec.grading_r = spec.grading_z = 2.0;
  AddAxisymMesh(m, spec, std::make_shared<CrushableFoam>(par), AxisymQuadSettings{});
  m.Fix("disc.bottom", 1);
  const std::vector<int>& axis = m.NodeSet("disc.axis");
  std::vector<int>& off = m.node_sets["disc.off_axis"];
  for (int n : m.NodeSet("disc.all"))
    if (std::find(axis.begin(), axis.end(), n) == axis.end()) off.push_back(n);
  m.Fix("disc.off_axis", 0);
  const double strain = 0.8;
  const int top = m.Prescribe("disc.top", 1, -strain * spec.height,
                              {AmplitudeShape::kSmoothStep, 0.0, c.t_load});
  m.AssembleMass();
  const int top_node = m.NodeSet("disc.top").front();
  const double area = M_PI * spec.r_outer * spec.r_outer;
  ExplicitSettings es;
  es.duration = c.t_load;
  es.safety_factor = c.safety;
  es.output_interval = 1e-300;  // every step: the targets are taken at the first step past
  PreparedRun run = PrepareRun(std::move(m), {c.factor, 0.0}, es);
  const Model& model = run.model;
  double worst = 0.0;
  int next = 1;
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo& i) {
    const double e = -model.nodes.u[1][top_node] / spec.height;
    if (next > 8 || e < 0.1 * next * (1.0 - 1e-12)) return;
    double reaction = 0.0;
    for (std::size_t k = 0; k < model.constraints.size(); ++k)
      if (model.constraints[k].label == top) reaction += (*i.reactions)[k];
    worst = std::max(worst, std::abs(-reaction / area / oracles::FoamUniaxialStress(par, e) - 1.0));
    ++next;
  });
  const RunResult r = solver.Run();
  const bool ok = r.status == RunStatus::kCompleted && next == 9;
  return {c.knob, c.label, r.wall_seconds, ok ? worst : NAN,
          ok ? "KE/IE late " + Num(r.kinetic_over_internal_late, 2) : ToString(r.status)};
}

}  // namespace

std::vector<SpeedPoint> DiscPoints(const ReportContext& ctx) {
  CrushableFoamParameters par = ReadFoamMaterial(DataPath("foam/rohacell_51wf.toml")).parameters;
  par.damage.reset();  // the oracle has none
  auto mesh = [](int n) { return std::to_string(n) + " x " + std::to_string(n); };
  std::vector<DiscSetting> set;
  for (int n : Sweep(ctx, std::vector<int>{4, 8, 16}, 2))
    set.push_back({"element length", mesh(n), n, 10e-3, 1.0, 0.9});
  for (double t : Sweep(ctx, std::vector<double>{0.5e-3, 1e-3, 2e-3, 5e-3}, 1))
    set.push_back({"loading time", "8 x 8, " + Num(t * 1e3, 3) + " ms", 8, t, 1.0, 0.9});
  for (double f : Sweep(ctx, std::vector<double>{10.0, 100.0, 1000.0}, 1))
    set.push_back({"mass scaling", "8 x 8, 10 ms, x" + Num(f, 4), 8, 10e-3, f, 0.9});
  for (double sf : Sweep(ctx, std::vector<double>{0.5, 1.0}, 1))
    set.push_back({"safety factor", "8 x 8, 10 ms, safety " + Num(sf, 3), 8, 10e-3, 1.0, sf});
  std::vector<SpeedPoint> out(set.size());
  ParallelFor(static_cast<int>(set.size()), ctx.jobs, [&](int k) {
    out[k] = RunHeldDisc(set[k], par);
    ctx.Progress("speed-vs-error disc " + set[k].label + " (" + Num(out[k].wall, 3) + " s)");
  });
  return out;
}

std::vector<SpeedPoint> NeedlePoints(const ReportContext& ctx, std::string* reference) {
  struct Setting {
    std::string knob;
    NeedleMesh mesh;
    double factor;
    NeedleLoading loading{};
  };
  const NeedleMesh finest = Sized(ctx, {60, 16, 120}), standard = Sized(ctx, {});
  std::vector<Setting> set = {{"", finest, 1.0}};  // the reference, first (the slowest)
  for (const NeedleMesh& m : {NeedleMesh{20, 5, 40}, NeedleMesh{30, 8, 60}, NeedleMesh{45, 12, 90}})
    set.push_back({"element length", Sized(ctx, m), 1.0});
  for (double f : Sweep(ctx, std::vector<double>{10.0, 100.0}, 1))
    set.push_back({"mass scaling", finest, f});
  // The mass-scaling report's factors on the default mesh (the same runs when `report all`).
  for (double f : Sweep(ctx, std::vector<double>{2.0, 5.0, 10.0}, 1))
    set.push_back({"mass scaling", standard, f});
  // Loading time: the needle faster than the thesis's 5 m/s (the same travel in less time).
  for (double v : Sweep(ctx, std::vector<double>{10.0, 20.0}, 1))
    set.push_back({"loading time", standard, 1.0, {v, 0.9}});
  // The time-step safety factor (the default 0.9 is the mesh row above).
  for (double sf : Sweep(ctx, std::vector<double>{0.5, 0.7}, 1))
    set.push_back({"safety factor", standard, 1.0, {5.0, sf}});
  std::vector<NeedleRun> runs(set.size());
  auto label = [&](int k) {
    const NeedleMesh& m = set[k].mesh;
    const NeedleLoading& l = set[k].loading;
    return std::to_string(m.elements_r) + " (" + std::to_string(m.elements_core) + ") x " +
           std::to_string(m.elements_z) +
           (set[k].factor != 1.0 ? ", x" + Num(set[k].factor, 4) : "") +
           (l.speed != 5.0 ? ", " + Num(l.speed, 3) + " m/s" : "") +
           (l.safety_factor != 0.9 ? ", safety " + Num(l.safety_factor, 2) : "");
  };
  ParallelFor(static_cast<int>(set.size()), ctx.jobs, [&](int k) {
    runs[k] = RunNeedle(set[k].mesh, set[k].factor, set[k].loading);
    ctx.Progress("speed-vs-error needle " + label(k) + " (" + Num(runs[k].wall_s, 3) + " s)");
  });
  const double ref = runs[0].force_29_5;
  *reference = "reference: F(29.5 mm) = " + Num(ref, 5) + " N of the unscaled " + label(0) +
               " mesh (wall " + Num(runs[0].wall_s, 3) + " s), the finest run";
  std::vector<SpeedPoint> out;
  for (std::size_t k = 1; k < set.size(); ++k)
    out.push_back(
        {set[k].knob, label(static_cast<int>(k)), runs[k].wall_s,
         runs[k].status == "completed" ? std::abs(runs[k].force_29_5 / ref - 1.0) : NAN,
         "F(29.5) " + Num(runs[k].force_29_5, 4) + " N, max KE/IE " + Num(runs[k].ke_ie_max, 2)});
  return out;
}

}  // namespace stitchsim::reports
