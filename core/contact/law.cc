#include "core/contact/law.h"

#include <algorithm>
#include <cmath>

namespace stitchsim {

ContactForce EvaluateContact(const ContactLaw& law, double gap, const double n[3],
                             const double du[3], double mass, double dt, ContactPointState* st,
                             double* friction_energy, double* viscous_energy) {
  ContactForce out;
  const double dun = du[0] * n[0] + du[1] * n[1] + du[2] * n[2];
  const double f_elastic = -law.kn * gap;
  double fn = f_elastic;
  // The second half of the last step's damping work, with the displacement that followed it.
  *viscous_energy -= 0.5 * st->fd * (st->nd[0] * du[0] + st->nd[1] * du[1] + st->nd[2] * du[2]);
  st->fd = 0.0;
  if (law.damping_ratio > 0.0 && dt > 0.0) {
    const double c = 2.0 * law.damping_ratio * std::sqrt(law.kn * mass);
    fn = std::max(0.0, f_elastic - c * dun / dt);
    st->fd = fn - f_elastic;
    for (int d = 0; d < 3; ++d) st->nd[d] = n[d];
    *viscous_energy -= 0.5 * st->fd * dun;
  }
  const double ftn = st->ft[0] * n[0] + st->ft[1] * n[1] + st->ft[2] * n[2];
  double trial[3];
  for (int d = 0; d < 3; ++d) trial[d] = (st->ft[d] - ftn * n[d]) - law.kt * (du[d] - dun * n[d]);
  const double tmag = std::sqrt(trial[0] * trial[0] + trial[1] * trial[1] + trial[2] * trial[2]);
  const double limit = law.friction * fn;
  double scale = 1.0;
  if (tmag > limit) {
    scale = tmag > 0.0 ? limit / tmag : 0.0;
    *friction_energy += limit * (tmag - limit) / law.kt;
  }
  double ft2 = 0.0;
  for (int d = 0; d < 3; ++d) {
    st->ft[d] = trial[d] * scale;
    out.f[d] = fn * n[d] + st->ft[d];
    ft2 += st->ft[d] * st->ft[d];
  }
  out.fn = fn;
  if (st->fe == 0.0 && dt > 0.0) out.onset = 0.5 * f_elastic * std::max(0.0, -dun + gap);
  st->fe = f_elastic;
  out.stored = 0.5 * law.kn * gap * gap + 0.5 * ft2 / law.kt;
  return out;
}

}  // namespace stitchsim
