// The [[axisym_solid]] table of scene files (see io/scene_reader.h).
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "core/base/error.h"
#include "core/materials/crushable_foam.h"
#include "core/materials/solid_material.h"
#include "io/material_reader.h"
#include "io/scene_reader_internal.h"

namespace stitchsim::scene_reader_internal {

namespace {

const Units kRInnerUnits = {{"r_inner_mm", 1e-3}, {"r_inner_m", 1.0}};
const Units kROuterUnits = {{"r_outer_mm", 1e-3}, {"r_outer_m", 1.0}};
const Units kZBottomUnits = {{"z_bottom_mm", 1e-3}, {"z_bottom_m", 1.0}};
const Units kHeightUnits = {{"height_mm", 1e-3}, {"height_m", 1.0}};
const Units kRCoreUnits = {{"core_radius_mm", 1e-3}, {"core_radius_m", 1.0}};

// The solid's name: valid and neither that of a chain nor of a previous solid.
void ReadSolidName(Table& t, const SceneSpec& scene, AxisymMeshSpec& m) {
  m.name = t.RequiredString("name", "solid name of letters, digits and '_'");
  t.Require(IsChainName(m.name), "name",
            "must be a non-empty name of letters, digits and '_' ([A-Za-z0-9_]+)");
  for (const ChainSpec& c : scene.chains)
    t.Require(c.name != m.name, "name", "also the name of a [[chain]]; names must be unique");
  for (const AxisymSolidSpec& o : scene.solids)
    t.Require(o.mesh.name != m.name, "name", "duplicate [[axisym_solid]] name");
}

// The radii, the bottom and the height of the mesh.
void ReadSolidGeometry(Table& t, AxisymMeshSpec& m) {
  if (const std::optional<Given<double>> r0 = t.Quantity(kRInnerUnits)) {
    t.Require(r0->value >= 0.0 && r0->si <= kMaxLength, r0->key,
              "must be in 0 .. 1e3 m (inner radius; 0 = a solid disc)");
    m.r_inner = r0->si;
  }
  const Given<double> r1 = t.RequiredQuantity(kROuterUnits, "outer radius");
  t.Require(r1.si > m.r_inner && r1.si <= kMaxLength, r1.key,
            "must be > the inner radius and at most 1e3 m (outer radius)");
  m.r_outer = r1.si;
  if (const std::optional<Given<double>> zb = t.Quantity(kZBottomUnits)) {
    t.Require(std::abs(zb->si) <= kMaxCoordinate, zb->key,
              "must be in -1e3 .. 1e3 m (axial position of the bottom)");
    m.z_bottom = zb->si;
  }
  const Given<double> h = t.RequiredQuantity(kHeightUnits, "height");
  t.Require(h.value > 0.0 && h.si <= kMaxLength, h.key, "must be > 0 and at most 1e3 m (height)");
  m.height = h.si;
}

// The elements along r and z, their grading and the optional uniform core.
void ReadSolidElements(Table& t, const toml::table& tt, AxisymMeshSpec& m) {
  // At most 1e4 x 1e4 = 1e8 elements (45 GB; the memory check refuses what does not fit).
  const std::string elements = " (number of elements along ";
  m.elements_r = t.RequiredInteger("elements_r", "number of elements along r, >= 1");
  t.Require(m.elements_r >= 1 && m.elements_r <= 10000, "elements_r",
            "must be in 1 .. 1e4" + elements + "r)");
  m.elements_z = t.RequiredInteger("elements_z", "number of elements along z, >= 1");
  t.Require(m.elements_z >= 1 && m.elements_z <= 10000, "elements_z",
            "must be in 1 .. 1e4" + elements + "z)");
  m.grading_r = t.Number("grading_r").value_or(1.0);
  t.Require(m.grading_r >= 1.0 && m.grading_r <= 1e4, "grading_r",
            "must be in 1 .. 1e4 (largest over smallest radial element size; the smallest at the "
            "axis)");
  if (const std::optional<Given<double>> rc = t.Quantity(kRCoreUnits)) {
    t.Require(rc->si > m.r_inner && rc->si < m.r_outer, rc->key,
              "must lie between the inner and the outer radius (core: uniform elements inside)");
    m.r_core = rc->si;
    m.elements_core = t.RequiredInteger("elements_core", "elements inside the core radius");
    t.Require(m.elements_core >= 1 && m.elements_core < m.elements_r, "elements_core",
              "must be >= 1 and < elements_r");
  } else {
    t.Require(!tt.contains("elements_core"), "elements_core", "needs core_radius_mm");
  }
  m.grading_z = t.Number("grading_z").value_or(1.0);
  t.Require(m.grading_z >= 1.0 && m.grading_z <= 1e4, "grading_z",
            "must be in 1 .. 1e4 (largest over smallest axial element size; the smallest at the "
            "top)");
}

// The material: a foam file (relative to the scene file) or linear elastic; whether its elements
// can fail (a foam with damage).
bool ReadSolidMaterial(const Source& src, Table& t, AxisymSolidSpec& s) {
  const std::optional<std::string> file = t.String("material_file");
  const std::optional<Given<double>> modulus = t.Quantity(kModulusUnits);
  const std::string one_material =
      "a solid's material is either a foam file (material_file, e.g. "
      "\"../foam/rohacell_51wf.toml\","
      " relative to this scene file) or linear elastic (youngs_modulus_mpa, poisson_ratio, "
      "density_kg_m3); give exactly one";
  if (file && modulus) t.FailKey("material_file", one_material + ", not both");
  if (!file && !modulus) t.Fail("missing key material_file or youngs_modulus_*: " + one_material);
  bool can_fail = false;
  if (file) {
    std::filesystem::path p(*file);
    if (p.is_relative()) p = std::filesystem::path(src.name()).parent_path() / p;
    s.material_source = p.lexically_normal().string();
    FoamMaterialFile foam;
    try {
      foam = ReadFoamMaterial(s.material_source);
    } catch (const Error& e) {
      t.FailKey("material_file", e.what());
    }
    const int damage = t.Enum("damage", {"on", "off"}).value_or(0);
    if (damage == 1) foam.parameters.damage.reset();
    can_fail = foam.parameters.damage.has_value();
    s.material = std::make_shared<CrushableFoam>(foam.parameters);
  } else {
    t.Forbid({{"damage", 1.0}}, "damage applies to a foam material_file only");
    // As for a [[chain]]; the material's own check (LinearElastic) stays as a safety net.
    t.Require(modulus->si >= 1.0 && modulus->si <= 1e13, modulus->key,
              "must be in 1 Pa .. 1e13 Pa (Young's modulus)");
    const double nu = t.RequiredNumber("poisson_ratio", "Poisson's ratio, in (-1, 0.5)");
    t.Require(nu > -1.0 && nu < 0.5, "poisson_ratio",
              "must be in (-1, 0.5) (Poisson's ratio; 0.5 is incompressible, which an explicit "
              "solver cannot step)");
    const double rho = t.RequiredNumber("density_kg_m3", "density [kg/m^3]");
    t.Require(rho >= 1.0 && rho <= 1e5, "density_kg_m3", "must be in 1 .. 1e5 kg/m^3 (density)");
    try {
      s.material = std::make_shared<LinearElastic>(modulus->si, nu, rho);
    } catch (const Error& e) {
      t.FailKey(modulus->key, e.what());
    }
    s.material_source = "linear elastic";
  }
  return can_fail;
}

// The element settings: integration, hourglass control and bulk viscosity.
void ReadSolidSettings(Table& t, AxisymQuadSettings& q) {
  q.integration = t.Enum("integration", {"reduced", "full"}).value_or(0) == 1
                      ? AxisymIntegration::kFull
                      : AxisymIntegration::kReduced;
  q.hourglass = t.Enum("hourglass", {"stiffness", "viscous"}).value_or(0) == 1
                    ? HourglassForm::kViscous
                    : HourglassForm::kStiffness;
  q.hourglass_stiffness = t.Number("hourglass_stiffness").value_or(q.hourglass_stiffness);
  t.Require(q.hourglass_stiffness >= 0.0 && q.hourglass_stiffness <= 10.0, "hourglass_stiffness",
            "must be in 0 .. 10 (k = factor G V b.b, default 0.005)");
  q.hourglass_viscosity = t.Number("hourglass_viscosity").value_or(q.hourglass_viscosity);
  t.Require(q.hourglass_viscosity >= 0.0 && q.hourglass_viscosity <= 10.0, "hourglass_viscosity",
            "must be in 0 .. 10 (damping fraction at the element frequency, default 0.1)");
  q.bulk_linear = t.Number("bulk_linear").value_or(q.bulk_linear);
  t.Require(q.bulk_linear >= 0.0 && q.bulk_linear <= 10.0, "bulk_linear",
            "must be in 0 .. 10 (linear bulk viscosity coefficient, default 0.06)");
  q.bulk_quadratic = t.Number("bulk_quadratic").value_or(q.bulk_quadratic);
  t.Require(q.bulk_quadratic >= 0.0 && q.bulk_quadratic <= 10.0, "bulk_quadratic",
            "must be in 0 .. 10 (quadratic bulk viscosity coefficient, default 1.2)");
}

}  // namespace

AxisymSolidSpec ReadAxisymSolid(const Source& src, const toml::table& tt, std::size_t index,
                                const SceneSpec& scene) {
  const std::string label = NamedLabel(tt, "axisym_solid", index);
  Table t(src, tt, label,
          {"name",
           "r_inner_mm",
           "r_inner_m",
           "r_outer_mm",
           "r_outer_m",
           "z_bottom_mm",
           "z_bottom_m",
           "height_mm",
           "height_m",
           "elements_r",
           "elements_z",
           "grading_r",
           "grading_z",
           "core_radius_mm",
           "core_radius_m",
           "elements_core",
           "material_file",
           "damage",
           "youngs_modulus_gpa",
           "youngs_modulus_mpa",
           "youngs_modulus_pa",
           "poisson_ratio",
           "density_kg_m3",
           "integration",
           "hourglass",
           "hourglass_stiffness",
           "hourglass_viscosity",
           "bulk_linear",
           "bulk_quadratic"});
  AxisymSolidSpec s;
  ReadSolidName(t, scene, s.mesh);
  ReadSolidGeometry(t, s.mesh);
  ReadSolidElements(t, tt, s.mesh);
  const bool can_fail = ReadSolidMaterial(src, t, s);
  ReadSolidSettings(t, s.settings);
  // A foam with damage loses an inverted element, else an error.
  s.settings.delete_inverted = can_fail;
  t.Finish();
  return s;
}

}  // namespace stitchsim::scene_reader_internal
