#include "core/materials/ductile_damage.h"

#include <cstdio>
#include <string>

#include "core/base/error.h"

namespace stitchsim {

void ValidateDuctileDamage(const DuctileDamageParameters& p) {
  const std::string where = "ductile damage: ";
  if (!(p.initiation_strain > 0.0) || !std::isfinite(p.initiation_strain))
    throw Error(where + "initiation plastic strain eps_D = " + ShowNumber(p.initiation_strain) +
                " must be > 0 (and finite)");
  if (!(p.fracture_energy > 0.0) || !std::isfinite(p.fracture_energy))
    throw Error(where + "fracture energy G_f = " + ShowNumber(p.fracture_energy) +
                " J/m^2 must be > 0 (and finite)");
  if (!(p.max_degradation > 0.0 && p.max_degradation <= 1.0))
    throw Error(where + "maximum degradation D_max = " + ShowNumber(p.max_degradation) +
                " must lie in (0, 1]");
}

}  // namespace stitchsim
