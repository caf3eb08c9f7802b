#ifndef STITCHSIM_CORE_CONTACT_BOOKS_H_
#define STITCHSIM_CORE_CONTACT_BOOKS_H_

#include "core/solver/operator.h"

namespace stitchsim {

// The energy books every penalty contact keeps for the ledger (ForceContributor): friction and
// damping dissipation, the work of a moving surface, and the uncertainty of its onsets and
// releases (ContactForce::onset), each since t = 0 [J]. The contacts add to them as they go.
class ContactBooks : public ForceContributor {
 public:
  double DissipatedEnergy() const override { return dissipated_; }
  double ViscousEnergy() const override { return viscous_; }
  double ExternalWork() const override { return work_; }
  double ContactOnsetEnergy() const override { return onset_; }

 protected:
  double dissipated_ = 0.0, viscous_ = 0.0, work_ = 0.0, onset_ = 0.0;
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_CONTACT_BOOKS_H_
