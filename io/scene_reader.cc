#include "io/scene_reader.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/error.h"
#include "io/scene_reader_internal.h"
#include "io/toml_table.h"

namespace stitchsim {

namespace scene_reader_internal {

const Units kEndUnits = {{"end_mm", 1e-3}, {"end_m", 1.0}};
const Units kDisplacementUnits = {{"displacement_mm", 1e-3}, {"displacement_m", 1.0}};
const Units kModulusUnits = {
    {"youngs_modulus_gpa", 1e9}, {"youngs_modulus_mpa", 1e6}, {"youngs_modulus_pa", 1.0}};

std::string Str(std::string_view s) { return std::string(s); }

bool IsChainName(std::string_view s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

std::string Label(std::string_view table, std::size_t index) {
  return "[[" + Str(table) + "]] #" + std::to_string(index + 1);
}

std::string NamedLabel(const toml::table& tt, std::string_view table, std::size_t index) {
  std::string label = Label(table, index);
  if (const toml::value<std::string>* n = tt.get_as<std::string>("name"))
    label += " '" + n->get() + "'";
  return label;
}

void RequireDefined(const Table& t, std::string_view key, const std::string& value,
                    const Keys& names, std::string_view table) {
  if (names.empty())
    t.FailKey(key, "no [[" + Str(table) + "]] is defined; must name a defined " + Str(table));
  t.Require(std::find(names.begin(), names.end(), value) != names.end(), key,
            "no [[" + Str(table) + "]] of that name is defined; must name a defined " + Str(table) +
                ": " + Join(names, "\""));
}

void ReadTimeWindow(Table& t, bool ramp, const std::string& amplitude, Amplitude* a) {
  a->t_start = t.Number("start_s").value_or(0.0);
  t.Require(a->t_start >= 0.0 && a->t_start <= kMaxTime, "start_s",
            "must be in 0 .. 1e6 s (start time of the amplitude [s])");
  std::optional<double> end = t.Number("end_s");
  if (ramp) {
    if (!end)
      t.Fail("missing key 'end_s' (end time [s] of the amplitude = \"" + amplitude +
             "\"; must be > start_s)");
    t.Require(*end > a->t_start, "end_s",
              "must be > start_s = " + t.Shown("start_s", "0 (default)") +
                  " (end time of the amplitude = \"" + amplitude + "\")");
    t.Require(*end <= kMaxTime, "end_s",
              "must be in (start_s, 1e6] s (end time of the amplitude = \"" + amplitude + "\")");
  } else if (end) {
    t.Require(*end >= 0.0 && *end <= kMaxTime, "end_s",
              "must be in 0 .. 1e6 s (unused by amplitude = \"constant\")");
  }
  a->t_end = end.value_or(0.0);
}

void RequirePoint(const Table& t, const Given<Vec3>& p, const std::string& what) {
  for (double x : p.si)
    t.Require(std::abs(x) <= kMaxCoordinate, p.key,
              "entries must be in -1e3 .. 1e3 m (" + what + ", coordinates [m])");
}

void RequireDirection(const Table& t, std::string_view key, const Vec3& v,
                      const std::string& what) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  t.Require(
      n >= 1e-6 && n <= 1e6, key,
      "must be a non-zero vector of length 1e-6 .. 1e6 (" + what + "; only its direction is used)");
}

void RequireMagnitude(const Table& t, std::string_view key, const Vec3& v, double max,
                      const std::string& message) {
  t.Require(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) <= max, key, message);
}

}  // namespace scene_reader_internal

namespace {

using scene_reader_internal::IsChainName;
using scene_reader_internal::kDisplacementUnits;
using scene_reader_internal::kEndUnits;
using scene_reader_internal::kMaxLength;
using scene_reader_internal::kMaxSpeed;
using scene_reader_internal::kMaxTime;
using scene_reader_internal::kModulusUnits;
using scene_reader_internal::Label;
using scene_reader_internal::NamedLabel;
using scene_reader_internal::ReadAxisymSolid;
using scene_reader_internal::ReadBundle;
using scene_reader_internal::ReadContact;
using scene_reader_internal::ReadFibreContact;
using scene_reader_internal::ReadHexSolid;
using scene_reader_internal::ReadPath;
using scene_reader_internal::ReadRigid;
using scene_reader_internal::ReadSurfaceContact;
using scene_reader_internal::ReadTimeWindow;
using scene_reader_internal::RequireDefined;
using scene_reader_internal::RequireDirection;
using scene_reader_internal::RequireMagnitude;
using scene_reader_internal::RequirePoint;
using scene_reader_internal::Str;

const Units kStartUnits = {{"start_mm", 1e-3}, {"start_m", 1.0}};
const Units kAreaUnits = {{"area_mm2", 1e-6}, {"area_m2", 1.0}};
const Units kDensityUnits = {{"density_kg_m3", 1.0}};
const Units kForceUnits = {{"force_n", 1.0}, {"force_mn", 1e-3}};
const Units kInitialDisplacementUnits = {{"amplitude_mm", 1e-3}, {"amplitude_m", 1.0}};
const Units kInitialVelocityUnits = {{"amplitude_m_s", 1.0}};
const Units kWidthUnits = {{"width_mm", 1e-3}, {"width_m", 1.0}};

const Keys kDofNames = {"x", "y", "z"};

std::string NodeSet(Table& t) {
  std::string s = t.RequiredString("node_set", "name of a node set, e.g. \"yarn.start\"");
  t.Require(!s.empty(), "node_set", "must be a non-empty node-set name, e.g. \"yarn.start\"");
  return s;
}

void ReadSceneTable(const Source& src, const toml::table& tt, SceneSpec* scene) {
  Table t(src, tt, "[scene]", {"name", "description"});
  scene->name = t.RequiredString("name", "name of the scene");
  t.Require(!scene->name.empty(), "name", "must be a non-empty string (name of the scene)");
  scene->description = t.String("description").value_or("");
  t.Finish();
}

ChainSpec ReadChain(const Source& src, const toml::table& tt, std::size_t index,
                    const std::vector<ChainSpec>& previous) {
  const std::string label = NamedLabel(tt, "chain", index);
  Table t(src, tt, label,
          {"name", "start_mm", "start_m", "end_mm", "end_m", "path", "elements", "area_mm2",
           "area_m2", "youngs_modulus_gpa", "youngs_modulus_mpa", "youngs_modulus_pa",
           "density_kg_m3", "prestrain"});
  ChainSpec c;
  c.name = t.RequiredString("name", "chain name of letters, digits and '_'");
  t.Require(IsChainName(c.name), "name",
            "must be a non-empty name of letters, digits and '_' ([A-Za-z0-9_]+)");
  for (std::size_t i = 0; i < previous.size(); ++i)
    t.Require(previous[i].name != c.name, "name",
              "duplicate chain name (also " + Label("chain", i) + "); chain names must be unique");

  const Given<Vec3> start = t.RequiredVectorQuantity(kStartUnits, "start point of the chain");
  RequirePoint(t, start, "start point of the chain");
  c.start = start.si;
  const std::optional<Given<Vec3>> end = t.VectorQuantity(kEndUnits);
  const toml::node* path = t.Take("path");
  const std::string straight_or_path =
      "a chain is either straight, with " + Alternatives(kEndUnits) +
      " (its end point), or follows a path, with [[chain.path]] pieces; give exactly one of the "
      "two";
  if (end && path != nullptr) t.FailKey(end->key, straight_or_path + ", not both");
  if (!end && path == nullptr)
    t.Fail("missing key " + Alternatives(kEndUnits) + " or [[chain.path]]: " + straight_or_path);
  if (end) {
    RequirePoint(t, *end, "end point of the chain");
    c.end = end->si;
    const double dx = c.end[0] - c.start[0], dy = c.end[1] - c.start[1], dz = c.end[2] - c.start[2];
    t.Require(std::sqrt(dx * dx + dy * dy + dz * dz) > 0.0, end->key,
              "non-positive length: |end - start| = 0 with '" + Str(start.key) +
                  "' = " + t.Shown(start.key, "") + "; the chain length must be > 0");
  } else {
    c.path = ReadPath(src, t, *path, label, start);
  }

  c.elements = t.RequiredInteger("elements", "number of elements, an integer >= 1");
  t.Require(c.elements >= 1 && c.elements <= 100000000, "elements",
            "must be in 1 .. 1e8 (number of elements; a model too big for the memory is refused "
            "before the run)");

  // Plausible ranges (SI), wide enough for anything a user of ABAQUS or LS-DYNA would model.
  const Given<double> area = t.RequiredQuantity(kAreaUnits, "cross-section area");
  t.Require(area.si >= 1e-14 && area.si <= 1.0, area.key,
            "must be in 1e-14 .. 1 m^2 (cross-section area: a 0.1 um to a 1 m fibre)");
  const Given<double> modulus = t.RequiredQuantity(kModulusUnits, "Young's modulus");
  t.Require(modulus.si >= 1.0 && modulus.si <= 1e13, modulus.key,
            "must be in 1 Pa .. 1e13 Pa (Young's modulus)");
  const Given<double> density = t.RequiredQuantity(kDensityUnits, "density");
  t.Require(density.si >= 1.0 && density.si <= 1e5, density.key,
            "must be in 1 .. 1e5 kg/m^3 (density)");
  c.material.area = area.si;
  c.material.youngs_modulus = modulus.si;
  c.material.density = density.si;

  c.prestrain = t.Number("prestrain").value_or(0.0);
  t.Require(c.prestrain > -1.0 && c.prestrain < 1.0, "prestrain",
            "must be in (-1, 1) (a strain: the stress-free length is |end - start| / (1 + "
            "prestrain))");
  t.Finish();
  return c;
}

BoundarySpec ReadBoundary(const Source& src, const toml::table& tt, std::size_t index) {
  Table t(src, tt, Label("boundary", index), {"node_set", "fix"});
  BoundarySpec b;
  b.node_set = NodeSet(t);
  const std::string allowed = "entries must be distinct and each one of " + Join(kDofNames, "\"");
  const toml::node* n = t.Take("fix");
  if (n == nullptr) t.Fail("missing key 'fix' (the fixed directions, e.g. [\"x\", \"y\", \"z\"])");
  const toml::array* a = n->as_array();
  if (a == nullptr) t.WrongType("fix", *n, "an array of \"x\", \"y\", \"z\"");
  t.Require(!a->empty(), "fix", "must be a non-empty array; " + allowed);
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = (*a)[i];
    const std::string entry = "entry " + std::to_string(i + 1);
    if (!e.is_string())
      t.FailKey("fix", "wrong type: " + entry + " is " + Str(TypeName(e)) + "; " + allowed);
    const std::string& s = e.as_string()->get();
    const auto it = std::find(kDofNames.begin(), kDofNames.end(), s);
    t.Require(it != kDofNames.end(), "fix", entry + " \"" + s + "\" is not allowed; " + allowed);
    const std::size_t dof = static_cast<std::size_t>(it - kDofNames.begin());
    t.Require(!b.fixed[dof], "fix", entry + " \"" + s + "\" is repeated; " + allowed);
    b.fixed[dof] = true;
  }
  t.Finish();
  return b;
}

PrescribedSpec ReadPrescribed(const Source& src, const toml::table& tt, std::size_t index) {
  Table t(
      src, tt, Label("prescribed", index),
      {"node_set", "dof", "displacement_mm", "displacement_m", "amplitude", "start_s", "end_s"});
  PrescribedSpec p;
  p.node_set = NodeSet(t);
  p.dof = t.RequiredEnum("dof", kDofNames, "direction of the prescribed displacement");
  const Given<double> u = t.RequiredQuantity(kDisplacementUnits, "final prescribed displacement");
  t.Require(std::abs(u.si) <= kMaxLength, u.key,
            "must be in -1e3 .. 1e3 m (final prescribed displacement)");
  p.displacement = u.si;
  const Keys shapes = {"linear", "smooth_step"};
  const int shape = t.RequiredEnum("amplitude", shapes, "time history of the displacement");
  p.amplitude.shape = shape == 0 ? AmplitudeShape::kLinear : AmplitudeShape::kSmoothStep;
  ReadTimeWindow(t, true, Str(shapes[shape]), &p.amplitude);
  t.Finish();
  return p;
}

LoadSpec ReadLoad(const Source& src, const toml::table& tt, std::size_t index) {
  Table t(src, tt, Label("load", index),
          {"node_set", "force_n", "force_mn", "amplitude", "start_s", "end_s"});
  LoadSpec l;
  l.node_set = NodeSet(t);
  const Given<Vec3> force =
      t.RequiredVectorQuantity(kForceUnits, "force on each node of the set, [x, y, z]");
  RequireMagnitude(t, force.key, force.si, 1e9,
                   "|F| must be in 0 .. 1e9 N (force on each node of the set)");
  l.force = force.si;
  const Keys shapes = {"constant", "linear", "smooth_step"};
  const int shape = t.Enum("amplitude", shapes).value_or(0);
  const AmplitudeShape kShapes[] = {AmplitudeShape::kConstant, AmplitudeShape::kLinear,
                                    AmplitudeShape::kSmoothStep};
  l.amplitude.shape = kShapes[shape];
  ReadTimeWindow(t, shape != 0, Str(shapes[shape]), &l.amplitude);
  t.Finish();
  return l;
}

InitialFieldSpec ReadInitial(const Source& src, const toml::table& tt, std::size_t index,
                             const std::vector<ChainSpec>& chains) {
  Table t(src, tt, Label("initial", index),
          {"quantity", "chain", "shape", "mode", "direction", "amplitude_mm", "amplitude_m",
           "amplitude_m_s", "width_mm", "width_m"});
  using Spec = InitialFieldSpec;
  Spec f;
  const Keys quantities = {"displacement", "velocity"};
  f.quantity = t.RequiredEnum("quantity", quantities, "which initial field") == 0
                   ? Spec::Quantity::kDisplacement
                   : Spec::Quantity::kVelocity;

  f.chain = t.RequiredString("chain", "name of the [[chain]] the field is on");
  Keys names;
  for (const ChainSpec& c : chains) names.push_back(c.name);
  RequireDefined(t, "chain", f.chain, names, "chain");

  const Keys shapes = {"uniform", "sine", "half_sine_pulse"};
  const Spec::Shape kShapes[] = {Spec::Shape::kUniform, Spec::Shape::kSine,
                                 Spec::Shape::kHalfSinePulse};
  const int shape = t.RequiredEnum("shape", shapes, "shape of the field along the chain");
  f.shape = kShapes[shape];
  const std::string shape_text = " (shape = \"" + Str(shapes[shape]) + "\")";

  if (f.shape == Spec::Shape::kSine) {
    f.mode = t.Integer("mode").value_or(1);
    int elements = 0;
    for (const ChainSpec& c : chains)
      if (c.name == f.chain) elements = c.elements;
    t.Require(f.mode >= 1 && f.mode < elements, "mode",
              "must be >= 1 and < the elements of chain \"" + f.chain +
                  "\" = " + std::to_string(elements) +
                  " (number of half waves of the sine; from mode = elements on, the sine at the "
                  "nodes is zero or a lower mode)");
  } else if (t.Has("mode")) {
    t.FailKey("mode", "only allowed with shape = \"sine\"" + shape_text);
  }

  if (std::optional<Vec3> d = t.Vector("direction")) {
    RequireDirection(t, "direction", *d, "direction of the field");
    f.direction = *d;
  }

  if (f.quantity == Spec::Quantity::kDisplacement) {
    t.Forbid(kInitialVelocityUnits,
             "only allowed with quantity = \"velocity\"; a displacement "
             "amplitude is given as " +
                 Alternatives(kInitialDisplacementUnits));
    const Given<double> a =
        t.RequiredQuantity(kInitialDisplacementUnits, "amplitude of the displacement");
    t.Require(std::abs(a.si) <= kMaxLength, a.key,
              "must be in -1e3 .. 1e3 m (amplitude of the initial displacement)");
    f.value = a.si;
  } else {
    t.Forbid(kInitialDisplacementUnits,
             "only allowed with quantity = \"displacement\"; a "
             "velocity amplitude is given as " +
                 Alternatives(kInitialVelocityUnits));
    const Given<double> a = t.RequiredQuantity(kInitialVelocityUnits, "amplitude of the velocity");
    t.Require(std::abs(a.si) <= kMaxSpeed, a.key,
              "must be in -1e4 .. 1e4 m/s (amplitude of the initial velocity)");
    f.value = a.si;
  }

  if (f.shape == Spec::Shape::kHalfSinePulse) {
    const Given<double> w = t.RequiredQuantity(kWidthUnits, "width of the half-sine pulse");
    t.Require(w.value > 0.0 && w.si <= kMaxLength, w.key,
              "must be > 0 and at most 1e3 m (width of the half-sine pulse)");
    f.width = w.si;
  } else {
    t.Forbid(kWidthUnits, "only allowed with shape = \"half_sine_pulse\"" + shape_text);
  }
  t.Finish();
  return f;
}

void ReadBody(const Source& src, const toml::table& tt, SceneSpec* scene) {
  Table t(src, tt, "[body]", {"gravity_m_s2", "damping_alpha_1_s"});
  if (std::optional<Vec3> g = t.Vector("gravity_m_s2")) {
    RequireMagnitude(t, "gravity_m_s2", *g, 1e7,
                     "|g| must be in 0 .. 1e7 m/s^2 (gravity; 1e6 g, an ultracentrifuge)");
    scene->gravity = *g;
  }
  scene->damping_alpha = t.Number("damping_alpha_1_s").value_or(0.0);
  t.Require(scene->damping_alpha >= 0.0 && scene->damping_alpha <= 1e9, "damping_alpha_1_s",
            "must be in 0 .. 1e9 1/s (mass-proportional damping)");
  t.Finish();
}

void ReadSolver(const Source& src, const toml::table& tt, SceneSpec* scene) {
  Table t(src, tt, "[solver]",
          {"duration_s", "safety_factor", "dt_update_interval", "energy_guard",
           "mass_scaling_factor", "mass_scaling_target_dt_s", "max_steps", "threads"});
  ExplicitSettings& s = scene->solver;
  // No upper bound here: a run's length is checked before it starts, in steps (io/run_checks.h;
  // [solver] max_steps allows a longer one).
  s.duration = t.RequiredNumber("duration_s", "simulated time [s], > 0");
  t.Require(s.duration > 0.0, "duration_s", "must be > 0 (simulated time [s])");
  s.safety_factor = t.Number("safety_factor").value_or(s.safety_factor);
  t.Require(s.safety_factor > 0.0 && s.safety_factor <= 10.0, "safety_factor",
            "must be in (0, 10] (fraction of the stable increment; above 1 the solver warns)");
  s.dt_update_interval = t.Integer("dt_update_interval").value_or(s.dt_update_interval);
  t.Require(s.dt_update_interval >= 1 && s.dt_update_interval <= 100000000, "dt_update_interval",
            "must be in 1 .. 1e8 (steps between recomputations of the stable increment)");
  s.energy_guard = t.Number("energy_guard").value_or(s.energy_guard);
  t.Require(s.energy_guard > 0.0 && s.energy_guard <= 1.0, "energy_guard",
            "must be in (0, 1] (largest energy balance error, relative to the largest energy)");
  const long max_steps = t.Integer("max_steps").value_or(0);
  t.Require(max_steps >= 0 && max_steps <= 1000000000, "max_steps",
            "must be in 0 .. 1e9 (stop after this many steps; 0 = no limit of your own, and a run "
            "estimated above 1e8 steps is refused before it starts)");
  s.max_steps = max_steps;
  // Default: every hardware thread (the results do not depend on the number).
  const long threads = t.Integer("threads").value_or(0);
  t.Require(threads >= 0 && threads <= 1024, "threads",
            "must be in 0 .. 1024 (threads of the step; 0 = every hardware thread)");
  s.threads = static_cast<int>(threads);
  MassScalingSettings& m = scene->mass_scaling;
  m.factor = t.Number("mass_scaling_factor").value_or(m.factor);
  t.Require(m.factor >= 1.0 && m.factor <= 1e8, "mass_scaling_factor",
            "must be in 1 .. 1e8 (density multiplier)");
  m.target_dt = t.Number("mass_scaling_target_dt_s").value_or(m.target_dt);
  t.Require(m.target_dt >= 0.0 && m.target_dt <= 1.0, "mass_scaling_target_dt_s",
            "must be in 0 .. 1 s (target element increment [s]; 0 = off)");
  t.Finish();
}

void ReadOutput(const Source& src, const toml::table& tt, SceneSpec* scene) {
  Table t(src, tt, "[output]", {"history_interval_s", "vtk_frames", "probes"});
  OutputSpec& o = scene->output;
  o.history_interval = t.Number("history_interval_s").value_or(o.history_interval);
  t.Require(o.history_interval >= 0.0 && o.history_interval <= kMaxTime, "history_interval_s",
            "must be in 0 .. 1e6 s (time between history rows [s]; 0 = default)");
  o.vtk_frames = t.Integer("vtk_frames").value_or(o.vtk_frames);
  t.Require(o.vtk_frames >= 0 && o.vtk_frames <= 100000, "vtk_frames",
            "must be in 0 .. 1e5 (number of VTK snapshots, a file each; 0 = none)");
  if (std::optional<std::vector<std::string>> p = t.StringArray("probes")) o.probes = *p;
  t.Finish();
}

// The top level: which tables there are.
const Keys kSingleTables = {"scene", "body", "solver", "output"};
const Keys kArrayTables = {"chain",    "bundle",     "axisym_solid",  "solid",
                           "boundary", "prescribed", "load",          "initial",
                           "rigid",    "contact",    "fibre_contact", "surface_contact"};

std::string AllowedTables() {
  return "allowed tables: [scene], [[chain]], [[bundle]], [[axisym_solid]], [[solid]], "
         "[[boundary]], [[prescribed]], [[load]], [[initial]], [[rigid]], [[contact]], "
         "[[fibre_contact]], [[surface_contact]], [body], [solver], [output]";
}

void CheckTopLevel(const Source& src, const toml::table& root) {
  for (auto&& [key, value] : root) {
    const std::string_view k = key.str();
    if (std::find(kSingleTables.begin(), kSingleTables.end(), k) != kSingleTables.end()) {
      if (!value.is_table())
        throw Error(src.name() + ": top level: key '" + Str(k) + "' = " + src.Show(value) +
                    ": must be a table, written [" + Str(k) + "]");
      continue;
    }
    if (std::find(kArrayTables.begin(), kArrayTables.end(), k) != kArrayTables.end()) {
      const toml::array* a = value.as_array();
      if (a == nullptr || !(a->empty() || a->is_array_of_tables()))
        throw Error(src.name() + ": top level: '" + Str(k) + "' is " + Str(TypeName(value)) +
                    ": must be an array of tables, written [[" + Str(k) + "]]");
      continue;
    }
    std::string what;
    if (value.is_table())
      what = "unknown table [" + Str(k) + "]";
    else if (value.is_array_of_tables())
      what = "unknown table [[" + Str(k) + "]]";
    else
      what = "unknown key '" + Str(k) + "' = " + src.Show(value);
    Keys all = kSingleTables;
    all.insert(all.end(), kArrayTables.begin(), kArrayTables.end());
    if (std::optional<std::string_view> hint = Closest(k, all))
      what += " (did you mean '" + Str(*hint) + "'?)";
    throw Error(src.name() + ": top level: " + what + "; " + AllowedTables());
  }
}

std::vector<const toml::table*> TableArray(const toml::table& root, std::string_view key) {
  std::vector<const toml::table*> out;
  if (const toml::array* a = root.get_as<toml::array>(key))
    for (const toml::node& n : *a) out.push_back(n.as_table());
  return out;
}

}  // namespace

SceneSpec ParseScene(std::string_view toml_text, const std::string& source_name) {
  const toml::table root = ParseTomlText(toml_text, source_name);
  const Source src(toml_text, source_name);
  CheckTopLevel(src, root);

  SceneSpec scene;
  scene.source = source_name;
  const toml::table* scene_table = root.get_as<toml::table>("scene");
  if (scene_table == nullptr)
    throw Error(source_name + ": missing table [scene] (required, with key 'name')");
  ReadSceneTable(src, *scene_table, &scene);

  const std::vector<const toml::table*> chains = TableArray(root, "chain");
  const std::vector<const toml::table*> solids = TableArray(root, "axisym_solid");
  const std::vector<const toml::table*> hex_solids = TableArray(root, "solid");
  if (chains.empty() && solids.empty() && hex_solids.empty())
    throw Error(source_name +
                ": missing table [[chain]], [[axisym_solid]] or [[solid]]: a scene models at "
                "least one yarn chain or one solid");
  if (!hex_solids.empty() && !solids.empty())
    throw Error(source_name +
                ": [[solid]] and [[axisym_solid]] together: a 3D solid and an r-z one cannot "
                "share the nodes' coordinates, so one scene has one kind");
  if (!chains.empty() && !solids.empty())
    throw Error(source_name +
                ": [[chain]] and [[axisym_solid]] together: an axisymmetric solid lives in the "
                "r-z plane and a chain in 3D space, so one scene has one kind (a yarn in an "
                "axisymmetric model would be a ring)");
  for (std::size_t i = 0; i < chains.size(); ++i)
    scene.chains.push_back(ReadChain(src, *chains[i], i, scene.chains));
  for (std::size_t i = 0; i < solids.size(); ++i)
    scene.solids.push_back(ReadAxisymSolid(src, *solids[i], i, scene));
  for (std::size_t i = 0; i < hex_solids.size(); ++i)
    scene.hex_solids.push_back(ReadHexSolid(src, *hex_solids[i], i, scene));
  const std::vector<const toml::table*> bundles = TableArray(root, "bundle");
  for (std::size_t i = 0; i < bundles.size(); ++i)
    scene.bundles.push_back(ReadBundle(src, *bundles[i], i, scene));

  const std::vector<const toml::table*> boundaries = TableArray(root, "boundary");
  for (std::size_t i = 0; i < boundaries.size(); ++i)
    scene.boundaries.push_back(ReadBoundary(src, *boundaries[i], i));
  const std::vector<const toml::table*> prescribed = TableArray(root, "prescribed");
  for (std::size_t i = 0; i < prescribed.size(); ++i)
    scene.prescribed.push_back(ReadPrescribed(src, *prescribed[i], i));
  const std::vector<const toml::table*> loads = TableArray(root, "load");
  for (std::size_t i = 0; i < loads.size(); ++i) scene.loads.push_back(ReadLoad(src, *loads[i], i));
  const std::vector<const toml::table*> initial = TableArray(root, "initial");
  for (std::size_t i = 0; i < initial.size(); ++i)
    scene.initial.push_back(ReadInitial(src, *initial[i], i, scene.chains));
  const std::vector<const toml::table*> rigids = TableArray(root, "rigid");
  for (std::size_t i = 0; i < rigids.size(); ++i)
    scene.rigids.push_back(ReadRigid(src, *rigids[i], i, scene.rigids));
  const std::vector<const toml::table*> contacts = TableArray(root, "contact");
  for (std::size_t i = 0; i < contacts.size(); ++i)
    scene.contacts.push_back(ReadContact(src, *contacts[i], i, scene));
  const std::vector<const toml::table*> fibre = TableArray(root, "fibre_contact");
  for (std::size_t i = 0; i < fibre.size(); ++i)
    scene.fibre_contacts.push_back(ReadFibreContact(src, *fibre[i], i, scene));
  const std::vector<const toml::table*> surface = TableArray(root, "surface_contact");
  for (std::size_t i = 0; i < surface.size(); ++i)
    scene.surface_contacts.push_back(ReadSurfaceContact(src, *surface[i], i, scene));

  if (const toml::table* body = root.get_as<toml::table>("body")) ReadBody(src, *body, &scene);
  const toml::table* solver = root.get_as<toml::table>("solver");
  if (solver == nullptr)
    throw Error(source_name + ": missing table [solver] (required, with key 'duration_s')");
  ReadSolver(src, *solver, &scene);
  if (const toml::table* output = root.get_as<toml::table>("output"))
    ReadOutput(src, *output, &scene);
  return scene;
}

SceneSpec ReadScene(const std::string& path) {
  return ParseScene(ReadTextFile(path, "scene file"), path);
}

}  // namespace stitchsim
