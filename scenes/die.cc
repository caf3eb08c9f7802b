#include "scenes/die.h"

#include <cmath>

namespace stitchsim::scenes {

SceneSpec DieScene(const DieSetup& d, DieGeometry* geo) {
  const double rc = d.die_radius + d.fibre_radius;  // yarn axis on the die
  // Segment contact touches at chord midpoints: put the nodes on the circle whose chords are
  // tangent to r_c (r_p cos(dtheta/2) = r_c, dtheta = element length / r_p); node contact
  // touches at the nodes: r_p = r_c.
  double rp = rc;
  if (d.variant == ContactSpec::Variant::kSegment)
    for (int it = 0; it < 50; ++it) rp = rc / std::cos(0.5 * d.element_length / rp);
  geo->path_radius = rp;
  geo->length = d.elements * d.element_length;
  const double arc = std::hypot(rp * d.alpha, d.helix_advance);
  geo->lead_out = d.lead_out > 0.0 ? d.lead_out : 0.5 * (geo->length - arc);
  geo->lead_in = geo->length - arc - geo->lead_out;
  geo->delta = d.pull_distance > 0.0 ? d.pull_distance : d.strain * geo->length;
  geo->helix_angle = std::atan2(d.helix_advance, rp * d.alpha);

  // The wrap starts at the top of the die, (0, r_p, 0), and turns clockwise about -z: the
  // point at angle phi is (r_p sin phi, r_p cos phi, -phi/alpha advance), its unit tangent
  // (cos phi, -sin phi, -advance/(r_p alpha)) / |.|.
  const double lift = d.helix_advance / (rp * d.alpha);
  const double tn = std::sqrt(1.0 + lift * lift);
  const double ca = std::cos(d.alpha), sa = std::sin(d.alpha);
  const Vec3 t_in{1.0 / tn, 0.0, -lift / tn}, t_out{ca / tn, -sa / tn, -lift / tn};
  const Vec3 top{0.0, rp, 0.0}, wrap_end{rp * sa, rp * ca, -d.helix_advance};

  SceneSpec s;
  s.name = "die";
  s.source = "die benchmark (scenes/die.cc)";
  ChainSpec c;
  c.name = "yarn";
  c.start = {top[0] - geo->lead_in * t_in[0], top[1], top[2] - geo->lead_in * t_in[2]};
  c.elements = d.elements;
  c.material = {3e9, 1153.0, M_PI * d.fibre_radius * d.fibre_radius};
  PathSegment in, wrap, out;
  in.kind = PathSegment::Kind::kLine;
  in.to = top;
  wrap.kind = PathSegment::Kind::kArc;
  wrap.center = {0.0, 0.0, 0.0};
  wrap.axis = {0.0, 0.0, -1.0};  // clockwise seen from +z: from the top towards +x
  wrap.angle = d.alpha;
  wrap.advance = d.helix_advance;
  out.kind = PathSegment::Kind::kLine;
  for (int k = 0; k < 3; ++k) out.to[k] = wrap_end[k] + geo->lead_out * t_out[k];
  c.path = {in, wrap, out};
  s.chains.push_back(c);
  const double area = M_PI * d.fibre_radius * d.fibre_radius;
  if (d.feed_tension > 0.0) {
    // Free along the lead-in (x) and pulled back; the preload as a prestrain T / (E A).
    s.boundaries.push_back({"yarn.start", {false, true, true}});
    s.loads.push_back({"yarn.start", {-d.feed_tension, 0.0, 0.0}, {}});
    s.chains[0].prestrain = d.feed_tension / (3e9 * area);
  } else {
    s.boundaries.push_back({"yarn.start", {true, true, true}});
  }
  if (d.helix_advance == 0.0) s.boundaries.push_back({"yarn.all", {false, false, true}});
  const Amplitude ramp{d.constant_speed ? AmplitudeShape::kLinear : AmplitudeShape::kSmoothStep,
                       0.0, d.pull_time};
  for (int k = 0; k < 3; ++k)
    if (k < 2 || d.helix_advance != 0.0)
      s.prescribed.push_back({"yarn.end", k, geo->delta * t_out[k], ramp});
  RigidSpec die;
  die.name = "die";
  die.shape = RigidSpec::Shape::kCylinder;
  die.axis_start = {0.0, 0.0, 5e-3};
  die.axis_end = {0.0, 0.0, -5e-3 - std::abs(d.helix_advance)};
  die.radius = d.die_radius;
  s.rigids.push_back(die);
  ContactSpec k;
  k.chain = "yarn";
  k.rigid = "die";
  k.variant = d.variant;
  k.fibre_radius = d.fibre_radius;
  k.friction = d.mu;
  s.contacts.push_back(k);
  s.solver.duration = d.pull_time;
  return s;
}

DieSetup AlignedDieSetup(int arc_elements, int lead_elements, double alpha, double advance) {
  DieSetup d;
  d.alpha = alpha;
  d.helix_advance = advance;
  const double rc = d.die_radius + d.fibre_radius;
  double rp = rc, a = std::hypot(rc * alpha, advance) / arc_elements;
  for (int it = 0; it < 50; ++it) {  // DieScene's iteration for r_p, with a tied to it
    rp = rc / std::cos(0.5 * a / rp);
    a = std::hypot(rp * alpha, advance) / arc_elements;
  }
  d.elements = arc_elements + 2 * lead_elements;
  d.element_length = a;
  d.lead_out = lead_elements * a;
  return d;
}

}  // namespace stitchsim::scenes
