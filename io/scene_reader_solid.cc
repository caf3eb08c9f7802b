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

// A [[solid]]'s name: valid and neither that of a chain nor of another solid.
std::string ReadHexSolidName(Table& t, const SceneSpec& scene) {
  const std::string name = t.RequiredString("name", "solid name of letters, digits and '_'");
  t.Require(IsChainName(name), "name",
            "must be a non-empty name of letters, digits and '_' ([A-Za-z0-9_]+)");
  for (const ChainSpec& c : scene.chains)
    t.Require(c.name != name, "name", "also the name of a [[chain]]; names must be unique");
  for (const HexSolidSpec& o : scene.hex_solids)
    t.Require(o.name != name, "name", "duplicate [[solid]] name");
  return name;
}

const Units kOriginUnits = {{"origin_mm", 1e-3}, {"origin_m", 1.0}};
const Units kSizeUnits = {{"size_mm", 1e-3}, {"size_m", 1.0}};
const Units kHalfWidthUnits = {{"half_width_mm", 1e-3}, {"half_width_m", 1.0}};
const Units kHoleRadiusUnits = {{"hole_radius_mm", 1e-3}, {"hole_radius_m", 1.0}};
const Units kRadiusUnits = {{"radius_mm", 1e-3}, {"radius_m", 1.0}};
const Units kRingRadiusUnits = {{"ring_radius_mm", 1e-3}, {"ring_radius_m", 1.0}};

// At most 1e3 elements along a line of a 3D mesh (1e9 elements; the memory check refuses what
// does not fit).
int ReadCount(Table& t, const char* key, int lo, const std::string& what) {
  const int n = t.RequiredInteger(key, what);
  t.Require(n >= lo && n <= 1000, key,
            "must be in " + std::to_string(lo) + " .. 1000 (" + what + ")");
  return n;
}

double ReadGrading(Table& t, const char* key, const std::string& where_small) {
  const double g = t.Number(key).value_or(1.0);
  t.Require(
      g >= 1.0 && g <= 1e4, key,
      "must be in 1 .. 1e4 (largest over smallest element size; the smallest " + where_small + ")");
  return g;
}

// The bottom (optional, default 0) and the height along z of a 3D solid [m].
void ReadZRange(Table& t, double* z_bottom, double* height) {
  if (const std::optional<Given<double>> zb = t.Quantity(kZBottomUnits)) {
    t.Require(std::abs(zb->si) <= kMaxCoordinate, zb->key, "must be in -1e3 .. 1e3 m");
    *z_bottom = zb->si;
  }
  const Given<double> ht = t.RequiredQuantity(kHeightUnits, "height");
  t.Require(ht.value > 0.0 && ht.si <= kMaxLength, ht.key, "must be > 0 and at most 1e3 m");
  *height = ht.si;
}

void ReadHexBlock(Table& t, HexBlockSpec& b) {
  const Given<Vec3> o = t.RequiredVectorQuantity(kOriginUnits, "corner with the smallest x, y, z");
  for (double v : o.si)
    t.Require(std::abs(v) <= kMaxCoordinate, o.key, "must be in -1e3 .. 1e3 m (each coordinate)");
  const Given<Vec3> size = t.RequiredVectorQuantity(kSizeUnits, "edge lengths along x, y, z");
  for (double v : size.si)
    t.Require(v > 0.0 && v <= kMaxLength, size.key, "must be > 0 and at most 1e3 m (each edge)");
  HexAxis* axes[3] = {&b.x, &b.y, &b.z};
  const char* const count[3] = {"elements_x", "elements_y", "elements_z"};
  const char* const grading[3] = {"grading_x", "grading_y", "grading_z"};
  const char* const small[3] = {"small_x", "small_y", "small_z"};
  for (int d = 0; d < 3; ++d) {
    HexAxis& a = *axes[d];
    a.lo = o.si[d];
    a.hi = o.si[d] + size.si[d];
    a.elements = ReadCount(t, count[d], 1, "number of elements along that axis");
    a.grading = ReadGrading(t, grading[d], "at the end small_* names");
    const int at = t.Enum(small[d], {"min", "max", "centre"}).value_or(0);
    a.small_at = at == 0 ? SmallAt::kMin : at == 1 ? SmallAt::kMax : SmallAt::kCentre;
    t.Require(a.small_at != SmallAt::kCentre || a.elements % 2 == 0, count[d],
              "must be even when the smallest elements are at the centre");
  }
}

void ReadHexHoleBlock(Table& t, HexHoleBlockSpec& h) {
  const Given<double> a = t.RequiredQuantity(kHalfWidthUnits, "half the block's width");
  t.Require(a.value > 0.0 && a.si <= kMaxLength, a.key, "must be > 0 and at most 1e3 m");
  h.half_width = a.si;
  const Given<double> r0 = t.RequiredQuantity(kHoleRadiusUnits, "radius of the hole");
  t.Require(r0.value > 0.0 && r0.si < h.half_width, r0.key,
            "must be > 0 and below the half width (radius of the hole)");
  h.hole_radius = r0.si;
  ReadZRange(t, &h.z_bottom, &h.height);
  h.elements_around = ReadCount(t, "elements_around", 2, "elements around a quarter of the hole");
  t.Require(h.elements_around % 2 == 0, "elements_around",
            "must be even (the two sides of a quarter meet at its diagonal)");
  h.elements_radial = ReadCount(t, "elements_radial", 1, "elements from the hole to the side");
  h.elements_z = ReadCount(t, "elements_z", 1, "elements along z");
  h.grading_radial = ReadGrading(t, "grading_radial", "at the hole");
  h.grading_z = ReadGrading(t, "grading_z", "at the top");
  h.quarter = t.Enum("symmetry", {"none", "quarter"}).value_or(0) == 1;
}

void ReadHexTube(Table& t, HexTubeSpec& s) {
  const Given<double> r0 = t.RequiredQuantity(kRInnerUnits, "inner radius");
  t.Require(r0.value > 0.0 && r0.si <= kMaxLength, r0.key, "must be > 0 and at most 1e3 m");
  s.r_inner = r0.si;
  const Given<double> r1 = t.RequiredQuantity(kROuterUnits, "outer radius");
  t.Require(r1.si > s.r_inner && r1.si <= kMaxLength, r1.key,
            "must be > the inner radius and at most 1e3 m");
  s.r_outer = r1.si;
  ReadZRange(t, &s.z_bottom, &s.height);
  s.around = ReadCount(t, "elements_around", 3, "elements around the whole circumference");
  s.elements_radial = ReadCount(t, "elements_radial", 1, "elements through the wall");
  s.elements_z = ReadCount(t, "elements_z", 1, "elements along z");
  s.grading_radial = ReadGrading(t, "grading_radial", "at the surface small_at names");
  s.small_outside = t.Enum("small_at", {"outside", "inside"}).value_or(0) == 0;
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
bool ReadSolidMaterial(const Source& src, Table& t, std::shared_ptr<const SolidMaterial>* material,
                       std::string* source) {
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
    *source = p.lexically_normal().string();
    FoamMaterialFile foam;
    try {
      foam = ReadFoamMaterial(*source);
    } catch (const Error& e) {
      t.FailKey("material_file", e.what());
    }
    const int damage = t.Enum("damage", {"on", "off"}).value_or(0);
    if (damage == 1) foam.parameters.damage.reset();
    can_fail = foam.parameters.damage.has_value();
    *material = std::make_shared<CrushableFoam>(foam.parameters);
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
      *material = std::make_shared<LinearElastic>(modulus->si, nu, rho);
    } catch (const Error& e) {
      t.FailKey(modulus->key, e.what());
    }
    *source = "linear elastic";
  }
  return can_fail;
}

// The keys a solid table has besides its mesh's: the material's and the element settings'.
Keys WithMaterialAndElementKeys(Keys keys) {
  for (const char* k :
       {"material_file", "damage", "youngs_modulus_gpa", "youngs_modulus_mpa", "youngs_modulus_pa",
        "poisson_ratio", "density_kg_m3", "integration", "hourglass", "hourglass_stiffness",
        "hourglass_viscosity", "bulk_linear", "bulk_quadratic"})
    keys.push_back(k);
  return keys;
}

// The element settings: integration, hourglass control and bulk viscosity (AxisymQuadSettings
// or HexSettings, whose keys are the same).
template <class Settings, class Integration>
void ReadSolidSettings(Table& t, Settings& q) {
  q.integration = t.Enum("integration", {"reduced", "full"}).value_or(0) == 1
                      ? Integration::kFull
                      : Integration::kReduced;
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
          WithMaterialAndElementKeys({"name", "r_inner_mm", "r_inner_m", "r_outer_mm", "r_outer_m",
                                      "z_bottom_mm", "z_bottom_m", "height_mm", "height_m",
                                      "elements_r", "elements_z", "grading_r", "grading_z",
                                      "core_radius_mm", "core_radius_m", "elements_core"}));
  AxisymSolidSpec s;
  ReadSolidName(t, scene, s.mesh);
  ReadSolidGeometry(t, s.mesh);
  ReadSolidElements(t, tt, s.mesh);
  const bool can_fail = ReadSolidMaterial(src, t, &s.material, &s.material_source);
  ReadSolidSettings<AxisymQuadSettings, AxisymIntegration>(t, s.settings);
  // A foam with damage loses an inverted element, else an error.
  s.settings.delete_inverted = can_fail;
  t.Finish();
  return s;
}

void ReadHexQuarterCylinder(Table& t, HexCylinderSpec& s) {
  const Given<double> r = t.RequiredQuantity(kRadiusUnits, "radius");
  t.Require(r.value > 0.0 && r.si <= kMaxLength, r.key, "must be > 0 and at most 1e3 m");
  s.radius = r.si;
  ReadZRange(t, &s.z_bottom, &s.height);
  s.core_fraction = t.Number("core_fraction").value_or(s.core_fraction);
  t.Require(s.core_fraction > 0.0 && s.core_fraction < 0.7071, "core_fraction",
            "must be in (0, 0.7071) (the square core's side over the radius)");
  s.elements_around = ReadCount(t, "elements_around", 2, "elements along the quarter circle");
  t.Require(s.elements_around % 2 == 0, "elements_around",
            "must be even (the core's two sides take half each)");
  s.elements_radial = ReadCount(t, "elements_radial", 1, "elements from the core to the surface");
  s.elements_z = ReadCount(t, "elements_z", 1, "elements along z");
  s.grading_z = ReadGrading(t, "grading_z", "at the top");
  // An optional circle of nodes (a mesh line at a needle's radius).
  if (const std::optional<Given<double>> rm = t.Quantity(kRingRadiusUnits)) {
    t.Require(rm->value > 0.0 && rm->si < s.radius, rm->key,
              "must be > 0 and below the radius (a circle of nodes inside the cylinder)");
    s.ring_radius = rm->si;
    s.elements_ring = ReadCount(t, "elements_ring", 1, "elements from the core to the ring");
    s.grading_radial = ReadGrading(t, "grading_radial", "at the ring");
  } else {
    for (const char* key : {"elements_ring", "grading_radial"})
      t.Require(!t.Has(key), key, "only allowed with ring_radius_mm (a circle of nodes)");
  }
}

HexSolidSpec ReadHexSolid(const Source& src, const toml::table& tt, std::size_t index,
                          const SceneSpec& scene) {
  const std::string label = NamedLabel(tt, "solid", index);
  Table t(src, tt, label, WithMaterialAndElementKeys({"name",
                                                      "shape",
                                                      "origin_mm",
                                                      "origin_m",
                                                      "size_mm",
                                                      "size_m",
                                                      "elements_x",
                                                      "elements_y",
                                                      "elements_z",
                                                      "grading_x",
                                                      "grading_y",
                                                      "grading_z",
                                                      "small_x",
                                                      "small_y",
                                                      "small_z",
                                                      "half_width_mm",
                                                      "half_width_m",
                                                      "hole_radius_mm",
                                                      "hole_radius_m",
                                                      "z_bottom_mm",
                                                      "z_bottom_m",
                                                      "height_mm",
                                                      "height_m",
                                                      "elements_around",
                                                      "elements_radial",
                                                      "grading_radial",
                                                      "symmetry",
                                                      "r_inner_mm",
                                                      "r_inner_m",
                                                      "r_outer_mm",
                                                      "r_outer_m",
                                                      "small_at",
                                                      "radius_mm",
                                                      "radius_m",
                                                      "core_fraction",
                                                      "ring_radius_mm",
                                                      "ring_radius_m",
                                                      "elements_ring"}));
  HexSolidSpec s;
  s.name = ReadHexSolidName(t, scene);
  const int shape = t.RequiredEnum("shape", {"block", "hole_block", "tube", "quarter_cylinder"},
                                   "the mesh: a graded box, a square block with a cylindrical "
                                   "hole along z, a tube about z, or a quarter of a solid "
                                   "cylinder about z");
  if (shape == 0) {
    s.shape = HexSolidSpec::Shape::kBlock;
    s.block.name = s.name;
    ReadHexBlock(t, s.block);
  } else if (shape == 1) {
    s.shape = HexSolidSpec::Shape::kHoleBlock;
    s.hole_block.name = s.name;
    ReadHexHoleBlock(t, s.hole_block);
  } else if (shape == 2) {
    s.shape = HexSolidSpec::Shape::kTube;
    s.tube.name = s.name;
    ReadHexTube(t, s.tube);
  } else {
    s.shape = HexSolidSpec::Shape::kQuarterCylinder;
    s.cylinder.name = s.name;
    ReadHexQuarterCylinder(t, s.cylinder);
  }
  const bool can_fail = ReadSolidMaterial(src, t, &s.material, &s.material_source);
  ReadSolidSettings<HexSettings, HexIntegration>(t, s.settings);
  s.settings.delete_inverted = can_fail;
  t.Finish();  // a key of another shape is reported here
  return s;
}

}  // namespace stitchsim::scene_reader_internal
