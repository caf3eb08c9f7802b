// The readers of the geometry and contact tables of a scene file: the [[chain.path]] pieces of a
// chain (walked to reject degenerate pieces), [[rigid]] and [[contact]].

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/scene.h"
#include "io/scene_reader_internal.h"
#include "io/toml_table.h"

namespace stitchsim::scene_reader_internal {

namespace {

const Units kLineToUnits = {{"line_to_mm", 1e-3}, {"line_to_m", 1.0}};
const Units kArcCenterUnits = {{"arc_center_mm", 1e-3}, {"arc_center_m", 1.0}};
const Units kArcAngleUnits = {{"arc_angle_deg", std::numbers::pi / 180.0}, {"arc_angle_rad", 1.0}};
const Units kArcAdvanceUnits = {{"arc_advance_mm", 1e-3}, {"arc_advance_m", 1.0}};
const Units kPointUnits = {{"point_mm", 1e-3}, {"point_m", 1.0}};
const Units kNormalUnits = {{"normal", 1.0}};
const Units kAxisStartUnits = {{"axis_start_mm", 1e-3}, {"axis_start_m", 1.0}};
const Units kAxisEndUnits = {{"axis_end_mm", 1e-3}, {"axis_end_m", 1.0}};
const Units kRadiusUnits = {{"radius_mm", 1e-3}, {"radius_m", 1.0}};
const Units kFibreRadiusUnits = {{"fibre_radius_mm", 1e-3}, {"fibre_radius_m", 1.0}};
const Units kTipLengthUnits = {{"tip_length_mm", 1e-3}, {"tip_length_m", 1.0}};
const Units kFilletUnits = {{"fillet_mm", 1e-3}, {"fillet_m", 1.0}};
const Units kTipRadiusUnits = {{"tip_radius_mm", 1e-3}, {"tip_radius_m", 1.0}};
const Units kTipYUnits = {{"tip_y_mm", 1e-3}, {"tip_y_m", 1.0}};
const Units kTipZUnits = {{"tip_z_mm", 1e-3}, {"tip_z_m", 1.0}};
const Units kLengthUnits = {{"length_mm", 1e-3}, {"length_m", 1.0}};

// Vector arithmetic for walking chain paths.
Vec3 Sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double Dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double Norm(const Vec3& a) { return std::sqrt(Dot(a, a)); }
Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Relative tolerance of the degeneracy checks of paths: the points walked along a path carry
// rounding errors of the arcs' rotations, so "equal" and "on the axis" mean up to this.
constexpr double kPathTolerance = 1e-12;

// a == b up to rounding.
bool Coincide(const Vec3& a, const Vec3& b) {
  return Norm(Sub(a, b)) <= kPathTolerance * std::max(Norm(a), Norm(b));
}

// A point in SI, in the unit of key (whose name ends in "_mm" or "_m"), for messages:
// "[100, 0, 0] mm".
std::string ShowPoint(const Vec3& p, const Units& units, std::string_view key) {
  double to_si = 1.0;
  for (const Unit& u : units)
    if (u.key == key) to_si = u.to_si;
  const double scale = Norm(p);
  std::ostringstream os;
  os.precision(9);
  os << "[";
  for (std::size_t i = 0; i < 3; ++i) {
    const double v = std::abs(p[i]) <= kPathTolerance * scale ? 0.0 : p[i] / to_si;
    os << (i > 0 ? ", " : "") << v;
  }
  os << "] " << key.substr(key.rfind('_') + 1);
  return os.str();
}

// p rotated by angle about the line through center along axis (right-hand rule; Rodrigues).
Vec3 Rotate(const Vec3& p, const Vec3& center, const Vec3& axis, double angle) {
  const double n = Norm(axis);
  const Vec3 k{axis[0] / n, axis[1] / n, axis[2] / n};
  const Vec3 v = Sub(p, center);
  const Vec3 kv = Cross(k, v);
  const double c = std::cos(angle), s = std::sin(angle), kd = Dot(k, v) * (1.0 - c);
  Vec3 out{};
  for (std::size_t i = 0; i < 3; ++i) out[i] = center[i] + v[i] * c + kv[i] * s + k[i] * kd;
  return out;
}

}  // namespace

std::vector<PathSegment> ReadPath(const Source& src, const Table& chain, const toml::node& path,
                                  const std::string& chain_label, const Given<Vec3>& start) {
  const toml::array* pieces = path.as_array();
  const std::string written = "an array of tables, written [[chain.path]] after its [[chain]]";
  if (path.is_table())
    chain.Fail("key 'path' is a table, written [chain.path]: must be " + written);
  if (pieces == nullptr) chain.WrongType("path", path, written);
  chain.Require(!pieces->empty(), "path",
                "must be a non-empty path of [[chain.path]] pieces (or give " +
                    Alternatives(kEndUnits) + " for a straight chain)");
  if (!pieces->is_array_of_tables()) chain.WrongType("path", path, written);

  const Keys line_keys = {"line_to_mm", "line_to_m"};
  const Keys arc_keys = {"arc_center_mm", "arc_center_m",   "arc_axis",     "arc_angle_deg",
                         "arc_angle_rad", "arc_advance_mm", "arc_advance_m"};
  const std::string kinds = "a path piece is either a line, with " + Alternatives(kLineToUnits) +
                            ", or an arc, with " + Alternatives(kArcCenterUnits) +
                            ", 'arc_axis' and " + Alternatives(kArcAngleUnits);
  std::vector<PathSegment> out;
  Vec3 p = start.si;  // the current point
  for (std::size_t i = 0; i < pieces->size(); ++i) {
    const std::string piece = "[[chain.path]] #" + std::to_string(i + 1);
    Keys allowed = line_keys;
    allowed.insert(allowed.end(), arc_keys.begin(), arc_keys.end());
    Table t(src, *(*pieces)[i].as_table(), chain_label + ": " + piece, allowed);
    const auto first_of = [&t](const Keys& keys) -> std::optional<std::string_view> {
      for (std::string_view k : keys)
        if (t.Has(k)) return k;
      return std::nullopt;
    };
    const std::optional<std::string_view> line = first_of(line_keys);
    const std::optional<std::string_view> arc = first_of(arc_keys);
    if (line && arc)
      t.FailKey(*arc, "not allowed together with '" + Str(*line) + "' = " + t.Shown(*line, "") +
                          ": " + kinds + ", not both");
    if (!line && !arc) t.Fail("missing keys: " + kinds);
    const std::string here =
        i == 0 ? "the chain start '" + Str(start.key) + "' = " + chain.Shown(start.key, "")
               : "the end of [[chain.path]] #" + std::to_string(i);

    PathSegment s;
    if (line) {
      s.kind = PathSegment::Kind::kLine;
      const Given<Vec3> to = t.RequiredVectorQuantity(kLineToUnits, "end point of the line");
      RequirePoint(t, to, "end point of the line");
      s.to = to.si;
      t.Require(!Coincide(s.to, p), to.key,
                "zero-length line: it ends where it starts, at " +
                    ShowPoint(p, kLineToUnits, to.key) + " (" + here +
                    "); a line must have length > 0");
      p = s.to;
    } else {
      s.kind = PathSegment::Kind::kArc;
      const Given<Vec3> center =
          t.RequiredVectorQuantity(kArcCenterUnits, "a point on the axis of the arc");
      RequirePoint(t, center, "a point on the axis of the arc");
      s.center = center.si;
      const std::optional<Vec3> axis = t.Vector("arc_axis");
      if (!axis)
        t.Fail("missing key 'arc_axis' (direction of the axis of the arc, [x, y, z], non-zero)");
      RequireDirection(t, "arc_axis", *axis, "direction of the axis of the arc");
      s.axis = *axis;
      const Given<double> angle = t.RequiredQuantity(
          kArcAngleUnits, "angle of the arc, > 0, right-hand rule about 'arc_axis'");
      const bool degrees = angle.key == "arc_angle_deg";
      t.Require(angle.value > 0.0 && angle.value <= (degrees ? 3600.0 : 20.0 * std::numbers::pi),
                angle.key,
                degrees ? "must be > 0 and <= 3600 (angle of the arc [deg], at most 10 turns)"
                        : "must be > 0 and <= 20 pi = 62.83185307 (angle of the arc [rad], at "
                          "most 10 turns)");
      s.angle = angle.si;
      const Vec3 d = Sub(p, s.center);
      const double radius = Norm(Cross(d, s.axis)) / Norm(s.axis);
      t.Require(radius > kPathTolerance * Norm(d), center.key,
                "zero radius: the arc starts at " + ShowPoint(p, kArcCenterUnits, center.key) +
                    " (" + here + "), which lies on its axis, the line through '" +
                    Str(center.key) + "' along 'arc_axis' = " + t.Shown("arc_axis", "") +
                    "; the distance of the start of the arc from its axis must be > 0");
      p = Rotate(p, s.center, s.axis, s.angle);
      // Optional axial advance over the arc: a helix.
      if (const std::optional<Given<double>> adv = t.Quantity(kArcAdvanceUnits)) {
        t.Require(std::abs(adv->si) <= kMaxLength, adv->key,
                  "must be in -1e3 .. 1e3 m (advance along the axis over the arc: a helix)");
        s.advance = adv->si;
        for (int d = 0; d < 3; ++d) p[d] += s.advance * s.axis[d] / Norm(s.axis);
      }
    }
    t.Finish();
    out.push_back(s);
  }
  return out;
}

namespace {

// The rigid's name: valid and not that of a previous rigid.
std::string ReadRigidName(Table& t, const std::vector<RigidSpec>& previous) {
  std::string name = t.RequiredString("name", "rigid surface name of letters, digits and '_'");
  t.Require(IsChainName(name), "name",
            "must be a non-empty name of letters, digits and '_' ([A-Za-z0-9_]+)");
  for (std::size_t i = 0; i < previous.size(); ++i)
    t.Require(previous[i].name != name, "name",
              "duplicate rigid name (also " + Label("rigid", i) + "); rigid names must be unique");
  return name;
}

// A needle (shape = "needle"): its tip, radius, fillet, apex radius, height and length.
void ReadNeedle(Table& t, RigidSpec& r) {
  r.shape = RigidSpec::Shape::kNeedle;
  const std::string reason = "not a key of a needle (shape = \"needle\")";
  t.Forbid(kPointUnits, reason);
  t.Forbid(kNormalUnits, reason);
  t.Forbid(kAxisStartUnits, reason);
  t.Forbid(kAxisEndUnits, reason);
  NeedleProfile& n = r.needle;
  const int tip = t.RequiredEnum("tip", {"blunt", "cone", "ogive"}, "the needle's tip");
  n.tip = tip == 0 ? NeedleProfile::Tip::kBlunt
                   : (tip == 1 ? NeedleProfile::Tip::kCone : NeedleProfile::Tip::kOgive);
  const Given<double> radius = t.RequiredQuantity(kRadiusUnits, "radius of the needle's body");
  t.Require(radius.value > 0.0 && radius.si <= 10.0, radius.key,
            "must be > 0 and at most 10 m (radius of the needle's body)");
  n.radius = radius.si;
  if (tip != 0) {
    const Given<double> l = t.RequiredQuantity(kTipLengthUnits, "length of the sharp tip");
    t.Require(l.value > 0.0 && l.si <= kMaxLength, l.key,
              "must be > 0 and at most 1e3 m (length of the sharp tip, apex to body)");
    n.tip_length = l.si;
  } else {
    t.Forbid(kTipLengthUnits, "a blunt needle has no tip length");
    t.Forbid(kTipRadiusUnits, "a blunt needle has no apex (its face's edge has fillet_mm)");
  }
  if (const std::optional<Given<double>> f = t.Quantity(kFilletUnits)) {
    t.Require(f->value > 0.0 && f->si <= 10.0, f->key,
              "must be > 0 and at most 10 m (radius of the fillet; omit it for the default)");
    n.fillet = f->si;
  }
  if (const std::optional<Given<double>> f = t.Quantity(kTipRadiusUnits)) {
    t.Require(f->value > 0.0 && f->si <= 10.0, f->key,
              "must be > 0 and at most 10 m (radius of the rounded apex; omit it for the "
              "default R / 30)");
    n.tip_radius = f->si;
  }
  // The axis of revolution: y (the axisymmetric solids' axis) or z (3D solids about z).
  const bool along_z = t.Enum("axis", {"y", "z"}).value_or(0) == 1;
  n.axis = along_z ? NeedleProfile::Axis::kZ : NeedleProfile::Axis::kY;
  t.Forbid(along_z ? kTipYUnits : kTipZUnits,
           along_z ? "the needle's axis is z: its lowest point is tip_z_mm"
                   : "the needle's axis is y (axis = \"z\" for one along z): its lowest point is "
                     "tip_y_mm");
  const std::string c = along_z ? "z" : "y";
  const Given<double> tip_y = t.RequiredQuantity(
      along_z ? kTipZUnits : kTipYUnits, "height " + c + " of the needle's lowest point at t = 0");
  t.Require(std::abs(tip_y.si) <= kMaxCoordinate, tip_y.key,
            "must be in -1e3 .. 1e3 m (height " + c + " of the needle's lowest point at t = 0)");
  n.tip_y = tip_y.si;
  const Given<double> len = t.RequiredQuantity(kLengthUnits, "length of the needle from its tip");
  t.Require(len.value > 0.0 && len.si <= kMaxLength, len.key,
            "must be > 0 and at most 1e3 m (length of the needle from its tip)");
  n.length = len.si;
}

// A plane (shape = "plane"): a point of it and its normal.
void ReadPlane(Table& t, RigidSpec& r) {
  r.shape = RigidSpec::Shape::kPlane;
  const std::string reason =
      "only allowed with shape = \"cylinder\" or \"needle\" (shape = \"plane\": a plane "
      "has " +
      Alternatives(kPointUnits) + " and 'normal')";
  t.Forbid(kAxisStartUnits, reason);
  t.Forbid(kAxisEndUnits, reason);
  t.Forbid(kRadiusUnits, reason);
  const Given<Vec3> point = t.RequiredVectorQuantity(kPointUnits, "a point of the plane");
  RequirePoint(t, point, "a point of the plane");
  r.point = point.si;
  const std::optional<Vec3> normal = t.Vector("normal");
  if (!normal)
    t.Fail(
        "missing key 'normal' (normal of the plane, pointing to the free side, [x, y, z], "
        "non-zero)");
  RequireDirection(t, "normal", *normal, "normal of the plane, pointing to the free side");
  r.normal = *normal;
}

// A cylinder (shape = "cylinder"): the end points of its axis and its radius.
void ReadCylinder(Table& t, RigidSpec& r) {
  r.shape = RigidSpec::Shape::kCylinder;
  const std::string reason =
      "only allowed with shape = \"plane\" (shape = \"cylinder\": a cylinder has " +
      Alternatives(kAxisStartUnits) + ", " + Alternatives(kAxisEndUnits) + " and " +
      Alternatives(kRadiusUnits) + ")";
  t.Forbid(kPointUnits, reason);
  t.Forbid(kNormalUnits, reason);
  const Given<Vec3> axis_start =
      t.RequiredVectorQuantity(kAxisStartUnits, "start point of the axis");
  RequirePoint(t, axis_start, "start point of the axis");
  r.axis_start = axis_start.si;
  const Given<Vec3> axis_end = t.RequiredVectorQuantity(
      kAxisEndUnits, "end point of the axis; equal to its start for a sphere");
  RequirePoint(t, axis_end, "end point of the axis");
  r.axis_end = axis_end.si;
  const Given<double> radius = t.RequiredQuantity(kRadiusUnits, "radius of the cylinder");
  t.Require(radius.value > 0.0 && radius.si <= 10.0, radius.key,
            "must be > 0 and at most 10 m (radius of the cylinder)");
  r.radius = radius.si;
}

// The shape and its keys (the needle's keys refused on the others).
void ReadRigidShape(Table& t, RigidSpec& r) {
  const Keys shapes = {"plane", "cylinder", "needle"};
  const int shape = t.RequiredEnum("shape", shapes, "kind of rigid surface");
  if (shape != 2) {
    const std::string reason = "only allowed with shape = \"needle\"";
    for (const Units* u : {&kTipLengthUnits, &kFilletUnits, &kTipRadiusUnits, &kTipYUnits,
                           &kTipZUnits, &kLengthUnits})
      t.Forbid(*u, reason);
    if (t.Has("tip")) t.FailKey("tip", reason);
    if (t.Has("axis")) t.FailKey("axis", reason + " (a cylinder's axis is axis_start, axis_end)");
  }
  if (shape == 2)
    ReadNeedle(t, r);
  else if (shape == 0)
    ReadPlane(t, r);
  else
    ReadCylinder(t, r);
}

// A constant-speed motion at velocity v with a smooth start over ramp_s (a needle).
void ReadSpeedRamp(Table& t, const Vec3& v, RigidSpec& r) {
  const std::string reason =
      "not with 'velocity_m_s' (a constant-speed motion has velocity_m_s and ramp_s only)";
  t.Forbid(kDisplacementUnits, reason);
  for (std::string_view key : {"amplitude", "start_s", "end_s"})
    if (t.Has(key)) t.FailKey(key, reason);
  const double ramp = t.RequiredNumber("ramp_s", "duration of the smooth start to the speed [s]");
  t.Require(ramp > 0.0 && ramp <= kMaxTime, "ramp_s",
            "must be > 0 and at most 1e6 s (duration of the smooth start [s])");
  t.Require(Norm(v) > 0.0, "velocity_m_s", "must be non-zero ([vx, vy, vz] in m/s)");
  RequireMagnitude(t, "velocity_m_s", v, kMaxSpeed,
                   "|v| must be in (0, 1e4] m/s (constant speed of the rigid surface)");
  for (int d = 0; d < 3; ++d) r.displacement[d] = 0.5 * v[d] * ramp;
  r.amplitude = {AmplitudeShape::kSpeedRamp, 0.0, ramp};
}

// A motion as for [[prescribed]]: u(t) = displacement * a(t), or none.
void ReadPrescribedMotion(Table& t, RigidSpec& r) {
  if (t.Has("ramp_s")) t.FailKey("ramp_s", "only allowed with 'velocity_m_s'");
  const std::optional<Given<Vec3>> displacement = t.VectorQuantity(kDisplacementUnits);
  if (displacement) {
    RequireMagnitude(t, displacement->key, displacement->si, kMaxLength,
                     "|u| must be in 0 .. 1e3 m (final displacement of the rigid surface)");
    r.displacement = displacement->si;
  }
  const Keys amplitudes = {"linear", "smooth_step"};
  std::optional<int> amplitude;
  if (displacement && Norm(displacement->si) > 0.0)
    amplitude = t.RequiredEnum("amplitude", amplitudes,
                               "time history of the displacement of the rigid surface, required "
                               "with a non-zero '" +
                                   Str(displacement->key) + "'");
  else
    amplitude = t.Enum("amplitude", amplitudes);
  if (amplitude) {
    r.amplitude.shape = *amplitude == 0 ? AmplitudeShape::kLinear : AmplitudeShape::kSmoothStep;
    ReadTimeWindow(t, true, Str(amplitudes[*amplitude]), &r.amplitude);
  } else {
    for (std::string_view key : {"start_s", "end_s"})
      if (t.Has(key))
        t.FailKey(key,
                  "only allowed with key 'amplitude' (the time window of the motion given by " +
                      Alternatives(kDisplacementUnits) + ")");
  }
}

// samples_per_segment (capsule samples per yarn segment), 1 .. 64, `fallback` when absent;
// `note` ends the message.
int ReadSamplesPerSegment(Table& t, int fallback, const std::string& note) {
  const int q = t.Integer("samples_per_segment").value_or(fallback);
  t.Require(q >= 1 && q <= 64, "samples_per_segment",
            "must be an integer 1 .. 64 (capsule samples per yarn segment; " + note + ")");
  return q;
}

}  // namespace

RigidSpec ReadRigid(const Source& src, const toml::table& tt, std::size_t index,
                    const std::vector<RigidSpec>& previous) {
  Table t(src, tt, NamedLabel(tt, "rigid", index),
          {"name",          "shape",           "point_mm",       "point_m",
           "normal",        "axis_start_mm",   "axis_start_m",   "axis_end_mm",
           "axis_end_m",    "radius_mm",       "radius_m",       "tip",
           "tip_length_mm", "tip_length_m",    "fillet_mm",      "fillet_m",
           "tip_radius_mm", "tip_radius_m",    "tip_y_mm",       "tip_y_m",
           "tip_z_mm",      "tip_z_m",         "axis",           "length_mm",
           "length_m",      "displacement_mm", "displacement_m", "amplitude",
           "start_s",       "end_s",           "velocity_m_s",   "ramp_s"});
  RigidSpec r;
  r.name = ReadRigidName(t, previous);
  ReadRigidShape(t, r);
  if (const std::optional<Vec3> v = t.Vector("velocity_m_s"))
    ReadSpeedRamp(t, *v, r);
  else
    ReadPrescribedMotion(t, r);
  t.Finish();
  return r;
}

// The keys of the contact law shared by [[contact]] and [[fibre_contact]]; the pointed-to
// values hold the defaults on entry.
void ReadContactLaw(Table& t, double* friction, double* penalty_factor, double* stick_factor,
                    double* damping_ratio) {
  *friction = t.Number("friction").value_or(*friction);
  t.Require(*friction >= 0.0 && *friction <= 10.0, "friction",
            "must be in 0 .. 10 (Coulomb friction coefficient)");
  *penalty_factor = t.Number("penalty_factor").value_or(*penalty_factor);
  t.Require(*penalty_factor > 0.0 && *penalty_factor <= 1e6, "penalty_factor",
            "must be in (0, 1e6] (normal penalty stiffness = penalty_factor * max E A / L0)");
  *stick_factor = t.Number("stick_factor").value_or(*stick_factor);
  t.Require(*stick_factor > 0.0 && *stick_factor <= 1e6, "stick_factor",
            "must be in (0, 1e6] (tangential stick stiffness = stick_factor * normal penalty "
            "stiffness)");
  *damping_ratio = t.Number("damping_ratio").value_or(*damping_ratio);
  t.Require(*damping_ratio >= 0.0 && *damping_ratio < 1.0, "damping_ratio",
            "must be >= 0 and < 1 (normal contact damping as a fraction of critical)");
}

ContactSpec ReadContact(const Source& src, const toml::table& tt, std::size_t index,
                        const SceneSpec& scene) {
  Table t(src, tt, Label("contact", index),
          {"chain", "node_set", "rigid", "variant", "fibre_radius_mm", "fibre_radius_m", "friction",
           "penalty_factor", "stick_factor", "damping_ratio", "samples_per_segment"});
  ContactSpec c;
  if (const std::optional<std::string> set = t.String("node_set")) {
    // A solid's node set against a rigid surface (core/contact/solid.h).
    if (t.Has("chain")) t.FailKey("chain", "give either 'chain' (a yarn) or 'node_set' (a solid)");
    const std::string reason = "a yarn contact key; 'node_set' contact is node-to-surface";
    for (std::string_view key : {"variant", "samples_per_segment"})
      if (t.Has(key)) t.FailKey(key, reason);
    t.Forbid(kFibreRadiusUnits, reason);
    c.node_set = *set;
    c.rigid = t.RequiredString("rigid", "name of the [[rigid]] surface the nodes touch");
    Keys rigids;
    for (const RigidSpec& s : scene.rigids) rigids.push_back(s.name);
    RequireDefined(t, "rigid", c.rigid, rigids, "rigid");
    c.penalty_factor = 0.1;  // k = 0.1 m omega^2: the node's share of the stable increment 0.9
    ReadContactLaw(t, &c.friction, &c.penalty_factor, &c.stick_factor, &c.damping_ratio);
    t.Finish();
    return c;
  }
  c.chain = t.RequiredString("chain", "name of the [[chain]] in contact (or 'node_set')");
  Keys chains;
  for (const ChainSpec& s : scene.chains) chains.push_back(s.name);
  RequireDefined(t, "chain", c.chain, chains, "chain");
  c.rigid = t.RequiredString("rigid", "name of the [[rigid]] surface the chain touches");
  Keys rigids;
  for (const RigidSpec& s : scene.rigids) rigids.push_back(s.name);
  RequireDefined(t, "rigid", c.rigid, rigids, "rigid");
  for (std::size_t i = 0; i < scene.contacts.size(); ++i)
    t.Require(scene.contacts[i].chain != c.chain || scene.contacts[i].rigid != c.rigid, "rigid",
              "duplicate contact: " + Label("contact", i) + " is also between chain \"" + c.chain +
                  "\" and rigid \"" + c.rigid +
                  "\"; each (chain, rigid) pair may have one [[contact]] only");

  const Keys variants = {"segment", "node"};
  c.variant = t.Enum("variant", variants).value_or(0) == 0 ? ContactSpec::Variant::kSegment
                                                           : ContactSpec::Variant::kNode;
  const Given<double> radius = t.RequiredQuantity(kFibreRadiusUnits, "radius of the fibre");
  t.Require(radius.value > 0.0 && radius.si <= 0.1, radius.key,
            "must be > 0 and at most 0.1 m (radius of the fibre)");
  c.fibre_radius = radius.si;
  ReadContactLaw(t, &c.friction, &c.penalty_factor, &c.stick_factor, &c.damping_ratio);
  c.samples_per_segment = ReadSamplesPerSegment(t, c.samples_per_segment, "variant \"segment\"");
  t.Finish();
  return c;
}

FibreContactSpec ReadFibreContact(const Source& src, const toml::table& tt, std::size_t index,
                                  const SceneSpec& scene) {
  Table t(src, tt, Label("fibre_contact", index),
          {"chains", "fibre_radius_mm", "fibre_radius_m", "friction", "penalty_factor",
           "stick_factor", "damping_ratio"});
  FibreContactSpec c;
  const std::optional<std::vector<std::string>> chains = t.StringArray("chains");
  if (!chains)
    t.Fail("missing key 'chains' (names of the [[chain]] fibres in contact with each other)");
  t.Require(!chains->empty(), "chains", "must name at least one [[chain]]");
  Keys defined;
  for (const ChainSpec& s : scene.chains) defined.push_back(s.name);
  for (const std::string& name : *chains) RequireDefined(t, "chains", name, defined, "chain");
  c.chains = *chains;
  const Given<double> radius = t.RequiredQuantity(kFibreRadiusUnits, "radius of the fibres");
  t.Require(radius.value > 0.0 && radius.si <= 0.1, radius.key,
            "must be > 0 and at most 0.1 m (radius of the fibres)");
  c.fibre_radius = radius.si;
  ReadContactLaw(t, &c.friction, &c.penalty_factor, &c.stick_factor, &c.damping_ratio);
  t.Finish();
  return c;
}

SurfaceContactSpec ReadSurfaceContact(const Source& src, const toml::table& tt, std::size_t index,
                                      const SceneSpec& scene) {
  Table t(src, tt, Label("surface_contact", index),
          {"chains", "solid", "yarn_radius_mm", "yarn_radius_m", "friction", "penalty_factor",
           "stick_factor", "damping_ratio", "samples_per_segment", "passes"});
  SurfaceContactSpec c;
  const std::optional<std::vector<std::string>> chains = t.StringArray("chains");
  if (!chains) t.Fail("missing key 'chains' (names of the [[chain]]s that touch the solid)");
  t.Require(!chains->empty(), "chains", "must name at least one [[chain]]");
  Keys defined;
  for (const ChainSpec& s : scene.chains) defined.push_back(s.name);
  for (const std::string& name : *chains) RequireDefined(t, "chains", name, defined, "chain");
  c.chains = *chains;
  c.solid = t.RequiredString("solid", "name of the [[solid]] whose boundary the yarn touches");
  Keys solids;
  for (const HexSolidSpec& s : scene.hex_solids) solids.push_back(s.name);
  RequireDefined(t, "solid", c.solid, solids, "solid");
  const Units radius_units = {{"yarn_radius_mm", 1e-3}, {"yarn_radius_m", 1.0}};
  const Given<double> radius = t.RequiredQuantity(radius_units, "radius of the yarn");
  t.Require(radius.value >= 0.0 && radius.si <= 0.1, radius.key,
            "must be >= 0 and at most 0.1 m (radius of the yarn)");
  c.yarn_radius = radius.si;
  ReadContactLaw(t, &c.friction, &c.penalty_factor, &c.stick_factor, &c.damping_ratio);
  c.samples_per_segment = ReadSamplesPerSegment(t, c.samples_per_segment, "1: the nodes only");
  const Keys passes = {"yarn", "surface", "both"};
  c.passes = static_cast<SurfaceContactSpec::Passes>(t.Enum("passes", passes).value_or(0));
  t.Finish();
  return c;
}

BundleSpec ReadBundle(const Source& src, const toml::table& tt, std::size_t index,
                      const SceneSpec& scene) {
  Table t(
      src, tt, Label("bundle", index),
      {"chain", "fibres", "fibre_radius_mm", "fibre_radius_m", "spacing", "packing", "reference"});
  BundleSpec b;
  b.chain = t.RequiredString("chain", "name of the [[chain]] the bundle replaces");
  Keys chains;
  for (const ChainSpec& s : scene.chains) chains.push_back(s.name);
  RequireDefined(t, "chain", b.chain, chains, "chain");
  for (std::size_t i = 0; i < scene.bundles.size(); ++i)
    t.Require(scene.bundles[i].chain != b.chain, "chain",
              "duplicate bundle: " + Label("bundle", i) + " also replaces chain \"" + b.chain +
                  "\"; a chain may be one [[bundle]] only");
  b.fibres = t.RequiredInteger("fibres", "number of fibres: 1, 7, 19 or 37");
  t.Require(b.fibres == 1 || b.fibres == 7 || b.fibres == 19 || b.fibres == 37, "fibres",
            "must be 1, 7, 19 or 37 (a hexagon of 0 .. 3 rings)");
  const Given<double> radius = t.RequiredQuantity(kFibreRadiusUnits, "radius of each fibre");
  t.Require(radius.value > 0.0 && radius.si <= 0.1, radius.key,
            "must be > 0 and at most 0.1 m (radius of each fibre)");
  b.fibre_radius = radius.si;
  b.spacing = t.Number("spacing").value_or(b.spacing);
  t.Require(b.spacing >= 1.0 && b.spacing <= 10.0, "spacing",
            "must be in 1 .. 10 (centre distance over fibre diameter: 1 touching, closed packing; "
            "more is open packing; beyond 10 diameters apart the fibres are no bundle)");
  b.columns = t.Enum("packing", {"rows", "columns"}).value_or(0) == 1;
  b.reference = t.Enum("reference", {"centre", "inner"}).value_or(0) == 1
                    ? BundleSpec::Reference::kInner
                    : BundleSpec::Reference::kCentre;
  t.Finish();
  return b;
}

}  // namespace stitchsim::scene_reader_internal
