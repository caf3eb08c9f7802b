#include "core/solver/operator.h"

#include <algorithm>

namespace stitchsim {

SemiDiscreteOperator::Energies SemiDiscreteOperator::Assemble(double t, bool commit) {
  Nodes& n = model_.nodes;
  for (int d = 0; d < 3; ++d) std::fill(n.f[d].begin(), n.f[d].end(), 0.0);
  load_forces_.resize(model_.loads.size());
  for (std::size_t i = 0; i < model_.loads.size(); ++i) {
    const PointLoad& p = model_.loads[i];
    const double a = p.amplitude.Value(t);
    for (int d = 0; d < 3; ++d) {
      load_forces_[i][d] = p.force[d] * a;
      n.f[d][p.node] += load_forces_[i][d];
    }
  }
  Energies e;
  for (const TrussGroup& g : model_.trusses) e.internal += g.AddInternalForces(n, pool_);
  for (AxisymQuadGroup& g : model_.axisym) {
    const SolidEnergies s = g.AddInternalForces(n, t, commit, pool_);
    e.internal += s.internal;
    e.artificial += s.artificial;
    e.viscous += s.viscous;
    e.eroded += s.eroded;
  }
  for (HexGroup& g : model_.hex) {
    const SolidEnergies s = g.AddInternalForces(n, t, commit);
    e.internal += s.internal;
    e.artificial += s.artificial;
    e.viscous += s.viscous;
    e.eroded += s.eroded;
  }
  for (const auto& c : model_.contributors) e.contributor += c->AddForces(t, model_);
  return e;
}

SemiDiscreteOperator::Energies SemiDiscreteOperator::Evaluate(double t, bool commit) {
  Energies e = Assemble(t, commit);
  Nodes& n = model_.nodes;
  for (int d = 0; d < 3; ++d)
    for (std::size_t i = 0; i < n.size(); ++i)
      n.f[d][i] += n.mass[i] * (model_.gravity[d] - model_.damping_alpha * n.v[d][i]);
  return e;
}

}  // namespace stitchsim
