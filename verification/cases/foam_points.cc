// Verification case foam, sections 3.-6. (the rest, and the oracle of the uniaxial rows, in
// foam.cc):
// 3. Hydrostatic compression and tension of one element on the axis, 51 WF: every DOF
//    prescribed (u_r = -e r, u_z = -e z by a smooth step over 10 ms to e = 0.02, tension
//    e = -0.01; the axis nodes' u_r = 0 from the generator is the field there), so the
//    element's centre rates are exactly d_rr = d_zz = d_tt: its hoop rate mean(u_r) / r_c is
//    exact for a linear field, on the axis too, which is why the axis was chosen (the hoop
//    term is tested where half the nodes have r = 0). Rows: the pressure of the first step
//    with eps_vol_pl > 0 against pc0 = sigma_c0 / k = 0.8 MPa: the trial overshoots by up to
//    one step's elastic pressure increment (printed), but the return lands on pc(eps_vol_pl) =
//    pc0 + slope x d eps_vol_pl with slope 0 (the first table segment is flat), so the error
//    is the return's: |F| / B <= 1e-12 on the axis is |p - pc| <= 1e-12 (pc + pt) / 2, a strict
//    bound (the tolerance, relative to the yield pressure), plus 16 epsilon of round-off; in
//    tension, the first dilating step's pressure against -pt = -kt pc0 = -0.08 MPa (same
//    reasons), and the largest |p + pt| / pt over all later plastic steps, the same bound (pt
//    does not harden and pc never drops below pc0: perfectly plastic).
// 4. Elastic wave in a foam column, 51 WF (nu = 0, E = 75 MPa, rho = 52 kg/m^3,
//    c = sqrt(E / rho) = 1201 m/s), 1 x 100 elements of h = 1 mm on the axis (radius 1 mm):
//    the top moved 4 um by a smooth step over t_p = 40 h / c (a velocity pulse 40 elements
//    long, strain 1.9e-4: elastic), the bottom held. Row: the time of the peak of the mass-
//    weighted axial velocity of the node row 50 mm down (parabola through the peak step and
//    its neighbours) against t_p / 2 + d / c; the lumped mesh's group velocity lags c by
//    (k h)^2 / 8 (1 - (c dt / h)^2) for the pulse's wavenumber k h = 2 pi / 40, second order
//    in h, so the estimate is the error of the same column with 50 square elements over 4
//    (see WaveRows for the measured sequence), and the parabola locates the sampled peak to a
//    small part of dt. The row average takes out the
//    radial shear that the axis node's smaller mass (1/3 of the element's, for half its force)
//    excites.
// 5. Objectivity: one element at r in [100, 101] mm, z in [0, 1] mm (off the axis), compressed
//    axially by 30 % through the solver (plastic; 71 RIST without damage), then rotated
//    rigidly in the r-z plane about its node average by 90 degrees in 6 and in 900 committed
//    updates of the group (AddInternalForces at the exactly rotated positions: the solver
//    prescribes a DOF as magnitude x scalar amplitude, which cannot follow a circle, and a
//    chord path is not rigid: its midpoint contracts by dtheta^2 / 8, which a point on the
//    yield surface would answer plastically). The axisymmetric restriction: a rotation of the
//    meridian section is not a rigid motion of the ring, whose hoop stretch changes with r.
//    About the node average, though, the element's one hoop rate mean(du_r) / r_c is exactly
//    0 and the mid-step gradient of a rotation has no symmetric part, so for the one-point
//    element this IS a rigid motion (and at r = 100 mm the ring's real hoop stretch at the
//    corners differs from 1 by < h / (sqrt 2 r) = 0.7 %). Rows: max(|dp| / p, |dq| / q) over
//    the rotation for both step counts, and the largest stress component's difference from
//    R sigma R^T over |sigma|: the Hughes-Winget update of a mid-step spin is exactly the
//    rotation, so the error is round-off (16 epsilon E / sigma0, see ObjectivityRows) and the
//    material's zero increment, which returns to |F| / B < 1e-12.
// 6. Damage, 71 RIST as in its file (linear evolution, eps_D = 1.1, G_f = 1.0 J/m^2): the
//    element of 1. (default bulk viscosity), compressed by a smooth step over 20 ms that ends
//    at 0.3 % of strain past the deletion strain, so that the damage phase (a PEEQ range
//    u_f / L_e = 1.15e-3) takes about 200 steps; L_e is the length the group passes to the
//    material, char_length(0) = sqrt(A_0) = 1 mm. Rows:
//    (a) PEEQ at deletion against eps_D + u_f / L_e, u_f = 2 G_f / sigma_y0, sigma_y0 = the
//        table's sigma_c at eps_vol_pl = eps_D (uniaxial: PEEQ = eps_vol_pl). The element is
//        deleted at the end of the first step with D >= 1, so PEEQ overshoots by less than one
//        step's increment: a strict bound, the largest increment of the damage phase over the
//        expected value.
//    (b) the energy the element takes from initiation to deletion, the sum of its E_I
//        increments each over its current volume 2 pi r_c A (the step crossing eps_D with the
//        share of its PEEQ increment past eps_D), against G_f / L_e, the triangle
//        sigma_y0 u_f / 2 over L_e. A strict bound: the hardening over the damage phase (slope
//        H) adds H U / (3 sigma_y0) to the triangle (U = u_f / L_e) and the elastic strain it
//        takes on adds up to H / E (the stress (1 - D) sigma_bar times d sigma_bar / E); the
//        end steps add at most one step's share, dPEEQ / U (measured +3.6e-3 against the bound
//        1.1e-2). The elastic energy stored at initiation, sigma_y0^2 / 2E = 14 G_f / L_e, is
//        not in the sum (the strain is not recovered): it stays in E_I as eroded energy.
//    (c) the element is deleted (count 1, exact), and the ledger closes after the deletion:
//        |balance error| / largest energy, first order in dt (the deletion ends a step): the
//        estimate is twice its change at half the increment (deleted at zero stress, so removing
//        it changes no force; see 2.).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "verification/cases/foam.h"
#include "verification/support/common.h"

namespace stitchsim::cases::foam {

namespace {

double ElementVolume(const Model& m, const AxisymQuadGroup& g, int e) {
  const std::array<int, 4> n = g.element_nodes(e);
  double r[4], z[4];
  for (int a = 0; a < 4; ++a) {
    r[a] = m.nodes.Position(n[a], 0);
    z[a] = m.nodes.Position(n[a], 1);
  }
  const double area = 0.5 * ((r[2] - r[0]) * (z[3] - z[1]) - (r[3] - r[1]) * (z[2] - z[0]));
  return 2.0 * M_PI * 0.25 * (r[0] + r[1] + r[2] + r[3]) * area;
}

double Mises(const double* s) {
  const double p = (s[0] + s[1] + s[2]) / 3.0;
  const double a = s[0] - p, b = s[1] - p, c = s[2] - p;
  return std::sqrt(1.5 * (a * a + b * b + c * c + 2.0 * s[3] * s[3]));
}

// ---------------------------------------------------------------------------------------------
// 1 and 2: uniaxial compression between frictionless plates.

}  // namespace

void HydrostaticRows(const FoamData& f, std::vector<CheckRow>& rows) {
  const CrushableFoam mat(f.par);
  for (int tension = 0; tension < 2; ++tension) {
    Model m;
    AddAxisymMesh(m, SingleElement(), std::make_shared<CrushableFoam>(f.par));
    const double h = 1e-3, sign = tension ? 1.0 : -1.0;
    const double strain = tension ? 0.01 : 0.02;  // linear strain magnitude at the end
    const double T = 10e-3;
    const Amplitude a{AmplitudeShape::kSmoothStep, 0.0, T};
    m.Fix("foam.bottom", 1);
    m.Prescribe("foam.top", 1, sign * strain * h, a);
    m.Prescribe("foam.outer", 0, sign * strain * h, a);
    m.AssembleMass();
    ExplicitSettings es;
    es.duration = T;
    es.output_interval = 1e-300;
    PreparedRun run = PrepareRun(std::move(m), {}, es);
    const AxisymQuadGroup& g = run.model.axisym[0];
    double p_prev = 0.0, dp_max = 0.0, p_first = NAN, worst_after = 0.0;
    bool yielded = false;
    ExplicitSolver solver(run.model, run.settings);
    solver.AddObserver([&](const StepInfo&) {
      const double p = g.pressure(0), ev = g.state(0)[CrushableFoam::kEpsVolPl];
      const bool plastic = tension ? ev < 0.0 : ev > 0.0;
      if (!yielded) dp_max = std::max(dp_max, std::abs(p - p_prev));
      if (plastic && !yielded) {
        yielded = true;
        p_first = p;
      } else if (plastic && tension) {
        worst_after = std::max(worst_after, std::abs(p + mat.pt()) / mat.pt());
      }
      p_prev = p;
    });
    Stopwatch w;
    const RunResult r = solver.Run();
    const bool ok = r.status == RunStatus::kCompleted && yielded;
    // On the hydrostatic axis |F| / B <= 1e-12 puts p within 1e-12 (pc + pt) / 2 of the
    // surface (a strict bound), plus the round-off of the 16 or so operations of the return.
    const double reference = tension ? mat.pt() : mat.pc0();
    const double bound = 1e-12 * 0.5 * (mat.pc0() + mat.pt()) / reference + RoundoffEstimate(16.0);
    std::fprintf(stderr,
                 "  51WF hydrostatic %s: largest elastic step dp %.3g of the yield "
                 "pressure (the trial's overshoot)\n",
                 tension ? "tension" : "compression", dp_max / reference);
    if (!tension) {
      rows.push_back(
          MakeBoundedErrorRow(kName, "51WF hydrostatic compression: p at first eps_vol_pl>0 [MPa]",
                              1e-6 * mat.pc0(), ok ? 1e-6 * p_first : NAN, bound, w.Seconds()));
    } else {
      rows.push_back(
          MakeBoundedErrorRow(kName, "51WF hydrostatic tension: p at first eps_vol_pl<0 [MPa]",
                              -1e-6 * mat.pt(), ok ? 1e-6 * p_first : NAN, bound, w.Seconds()));
      rows.push_back(MakeBoundedErrorRow(kName,
                                         "51WF hydrostatic tension: max |p+pt|/pt after yield", 0.0,
                                         ok ? worst_after : NAN, bound, 0.0, 1.0));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 4: elastic wave arrival.

namespace {

// The column of 4. with n elements over its 100 mm (the pulse length fixed at 40 mm): the peak
// time of the node row 50 mm down, the expected t_p / 2 + d / c and the wall time.
struct WavePeak {
  double t_peak = NAN, expected = NAN, wall = 0.0;
};

WavePeak RunWaveColumn(const FoamData& f, int n) {
  const double height = 0.1, h = height / n, E = f.par.youngs_modulus, rho = f.par.density;
  const double c = std::sqrt(E / rho);
  const double tp = 40e-3 / c;
  Model m;
  AxisymMeshSpec s;
  s.r_outer = h;  // square elements at every n: the same Courant number
  s.height = height;
  s.elements_z = n;
  const AxisymMesh mesh = AddAxisymMesh(m, s, std::make_shared<CrushableFoam>(f.par));
  m.Fix("foam.bottom", 1);
  m.Prescribe("foam.top", 1, -4e-6, {AmplitudeShape::kSmoothStep, 0.0, tp});
  m.AssembleMass();
  const int row = n / 2;  // the node row 50 mm below the top
  const int n0 = mesh.first_node + row * mesh.nodes_r, n1 = n0 + 1;
  const double depth = s.height - m.nodes.X[1][n0];
  const double m0 = m.nodes.mass[n0], m1 = m.nodes.mass[n1];
  ExplicitSettings es;
  es.duration = tp / 2 + 1.3 * depth / c;
  es.output_interval = 1e-300;
  std::vector<double> ts, vs;
  PreparedRun run = PrepareRun(std::move(m), {}, es);
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo& i) {
    ts.push_back(i.time);
    vs.push_back(((*i.velocity)[1][n0] * m0 + (*i.velocity)[1][n1] * m1) / (m0 + m1));
  });
  Stopwatch w;
  const RunResult r = solver.Run();
  WavePeak out;
  out.wall = w.Seconds();
  out.expected = tp / 2 + depth / c;
  const std::size_t k = std::min_element(vs.begin(), vs.end()) - vs.begin();
  if (r.status == RunStatus::kCompleted && k > 0 && k + 1 < vs.size()) {
    const double a = vs[k - 1], b = vs[k], cc = vs[k + 1];
    out.t_peak = ts[k] + 0.5 * (a - cc) / (a - 2 * b + cc) * (ts[k + 1] - ts[k]);
  }
  return out;
}

}  // namespace

void WaveRows(const FoamData& f, std::vector<CheckRow>& rows) {
  const WavePeak fine = RunWaveColumn(f, 100), coarse = RunWaveColumn(f, 50);
  // The lag is second order in h (at least: the group velocity's), so the error at 100
  // elements is estimated as the 50-element column's over 4 (square elements in both, the same
  // Courant number). Measured: 2.2e-2, 1.45e-3, 5.0e-5, 1.0e-4, -4.1e-5 at 25, 50, 100, 200,
  // 400 elements: the coarse columns fall faster than second order, the fine ones sit at a
  // floor of about 1e-4 (0.01-0.02 of a step) whose cause we have not found, below the
  // estimate.
  const double e50 = std::abs(coarse.t_peak / coarse.expected - 1.0);
  std::fprintf(stderr, "  51WF column: peak time error %.3g (100 elements), %.3g (50)\n",
               std::abs(fine.t_peak / fine.expected - 1.0), e50);
  rows.push_back(MakeEstimatedRow(kName,
                                  "51WF column 1x100: pulse peak at 50 mm vs t_p/2 + d/c [s]",
                                  fine.expected, fine.t_peak, e50 / 4.0, fine.wall + coarse.wall));
}

// ---------------------------------------------------------------------------------------------
// 5: objectivity.

void ObjectivityRows(const FoamData& f, std::vector<CheckRow>& rows) {
  const double h = 1e-3, r0 = 0.1;
  double worst_pq[2] = {0.0, 0.0}, worst_tensor = 0.0, sigma0_scale = INFINITY;
  bool ok = true;
  Stopwatch w;
  for (int variant = 0; variant < 2; ++variant) {
    const int steps = variant == 0 ? 6 : 900;
    Model m;
    AxisymMeshSpec s;
    s.r_inner = r0;
    s.r_outer = r0 + h;
    s.height = h;
    AddAxisymMesh(m, s, std::make_shared<CrushableFoam>(f.par));
    m.Fix("foam.bottom", 1);
    const double T = 2e-3;
    m.Prescribe("foam.top", 1, -0.3 * h, {AmplitudeShape::kSmoothStep, 0.0, T});
    m.AssembleMass();
    ExplicitSettings es;
    es.duration = T;
    PreparedRun run = PrepareRun(std::move(m), {}, es);
    ExplicitSolver solver(run.model, run.settings);
    const RunResult r = solver.Run();
    AxisymQuadGroup& g = run.model.axisym[0];
    ok = ok && r.status == RunStatus::kCompleted && g.state(0)[CrushableFoam::kEpsVolPl] > 0.1;
    const double p0 = g.pressure(0), q0 = Mises(g.stress(0));
    const double* s0p = g.stress(0);
    const double s0[4] = {s0p[0], s0p[1], s0p[2], s0p[3]};
    const double norm =
        std::sqrt(s0[0] * s0[0] + s0[1] * s0[1] + s0[2] * s0[2] + 2.0 * s0[3] * s0[3]);
    sigma0_scale = std::min({sigma0_scale, std::abs(p0), q0, norm});
    // Positions at the end of the compression and their node average.
    const std::array<int, 4> nodes = g.element_nodes(0);
    double x[4][2], c[2] = {0.0, 0.0};
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 2; ++d) {
        x[a][d] = run.model.nodes.Position(nodes[a], d);
        c[d] += 0.25 * x[a][d];
      }
    const double total = 0.5 * M_PI;
    double t = r.end_time;
    for (int k = 1; k <= steps; ++k) {
      const double th = total * k / steps, cs = std::cos(th), sn = std::sin(th);
      for (int a = 0; a < 4; ++a) {
        const double dr = x[a][0] - c[0], dz = x[a][1] - c[1];
        const int n = nodes[a];
        run.model.nodes.u[0][n] = c[0] + cs * dr - sn * dz - run.model.nodes.X[0][n];
        run.model.nodes.u[1][n] = c[1] + sn * dr + cs * dz - run.model.nodes.X[1][n];
      }
      t += 1e-7;
      g.AddInternalForces(run.model.nodes, t, true);
      const double dp = std::abs(g.pressure(0) / p0 - 1.0);
      const double dq = std::abs(Mises(g.stress(0)) / q0 - 1.0);
      worst_pq[variant] = std::max({worst_pq[variant], dp, dq});
    }
    // sigma' = R sigma R^T in the (r, z) plane, R the rotation by +90 degrees (r -> z).
    const double cs = std::cos(total), sn = std::sin(total);
    const double rr = cs * cs * s0[0] - 2 * cs * sn * s0[3] + sn * sn * s0[1];
    const double zz = sn * sn * s0[0] + 2 * cs * sn * s0[3] + cs * cs * s0[1];
    const double rz = cs * sn * (s0[0] - s0[1]) + (cs * cs - sn * sn) * s0[3];
    const double* s1 = g.stress(0);
    worst_tensor = std::max({worst_tensor, std::abs(s1[0] - rr) / norm, std::abs(s1[1] - zz) / norm,
                             std::abs(s1[2] - s0[2]) / norm, std::abs(s1[3] - rz) / norm});
  }
  // Round-off: the kernel forms the strain increment from displacement increments (each the
  // element's size, rounded at both steps' ends: 4 nodes x 2 coordinates x 2 roundings), E /
  // sigma0 times larger in the stress (sigma0 the smallest of p, q and |sigma| before the
  // rotation); it does not accumulate over the steps (each step's displacement is set anew,
  // so the increments' roundings telescope). Estimate 16 epsilon E / sigma0, plus the
  // return's 1e-12.
  const double estimate = RoundoffEstimate(16.0, f.par.youngs_modulus / sigma0_scale) + 1e-12;
  std::fprintf(stderr, "  71RIST objectivity: round-off estimate %.3g (E / sigma0 %.3g)\n",
               estimate, f.par.youngs_modulus / sigma0_scale);
  rows.push_back(MakeEstimatedRow(kName,
                                  "71RIST objectivity: 90 deg in 6 steps, max |dp|/p, |dq|/q", 0.0,
                                  ok ? worst_pq[0] : NAN, estimate, w.Seconds(), 1.0));
  rows.push_back(MakeEstimatedRow(kName,
                                  "71RIST objectivity: 90 deg in 900 steps, max |dp|/p, |dq|/q",
                                  0.0, ok ? worst_pq[1] : NAN, estimate, 0.0, 1.0));
  rows.push_back(MakeEstimatedRow(kName,
                                  "71RIST objectivity: max |sigma - R sigma0 R^T| / |sigma0|", 0.0,
                                  ok ? worst_tensor : NAN, estimate, 0.0, 1.0));
}

// ---------------------------------------------------------------------------------------------
// 6: damage and deletion.

namespace {

// The damage element of 6. run at the given safety factor on the stable increment.
struct DamageRun {
  double peeq_del = NAN, uf_l = NAN, slope = NAN, sy0 = NAN, le = NAN;  // the oracle's parts
  double peeq_at_deletion = NAN, dpeeq_max = 0.0, dissipated = 0.0, balance = NAN;
  int deleted = 0;
  bool ok = false;
  double wall = 0.0;
};

DamageRun RunDamageElement(const FoamData& f, double safety_factor) {
  const DuctileDamageParameters& dp = *f.par.damage;
  const HardeningCurve& hc = f.par.hardening;
  const double E = f.par.youngs_modulus;
  Model m;
  AxisymQuadSettings qs;
  qs.delete_inverted = true;  // the material can fail
  AddAxisymMesh(m, SingleElement(), std::make_shared<CrushableFoam>(f.par), qs);
  DamageRun out;
  const double h = 1e-3;
  out.le = m.axisym[0].char_length(0);
  out.sy0 = hc.Evaluate(dp.initiation_strain);
  out.uf_l = 2.0 * dp.fracture_energy / out.sy0 / out.le;
  out.peeq_del = dp.initiation_strain + out.uf_l;
  out.slope = (hc.Evaluate(out.peeq_del) - out.sy0) / out.uf_l;
  const double e_del = 1.0 - std::exp(-(out.peeq_del + hc.Evaluate(out.peeq_del) / E));
  const double e_end = e_del + 0.003, T = 20e-3;
  m.Fix("foam.bottom", 1);
  m.Prescribe("foam.top", 1, -e_end * h, {AmplitudeShape::kSmoothStep, 0.0, T});
  m.AssembleMass();
  ExplicitSettings es;
  es.duration = 1.05 * T;
  es.output_interval = 1e-300;
  es.safety_factor = safety_factor;
  PreparedRun run = PrepareRun(std::move(m), {}, es);
  const AxisymQuadGroup& g = run.model.axisym[0];
  double peeq_prev = 0.0, energy_prev = 0.0;
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo&) {
    const double peeq = g.state(0)[CrushableFoam::kPeeq];
    const double energy = g.element_energy(0);
    if (std::isnan(out.peeq_at_deletion) && peeq > dp.initiation_strain) {
      // The step that crosses eps_D counts with the fraction of its PEEQ increment past it.
      const double from = std::max(peeq_prev, dp.initiation_strain);
      const double share = (peeq - from) / (peeq - peeq_prev);
      out.dissipated += share * (energy - energy_prev) / ElementVolume(run.model, g, 0);
      out.dpeeq_max = std::max(out.dpeeq_max, peeq - from);
      if (g.deleted(0)) out.peeq_at_deletion = peeq;
    }
    peeq_prev = peeq;
    energy_prev = energy;
  });
  Stopwatch w;
  const RunResult r = solver.Run();
  out.wall = w.Seconds();
  out.ok = r.status == RunStatus::kCompleted && !std::isnan(out.peeq_at_deletion);
  out.deleted = g.num_deleted();
  out.balance = r.ledger.relative_error();
  return out;
}

}  // namespace

void DamageRows(const FoamData& f, std::vector<CheckRow>& rows) {
  const DuctileDamageParameters& dp = *f.par.damage;
  const double E = f.par.youngs_modulus;
  const DamageRun d = RunDamageElement(f, ExplicitSettings().safety_factor);
  // The same element at half the increment: the deletion happens at the end of a step, so the
  // balance error is first order in dt (measured 6.5e-10, 3.9e-10 at half the increment), and
  // its estimate is twice the change.
  const DamageRun half = RunDamageElement(f, 0.5 * ExplicitSettings().safety_factor);
  std::fprintf(stderr, "  71RIST damage: balance error %.3g, at half the increment %.3g\n",
               d.balance, half.balance);
  rows.push_back(MakeBoundedErrorRow(kName, "71RIST damage: PEEQ at deletion vs eps_D + u_f/L_e",
                                     d.peeq_del, d.ok ? d.peeq_at_deletion : NAN,
                                     d.dpeeq_max / d.peeq_del + 1e-12, d.wall + half.wall));
  // The hardening over the damage phase (slope H) adds H U / (3 sigma_y0) to the triangle, the
  // elastic strain it takes at most H / E, the end steps at most one step's share: the sum is
  // a strict bound.
  const double bound = d.slope / E + d.slope * d.uf_l / (3.0 * d.sy0) + d.dpeeq_max / d.uf_l;
  rows.push_back(MakeBoundedErrorRow(
      kName, "71RIST damage: energy initiation->deletion / V vs G_f/L_e [J/m^3]",
      dp.fracture_energy / d.le, d.ok ? d.dissipated : NAN, bound, 0.0));
  rows.push_back(MakeExactRow(kName, "71RIST damage: elements deleted", 1.0,
                              static_cast<double>(d.deleted), 0.0));
  rows.push_back(
      MakeEstimatedRow(kName, "71RIST damage: |balance error| / largest energy after deletion", 0.0,
                       d.ok ? d.balance : NAN, 2.0 * std::abs(d.balance - half.balance), 0.0, 1.0));
}

}  // namespace stitchsim::cases::foam
