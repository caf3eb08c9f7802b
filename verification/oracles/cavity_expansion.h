#ifndef STITCHSIM_VERIFICATION_ORACLES_CAVITY_EXPANSION_H_
#define STITCHSIM_VERIFICATION_ORACLES_CAVITY_EXPANSION_H_

#include <functional>
#include <vector>

#include "core/materials/crushable_foam.h"

namespace stitchsim::oracles {

// Quasi-static expansion of a cylindrical cavity in a crushable foam, large strain, the slice
// of foam around a needle that its tip widens from a0 to R and its body then slides past: the
// oracle of the needle rows for the pressure on the body sigma_N2 and for the crushing part of
// the force, W(R) = the internal energy per unit length a slice holds once the tip has passed
// [J/m = N] (the needle's crushing part once its whole tip is inside).
//
// The slice: fields depend on the radius only (no gradient along the axis: a slender tip, far
// from the foam's faces), radial and axial displacements u(r), w(r) (eps_z = 0, the axial shear
// dw/dr), stresses sigma_r, sigma_theta, sigma_z, tau_rz. Equilibrium: d sigma_r / dr +
// (sigma_r - sigma_theta) / r = 0 and d(r tau_rz) / dr = 0. At the cavity wall r = a the radius
// a is prescribed (from a0 to R) and the axial traction is c times the radial pressure p: a
// needle whose wall has the local slope tan(phi) = da/dz (phi = the cone's half-angle on its
// tip, 0 on its body) pushes with a normal pressure on its slanted wall, whose axial part is
// tan(phi) p, and, the foam sliding along it, drags it down by friction mu along the wall:
// c = (tan(phi) + mu) / (1 - mu tan(phi)) (WallShearRatio), mu on the body. The outer radius b0
// is fixed (u = w = 0), as the needle discs' outer surface.
//
// Computed independently of the explicit solver and of core/materials/crushable_foam.cc's return
// mapping:
//  - The foam law is the same model (ABAQUS's crushable foam with volumetric hardening, the
//    formulas of core/materials/crushable_foam.h: ellipse F = q^2 + alpha^2 (p - pc)(p + pt), pc
//    from the uniaxial yield stress sigma_c(eps_vol_pl) of the hardening table, flow potential G =
//    sqrt(q^2 + 4.5 p^2)) with the Jaumann rate, as ABAQUS/Explicit's solids.
//  - Its rate equations (sigma' = C (d - lambda' m) + W sigma - sigma W, lambda' from the
//    consistency condition F' = 0, eps_vol_pl' = -lambda' tr m) are integrated forward: within
//    each load increment the elastic part is taken exactly (F is a quadratic in the fraction of
//    the increment), the rest by classical fourth-order Runge-Kutta substeps of at most
//    `substep_strain` of strain each, the strain rate d and spin W constant over the increment,
//    each substep followed by a correction back onto F = 0 along C m (Sloan, Abbo and Sheng
//    2001, "Refined explicit integration of elastoplastic models with automatic error control",
//    Engineering Computations 18: 121-194, Section 5). The core's return mapping is backward
//    Euler with a Hughes-Winget rotation.
//  - Space: the radial line [a0, b0] in the reference configuration, `elements` two-node
//    elements of geometrically growing size (log-uniform nodes: smallest at the cavity, where
//    the strains are largest), one point each; stretches lambda_r = dr/dR, lambda_theta =
//    (r_0 + r_1) / (R_0 + R_1) (so that the element's volume per unit length pi (r_1^2 - r_0^2)
//    is V_0 lambda_r lambda_theta exactly) and the shear dw/dR; over an increment the strains
//    are the log-stretch ratios and half the shear increment over the mid-increment lambda_r.
//    Nodal forces from the virtual work, V_0 (lambda_theta sigma_r d lambda_r + lambda_r
//    sigma_theta d lambda_theta + lambda_theta tau_rz d(dw/dR)); equilibrium at the free
//    degrees of freedom by Newton's method with a block-tridiagonal finite-difference Jacobian.
//  - Load: the cavity radius in `increments` steps uniform in ln a, then, with a = R held,
//    `body_increments` steps that take the traction ratio from the tip's last value to
//    body_shear_ratio (the body sliding past; a rate-independent slice then stays as it is).
//    The wall pressure is the first node's radial force over 2 pi a (the reaction, exact in
//    the discrete sense).
// Errors: second order in the element size and, the strain path within an increment being
// straight, first order in the increment for a path that turns; both are measured by halving
// them (tests/verification/cavity_expansion_test.cc) and by the rows that use it.
// Only E, nu, k, kt and the hardening table of the parameters are used (no damage).
struct CavityExpansionSpec {
  double initial_radius = 0.0;  // a0 [m], > 0 (a predrilled hole)
  double final_radius = 0.0;    // R [m], > a0
  double outer_radius = 0.0;    // b0 [m], > R, fixed
  int elements = 400;           // radial elements, >= 4
  int increments = 200;         // load increments from a0 to R, >= 1
  // c(a) = axial traction / radial pressure at the wall while a grows; empty: 0 (plane strain,
  // no shear).
  std::function<double(double a)> wall_shear_ratio;
  double body_shear_ratio = 0.0;  // c once a = R (mu for a needle's body)
  int body_increments = 0;        // steps of the change of c at a = R, >= 0
  // Largest strain change of one Runge-Kutta substep (any component): 5e-3 gives p(R) and
  // W(R) of the needle's hole to 1e-6 of 1e-3's (tests/verification/cavity_expansion_test.cc).
  double substep_strain = 5e-3;
};

// c = (tan(phi) + mu) / (1 - mu tan(phi)) for a wall of slope tan(phi) = da/dz sliding with
// friction mu (see above); requires mu tan(phi) < 1.
double WallShearRatio(double slope, double mu);

struct CavityExpansionResult {
  // Per increment end, increment 0 being the undeformed state.
  std::vector<double> radius;    // cavity radius a [m]
  std::vector<double> pressure;  // wall pressure p = -sigma_r at the cavity [Pa]
  std::vector<double> work;      // external work on the slice, radial and axial [N]
  // Final state, per element (reference centre increasing).
  std::vector<double> reference_centre;                       // (R_0 + R_1) / 2 [m]
  std::vector<double> centre;                                 // (r_0 + r_1) / 2 [m]
  std::vector<double> sigma_r, sigma_theta, sigma_z, tau_rz;  // [Pa]
  std::vector<double> eps_vol_pl;                             // compaction [-]
  std::vector<double> stretch_r;                              // lambda_r [-]
  double wall_axial_displacement = 0.0;                       // w at the cavity [m]
  // The stress work of every element summed, sum_e V_0 integral tau : d(eps) (trapezoidal per
  // increment) [N]: equals work.back() to the increments' discretisation error (a check).
  double element_work = 0.0;
  // Current radius of the outermost element that has yielded [m] (0 if none).
  double plastic_radius = 0.0;
  int max_newton_iterations = 0;  // the most Newton iterations one increment took
};

// Throws Error for inadmissible geometry or counts, bad foam parameters, an element that
// inverts, or Newton failing to converge (naming the increment and the residual).
CavityExpansionResult ExpandCavity(const CrushableFoamParameters& foam,
                                   const CavityExpansionSpec& spec);

// One material point of the oracle's foam law, for its tests: advances the stress sigma
// [rr, theta theta, zz, rz] (tensor shear) and the compaction eps_vol_pl by the strain
// increment deps (same order, tensor shear) with the spin increment omega = W_rz.
void CavityFoamUpdate(const CrushableFoamParameters& foam, const double deps[4], double omega,
                      double sigma[4], double* eps_vol_pl, double substep_strain = 5e-3);

}  // namespace stitchsim::oracles

#endif  // STITCHSIM_VERIFICATION_ORACLES_CAVITY_EXPANSION_H_
