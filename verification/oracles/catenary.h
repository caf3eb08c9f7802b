#ifndef STITCHSIM_VERIFICATION_ORACLES_CATENARY_H_
#define STITCHSIM_VERIFICATION_ORACLES_CATENARY_H_

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/error.h"

namespace stitchsim::oracles {

// The elastic catenary (Irvine, Cable Structures, 1981, Section 2.2): a cable of unstretched
// length L0, axial stiffness E A and weight w per unit unstretched length, hanging between
// pins A (origin) and B = (l, h) (l horizontal span > 0, h the height of B above A), z up.
// Lagrangian coordinate s in [0, L0] (unstretched arc length from A). Forces on the cable:
// at A the support pulls (-H, V) (H > 0 the horizontal tension, V the upward reaction), so
// the tension at s is T(s) t(s) = (H, w s - V), T(s) = sqrt(H^2 + (V - w s)^2), and the
// stretch |dp/ds| = 1 + T / (E A) (N = E A eps, engineering strain). Integrating
// dp/ds = (1 + T / EA) (H, w s - V) / T:
//   x(s) = H s / EA + (H / w) [asinh(V / H) - asinh((V - w s) / H)],
//   z(s) = (w s^2 / 2 - V s) / EA + (1 / w) [T(s) - T(0)].
// H and V follow from x(L0) = l, z(L0) = h (two equations, solved here by Newton with the
// analytic Jacobian and backtracking). The reaction at B is (H, w L0 - V) pulling upward-out.
// Limits (tested): E A -> infinity gives the inextensible catenary
// L0^2 = h^2 + (2 H / w sinh(w l / 2H))^2; w -> 0 gives the straight string with
// T = E A (|AB| / L0 - 1).
struct ElasticCatenary {
  double span = 0.0;    // l [m], > 0
  double height = 0.0;  // h [m]
  double length = 0.0;  // L0, unstretched [m]
  double weight = 0.0;  // w per unstretched length [N/m], > 0
  double ea = 0.0;      // E A [N]
  double H = 0.0;       // horizontal tension [N]
  double V = 0.0;       // upward reaction at A [N]

  double Tension(double s) const { return std::hypot(H, V - weight * s); }
  double X(double s) const { return H * s / ea + H * Q(s) * AsinhRatio(weight * Q(s)); }
  double Z(double s) const { return (0.5 * weight * s * s - V * s) / ea + DeltaT(s) / weight; }

  // (T(s) - T(0)) = s w (w s - 2 V) / (T(s) + T(0)), free of the cancellation that the
  // difference has when w s << T (the taut-string limit). [N]
  double DeltaT(double s) const {
    return s * weight * (weight * s - 2.0 * V) / (Tension(s) + Tension(0.0));
  }
  // asinh(V / H) - asinh((V - w s) / H) = asinh(w Q(s)) by the addition theorem
  // asinh a - asinh b = asinh(a sqrt(1 + b^2) - b sqrt(1 + a^2)), with
  // w Q = (V (T(s) - T(0)) + w s T(0)) / H^2. [m / N * N = 1/(N/m)]
  double Q(double s) const {
    return s * (V * (weight * s - 2.0 * V) / (Tension(s) + Tension(0.0)) + Tension(0.0)) / (H * H);
  }
  // asinh(y) / y, with its series near 0.
  static double AsinhRatio(double y) {
    return std::abs(y) < 1e-6 ? 1.0 - y * y / 6.0 : std::asinh(y) / y;
  }
};

// Solves for H and V; throws Error when the data are not admissible or Newton fails.
inline ElasticCatenary SolveElasticCatenary(double span, double height, double length,
                                            double weight, double ea) {
  if (!(span > 0.0) || !(length > 0.0) || !(weight > 0.0) || !(ea > 0.0) || !std::isfinite(height))
    throw Error("elastic catenary: need span, length, weight, E A > 0 (got l = " +
                ShowNumber(span) + ", L0 = " + ShowNumber(length) + ", w = " + ShowNumber(weight) +
                ", EA = " + ShowNumber(ea) + ")");
  ElasticCatenary c{span, height, length, weight, ea, 0.0, 0.0};
  const double chord = std::hypot(span, height), L = length, w = weight;
  // Start: the larger of the parabolic-sag estimate (slack) and the taut-string tension.
  const double sag = L > chord ? std::sqrt(3.0 * chord * (L - chord) / 8.0) : 0.0;
  const double h_parabola = sag > 0.0 ? w * L * span / (8.0 * sag) : 0.0;
  const double h_taut = ea * std::max(chord / L - 1.0, 0.0) * span / chord;
  c.H = std::max({h_parabola, h_taut, 1e-3 * w * L});
  c.V = 0.5 * w * L + c.H * height / span;
  auto residual = [&](const ElasticCatenary& k, double* f1, double* f2) {
    *f1 = k.X(L) - span;
    *f2 = k.Z(L) - height;
    return std::hypot(*f1, *f2);
  };
  double f1, f2;
  double norm = residual(c, &f1, &f2);
  const double tol = 1e-14 * (chord + L);
  for (int it = 0; it < 200 && norm > tol; ++it) {
    // The partial derivatives of x(L0), z(L0), written without differences of nearly equal
    // terms (w L0 << T in the taut limit): with S = T_A + T_B, T_B - T_A = w L0 (w L0 - 2V) / S.
    const double ta = c.Tension(0.0), tb = c.Tension(L), sum = ta + tb;
    const double dtt = L * (w * L - 2.0 * c.V) / (sum * ta * tb);  // (1/T_A - 1/T_B) / w
    const double dvt = (c.V * L * (2.0 * c.V - w * L) / sum - L * ta) / (ta * tb);
    const double dxdh = L / ea + c.Q(L) * ElasticCatenary::AsinhRatio(w * c.Q(L)) + dvt;
    const double dxdv = c.H * dtt;
    const double dzdh = -c.H * dtt;
    const double dzdv = -L / ea + dvt;
    const double det = dxdh * dzdv - dxdv * dzdh;
    const double dh = -(f1 * dzdv - f2 * dxdv) / det;
    const double dv = -(dxdh * f2 - dzdh * f1) / det;
    double step = 1.0;
    for (int cut = 0; cut < 60; ++cut, step *= 0.5) {
      ElasticCatenary trial = c;
      trial.H = c.H + step * dh;
      trial.V = c.V + step * dv;
      if (!(trial.H > 0.0)) continue;
      double g1, g2;
      const double trial_norm = residual(trial, &g1, &g2);
      if (trial_norm < norm || cut == 59) {
        c = trial;
        f1 = g1;
        f2 = g2;
        norm = trial_norm;
        break;
      }
    }
  }
  if (!(norm <= tol) || !std::isfinite(c.H))
    throw Error("elastic catenary: Newton did not converge (residual " + ShowNumber(norm) +
                " m, l = " + ShowNumber(span) + ", h = " + ShowNumber(height) +
                ", L0 = " + ShowNumber(L) + ")");
  return c;
}

}  // namespace stitchsim::oracles

#endif  // STITCHSIM_VERIFICATION_ORACLES_CATENARY_H_
