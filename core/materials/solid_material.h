#ifndef STITCHSIM_CORE_MATERIALS_SOLID_MATERIAL_H_
#define STITCHSIM_CORE_MATERIALS_SOLID_MATERIAL_H_

#include <string>
#include <vector>

namespace stitchsim {

// The constitutive interface of continuum element groups (AxisymQuad now, Hex8 later).
//
// Conventions, SI units:
// - Stress: Cauchy, tension positive, in the element's corotational frame, 6 components in the
//   order [xx, yy, zz, xy, yz, zx]. An axisymmetric element maps r -> x, z -> y, theta -> z and
//   rz -> xy; its yz and zx components stay 0.
// - Strain increment deps: the rate of deformation times dt in the same frame and order, with
//   tensor (not engineering) shear components: deps[3] = d_xy dt = 0.5 gamma_xy.
// - History: num_state() doubles per material point, laid out point after point.
//
// A group calls Update once per step for all its points (one virtual call per group and step,
// none per element).
class SolidMaterial {
 public:
  virtual ~SolidMaterial() = default;

  virtual std::string name() const = 0;
  virtual double density() const = 0;  // [kg/m^3], as meshed (before mass scaling)

  // Elastic moduli [Pa] (for the stable increment, bulk viscosity and hourglass stiffness).
  virtual double bulk_modulus() const = 0;
  virtual double shear_modulus() const = 0;
  // Dilatational wave speed at density rho: sqrt((K + 4G/3) / rho) [m/s].
  double WaveSpeed(double rho) const;

  virtual int num_state() const { return 0; }
  // Names of the state variables, with units where they have one (for output), num_state() of
  // them.
  virtual std::vector<std::string> StateNames() const { return {}; }
  virtual void InitState(double* /*state*/) const {}

  // Advances n points by their strain increments. stress (6n) and state (num_state() n) hold
  // the values at t_n on entry and t_(n+1) on return. char_length (n) is each point's element
  // characteristic length [m] (damage regularisation). Returns nothing; a material that fails
  // a point reports it through Failed().
  virtual void Update(int n, const double* deps, const double* char_length, double* stress,
                      double* state) const = 0;

  // True if the point with this state has lost all capacity (element to be deleted).
  virtual bool Failed(const double* /*state*/) const { return false; }
};

// Isotropic linear elasticity in rate form: dsigma = lambda tr(deps) I + 2 G deps.
class LinearElastic final : public SolidMaterial {
 public:
  // Throws Error if E <= 0, nu outside (-1, 0.5) or density <= 0.
  LinearElastic(double youngs_modulus, double poisson_ratio, double density);

  std::string name() const override { return "linear elastic"; }
  double density() const override { return density_; }
  double bulk_modulus() const override { return bulk_; }
  double shear_modulus() const override { return shear_; }
  void Update(int n, const double* deps, const double* char_length, double* stress,
              double* state) const override;

 private:
  double density_, bulk_, shear_, lambda_;
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_MATERIALS_SOLID_MATERIAL_H_
