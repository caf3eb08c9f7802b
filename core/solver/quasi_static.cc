#include "core/solver/quasi_static.h"

namespace stitchsim {

std::vector<QuasiStaticCheck> QuasiStaticChecks(const RunResult& run) {
  const EnergyLedger& L = run.ledger;
  std::vector<QuasiStaticCheck> out;
  auto add = [&](const char* name, double value, double limit) {
    out.push_back({name, value, limit, value <= limit});
  };
  if (L.internal > 0.0) add("KE/IE", run.kinetic_over_internal_late, 0.05);
  if (L.external_work > 0.0) add("VD/W", L.viscous / L.external_work, 0.10);
  if (L.internal > 0.0 && L.contact > 0.0) add("contact/IE", L.contact / L.internal, 0.05);
  if (L.internal > 0.0 && L.artificial != 0.0)
    add("artificial/IE", L.artificial / L.internal, 0.05);
  return out;
}

}  // namespace stitchsim
