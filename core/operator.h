#ifndef STITCHSIM_CORE_OPERATOR_H_
#define STITCHSIM_CORE_OPERATOR_H_

#include <array>
#include <limits>
#include <vector>

#include "core/model.h"

namespace stitchsim {

// A source of nodal forces beyond the element groups of the Model (contact, for instance).
// It adds to nodes.f for the state in nodes (u at time t, v) and keeps its own energy books.
class ForceContributor {
 public:
  virtual ~ForceContributor() = default;
  // Adds its forces to model.nodes.f; returns the energy it stores at this state [J]
  // (a penalty spring's energy, say).
  virtual double AddForces(double t, Model& model) = 0;
  // Energy it has dissipated since t = 0 [J] (friction, say).
  virtual double DissipatedEnergy() const { return 0.0; }
  // Its own stable-increment limit [s] (a penalty spring's, say).
  virtual double StableIncrement(const Model&) const {
    return std::numeric_limits<double>::infinity();
  }
};

// The semi-discrete equations of motion M a = f_ext(t) - f_int(u, v) (+ M g - alpha M v).
// The explicit stepper calls Assemble and adds the mass-proportional terms (gravity, damping)
// inside its fused update; an implicit integrator calls Evaluate for the whole right-hand side.
class SemiDiscreteOperator {
 public:
  explicit SemiDiscreteOperator(Model& model) : model_(model) {}

  void AddContributor(ForceContributor* c) { contributors_.push_back(c); }
  const std::vector<ForceContributor*>& contributors() const { return contributors_; }

  struct Energies {
    double internal = 0.0;     // stored in the element groups [J]
    double contributor = 0.0;  // stored in the contributors [J]
  };

  // nodes.f = sum of point loads at t - internal forces + contributors' forces.
  Energies Assemble(double t);

  // nodes.f = the full right-hand side M a: Assemble plus M g - alpha M v.
  Energies Evaluate(double t);

  // Point-load force vectors applied by the last Assemble, one per model.loads entry [N].
  const std::vector<std::array<double, 3>>& load_forces() const { return load_forces_; }

  Model& model() { return model_; }

 private:
  Model& model_;
  std::vector<ForceContributor*> contributors_;
  std::vector<std::array<double, 3>> load_forces_;
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_OPERATOR_H_
