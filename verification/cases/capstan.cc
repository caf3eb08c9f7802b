// Verification case capstan: the die benchmark (thesis Sections 4.2, 4.5.2 and 5.2) against
// the capstan relation. A yarn (fibre radius 0.5 mm, E = 3 GPa, rho = 1153 kg/m^3) wraps a
// rigid die of radius 5 mm by alpha = pi/2, clamped on the lead-in side and pulled out on the
// lead-out side by 0.1 % of its length with a smooth step over 0.01 s (800 axial transit times:
// quasi-static; tripling the pull time changes the ratio by < 2e-4 at 60 elements and 1e-5 at
// 120). Segment (capsule) contact with 4 samples per segment, penalty k_n = E A / L0, stick
// stiffness k_t = k_n, contact damping 0.2 of critical. Geometry and oracle:
// scenes/die.cc and verification/oracles/capstan.h. Rows, and why each tolerance:
//  - frictionless (mu = 0): T_high / T_low = 1 and T_low against Hooke's law over the path,
//    T = E A delta / L (our version of the thesis's Eq. 4.4, 51.1 MPa Hooke against 49.1 MPa
//    simulated). Both at 120 elements (L_e = 0.1675 mm). The tension falls short of Hooke's
//    law by the penalty penetration, which shrinks the wrap and so the path: the die is touched
//    by one or two of a chord's four samples (k_n / 4 each), so the wrap radius drops by about
//    4 T a / (R k_n) and the path by alpha times that, 4 alpha a^2 / (R L) = 1.6e-3 of the pull
//    at this mesh (measured 1.6e-3; 3.9e-4 with penalty_factor 4, 4.2e-5 with 16, and it falls
//    as a^2). Estimate: the 60-element run's deviation over 4 (measured 6.2e-3 -> 1.6e-3),
//    plus 1e-5. The ratio's estimate: see the row (the capsule's tilted normals, second order
//    in a / R, read at 60 elements).
//  - with friction, mu in {0.1, 0.3, 0.5}: the ratio at 120 elements against exp(mu alpha),
//    and the distribution T(theta) = T_low exp(mu theta) over the wrap at 120 elements
//    (elements whose midpoint lies on the wrap, one element in from each end: an element's
//    tension is constant over its chord, a / R = 0.03 rad, and measured against the chord's
//    midpoint angle the first-order part cancels to O((a / R)^2)); both with the estimate of
//    ChordEstimate below: the error at 60 elements over 4 (the chord error's order 2, the
//    polygon's kinks mu alpha (a/R)^2 / 12 in the ratio) plus the quasi-static 1e-5. And the
//    observed order of the ratio error between 30 and 120 elements (a = 0.67 and 0.1675 mm),
//    a bound >= 1.9: the three meshes' errors do not fall at one order (see ChordEstimate), so
//    no two-sided order is asserted; the sequence goes on falling to 480 elements (9.7e-6 at
//    mu = 0.3, the orders 2.8, 2.5, 1.5, 1.8 from 30 elements on). The ratio at the end of the
//    pull also depends on how the motion stopped: held 5 ms more, the 240-element ratio falls
//    by a further 1.2e-4, and with no contact damping at all the ratio at the end of the pull
//    is 27 % low: the wrap relaxes under the yarn's residual vibration, which the measured
//    errors carry. Where the sequence flattens: at mu = 0.3 the IDA twin (cases/implicit_ida.cc,
//    the same 120-element model solved quasi-statically) is 7.6e-5 off exp(mu alpha) and the
//    explicit run 9.3e-5, so about 2-3e-5 of the explicit error at 120 elements is the 0.01 s
//    pull's quasi-static error (the twin measures 2.8e-5 in the ratio; it falls as 1 / T), the
//    floor the finer meshes run into. Below it the mesh error itself does not fall at order 2
//    either: 60 -> 120 elements, explicit 5.4e-4 less its ~3e-5 against IDA's 7.6e-5, order
//    2.7. A second-order constant plus a large higher-order term at these a / R (0.12 .. 0.03),
//    or a term of the capsule's sampling; not resolved, so the orders stay a one-sided bound.
#include "verification/oracles/capstan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/solver/explicit_solver.h"
#include "scenes/die.h"
#include "verification/cases/cases.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace {

struct CapstanRun {
  double t_low = 0.0, t_high = 0.0;
  double worst_distribution = 0.0;  // max |T_e / (T_low exp(mu theta_e)) - 1| on the wrap
  scenes::DieGeometry geometry;
  double alpha = 0.0;  // the wrap angle run [rad]
  bool completed = false;
  double wall = 0.0;
};

CapstanRun Run(const scenes::DieSetup& d) {
  CapstanRun out;
  const SceneSpec s = scenes::DieScene(d, &out.geometry);
  out.alpha = d.alpha;
  PreparedRun run = PrepareRun(s);
  Model& m = run.model;
  Stopwatch w;
  ExplicitSolver solver(m, run.settings);
  const RunResult r = solver.Run();
  out.wall = w.Seconds();
  out.completed = r.status == RunStatus::kCompleted;
  const std::vector<double> N = m.trusses[0].AxialForces(m.nodes);
  out.t_low = N.front();
  out.t_high = N.back();
  const double dtheta = d.element_length / (d.die_radius + d.fibre_radius);
  for (int e = 0; e < static_cast<int>(N.size()); ++e) {
    const double x = 0.5 * (m.nodes.Position(e, 0) + m.nodes.Position(e + 1, 0));
    const double y = 0.5 * (m.nodes.Position(e, 1) + m.nodes.Position(e + 1, 1));
    double theta = std::atan2(x, y);  // clockwise from the top of the die
    if (theta < -0.5 * dtheta) theta += 2.0 * M_PI;
    if (theta < dtheta || theta > d.alpha - dtheta) continue;
    const double expected = oracles::CapstanTension(out.t_low, d.mu, theta);
    out.worst_distribution = std::max(out.worst_distribution, std::abs(N[e] / expected - 1.0));
  }
  return out;
}

// The estimate on the finest of three meshes (element lengths a, a/2, a/4): the middle mesh's
// error over 4 (the chord error's order 2 with the constant measured there), plus the
// quasi-static error of the 0.01 s pull, 1e-5 (the explicit runs against IDA's quasi-static
// twin, cases/implicit_ida.cc: 4.9e-6 in T_low, 1.0e-5 in the frictionless T_high / T_low).
// Not the order the meshes show: it is erratic (ratio errors 3.2e-3, 4.9e-4, 2.1e-5 for
// mu = 0.1, 8.6e-3, 6.6e-4, 1.8e-4 for mu = 0.5: observed orders 4.6 and 1.9 on the last
// pair), so extrapolating with it under-estimates the finest error by up to 3 (mu = 0.5).
double ChordEstimate(double e_middle) { return e_middle / 4.0 + 1e-5; }

scenes::DieSetup Setup(double mu, int refine) {
  scenes::DieSetup d;
  d.mu = mu;
  d.elements = 30 * refine;
  d.element_length = 0.67e-3 / refine;
  return d;
}

}  // namespace

std::vector<CheckRow> RunCapstan() {
  const std::string name = "capstan";
  std::vector<CheckRow> rows;
  char q[128];
  {  // Frictionless: Hooke's law and a uniform tension.
    const scenes::DieSetup d = Setup(0.0, 4);
    const CapstanRun r = Run(d);
    const double ea = 3e9 * M_PI * d.fibre_radius * d.fibre_radius;
    const double hooke = ea * r.geometry.delta / r.geometry.length;
    // Not exactly 1 even at rest: a capsule sample off its chord's midpoint is pushed along
    // the radius, which is tilted from the chord's normal, so the contact has a part along the
    // chord (the KINSOL twin's static answer is 1.9e-5 off, cases/implicit.cc). Estimate: the
    // deviation with 60 elements over 4 (second order in a / R), plus the 1e-5 the explicit
    // run and the static twin differ by.
    const CapstanRun r60 = Run(Setup(0.0, 2));
    const double e60 = std::abs(r60.t_high / r60.t_low - 1.0);
    std::fprintf(stderr, "  mu=0: |T_high/T_low - 1| %.3g (120 elements), %.3g (60)\n",
                 std::abs(r.t_high / r.t_low - 1.0), e60);
    rows.push_back(MakeEstimatedRow(name, "mu=0: T_high/T_low (uniform tension), N=120", 1.0,
                                    r.completed ? r.t_high / r.t_low : NAN, e60 / 4.0 + 1e-5,
                                    r.wall + r60.wall));
    // Hooke's law: short by the penalty penetration of the wrap (its path shortens by alpha
    // times the penetration, which is second order in a / R: the contact force per element
    // is T a / R over a penalty E A / a), so the estimate is the 60-element run's deviation
    // over 4, plus the 1e-5 of the ratio row.
    const double hooke60 = ea * r60.geometry.delta / r60.geometry.length;
    const double h60 = std::abs(r60.t_low / hooke60 - 1.0);
    std::fprintf(stderr, "  mu=0: |T_low / Hooke - 1| %.3g (120 elements), %.3g (60)\n",
                 std::abs(r.t_low / hooke - 1.0), h60);
    rows.push_back(MakeEstimatedRow(name, "mu=0: stress vs Hooke E delta/L [MPa], N=120",
                                    1e-6 * hooke / (M_PI * d.fibre_radius * d.fibre_radius),
                                    1e-6 * r.t_low / (M_PI * d.fibre_radius * d.fibre_radius),
                                    h60 / 4.0 + 1e-5, 0.0));
  }
  for (double mu : {0.1, 0.3, 0.5}) {
    const scenes::DieSetup coarse = Setup(mu, 1), middle = Setup(mu, 2), fine = Setup(mu, 4);
    const CapstanRun rc = Run(coarse), rm = Run(middle), rf = Run(fine);
    const double ratio = oracles::CapstanRatio(mu, fine.alpha);
    const double e_coarse = std::abs(rc.t_high / rc.t_low / ratio - 1.0);
    const double e_middle = std::abs(rm.t_high / rm.t_low / ratio - 1.0);
    const double e_fine = std::abs(rf.t_high / rf.t_low / ratio - 1.0);
    std::fprintf(stderr, "  mu=%.1f: ratio errors %.3g %.3g %.3g, distribution %.3g %.3g %.3g\n",
                 mu, e_coarse, e_middle, e_fine, rc.worst_distribution, rm.worst_distribution,
                 rf.worst_distribution);
    std::snprintf(q, sizeof q, "mu=%.1f: T_high/T_low vs exp(mu alpha), N=120", mu);
    rows.push_back(MakeEstimatedRow(name, q, ratio, rf.completed ? rf.t_high / rf.t_low : NAN,
                                    ChordEstimate(e_middle), rc.wall + rm.wall + rf.wall));
    std::snprintf(q, sizeof q, "mu=%.1f: observed order of the ratio error, N=30->120", mu);
    rows.push_back(MakeAtLeastRow(name, q, 1.9, std::log(e_coarse / e_fine) / std::log(4.0), 0.0,
                                  RowKind::kBound, "one-sided, two meshes; the chord's order 2"));
    std::snprintf(q, sizeof q, "mu=%.1f: max |T(theta)/(T_low e^(mu theta)) - 1|, N=120", mu);
    rows.push_back(MakeEstimatedRow(name, q, 0.0, rf.completed ? rf.worst_distribution : NAN,
                                    ChordEstimate(rm.worst_distribution), 0.0, 1.0));
  }
  // Larger wraps at mu = 0.3: alpha = pi (planar, 45 -> 180 elements) and a helix of 3 pi / 2
  // advancing 2 mm along the die (60 -> 240 elements; helix angle 4.4 deg, oracle
  // exp(mu alpha cos psi), 0.4 % below the planar exp(mu alpha), which the tolerance resolves).
  // Same tolerances and reasons as above.
  for (int helix = 0; helix < 2; ++helix) {
    scenes::DieSetup coarse = Setup(0.3, 1);
    coarse.alpha = helix ? 1.5 * M_PI : M_PI;
    coarse.elements = helix ? 60 : 45;
    coarse.helix_advance = helix ? 2e-3 : 0.0;
    scenes::DieSetup middle = coarse, fine = coarse;
    middle.elements *= 2;
    middle.element_length /= 2;
    fine.elements *= 4;
    fine.element_length /= 4;
    const CapstanRun rc = Run(coarse), rm = Run(middle), rf = Run(fine);
    auto error = [](const CapstanRun& r) {
      return std::abs(r.t_high / r.t_low /
                          oracles::CapstanRatioHelix(0.3, r.alpha, r.geometry.helix_angle) -
                      1.0);
    };
    const double ratio_f = oracles::CapstanRatioHelix(0.3, fine.alpha, rf.geometry.helix_angle);
    const double e_coarse = error(rc), e_middle = error(rm), e_fine = error(rf);
    std::fprintf(stderr, "  wrap %.3g: ratio errors %.3g %.3g %.3g\n", coarse.alpha, e_coarse,
                 e_middle, e_fine);
    const char* what = helix ? "helix 3pi/2" : "alpha=pi";
    std::snprintf(q, sizeof q, "mu=0.3 %s: T_high/T_low vs capstan, N=%d", what, fine.elements);
    rows.push_back(MakeEstimatedRow(name, q, ratio_f, rf.completed ? rf.t_high / rf.t_low : NAN,
                                    ChordEstimate(e_middle), rc.wall + rm.wall + rf.wall));
    std::snprintf(q, sizeof q, "mu=0.3 %s: observed order of the ratio error, N=%d->%d", what,
                  coarse.elements, fine.elements);
    rows.push_back(MakeAtLeastRow(name, q, 1.9, std::log(e_coarse / e_fine) / std::log(4.0), 0.0,
                                  RowKind::kBound, "one-sided, two meshes; the chord's order 2"));
  }
  return rows;
}

}  // namespace stitchsim::cases
