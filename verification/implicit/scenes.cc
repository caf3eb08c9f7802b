#include "verification/implicit/scenes.h"

#include <cmath>
#include <string>

#include "core/base/error.h"
#include "verification/support/common.h"

namespace stitchsim::implicit {

SceneSpec PointLoadedStringScene(const PointLoadedString& setup) {
  if (setup.elements < 2 || setup.elements % 2 != 0)
    throw Error("point-loaded string: elements = " + std::to_string(setup.elements) +
                "; allowed: an even number >= 2");
  SceneSpec s = cases::LoadDataScene("string_table_5_5.toml");
  s.initial.clear();
  s.chains.at(0).elements = setup.elements;
  s.chains.at(0).prestrain = setup.prestrain;
  LoadSpec load;
  load.node_set = "yarn." + std::to_string(setup.elements / 2);
  load.force = {0.0, -setup.load, 0.0};
  load.amplitude = {AmplitudeShape::kLinear, 0.0, 1.0};
  s.loads.push_back(load);
  return s;
}

double PointLoadedStringDeflection(double a, double a0, double ea, double load) {
  auto lhs = [&](double d) {
    const double l = std::hypot(a, d);
    return 2.0 * ea * (l / a0 - 1.0) * d / l;
  };
  double lo = 0.0, hi = a;
  while (lhs(hi) < load) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-16 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (lhs(mid) < load ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SceneSpec HangingCordScene(const HangingCord& c) {
  SceneSpec s;
  s.name = "hanging_cord";
  s.source = "elastic catenary (verification/implicit/scenes.cc)";
  ChainSpec chain;
  chain.name = "cord";
  const double meshed = c.length * (1.0 + c.prestrain);
  chain.start = {0.0, 0.0, 0.0};
  chain.end = {meshed, 0.0, 0.0};
  chain.elements = c.elements;
  chain.material = {c.youngs_modulus, c.density, c.area};
  chain.prestrain = c.prestrain;
  s.chains.push_back(chain);
  s.boundaries.push_back({"cord.start", {true, true, true}});
  s.boundaries.push_back({"cord.end", {false, true, false}});
  const Amplitude ramp{AmplitudeShape::kLinear, 0.0, 1.0};
  s.prescribed.push_back({"cord.end", 0, c.span - meshed, ramp});
  s.prescribed.push_back({"cord.end", 2, c.height, ramp});
  s.gravity = {0.0, 0.0, -9.81};
  return s;
}

SceneSpec FrictionSpringMassScene(const FrictionSpringMass& c) {
  if (!(c.peak_factor > 2.0 && c.peak_factor < 4.0))
    throw Error("friction spring-mass: peak_factor = " + ShowNumber(c.peak_factor) +
                "; allowed: (2, 4) (slip on loading, none on unloading)");
  SceneSpec s;
  s.name = "friction_spring_mass";
  s.source = "spring-mass with friction (verification/implicit/scenes.cc)";
  ChainSpec chain;
  chain.name = "spring";
  chain.end = {c.length, 0.0, 0.0};
  chain.elements = 1;
  const double area = 1e-6;  // [m^2]
  chain.material = {c.stiffness * c.length / area, 2.0 * c.mass / (area * c.length), area};
  s.chains.push_back(chain);
  s.boundaries.push_back({"spring.start", {true, true, true}});
  s.boundaries.push_back({"spring.end", {false, true, true}});
  RigidSpec plane;
  plane.name = "plane";
  plane.shape = RigidSpec::Shape::kPlane;
  plane.point = {0.0, -c.fibre_radius, 0.0};
  plane.normal = {0.0, 1.0, 0.0};
  plane.displacement = {0.0, c.normal / c.stiffness, 0.0};  // k_n = E A / L (penalty 1)
  plane.amplitude = {AmplitudeShape::kSmoothStep, 0.0, 1.0};
  s.rigids.push_back(plane);
  ContactSpec k;
  k.chain = "spring";
  k.rigid = "plane";
  k.variant = ContactSpec::Variant::kNode;
  k.fibre_radius = c.fibre_radius;
  k.friction = c.mu;
  s.contacts.push_back(k);
  const double peak = c.peak_factor * c.mu * c.normal;
  s.loads.push_back({"spring.end", {peak, 0.0, 0.0}, {AmplitudeShape::kSmoothStep, 1.0, 2.0}});
  s.loads.push_back({"spring.end", {-peak, 0.0, 0.0}, {AmplitudeShape::kSmoothStep, 2.0, 3.0}});
  s.solver.duration = 3.0;
  return s;
}

FrictionSpringMassState FrictionSpringMassOracle(const FrictionSpringMass& c, double t) {
  const double fs = c.mu * c.normal, k = c.stiffness, peak = c.peak_factor * fs;
  const Amplitude up{AmplitudeShape::kSmoothStep, 1.0, 2.0},
      down{AmplitudeShape::kSmoothStep, 2.0, 3.0};
  FrictionSpringMassState out;
  if (t <= 2.0) {
    const double F = peak * up.Value(t);
    out.u1 = F <= 2.0 * fs ? F / (2.0 * k) : (F - fs) / k;
    out.dissipated = F <= 2.0 * fs ? 0.0 : fs * (F - 2.0 * fs) / k;
    return out;
  }
  const double F = peak * (1.0 - down.Value(t));
  out.u1 = (peak - fs) / k - (peak - F) / (2.0 * k);
  out.dissipated = fs * (peak - 2.0 * fs) / k;
  return out;
}

}  // namespace stitchsim::implicit
