#include "scenes/needle.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>

namespace stitchsim::scenes::needle {

SplitContact::SplitContact(const Model& m, const std::string& set,
                           std::shared_ptr<const NeedleSurface> s,
                           const SolidNodeContact::Settings& cs)
    : inner_(m, set, s, cs), needle_(std::move(s)), mu_(cs.friction) {
  f0_.resize(2 * inner_.nodes().size());
}

double SplitContact::AddForces(double t, Model& m) {
  const std::vector<int>& nodes = inner_.nodes();
  const std::size_t n = nodes.size();
  for (std::size_t j = 0; j < n; ++j) {
    f0_[2 * j] = m.nodes.f[0][nodes[j]];
    f0_[2 * j + 1] = m.nodes.f[1][nodes[j]];
  }
  const double stored = inner_.AddForces(t, m);
  const RigidSurface::Vec off = needle_->Offset(t);
  split_ = {};
  body_.clear();
  for (std::size_t j = 0; j < n; ++j) {
    const int i = nodes[j];
    const double fx = m.nodes.f[0][i] - f0_[2 * j], fy = m.nodes.f[1][i] - f0_[2 * j + 1];
    if (fx == 0.0 && fy == 0.0) continue;
    RigidSurface::Vec nrm;
    const double y = m.nodes.Position(i, 1);
    needle_->Distance({m.nodes.Position(i, 0) - off[0], y - off[1], -off[2]}, &nrm);
    const double fn = fx * nrm[0] + fy * nrm[1];
    const double ty = fy - fn * nrm[1];
    if (nrm[1] == 0.0) {
      split_.body_normal += fn;
      split_.body_friction_y -= fy;
      ++split_.body_nodes;
      // Sliding against the needle's motion: the friction on the node points down.
      if (std::abs(fy) >= (1.0 - 1e-13) * mu_ * fn && fy < 0.0) ++split_.body_sliding;
      body_.push_back({y, fn, -fy});
    } else {
      split_.tip_friction_y -= ty;
    }
  }
  std::sort(body_.begin(), body_.end(),
            [](const BodyNode& a, const BodyNode& b) { return a.y < b.y; });
  return stored;
}

namespace {

// The mean of one field of the body nodes in [y_lo, y_hi] per unit body area (BodyPressure).
double BodyMean(const std::vector<SplitContact::BodyNode>& nodes,
                double SplitContact::BodyNode::*field, double radius, double y_lo, double y_hi) {
  double force = 0.0, length = 0.0;
  const std::size_t n = nodes.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double y = nodes[k].y;
    if (y < y_lo || y > y_hi) continue;
    const double below = k > 0 ? 0.5 * (y - nodes[k - 1].y) : 0.0;
    const double above = k + 1 < n ? 0.5 * (nodes[k + 1].y - y) : 0.0;
    force += nodes[k].*field;
    length += below + above;
  }
  return length > 0.0 ? force / (2.0 * M_PI * radius * length) : 0.0;
}

}  // namespace

double BodyPressure(const std::vector<SplitContact::BodyNode>& nodes, double radius, double y_lo,
                    double y_hi) {
  return BodyMean(nodes, &SplitContact::BodyNode::f_n, radius, y_lo, y_hi);
}

double BodyFrictionTraction(const std::vector<SplitContact::BodyNode>& nodes, double radius,
                            double y_lo, double y_hi) {
  return BodyMean(nodes, &SplitContact::BodyNode::f_t, radius, y_lo, y_hi);
}

AxisymMeshSpec Disc(double height, int nz, double grading_z, int elements_r) {
  AxisymMeshSpec s;
  s.name = "disc";
  s.r_outer = 7.5e-3;
  s.height = height;
  s.elements_r = elements_r;
  s.elements_z = nz;
  s.grading_r = 4.0;
  s.grading_z = grading_z;
  return s;
}

NeedleSetup Blunt() {
  NeedleSetup blunt;
  blunt.profile.tip = NeedleProfile::Tip::kBlunt;
  blunt.profile.radius = kRadius;
  blunt.profile.fillet = kBluntFillet;
  blunt.profile.length = 20e-3;
  blunt.mesh = Disc(8e-3, 40, 2.0);
  blunt.d_end = 4.2e-3;
  return blunt;
}

Scene Build(const CrushableFoamParameters& foam_in, const NeedleSetup& c, double speed, Model& m,
            const ContactFactory& make_contact) {
  CrushableFoamParameters foam = foam_in;
  foam.density *= c.mass_scaling;
  AxisymQuadSettings qs = c.element;
  qs.delete_inverted = foam.damage.has_value();
  const AxisymMeshSpec& spec = c.mesh;
  AddAxisymMesh(m, spec, std::make_shared<CrushableFoam>(foam), qs);
  m.Fix(spec.name + ".outer", 0);
  m.Fix(spec.name + ".outer", 1);
  m.Fix(spec.name + ".bottom", 1);
  Scene s;
  s.top = spec.z_bottom + spec.height;
  NeedleProfile p = c.profile;
  p.tip_y = s.top + kGap;
  s.ramp_time = kRampTime * (kSpeed / speed);  // exactly kRampTime at kSpeed
  s.start = 0.5 * speed * s.ramp_time;         // kSpeedRamp: speed 2 D / t_s after the start
  auto needle =
      std::make_shared<NeedleSurface>("needle", p, RigidSurface::Vec{0.0, -s.start, 0.0},
                                      Amplitude{AmplitudeShape::kSpeedRamp, 0.0, s.ramp_time});
  s.lead_y = p.tip == NeedleProfile::Tip::kBlunt ? needle->y_low() : needle->apex_y();
  s.needle = needle;
  SolidNodeContact::Settings cs;
  cs.friction = kMu;
  const std::string set = spec.name + ".all";
  if (make_contact)
    m.contributors.push_back(make_contact(m, set, needle, cs));
  else
    m.contributors.push_back(std::make_unique<SolidNodeContact>(m, set, needle, cs));
  m.AssembleMass();
  s.duration = s.TimeAt(c.d_end);
  return s;
}

}  // namespace stitchsim::scenes::needle
