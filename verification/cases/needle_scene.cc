#include "verification/cases/needle_scene.h"

#include <memory>
#include <string>
#include <utility>

namespace stitchsim::cases::needle_scene {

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
  foam.density *= kMassScaling;
  AxisymQuadSettings qs;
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

}  // namespace stitchsim::cases::needle_scene
