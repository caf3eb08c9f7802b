// The hard cases of the stability suite (verification/reports/stability.h): scenes and runs.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/base/error.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/materials/solid_material.h"
#include "core/model/scene.h"
#include "io/material_reader.h"
#include "io/scene_reader.h"
#include "scenes/die.h"
#include "verification/oracles/capstan.h"
#include "verification/reports/stability.h"

#ifndef STITCHSIM_DATA_DIR
#error "STITCHSIM_DATA_DIR must be defined by the build"
#endif

namespace stitchsim::reports {

namespace {

const std::string kData = STITCHSIM_DATA_DIR;

bool FiniteState(const Model& m) {
  for (int d = 0; d < 3; ++d)
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
      if (!std::isfinite(m.nodes.u[d][i]) || !std::isfinite(m.nodes.v[d][i])) return false;
  return true;
}

CaseRun Finish(const Model& m, RunResult r) {
  CaseRun out;
  out.finite_state = FiniteState(m);
  out.checks = QuasiStaticChecks(r);
  out.run = std::move(r);
  return out;
}

// The Table 5.5 yarn: E = 73 GPa, rho = 1153 kg/m^3, A = 0.785 mm^2, 0.1 m along x.
SceneSpec Yarn(int elements, double prestrain) {
  SceneSpec s;
  s.name = "yarn";
  ChainSpec c;
  c.name = "yarn";
  c.end = {0.1, 0.0, 0.0};
  c.elements = elements;
  c.material = {73e9, 1153.0, 0.785e-6};
  c.prestrain = prestrain;
  s.chains.push_back(c);
  s.boundaries.push_back({"yarn.start", {true, true, true}});
  s.boundaries.push_back({"yarn.end", {true, true, true}});
  return s;
}

InitialFieldSpec Mode(InitialFieldSpec::Quantity q, int mode, double value) {
  return {q, InitialFieldSpec::Shape::kSine, "yarn", {0.0, 1.0, 0.0}, value, mode, 0.0};
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The scene run to its end with no observers (so none at the default output interval), and
// checked; *run holds the model as it ends.
CaseRun RunToEnd(const SceneSpec& sc, PreparedRun* run) {
  *run = PrepareRun(sc);
  run->settings.output_interval = sc.solver.output_interval;
  ExplicitSolver solver(run->model, run->settings);
  RunResult r = solver.Run();
  return Finish(run->model, std::move(r));
}

CaseRun RunToEnd(const SceneSpec& sc) {
  PreparedRun run;
  return RunToEnd(sc, &run);
}

void ReplaceOnce(std::string& text, const std::string& from, const std::string& to,
                 const std::string& file) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw Error(file + ": expected '" + from + "' in the scene");
  text.replace(at, from.size(), to);
}

}  // namespace

TimeStepCase TimeStepAboveLimit(double factor) {
  SceneSpec sc = Yarn(100, 1e-3);
  sc.initial.push_back(Mode(InitialFieldSpec::Quantity::kDisplacement, 1, 1e-4));
  sc.solver.duration = 1.0;
  sc.solver.max_steps = 20000;
  sc.solver.safety_factor = factor;
  TimeStepCase out;
  {
    PreparedRun run = PrepareRun(sc);
    run.settings.guard_enabled = false;
    run.settings.output_interval = 1e-300;  // observe every step
    ExplicitSolver watched(run.model, run.settings);
    watched.AddObserver([&](const StepInfo& i) {
      if (out.blow_up_step < 0 && !(i.ledger->relative_error() < 1.0)) out.blow_up_step = i.step;
    });
    watched.Run();
  }
  out.guarded = RunToEnd(sc);
  return out;
}

CaseRun SlackChain() {
  SceneSpec sc = Yarn(50, 0.0);
  sc.chains[0].path.clear();
  PathSegment arc;
  arc.kind = PathSegment::Kind::kArc;
  arc.center = {0.05, 0.0, 0.0};
  arc.axis = {0.0, 0.0, 1.0};  // from (0, 0) down through (0.05, -0.05) to (0.1, 0)
  arc.angle = M_PI;
  sc.chains[0].path.push_back(arc);
  sc.gravity = {0.0, -9.81, 0.0};
  sc.solver.duration = 0.05;
  return RunToEnd(sc);
}

CaseRun ZeroTensionString() {
  SceneSpec sc = Yarn(100, 0.0);
  sc.initial.push_back(Mode(InitialFieldSpec::Quantity::kVelocity, 1, 0.1));
  sc.solver.duration = 2e-3;
  return RunToEnd(sc);
}

SnapBackCase SnapBack() {
  SceneSpec sc = Yarn(100, 1e-3);
  sc.boundaries.pop_back();  // the end is released at t = 0
  const TrussMaterial& mat = sc.chains[0].material;
  SnapBackCase out;
  out.transit_time = 0.1 / std::sqrt(mat.youngs_modulus / mat.density);
  sc.solver.duration = 1.5 * out.transit_time;
  sc.solver.output_interval = 1e-300;
  PreparedRun run = PrepareRun(sc);
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo& i) {
    if (i.step == 0) out.strain_energy0 = i.ledger->internal;
    if (i.ledger->kinetic > out.peak_kinetic) {
      out.peak_kinetic = i.ledger->kinetic;
      out.peak_kinetic_time = i.time;
    }
  });
  RunResult r = solver.Run();
  out.r = Finish(run.model, std::move(r));
  return out;
}

CaseRun SteelOnFoam() {
  const FoamMaterialFile foam = ReadFoamMaterial(kData + "/foam/rohacell_71rist.toml");
  Model m;
  AxisymMeshSpec disc;
  disc.name = "foam";
  disc.r_outer = 10e-3;
  disc.height = 10e-3;
  disc.elements_r = 10;
  disc.elements_z = 10;
  AxisymQuadSettings fs;
  fs.delete_inverted = foam.parameters.damage.has_value();
  const AxisymMesh mesh =
      AddAxisymMesh(m, disc, std::make_shared<CrushableFoam>(foam.parameters), fs);
  m.Fix("foam.bottom", 1);
  // The plate: one row of elements on the disc's top nodes, 1 mm thick.
  const double thickness = 1e-3;
  const int nr = disc.elements_r;
  const int top_row = mesh.first_node + disc.elements_z * (nr + 1);
  const int first_new = static_cast<int>(m.nodes.size());
  for (int i = 0; i <= nr; ++i) m.nodes.Add(mesh.r[i], disc.height + thickness, 0.0);
  AxisymQuadGroup steel("steel", std::make_shared<LinearElastic>(210e9, 0.3, 7850.0));
  std::vector<int> plate;
  for (int i = 0; i < nr; ++i)
    steel.AddElement(m.nodes, {top_row + i, top_row + i + 1, first_new + i + 1, first_new + i});
  m.axisym.push_back(std::move(steel));
  for (int i = 0; i <= nr; ++i) plate.push_back(top_row + i), plate.push_back(first_new + i);
  m.node_sets["steel.axis"] = {first_new};
  m.Fix("steel.axis", 0);
  m.AssembleMass();
  for (int i : plate) m.nodes.v[1][i] = -5.0;  // the plate (and the foam it sits on) at 5 m/s
  ExplicitSettings s;
  s.duration = 2e-4;
  PreparedRun run = PrepareRun(std::move(m), {}, s);
  ExplicitSolver solver(run.model, run.settings);
  RunResult r = solver.Run();
  return Finish(run.model, std::move(r));
}

HelixCase HelicalWrap(double turns) {
  scenes::DieSetup d;
  d.mu = 1.0;
  d.alpha = 2.0 * M_PI * turns;
  d.helix_advance = 2e-3 * turns;
  const double wrap = d.alpha * (d.die_radius + d.fibre_radius);
  d.elements = static_cast<int>(std::ceil((wrap + 24e-3) / d.element_length));
  scenes::DieGeometry g;
  const SceneSpec sc = scenes::DieScene(d, &g);
  PreparedRun run;
  HelixCase out;
  out.r = RunToEnd(sc, &run);
  const Model& m = run.model;
  const std::vector<double> N = m.trusses[0].AxialForces(m.nodes);
  out.ratio = N.back() / N.front();
  out.oracle_ratio = oracles::CapstanRatioHelix(d.mu, d.alpha, g.helix_angle);
  // Unwrapped clockwise angle of each element's midpoint from the top of the die.
  const double dtheta = d.element_length / g.path_radius;
  double theta = 0.0, raw_prev = 0.0;
  for (int e = 0; e < static_cast<int>(N.size()); ++e) {
    const double x = 0.5 * (m.nodes.Position(e, 0) + m.nodes.Position(e + 1, 0));
    const double y = 0.5 * (m.nodes.Position(e, 1) + m.nodes.Position(e + 1, 1));
    const double raw = std::atan2(x, y);
    if (e == 0) {
      theta = raw;
    } else {
      theta += std::remainder(raw - raw_prev, 2.0 * M_PI);
    }
    raw_prev = raw;
    if (std::hypot(x, y) > 1.01 * g.path_radius) continue;  // on a lead
    if (theta < d.alpha - M_PI || theta > d.alpha - dtheta) continue;
    const double expected =
        N.back() * std::exp(-d.mu * std::cos(g.helix_angle) * (d.alpha - theta));
    out.worst_near_high_end = std::max(out.worst_near_high_end, std::abs(N[e] / expected - 1.0));
  }
  return out;
}

MassScaledDie MassScaledDieRun(double factor, double pull_time) {
  scenes::DieSetup d;
  d.pull_time = pull_time;
  scenes::DieGeometry g;
  SceneSpec sc = scenes::DieScene(d, &g);
  sc.mass_scaling = {factor, 0.0};
  PreparedRun run;
  MassScaledDie out;
  out.r = RunToEnd(sc, &run);
  const Model& m = run.model;
  const std::vector<double> N = m.trusses[0].AxialForces(m.nodes);
  out.ratio = N.back() / N.front();
  for (const QuasiStaticCheck& q : out.r.checks) out.flagged = out.flagged || !q.pass;
  return out;
}

FreeVibrationCase FreeVibration(long steps) {
  const double eps0 = 1e-3;
  SceneSpec sc = Yarn(100, eps0);
  sc.initial.push_back(Mode(InitialFieldSpec::Quantity::kDisplacement, 1, 1e-4));
  sc.solver.duration = 1e6;  // the step limit ends it
  sc.solver.max_steps = steps;
  PreparedRun run = PrepareRun(sc);
  const TrussMaterial& mat = sc.chains[0].material;
  const double prestress = 0.5 * mat.youngs_modulus * mat.area * eps0 * eps0 * 0.1 / (1.0 + eps0);
  FreeVibrationCase out;
  {
    RunResult probe;
    out.dt = ExplicitSolver(run.model, run.settings).StableTimeIncrement(&probe);
  }
  run.settings.output_interval = out.dt * std::max(1L, steps / 100) * 0.999999;
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo& i) {
    if (i.step == 0) out.vibration_energy = i.ledger->kinetic + i.ledger->internal - prestress;
    if (out.vibration_energy > 0.0)
      out.history.emplace_back(i.step, std::abs(i.ledger->balance_error) / out.vibration_energy);
  });
  RunResult r = solver.Run();
  out.final_error = std::abs(r.ledger.balance_error);
  out.max_relative = r.max_relative_error;
  out.r = Finish(run.model, std::move(r));
  return out;
}

InvertedCase InvertedFoam(bool damage) {
  const std::string text = std::string(R"([scene]
name = "inverted_foam"
description = "one foam element crushed by two heights"
[[axisym_solid]]
name = "foam"
r_outer_mm = 1.0
height_mm = 1.0
elements_r = 1
elements_z = 1
material_file = ")") + kData +
                           R"(/foam/rohacell_71rist.toml"
damage = ")" + (damage ? "on" : "off") +
                           R"("
[[boundary]]
node_set = "foam.outer"
fix = ["x"]
[[boundary]]
node_set = "foam.bottom"
fix = ["y"]
[[prescribed]]
node_set = "foam.top"
dof = "y"
displacement_mm = -2.0
amplitude = "linear"
end_s = 5.0e-6
[solver]
duration_s = 5.0e-6
)";
  const SceneSpec sc = ParseScene(text, "inverted_foam (verification/reports)");
  PreparedRun run;
  InvertedCase out;
  out.r = RunToEnd(sc, &run);
  out.inversions = static_cast<int>(run.model.axisym[0].inversions().size());
  out.deleted = run.model.axisym[0].num_deleted();
  return out;
}

CaseRun FastNeedle() {
  const std::string path = kData + "/scenes/needle_71rist_calibration.toml";
  std::string text = ReadText(path);
  ReplaceOnce(text, "velocity_m_s = [0.0, -5.0, 0.0]", "velocity_m_s = [0.0, -50.0, 0.0]", path);
  ReplaceOnce(text, "ramp_s = 4.0e-5", "ramp_s = 4.0e-6", path);
  ReplaceOnce(text, "duration_s = 8.1e-3", "duration_s = 3.0e-4", path);
  return RunToEnd(ParseScene(text, path));  // material_file stays relative to the scene
}

}  // namespace stitchsim::reports
