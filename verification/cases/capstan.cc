// Verification case capstan: the die benchmark (thesis Sections 4.2, 4.5.2 and 5.2) against
// the capstan relation. A yarn (fibre radius 0.5 mm, E = 3 GPa, rho = 1153 kg/m^3) wraps a
// rigid die of radius 5 mm by alpha = pi/2, clamped on the lead-in side and pulled out on the
// lead-out side by 0.1 % of its length with a smooth step over 0.01 s (800 axial transit times:
// quasi-static; on the former meshes below, tripling the pull time changed the ratio by < 2e-4
// at 60 elements and 1e-5 at 120). Segment (capsule) contact with 4 samples per segment, penalty
// k_n = E A / L0, stick stiffness k_t = k_n, contact damping 0.2 of critical. Geometry and oracle:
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
//  - with friction, mu in {0.1, 0.3, 0.5}, on three meshes whose wrap begins and ends at a node
//    (scenes::AlignedDieSetup: 13 r elements on the arc, two leads of 9 r, N = 31 r; rows at
//    r = 2, 4, 8, N = 62, 124, 248, a = 0.332, 0.166, 0.083 mm). The mesh error is derived
//    (oracles::SegmentCapstanRatio): only each chord's midpoint sample touches the die (the
//    midpoint sinks by 4 T a^2 / (r E A) under its k_n / 4, the quarter samples clear the die by
//    a^2 / (32 r), the ratio 128 T / (E A) <= 0.23 here at every a), its force goes half to each
//    node, and the nodes' balance gives T_high / T_low = exp((alpha / b) asinh(mu sin b)),
//    b = a / r_p: below exp(mu alpha) by mu (1 + mu^2) alpha b^2 / 6 (the constant C of the
//    rows), second order. Rows:
//    - the ratio at N = 248 against exp(mu alpha), estimate ChordEstimate (the 124-element
//      error over 4 plus the quasi-static 1e-5);
//    - the observed order on both pairs, 62 -> 124 and 124 -> 248, within 1.8 .. 2.2 (a
//      criterion, kOrderBand; measured 1.92, 2.03 at mu = 0.1, 1.98, 1.99 at 0.3, 1.98, 1.99 at
//      0.5);
//    - the error constant, error / b^2 at N = 248, within a factor 2 of the derived C (a
//      criterion, kOrderBand; the sign must agree; measured -0.0305, -0.0911, -0.1698 against
//      -0.0264, -0.0856, -0.1636: 1.15, 1.06 and 1.04 times C; at 62 and 124 elements 1.11 ..
//      1.18 times C at mu = 0.1, 1.04 .. 1.06 at 0.3, 1.02 .. 1.04 at 0.5);
//    - the distribution T(theta) = T_low exp(mu theta) over the wrap at N = 248 (elements whose
//      midpoint lies on the wrap, one element in from each end: an element's tension is
//      constant over its chord, and measured against the chord's midpoint angle the first-
//      order part cancels to O((a / R)^2)), estimate ChordEstimate of the 124-element value.
//    The same rows at alpha = pi, mu = 0.3, on 44, 88, 176 elements (26 r on the wrap, same a
//    as 31, 62, 124): orders 2.01, 2.00, the constant -0.1733 against the derived -0.1712 (1.01
//    times; 1.02 and 1.01 times at 44 and 88; at 352 elements 0.96 times: the floor, below).
//    And at mu = 0.3 on a helix of 3 pi / 2 advancing 2 mm along the die (57, 114, 228
//    elements, 39 r on the wrap; helix angle psi = 4.4 deg, oracle exp(mu alpha cos psi)): the
//    helix is a geodesic, so its chords kink in the plane of the die's normal, by b = a cos^2(psi)
//    / r_p (its curvature cos^2(psi) / r_p), and turn by alpha cos(psi) in all, so the derived
//    constant is the planar one with alpha cos(psi) (the samples' normals, perpendicular to the
//    axis, lie in that plane): orders 2.04, 2.00, the constant -0.2579 against -0.2561 (1.01
//    times; 1.04 and 1.01 at 57 and 114).
//    A factor 1.05 on the contact's mu fails every one of these rows (the errors become
//    +7.9e-3 .. +4.0e-2 at every mesh: order 0, the constant's sign wrong), and so would C / 2
//    (the node polygon's b^2 / 12 magnitude: 2.1 times off at mu = 0.3, from the measured
//    constants).
//    Measured at mu = 0.3, explicit (0.01 s pull): ratio errors -1.472e-3, -3.243e-4,
//    -8.243e-5, -2.079e-5, -4.587e-6 at N = 31, 62, 124, 248, 496 (orders 2.18, 1.98, 1.99,
//    2.18), against the derived -1.249e-3, -3.124e-4, -7.811e-5, -1.953e-5, -4.882e-6: the
//    remainder is -2.2e-4, -1.2e-5, -4.3e-6, -1.3e-6, +3e-7 (the wrap's ends, which the derived
//    ratio leaves out, and the explicit run's quasi-static error; the IDA twin of the same
//    meshes, quasi-static, has -1.9e-5, -7.4e-6, -3.3e-6 at 31, 62, 124). So the sequence is in
//    its asymptotic range from 62 elements and reaches the explicit run's floor of ~1e-6 at 496
//    (the remainder changes sign there and the order is at the band's edge); at 31 the
//    remainder is 15 % of the error (order 31 -> 62 2.18 .. 2.24 over the three mu). Hence 62,
//    124, 248.
//    Why the former meshes (30 r elements of 0.67 / r mm, the leads each half of what the arc
//    leaves) had erratic orders (ratio errors 3.7e-3, 5.4e-4, 9.3e-5, 3.3e-5, 9.7e-6 at 30 ..
//    480 elements, orders 2.8, 2.5, 1.5, 1.8): their wrap ends fall inside an element, at a
//    phase frac(lead_in / a) = 0.54, 0.10, 0.21, 0.42, 0.85 that changes with the mesh, so the
//    end structure (which node the lead runs to, how the first chords share the contact; the
//    derivation's second root, a mode of alternating contact forces, is set there and decays
//    only as exp(-mu theta) along the wrap) differs from mesh to mesh.
//    The IDA twin (quasi-static) of those meshes: -2.26e-3, -3.13e-4, -7.61e-5, -1.39e-5 at 30
//    .. 240 elements against the derived -1.26e-3, -3.17e-4, -7.94e-5, -1.98e-5, so -1.0e-3 of
//    end effect at 30 elements and +3 .. +6e-6 beyond it (IDA's own tolerance there: rtol 1e-7
//    -> 1e-8 moves the 120-element ratio by 4.5e-6); the explicit run differed from its twin by
//    -1.45e-3, -2.3e-4 and -1.7e-5 at 30, 60 and 120 elements (a 4 times slower pull: -9.3e-5
//    at 60), and held 5 ms after the pull the 240-element ratio moved by 1.2e-4: the end
//    structure relaxes under the yarn's residual vibration. With the ends on nodes, held 5 ms
//    more, the ratio moves by 5.1e-7 (124 elements) and 1.2e-8 (248). Not an end effect, and
//    not removed: with no contact damping at all the ratio is far low on either kind of mesh
//    (-17 % and -31 % at 62 and 124 elements with the ends on nodes, -22 % at the former 120),
//    so the contact damping of 0.2 of critical is part of the model these rows verify.
// The whole case: 19 s on one core (15 explicit runs of 44 to 248 elements and the two frictionless
// ones).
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
// error over 4 (the order 2 of SegmentCapstanRatio's b^2 term, with the constant measured
// there), plus the quasi-static error of the 0.01 s pull, 1e-5 (the explicit runs against IDA's
// quasi-static twin, cases/implicit_ida.cc: 4.9e-6 in T_low, 1.0e-5 in the frictionless
// T_high / T_low).
double ChordEstimate(double e_middle) { return e_middle / 4.0 + 1e-5; }

scenes::DieSetup Setup(double mu, int refine) {
  scenes::DieSetup d;
  d.mu = mu;
  d.elements = 30 * refine;
  d.element_length = 0.67e-3 / refine;
  return d;
}

// A mesh whose wrap begins and ends at a node (see the header): `arc` r elements on the wrap,
// two leads of 9 r (a = 0.666 mm at r = 1 for 13 elements on pi / 2 or 26 on pi).
scenes::DieSetup AlignedSetup(double mu, int refine, double alpha, int arc, double advance) {
  scenes::DieSetup d = scenes::AlignedDieSetup(arc * refine, 9 * refine, alpha, advance);
  d.mu = mu;
  return d;
}

// The rows of three aligned meshes (refinements r, 2 r, 4 r; see the header): the ratio on the
// finest against exp(mu alpha), the observed order on both pairs two-sided, the error constant
// against the derived one, and with `distribution` T(theta) over the finest wrap.
void AlignedRows(const std::string& name, const std::string& label, double mu, double alpha,
                 int arc, double advance, int refine, bool distribution,
                 std::vector<CheckRow>* rows) {
  const scenes::DieSetup setups[3] = {AlignedSetup(mu, refine, alpha, arc, advance),
                                      AlignedSetup(mu, 2 * refine, alpha, arc, advance),
                                      AlignedSetup(mu, 4 * refine, alpha, arc, advance)};
  const CapstanRun runs[3] = {Run(setups[0]), Run(setups[1]), Run(setups[2])};
  const double psi = runs[2].geometry.helix_angle, cos_psi = std::cos(psi);
  const double ratio = oracles::CapstanRatioHelix(mu, alpha, psi);  // exp(mu alpha) when planar
  const bool ok = runs[0].completed && runs[1].completed && runs[2].completed;
  // Signed errors, and each mesh's error over b^2 (b = a cos^2(psi) / r_p, the kink at a node;
  // a / r_p when planar).
  double e[3], c[3];
  for (int k = 0; k < 3; ++k) {
    const double psi_k = runs[k].geometry.helix_angle, cos_k = std::cos(psi_k);
    e[k] = runs[k].t_high / runs[k].t_low / oracles::CapstanRatioHelix(mu, alpha, psi_k) - 1.0;
    const double b = setups[k].element_length * cos_k * cos_k / runs[k].geometry.path_radius;
    c[k] = e[k] / (b * b);
  }
  const double c_derived = oracles::SegmentCapstanConstant(mu, alpha * cos_psi);
  const bool helix = advance != 0.0;
  std::fprintf(stderr,
               "  %s: ratio errors %+.4e %+.4e %+.4e (N = %d, %d, %d), over b^2 %+.4f %+.4f "
               "%+.4f (derived %+.4f), distribution %.3g %.3g %.3g\n",
               label.c_str(), e[0], e[1], e[2], setups[0].elements, setups[1].elements,
               setups[2].elements, c[0], c[1], c[2], c_derived, runs[0].worst_distribution,
               runs[1].worst_distribution, runs[2].worst_distribution);
  char q[160];
  const int n = setups[2].elements;
  std::snprintf(q, sizeof q, "%s: T_high/T_low vs %s, N=%d", label.c_str(),
                helix ? "capstan" : "exp(mu alpha)", n);
  rows->push_back(MakeEstimatedRow(name, q, ratio, ok ? runs[2].t_high / runs[2].t_low : NAN,
                                   ChordEstimate(std::abs(e[1])),
                                   runs[0].wall + runs[1].wall + runs[2].wall));
  for (int k = 0; k < 2; ++k) {
    std::snprintf(q, sizeof q, "%s: |order of the ratio error - 2| / 2, N=%d->%d", label.c_str(),
                  setups[k].elements, setups[k + 1].elements);
    rows->push_back(MakeCriterionRow(name, q,
                                     ok ? std::abs(std::log2(e[k] / e[k + 1]) - 2.0) / 2.0 : NAN,
                                     0.1, kOrderBand, 0.0));
  }
  // The error constant against the derived one (within a factor 2: |log2(C / C_derived)| <= 1;
  // NaN, so failing, when the sign differs).
  std::snprintf(q, sizeof q, "%s: |log2(error / b^2 / (-mu(1+mu^2)alpha%s/6))|, N=%d",
                label.c_str(), helix ? " cos(psi)" : "", n);
  rows->push_back(MakeCriterionRow(name, q, ok ? std::abs(std::log2(c[2] / c_derived)) : NAN, 1.0,
                                   kOrderBand, 0.0));
  if (!distribution) return;
  std::snprintf(q, sizeof q, "%s: max |T(theta)/(T_low e^(mu theta)) - 1|, N=%d", label.c_str(), n);
  rows->push_back(MakeEstimatedRow(name, q, 0.0, ok ? runs[2].worst_distribution : NAN,
                                   ChordEstimate(runs[1].worst_distribution), 0.0, 1.0));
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
  // Three meshes with the wrap's ends on nodes, 62, 124 and 248 elements (a = 0.332, 0.166 and
  // 0.083 mm, a / r_p = 0.060, 0.030, 0.015).
  for (double mu : {0.1, 0.3, 0.5}) {
    std::snprintf(q, sizeof q, "mu=%.1f", mu);
    AlignedRows(name, q, mu, M_PI / 2, 13, 0.0, 2, true, &rows);
  }
  // alpha = pi at mu = 0.3: 26 r elements on the wrap, r = 1, 2, 4 (44, 88, 176 elements, the
  // same a as 31, 62, 124 above).
  AlignedRows(name, "mu=0.3 alpha=pi", 0.3, M_PI, 26, 0.0, 1, false, &rows);
  // A helix of 3 pi / 2 at mu = 0.3, advancing 2 mm along the die: 39 r elements on the wrap,
  // r = 1, 2, 4 (57, 114, 228 elements of 0.668 / r mm; helix angle psi = 4.4 deg, oracle
  // exp(mu alpha cos psi), 0.4 % below the planar exp(mu alpha), which the rows resolve).
  AlignedRows(name, "mu=0.3 helix 3pi/2", 0.3, 1.5 * M_PI, 39, 2e-3, 1, false, &rows);
  return rows;
}

}  // namespace stitchsim::cases
