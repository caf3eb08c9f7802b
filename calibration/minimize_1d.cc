#include "calibration/minimize_1d.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/error.h"

namespace stitchsim::calibration {

IntervalMinimum MinimizeOnInterval(const std::function<double(double)>& f, double lower,
                                   double upper, double start, double tolerance,
                                   int max_evaluations) {
  if (!(lower < upper))
    throw Error("interval minimum: lower " + ShowNumber(lower) + " must be below upper " +
                ShowNumber(upper));
  if (!(start >= lower && start <= upper))
    throw Error("interval minimum: start " + ShowNumber(start) + " outside [" + ShowNumber(lower) +
                ", " + ShowNumber(upper) + "]");
  if (!(tolerance > 0.0))
    throw Error("interval minimum: tolerance " + ShowNumber(tolerance) + "; allowed: > 0");
  if (max_evaluations < 1)
    throw Error("interval minimum: max_evaluations " + std::to_string(max_evaluations) +
                "; allowed: >= 1");
  const double golden = 0.5 * (3.0 - std::sqrt(5.0));
  double a = lower, b = upper;
  // x: the best point so far, w: the second best, v: the previous w.
  double x = start, w = start, v = start;
  IntervalMinimum out;
  double fx = f(x);
  out.evaluations = 1;
  double fw = fx, fv = fx;
  double d = 0.0, e = 0.0;  // the last step and the one before it
  while (true) {
    const double m = 0.5 * (a + b);
    const double tol = tolerance;
    const double tol2 = 2.0 * tol;
    if (std::abs(x - m) <= tol2 - 0.5 * (b - a)) {
      out.converged = true;
      break;
    }
    if (out.evaluations >= max_evaluations) break;
    bool parabolic = false;
    if (std::abs(e) > tol) {
      // The parabola through (v, fv), (w, fw), (x, fx); its vertex is x + p / q.
      double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0)
        p = -p;
      else
        q = -q;
      r = e;
      e = d;
      // Accepted when it lies inside (a, b) and moves less than half the step before last
      // (so the steps shrink); NaN (an infinite value among the three) fails every test.
      if (std::abs(p) < std::abs(0.5 * q * r) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = x < m ? tol : -tol;
        parabolic = true;
      }
    }
    if (!parabolic) {
      e = x < m ? b - x : a - x;  // into the larger part
      d = golden * e;
    }
    double u = std::abs(d) >= tol ? x + d : (d > 0.0 ? x + tol : x - tol);
    u = std::min(std::max(u, lower), upper);
    const double fu = f(u);
    ++out.evaluations;
    if (fu <= fx) {
      if (u < x)
        b = x;
      else
        a = x;
      v = w, fv = fw;
      w = x, fw = fx;
      x = u, fx = fu;
    } else {
      if (u < x)
        a = u;
      else
        b = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw;
        w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  out.x = x;
  out.value = fx;
  out.width = b - a;
  return out;
}

}  // namespace stitchsim::calibration
