#include "core/solver/mass_scaling.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/error.h"

namespace stitchsim {

namespace {

double SmallestIncrement(const Model& model) {
  double dt = std::numeric_limits<double>::infinity();
  for (const TrussGroup& g : model.trusses)
    dt = std::min(dt, g.ComputeStableIncrement(model.nodes).dt);
  for (const AxisymQuadGroup& g : model.axisym)
    dt = std::min(dt, g.ComputeStableIncrement(model.nodes).dt);
  for (const HexGroup& g : model.hex) dt = std::min(dt, g.ComputeStableIncrement(model.nodes).dt);
  return dt;
}

// Scales the element densities of one group: by the factor, then each element whose dt_e is
// below target_dt up to it (dt_e is proportional to 1 / sqrt(density), so each slow element is
// scaled on its own); counts the elements scaled.
template <class Group>
void ScaleGroup(Group& g, const Nodes& nodes, const MassScalingSettings& s, int* scaled) {
  for (int e = 0; e < g.num_elements(); ++e) {
    if (s.factor != 1.0) g.set_density_scale(e, g.density_scale(e) * s.factor);
    if (s.target_dt > 0.0) {
      const double dt_e = g.ElementIncrement(nodes, e);
      if (dt_e < s.target_dt) {
        const double k = s.target_dt / dt_e;
        g.set_density_scale(e, g.density_scale(e) * k * k);
        ++*scaled;
      }
    } else if (s.factor != 1.0) {
      ++*scaled;
    }
  }
}

}  // namespace

MassScalingReport ApplyMassScaling(Model& model, const MassScalingSettings& s) {
  if (!(s.factor >= 1.0) || !std::isfinite(s.factor))
    throw Error("mass scaling factor = " + std::to_string(s.factor) + ": must be >= 1");
  if (!(s.target_dt >= 0.0) || !std::isfinite(s.target_dt))
    throw Error("mass scaling target_dt = " + std::to_string(s.target_dt) + ": must be >= 0");
  MassScalingReport r;
  model.AssembleMass();
  r.mass_before = model.TotalMass();
  r.dt_min_before = SmallestIncrement(model);
  for (TrussGroup& g : model.trusses) ScaleGroup(g, model.nodes, s, &r.elements_scaled);
  for (AxisymQuadGroup& g : model.axisym) ScaleGroup(g, model.nodes, s, &r.elements_scaled);
  for (HexGroup& g : model.hex) ScaleGroup(g, model.nodes, s, &r.elements_scaled);
  model.AssembleMass();
  r.mass_after = model.TotalMass();
  r.added_mass = r.mass_after - r.mass_before;
  r.added_fraction = r.mass_before > 0.0 ? r.added_mass / r.mass_before : 0.0;
  r.dt_min_after = SmallestIncrement(model);
  return r;
}

}  // namespace stitchsim
