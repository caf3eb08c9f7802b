#include "core/materials/solid_material.h"

#include <cmath>

#include "core/base/error.h"

namespace stitchsim {

double SolidMaterial::WaveSpeed(double rho) const {
  return std::sqrt((bulk_modulus() + 4.0 * shear_modulus() / 3.0) / rho);
}

LinearElastic::LinearElastic(double youngs_modulus, double poisson_ratio, double density)
    : density_(density) {
  if (!(youngs_modulus > 0.0))
    throw Error("linear elastic: Young's modulus " + std::to_string(youngs_modulus) +
                " Pa must be > 0");
  if (!(poisson_ratio > -1.0 && poisson_ratio < 0.5))
    throw Error("linear elastic: Poisson's ratio " + std::to_string(poisson_ratio) +
                " must lie in (-1, 0.5)");
  if (!(density > 0.0))
    throw Error("linear elastic: density " + std::to_string(density) + " kg/m^3 must be > 0");
  shear_ = youngs_modulus / (2.0 * (1.0 + poisson_ratio));
  bulk_ = youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio));
  lambda_ = bulk_ - 2.0 * shear_ / 3.0;
}

void LinearElastic::Update(int n, const double* deps, const double* /*char_length*/, double* stress,
                           double* /*state*/) const {
  for (int i = 0; i < n; ++i) {
    const double* d = deps + 6 * i;
    double* s = stress + 6 * i;
    const double lt = lambda_ * (d[0] + d[1] + d[2]);
    for (int c = 0; c < 3; ++c) s[c] += lt + 2.0 * shear_ * d[c];
    for (int c = 3; c < 6; ++c) s[c] += 2.0 * shear_ * d[c];
  }
}

}  // namespace stitchsim
