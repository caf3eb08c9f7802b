#ifndef STITCHSIM_CORE_SOLVER_OPERATOR_H_
#define STITCHSIM_CORE_SOLVER_OPERATOR_H_

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "core/base/step_pool.h"
#include "core/model/model.h"

namespace stitchsim {

// A source of nodal forces beyond the element groups of the Model (contact, for instance),
// owned by the Model. It adds to nodes.f for the state in nodes (u at time t, v = v_(n-1/2))
// and keeps its own energy books, so that the ledger closes:
//   stored (penalty) energy + dissipated energy - external work = the work of its forces on
//   the nodes, up to the integrator's O(dt^2).
class ForceContributor {
 public:
  virtual ~ForceContributor() = default;
  // Adds its forces to model.nodes.f; returns the energy it stores at this state [J].
  virtual double AddForces(double t, Model& model) = 0;
  // Energy it has dissipated since t = 0 by friction [J] (ledger: E_FD).
  virtual double DissipatedEnergy() const { return 0.0; }
  // Energy it has dissipated since t = 0 by viscous damping [J] (ledger: E_VD).
  virtual double ViscousEnergy() const { return 0.0; }
  // Energy uncertainty of its contact onsets and releases since t = 0 [J]
  // (ContactForce::onset): work the integrator does that no booking error causes; the
  // stability guard allows it as it allows the integrator's own.
  virtual double ContactOnsetEnergy() const { return 0.0; }
  // Work done on the model by what it represents since t = 0 [J] (a moving rigid body).
  virtual double ExternalWork() const { return 0.0; }
  // Its own stable-increment limit [s] (a penalty spring's, say).
  virtual double StableIncrement(const Model&) const {
    return std::numeric_limits<double>::infinity();
  }
  // Name for messages and output columns.
  virtual std::string name() const = 0;
  // Threads for its loops that can use them (null: the caller alone); a contributor that uses
  // them gives the same bits on any number of threads.
  virtual void set_pool(StepPool*) {}
  // Extra history columns (name with unit) and their values at the last AddForces.
  virtual std::vector<std::string> HistoryNames() const { return {}; }
  virtual std::vector<double> HistoryValues() const { return {}; }
};

// The semi-discrete equations of motion M a = f_ext(t) - f_int(u, v) (+ M g - alpha M v).
// The explicit stepper calls Assemble and adds the mass-proportional terms (gravity, damping)
// inside its fused update; an implicit integrator calls Evaluate for the whole right-hand side.
class SemiDiscreteOperator {
 public:
  explicit SemiDiscreteOperator(Model& model) : model_(model) {}

  struct Energies {
    double internal = 0.0;     // in the element groups: truss stored energy + solid E_I [J]
    double contributor = 0.0;  // stored in the contributors [J]
    double artificial = 0.0;   // solid hourglass work since t = 0 (ALLAE) [J]
    double viscous = 0.0;      // solid bulk-viscosity dissipation since t = 0 (in E_VD) [J]
    double eroded = 0.0;       // part of `internal` held by deleted solid elements [J]
  };

  // nodes.f = sum of point loads at t - internal forces + the model's contributors' forces.
  // commit: the solid groups take this state as their new history (once per explicit step);
  // false evaluates a trial state (an implicit iteration) and leaves their history alone.
  Energies Assemble(double t, bool commit = true);

  // nodes.f = the full right-hand side M a: Assemble plus M g - alpha M v.
  Energies Evaluate(double t, bool commit = true);

  // Point-load force vectors applied by the last Assemble, one per model.loads entry [N].
  const std::vector<std::array<double, 3>>& load_forces() const { return load_forces_; }

  Model& model() { return model_; }

  // Threads for the element loops and the contributors that can use them (null: the caller
  // alone).
  void set_pool(StepPool* pool) {
    pool_ = pool;
    for (const auto& c : model_.contributors) c->set_pool(pool);
  }

 private:
  Model& model_;
  StepPool* pool_ = nullptr;
  std::vector<std::array<double, 3>> load_forces_;
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_SOLVER_OPERATOR_H_
