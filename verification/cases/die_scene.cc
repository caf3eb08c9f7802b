#include <cmath>

#include "verification/cases/capstan.h"

namespace stitchsim::cases {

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
  geo->lead_in = geo->lead_out = 0.5 * (geo->length - rp * d.alpha);
  geo->delta = d.strain * geo->length;

  SceneSpec s;
  s.name = "die";
  s.source = "die benchmark (verification/cases/die_scene.cc)";
  ChainSpec c;
  c.name = "yarn";
  c.start = {-geo->lead_in, rp, 0.0};
  c.elements = d.elements;
  c.material = {3e9, 1153.0, M_PI * d.fibre_radius * d.fibre_radius};
  PathSegment in, arc, out;
  in.kind = PathSegment::Kind::kLine;
  in.to = {0.0, rp, 0.0};
  arc.kind = PathSegment::Kind::kArc;
  arc.center = {0.0, 0.0, 0.0};
  arc.axis = {0.0, 0.0, -1.0};  // clockwise seen from +z: from the top towards +x
  arc.angle = d.alpha;
  const double ca = std::cos(d.alpha), sa = std::sin(d.alpha);
  out.kind = PathSegment::Kind::kLine;
  out.to = {rp * sa + geo->lead_out * ca, rp * ca - geo->lead_out * sa, 0.0};
  c.path = {in, arc, out};
  s.chains.push_back(c);
  s.boundaries.push_back({"yarn.start", {true, true, true}});
  s.boundaries.push_back({"yarn.all", {false, false, true}});
  const Amplitude ramp{AmplitudeShape::kSmoothStep, 0.0, d.pull_time};
  s.prescribed.push_back({"yarn.end", 0, geo->delta * ca, ramp});
  s.prescribed.push_back({"yarn.end", 1, -geo->delta * sa, ramp});
  RigidSpec die;
  die.name = "die";
  die.shape = RigidSpec::Shape::kCylinder;
  die.axis_start = {0.0, 0.0, -5e-3};
  die.axis_end = {0.0, 0.0, 5e-3};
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

}  // namespace stitchsim::cases
