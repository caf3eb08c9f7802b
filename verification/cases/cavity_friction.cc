// The cavity case's part 4 (verification/cases/cavity.cc's header): the slender cones with the
// needle case's friction against the cavity-expansion slice with the wall shear of mu.
#include <cmath>
#include <cstdio>
#include <vector>

#include "verification/cases/cavity.h"
#include "verification/oracles/cavity_expansion.h"
#include "verification/suite.h"
#include "verification/support/common.h"

namespace stitchsim::cases::cavity {

namespace {

// The slice with the wall shear of friction mu, the slender limit of a needle with friction: the
// wall's axial traction c p = WallShearRatio(0, mu) p = mu p while the wall moves and after.
struct FrictionSlice {
  double pressure = NAN;  // p(R) [Pa]
  double integral = NAN;  // the integral of 2 pi a p(a) da from a0 to R (trapezoidal) [N]
  double wall = 0.0;
};

FrictionSlice RunFrictionSlice(const CrushableFoamParameters& foam, double mu, int elements,
                               int increments) {
  Stopwatch w;
  oracles::CavityExpansionSpec spec;
  spec.initial_radius = kA0;
  spec.final_radius = kR;
  spec.outer_radius = kB0;
  spec.elements = elements;
  spec.increments = increments;
  const double c = oracles::WallShearRatio(0.0, mu);
  spec.wall_shear_ratio = [c](double) { return c; };
  spec.body_shear_ratio = mu;
  const oracles::CavityExpansionResult r = oracles::ExpandCavity(foam, spec);
  FrictionSlice out;
  out.pressure = r.pressure.back();
  out.integral = 0.0;
  for (std::size_t k = 1; k < r.radius.size(); ++k)
    out.integral += M_PI * (r.pressure[k] * r.radius[k] + r.pressure[k - 1] * r.radius[k - 1]) *
                    (r.radius[k] - r.radius[k - 1]);
  out.wall = w.Seconds();
  return out;
}

// One slender cone with friction, reduced to the values its rows use.
struct FrictionCone {
  double tip = 0.0;            // L [m]
  double body_pressure = NAN;  // [Pa]
  double body_friction = NAN;  // the friction traction on the body [Pa]
  double tip_integral = NAN;   // t (1 - mu t) F_tip, t = R / L [N]
  double sliding = NAN, wall = 0.0;
};

// The three slender cones with friction mu at n = 4, density x 10 (tips[0..2]), the widest at
// n = 6 (fine) and at density x 2 (light).
struct FrictionCones {
  FrictionCone c[3], fine, light;
};

FrictionCones RunFrictionCones(const CrushableFoamParameters& foam, double sc0, double mu) {
  const double tips[3] = {12e-3, 24e-3, 48e-3};
  auto run = [&](double tip, int n, double scaling) {
    ConeSpec sl;
    sl.tip_length = tip;
    sl.mass_scaling = scaling;
    sl.n = n;
    sl.friction = mu;
    const ConeResult r = RunCone(foam, sl);
    const double t = kR / tip;
    FrictionCone out;
    out.tip = tip;
    out.body_pressure = r.body_pressure;
    out.body_friction = r.body_friction;
    out.tip_integral = t * (1.0 - mu * t) * r.tip_friction;
    out.sliding = r.sliding;
    out.wall = r.wall;
    std::fprintf(stderr,
                 "  cone L = %.0f mm, mu = %.2f, n = %d, density x %.0f: body pressure %.5f, "
                 "friction traction %.5f sigma_c0 (ratio %.15f, sliding %.3f); tip friction "
                 "%.4f N, t (1 - mu t) F_tip %.5f N; %ld steps, %.2f s, KE/IE late %.1e\n",
                 tip * 1e3, mu, n, scaling, r.body_pressure / sc0, r.body_friction / sc0,
                 r.body_friction / r.body_pressure, r.sliding, r.tip_friction, out.tip_integral,
                 r.steps, r.wall, r.ke_ie);
    return out;
  };
  FrictionCones cones;
  for (int k = 0; k < 3; ++k) cones.c[k] = run(tips[k], 4, kSlenderMassScaling);
  cones.fine = run(tips[0], 6, kSlenderMassScaling);
  cones.light = run(tips[0], 4, scenes::needle::kMassScaling);
  return cones;
}

// The slender limit of v over the three cones (t halved each time; orders 1 and 2 eliminated)
// and its error estimate, 1.25 times the change from the order-1-only value of the two
// slimmest (see AddSlenderConeRows).
struct SlenderLimit {
  double value = NAN, order1 = NAN, error = NAN;
};
SlenderLimit Extrapolate(const double v[3]) {
  SlenderLimit l;
  l.order1 = 2.0 * v[2] - v[1];
  l.value = (8.0 * v[2] - 6.0 * v[1] + v[0]) / 3.0;
  l.error = 1.25 * std::abs(l.value - l.order1);
  return l;
}

}  // namespace

void AddFrictionRows(const CrushableFoamParameters& foam, double sc0, std::vector<CheckRow>* rows) {
  const double mu = scenes::needle::kMu;
  const FrictionSlice slice = RunFrictionSlice(foam, mu, 200, 100);
  const FrictionSlice coarse = RunFrictionSlice(foam, mu, 100, 50);
  std::fprintf(stderr,
               "  slice with the wall shear of mu = %.2f (200 x 100, %.2f s): p(R) %.6f sigma_c0, "
               "int 2 pi a p da %.6f N; 100 x 50: %.6f sigma_c0, %.6f N\n",
               mu, slice.wall, slice.pressure / sc0, slice.integral, coarse.pressure / sc0,
               coarse.integral);
  const FrictionCones fc = RunFrictionCones(foam, sc0, mu);
  double wall = slice.wall + coarse.wall + fc.fine.wall + fc.light.wall;
  double g[3], tau[3], pn[3];
  for (int k = 0; k < 3; ++k) {
    g[k] = fc.c[k].tip_integral;
    tau[k] = fc.c[k].body_friction;
    pn[k] = fc.c[k].body_pressure;
    wall += fc.c[k].wall;
  }
  const SlenderLimit lg = Extrapolate(g), lt = Extrapolate(tau), lp = Extrapolate(pn);
  std::fprintf(stderr,
               "  slender limit with friction: t (1 - mu t) F_tip %.5f N (order 1 only %.5f), "
               "body friction traction %.5f (%.5f), body pressure %.5f (%.5f) sigma_c0\n",
               lg.value, lg.order1, lt.value / sc0, lt.order1 / sc0, lp.value / sc0,
               lp.order1 / sc0);
  // Tip: the extrapolation's error, the mesh's (the widest cone, n = 4 -> 6), the quasi-static
  // one (density x 10 -> x 2) and the slice's own (200 x 100 against 100 x 50).
  const double expected_tip = mu * slice.integral;
  const double tol_tip =
      (lg.error + std::abs(fc.fine.tip_integral - g[0]) + std::abs(fc.light.tip_integral - g[0])) /
          expected_tip +
      std::abs(coarse.integral - slice.integral) / slice.integral;
  rows->push_back(MakeBoundedErrorRow(
      kName,
      "slender cones, mu 0.3: tip friction x t (1 - mu t) at the slender limit [N] vs mu "
      "int 2 pi a p da of the slice with the wall shear",
      expected_tip, lg.value, tol_tip, wall));
  // Body: Coulomb's law where every node slides (the law's assumption), exact to round-off:
  // per node a few operations of the contact law and the split's two subtractions.
  const FrictionCone& slim = fc.c[2];
  rows->push_back(MakeBoundedErrorRow(
      kName, "slender cone 1.8 deg, mu 0.3: body friction traction / body pressure vs mu", mu,
      slim.sliding == 1.0 ? slim.body_friction / slim.body_pressure : NAN, RoundoffEstimate(100.0),
      0.0));
  rows->push_back(MakeInfoRow(
      kName,
      "slender cones, mu 0.3: body friction traction at the slender limit [sigma_c0] vs mu p(R) "
      "of the slice with the wall shear",
      mu * slice.pressure / sc0, lt.value / sc0, 0.0));
}

}  // namespace stitchsim::cases::cavity
