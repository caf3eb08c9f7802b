#include "calibration/law_fit.h"

#include <algorithm>
#include <cmath>

#include "calibration/least_squares.h"
#include "core/base/error.h"
#include "verification/oracles/needle.h"

namespace stitchsim::calibration {

std::vector<FitParameter> DefaultLawParameters(NeedleLawKind kind) {
  auto p = [](const char* name, double start, bool held = false) {
    FitParameter q;
    q.name = name;
    q.start = start;
    q.lower = 0.0;
    q.upper = 20.0;
    q.held = held;
    return q;
  };
  // Start values: the order of the foam's crush strength (Rohacell 71 RIST: 1.6 MPa) and of
  // mu = 0.3 times a fraction of it; the fit is linear or piecewise linear in them, so the start
  // matters little.
  if (kind == NeedleLawKind::kBlunt)
    return {p("mu_sigma_N_MPa", 0.3), p("sigma_c_MPa", 1.6), p("f_shear_MPa", 0.5)};
  return {p("mu_sigma_N1_MPa", 0.3), p("mu_sigma_N2_MPa", 0.2), p("sigma_c_MPa", 1.6, true)};
}

double LawForce(NeedleLawKind kind, const NeedleLawGeometry& g, const double* p, double d,
                double* grad) {
  constexpr double kMPa = 1e6;
  if (kind == NeedleLawKind::kBlunt) {
    oracles::BluntNeedleLaw law;
    law.radius = g.radius;
    law.thickness = g.thickness;
    law.friction = 1.0;
    law.side_pressure = p[0] * kMPa;
    law.crush_strength = p[1] * kMPa;
    law.shear_strength = p[2] * kMPa;
    if (grad) {
      grad[0] = 2.0 * M_PI * g.radius * std::clamp(d, 0.0, g.thickness) * kMPa;
      grad[1] = grad[2] = 0.0;
      if (d > 0.0 && d < g.thickness) {
        const double crush = M_PI * g.radius * g.radius;
        const double fail = 2.0 * M_PI * g.radius * (g.thickness - d);
        if (law.crush_strength * crush <= law.shear_strength * fail)
          grad[1] = crush * kMPa;
        else
          grad[2] = fail * kMPa;
      }
    }
    return law.Total(d);
  }
  // Sharp: linear in its three parameters; the unit-pressure laws are the gradient.
  oracles::SharpNeedleLaw unit;
  unit.radius = g.radius;
  unit.tip_length = g.tip_length;
  unit.thickness = g.thickness;
  unit.friction = 1.0;
  unit.tip_pressure = unit.body_pressure = unit.crush_strength = kMPa;
  const double g0 = unit.TipFriction(d), g1 = unit.BodyFriction(d), g2 = unit.Crushing(d);
  if (grad) {
    grad[0] = g0;
    grad[1] = g1;
    grad[2] = g2;
  }
  return p[0] * g0 + p[1] * g1 + p[2] * g2;
}

void CheckParameters(const std::vector<FitParameter>& parameters) {
  for (const FitParameter& q : parameters) {
    if (!std::isfinite(q.start) || !std::isfinite(q.lower) || !std::isfinite(q.upper))
      throw Error("parameter " + q.name + ": start " + ShowNumber(q.start) + ", bounds [" +
                  ShowNumber(q.lower) + ", " + ShowNumber(q.upper) + "] must be finite");
    if (!(q.lower < q.upper))
      throw Error("parameter " + q.name + ": lower bound " + ShowNumber(q.lower) +
                  " is not below the upper bound " + ShowNumber(q.upper));
    if (!q.held && (q.start < q.lower || q.start > q.upper))
      throw Error("parameter " + q.name + ": start value " + ShowNumber(q.start) +
                  " lies outside its bounds [" + ShowNumber(q.lower) + ", " + ShowNumber(q.upper) +
                  "]");
  }
}

FitResult FitNeedleLaw(NeedleLawKind kind, const NeedleLawGeometry& g, const ForceCurve& curve,
                       std::vector<FitParameter> parameters) {
  if (parameters.size() != 3)
    throw Error("needle law fit: 3 parameters expected, got " + std::to_string(parameters.size()));
  if (!(g.radius > 0.0) || !(g.thickness > 0.0) ||
      (kind == NeedleLawKind::kSharp && !(g.tip_length > 0.0)))
    throw Error("needle law fit: radius, thickness (and tip length) must be > 0");
  const std::size_t n = curve.displacement.size();
  LeastSquaresProblem lp;
  lp.what = std::string(kind == NeedleLawKind::kBlunt ? "blunt" : "sharp") + " needle law fit to " +
            curve.source;
  lp.num_residuals = static_cast<int>(n);
  lp.residual = [&](const std::vector<double>& p, std::vector<double>& r) {
    r.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      r[i] = LawForce(kind, g, p.data(), curve.displacement[i], nullptr) - curve.force[i];
  };
  lp.jacobian = [&](const std::vector<double>& p, std::vector<double>& jac) {
    jac.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      LawForce(kind, g, p.data(), curve.displacement[i], &jac[3 * i]);
  };
  return SolveLeastSquares(lp, std::move(parameters));
}

}  // namespace stitchsim::calibration
