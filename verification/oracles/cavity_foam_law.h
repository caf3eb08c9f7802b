// The crushable foam of the cavity-expansion oracle, integrated on its own (forward, with
// substeps and a consistent return to the yield surface), independently of the solver's
// CrushableFoam: the constitutive half of verification/oracles/cavity_expansion.cc, which
// solves the slice with it. Internal to that file (and its tests through CavityFoamUpdate).
#ifndef STITCHSIM_VERIFICATION_ORACLES_CAVITY_FOAM_LAW_H_
#define STITCHSIM_VERIFICATION_ORACLES_CAVITY_FOAM_LAW_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/materials/crushable_foam.h"

namespace stitchsim::oracles::cavity_internal {

using Vec4 = std::array<double, 4>;  // [rr, theta theta, zz, rz], tensor shear

[[noreturn]] inline void Fail(const std::string& what) { throw Error("cavity expansion: " + what); }

// The contraction a : b of two symmetric tensors held as Vec4.
inline double Dot(const Vec4& a, const Vec4& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + 2.0 * a[3] * b[3];
}

// W sigma - sigma W for the in-plane spin W_rz = omega (W_zr = -omega).
inline Vec4 Spin(const Vec4& s, double omega) {
  return {2.0 * omega * s[3], 0.0, -2.0 * omega * s[3], omega * (s[2] - s[0])};
}

// The crushable foam, integrated forward (see the header).
class FoamLaw {
 public:
  explicit FoamLaw(const CrushableFoamParameters& f) : eps_(f.hardening.eps_vol_pl) {
    const double e = f.youngs_modulus, nu = f.poisson_ratio;
    const std::vector<double>& s = f.hardening.sigma_c;
    if (!(e > 0.0) || !(nu >= 0.0 && nu < 0.5) || !(f.k > 0.0 && f.k < 3.0) || !(f.kt >= 0.0) ||
        s.size() < 2 || s.size() != eps_.size() || eps_[0] != 0.0)
      Fail(
          "foam parameters out of range (E > 0, 0 <= nu < 0.5, 0 < k < 3, kt >= 0, a hardening "
          "table of at least 2 points from eps_vol_pl = 0)");
    for (std::size_t i = 1; i < s.size(); ++i)
      if (!(eps_[i] > eps_[i - 1]) || !(s[i] >= s[i - 1]))
        Fail("hardening table: strains must increase and stresses not decrease");
    sig_ = s;
    shear_ = e / (2.0 * (1.0 + nu));
    lambda_ = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    alpha2_ = 9.0 * f.k * f.k / ((3.0 * f.kt + f.k) * (3.0 - f.k));
    a1_ = 1.0 / alpha2_ + 1.0 / 9.0;
    pt_ = f.kt * s[0] / f.k;
  }

  // C d (tensor shear: sigma_rz = 2 G d_rz).
  Vec4 Elastic(const Vec4& d) const {
    const double l = lambda_ * (d[0] + d[1] + d[2]);
    return {l + 2.0 * shear_ * d[0], l + 2.0 * shear_ * d[1], l + 2.0 * shear_ * d[2],
            2.0 * shear_ * d[3]};
  }

  // pc and dpc/d(eps_vol_pl) at eps_vol_pl = ev: the table linear between its points,
  // extrapolated with the last slope, held at sigma_c0 below 0.
  void Pc(double ev, double* pc, double* dpc) const {
    double sc = sig_[0], h = 0.0;
    if (ev > 0.0) {
      const std::size_t n = eps_.size();
      std::size_t i = std::upper_bound(eps_.begin(), eps_.end(), ev) - eps_.begin();
      i = std::min(std::max<std::size_t>(i, 1), n - 1) - 1;
      h = (sig_[i + 1] - sig_[i]) / (eps_[i + 1] - eps_[i]);
      sc = sig_[i] + h * (ev - eps_[i]);
    }
    const double den = pt_ + sc / 3.0;
    *pc = sc * (a1_ * sc + pt_ / 3.0) / den;
    *dpc = h * (2.0 * a1_ * sc + pt_ / 3.0 - *pc / 3.0) / den;
  }

  static double P(const Vec4& s) { return -(s[0] + s[1] + s[2]) / 3.0; }
  static Vec4 Dev(const Vec4& s) {
    const double p = P(s);
    return {s[0] + p, s[1] + p, s[2] + p, s[3]};
  }
  double F(const Vec4& s, double pc) const {
    const Vec4 d = Dev(s);
    const double p = P(s);
    return 1.5 * Dot(d, d) + alpha2_ * (p - pc) * (p + pt_);
  }
  // B^2 = alpha^2 (pc + pt)^2 / 4, the scale of F.
  double Scale(double pc) const { return 0.25 * alpha2_ * (pc + pt_) * (pc + pt_); }

  // The plastic directions at (s, ev): n = dF/dsigma, C m (m = dG^2/2 / dsigma) and the
  // modulus h = n : C m + hardening.
  struct Directions {
    Vec4 n, cm;
    double h, p;
  };
  Directions At(const Vec4& s, double ev) const {
    double pc, dpc;
    Pc(ev, &pc, &dpc);
    const Vec4 d = Dev(s);
    const double p = P(s);
    const double c = alpha2_ * (2.0 * p - pc + pt_) / 3.0;
    Directions o;
    o.p = p;
    o.n = {3.0 * d[0] - c, 3.0 * d[1] - c, 3.0 * d[2] - c, 3.0 * d[3]};
    o.cm = Elastic({1.5 * d[0] - 1.5 * p, 1.5 * d[1] - 1.5 * p, 1.5 * d[2] - 1.5 * p, 1.5 * d[3]});
    // dF/d(ev) = -alpha^2 (p + pt) dpc/dev and dev/dlambda = -tr m = 4.5 p.
    o.h = Dot(o.n, o.cm) + alpha2_ * (p + pt_) * dpc * 4.5 * p;
    return o;
  }

  // d(s, ev) for the strain increment de and spin omega; plastic: on the surface, by the
  // continuum elastoplastic law; returns the multiplier (0 when de unloads or elastic).
  double Rate(const Vec4& s, double ev, const Vec4& de, double omega, bool plastic, Vec4* ds,
              double* dev) const {
    const Vec4 ce = Elastic(de), rot = Spin(s, omega);
    double dl = 0.0, p = 0.0;
    Vec4 cm = {0, 0, 0, 0};
    if (plastic) {
      const Directions o = At(s, ev);
      if (!(o.h > 0.0)) Fail("non-positive plastic modulus (softening) at the foam's state");
      dl = std::max(0.0, Dot(o.n, ce) / o.h);
      cm = o.cm;
      p = o.p;
    }
    for (int k = 0; k < 4; ++k) (*ds)[k] = ce[k] - dl * cm[k] + rot[k];
    *dev = dl * 4.5 * p;
    return dl;
  }

  // Back onto F = 0 along C m (consistent correction).
  void Correct(Vec4& s, double& ev) const {
    for (int it = 0; it < 4; ++it) {
      double pc, dpc;
      Pc(ev, &pc, &dpc);
      const double f = F(s, pc);
      if (std::abs(f) <= 1e-13 * Scale(pc)) return;
      const Directions o = At(s, ev);
      const double dl = f / o.h;
      for (int k = 0; k < 4; ++k) s[k] -= dl * o.cm[k];
      ev += dl * 4.5 * o.p;
    }
  }

  // RK4 substeps over the fraction [0, 1] of (de, omega), elastic or on the surface.
  void Integrate(const Vec4& de, double omega, bool plastic, double substep, Vec4& s,
                 double& ev) const {
    const double big = std::max(
        {std::abs(de[0]), std::abs(de[1]), std::abs(de[2]), std::abs(de[3]), std::abs(omega)});
    if (big == 0.0) return;
    const int n = std::max(1, static_cast<int>(std::ceil(big / substep)));
    const Vec4 h = {de[0] / n, de[1] / n, de[2] / n, de[3] / n};
    const double w = omega / n;
    for (int i = 0; i < n; ++i) {
      Vec4 k1, k2, k3, k4, y;
      double e1, e2, e3, e4;
      const bool loading = Rate(s, ev, h, w, plastic, &k1, &e1) > 0.0;
      for (int k = 0; k < 4; ++k) y[k] = s[k] + 0.5 * k1[k];
      Rate(y, ev + 0.5 * e1, h, w, plastic, &k2, &e2);
      for (int k = 0; k < 4; ++k) y[k] = s[k] + 0.5 * k2[k];
      Rate(y, ev + 0.5 * e2, h, w, plastic, &k3, &e3);
      for (int k = 0; k < 4; ++k) y[k] = s[k] + k3[k];
      Rate(y, ev + e3, h, w, plastic, &k4, &e4);
      for (int k = 0; k < 4; ++k) s[k] += (k1[k] + 2.0 * k2[k] + 2.0 * k3[k] + k4[k]) / 6.0;
      ev += (e1 + 2.0 * e2 + 2.0 * e3 + e4) / 6.0;
      if (loading) Correct(s, ev);  // an unloading substep stays inside
    }
  }

  // The step: the elastic fraction (the root of F along the elastic path, the spin left out:
  // it does not change F), then the rest on the surface.
  void Update(const Vec4& de, double omega, Vec4& s, double& ev, double substep,
              bool* yielded) const {
    double pc, dpc;
    Pc(ev, &pc, &dpc);
    const Vec4 e = Elastic(de);
    // F(s + a e) = A a^2 + B a + F0 at frozen pc.
    const Vec4 ds = Dev(s), dse = Dev(e);
    const double p0 = P(s), pe = P(e);
    const double qa = 1.5 * Dot(dse, dse) + alpha2_ * pe * pe;
    const double qb = 3.0 * Dot(ds, dse) + alpha2_ * pe * (2.0 * p0 - pc + pt_);
    const double f0 = F(s, pc);
    double a = 1.0;  // the fraction of the increment taken elastically
    if (f0 < -1e-10 * Scale(pc)) {
      const double disc = std::max(0.0, qb * qb - 4.0 * qa * f0);
      const double root =
          qb >= 0.0 ? 2.0 * (-f0) / (qb + std::sqrt(disc)) : (std::sqrt(disc) - qb) / (2.0 * qa);
      a = std::min(1.0, root);
    } else {
      a = qb >= 0.0 ? 0.0 : (qa > 0.0 ? std::min(1.0, -qb / qa) : 1.0);
    }
    if (a > 0.0)
      Integrate({a * de[0], a * de[1], a * de[2], a * de[3]}, a * omega, false, substep, s, ev);
    if (a >= 1.0) return;
    *yielded = true;
    const double b = 1.0 - a;
    Integrate({b * de[0], b * de[1], b * de[2], b * de[3]}, b * omega, true, substep, s, ev);
  }

 private:
  std::vector<double> eps_, sig_;
  double shear_ = 0.0, lambda_ = 0.0, alpha2_ = 0.0, a1_ = 0.0, pt_ = 0.0;
};

}  // namespace stitchsim::oracles::cavity_internal

#endif  // STITCHSIM_VERIFICATION_ORACLES_CAVITY_FOAM_LAW_H_
