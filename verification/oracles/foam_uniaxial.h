#ifndef STITCHSIM_VERIFICATION_ORACLES_FOAM_UNIAXIAL_H_
#define STITCHSIM_VERIFICATION_ORACLES_FOAM_UNIAXIAL_H_

#include <cmath>

#include "core/materials/crushable_foam.h"

namespace stitchsim::oracles {

// The uniaxial response of a crushable foam from its own hardening table: compression along z
// with no lateral strain or stress (nu = 0 and plastic Poisson's ratio 0, so the two coincide
// and the engineering stress equals the true stress). With the log strain eps = -ln(1 - e) of
// the engineering strain e, eps = eps_pl + sigma_c(eps_pl) / E is solved for eps_pl by
// bisection (its right side increases with eps_pl); returns the compressive stress
// sigma_c(eps_pl) [Pa], or E eps before yield. Used by the foam case, the implicit foam discs
// and the reports.
inline double FoamUniaxialStress(const CrushableFoamParameters& p, double e) {
  const double eps = -std::log(1.0 - e), E = p.youngs_modulus;
  const HardeningCurve& h = p.hardening;
  if (eps <= h.sigma_c.front() / E) return E * eps;
  double lo = 0.0, hi = eps;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid + h.Evaluate(mid) / E < eps ? lo : hi) = mid;
  }
  return h.Evaluate(0.5 * (lo + hi));
}

}  // namespace stitchsim::oracles

#endif  // STITCHSIM_VERIFICATION_ORACLES_FOAM_UNIAXIAL_H_
