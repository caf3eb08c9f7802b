// Sections 7. and 8. of the foam case: the element's own terms, each against a law stated
// outside the code, on one elastic element of 51 WF (amplitudes of 1e-7 strain, far from yield).
//
// 7. Ring breathing (the hoop term). A thin ring (square section w x w at mean radius R,
//    w / R = 1e-3, one element) set moving radially at a uniform speed breathes at
//    f = c0 / (2 pi R), c0 = sqrt(E / rho): the extensional vibration of a thin circular ring
//    (Love, A Treatise on the Mathematical Theory of Elasticity, 4th ed., Section 293; Graff,
//    Wave Motion in Elastic Solids, 1975, Section 4.7), whatever nu, since the section is free
//    to contract. Only the hoop force resists the motion, so a hoop term dropped or scaled shows
//    at once. Central differences turn an oscillator's frequency f into
//    asin(pi f dt) / (pi dt), which is the expected value. Estimate: the ring's thickness
//    correction O((w / R)^2) (see below), plus
//    the frequency fit's own bound (FitRelativeError). Reduced and full integration.
//    The thickness correction is read as (e_coarse - e_fine) / 3 (second order, the ring
//    twice as thick), so that an error independent of the thickness cannot inflate it.
// 8. The hourglass mode (the stiffness form's law). A square element of side h at R = 1000 h
//    started in the r-hourglass pattern (+1, -1, +1, -1) vibrates in that mode alone, restored
//    by the Flanagan-Belytschko stiffness k = c_hg G V (b_ia b_ia) (Flanagan and Belytschko
//    1981, Eq. 2.20 with the stiffness coefficient; AxisymQuadSettings::hourglass_stiffness):
//    a square has b_ia b_ia = 2 / h^2 and gamma = (1, -1, 1, -1), so with the lumped mass
//    rho V / 4 per node m Q'' = -4 k Q and omega^2 = 32 c_hg G / (rho h^2). Expected:
//    asin(pi f dt) / (pi dt) as above; estimate: the same thickness correction (h / R)^2 read
//    from the element at R = 500 h, plus the fit's bound.
// 9. Bulk viscosity. One element on the axis compressed at a constant speed to 1 % strain in
//    2 ms: the top's reaction over pi R^2 minus the element's -sigma_zz is the bulk-viscosity
//    pressure, ABAQUS's (Analysis User's Manual, "Bulk viscosity"): q = rho L_e (b1 c_d eps_v' -
//    b2^2 L_e eps_v'^2) in compression, with the element's stated choices of the reference
//    density, the initial dilatational speed c_d = sqrt((lambda + 2 G) / rho) and
//    L_e = A / longest diagonal (at 1 % strain the current density differs from the reference
//    by 1 %), eps_v' = -v / h at the increment's mid-point (u_r held: the volumetric rate is
//    the axial one). Estimate: round-off of the difference of two stresses that are up to
//    sigma / q = 5e4 times q (E x 1 % against q at 5 / s), 4 eps sigma / q.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>

#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "verification/cases/foam.h"
#include "verification/signal/frequency.h"
#include "verification/support/common.h"

namespace stitchsim::cases::foam {

namespace {

struct ModeRun {
  double expected = 0.0, got = NAN, fit_error = NAN, dt = 0.0, wall = 0.0;
};

// One free element with its section w x w at mean radius R, started with the node velocities
// v_r = v0 pattern[a] (nodes counter-clockwise from the inner bottom one), run for `periods`
// periods of f_expected; the frequency of node 0's u_r.
ModeRun FreeElement(const FoamData& f, double R, double w, AxisymIntegration integration,
                    const double (&pattern)[4], double f_expected, double periods) {
  Model m;
  AxisymMeshSpec spec;
  spec.r_inner = R - 0.5 * w;
  spec.r_outer = R + 0.5 * w;
  spec.height = w;
  AxisymQuadSettings qs;
  qs.integration = integration;
  const AxisymMesh mesh = AddAxisymMesh(m, spec, std::make_shared<CrushableFoam>(f.par), qs);
  m.AssembleMass();
  const double c0 = std::sqrt(f.par.youngs_modulus / f.par.density);
  const int corner[4] = {mesh.first_node, mesh.first_node + 1, mesh.first_node + 3,
                         mesh.first_node + 2};
  for (int a = 0; a < 4; ++a) m.nodes.v[0][corner[a]] = 1e-7 * c0 * pattern[a];
  ExplicitSettings es;
  es.duration = periods / f_expected;
  es.output_interval = 1e-300;
  es.max_steps = 2000000;
  std::vector<double> t, u;
  PreparedRun run = PrepareRun(std::move(m), {}, es);
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo& i) {
    t.push_back(i.time);
    u.push_back(run.model.nodes.u[0][corner[0]]);
  });
  Stopwatch sw;
  const RunResult r = solver.Run();
  ModeRun out;
  out.wall = sw.Seconds();
  out.dt = r.dt_max;
  out.expected = std::asin(M_PI * f_expected * out.dt) / (M_PI * out.dt);
  if (r.status != RunStatus::kCompleted || t.size() < 64) return out;
  t.pop_back();  // the last increment is shortened to end at the duration
  u.pop_back();
  const FrequencyEstimate e = DominantFrequency(t, u);
  out.got = e.fit;
  out.fit_error = FitRelativeError(e);
  return out;
}

void ModeRow(const std::string& quantity, const ModeRun& fine, const ModeRun& coarse,
             std::vector<CheckRow>& rows) {
  // Second order in the thickness: e_coarse = 4 e_fine, so e_fine = (e_coarse - e_fine) / 3; an
  // error that does not change with the thickness (a wrong law) cancels in the difference.
  const double coarse_error = coarse.got / coarse.expected - 1.0;
  const double thickness = std::abs(coarse_error - (fine.got / fine.expected - 1.0)) / 3.0;
  const double estimate = thickness + fine.fit_error + 1e-12;
  std::fprintf(stderr,
               "  %s: f %.9g (expected %.9g, dt %.3g s), coarse error %.3g, thickness %.3g, fit "
               "%.3g\n",
               quantity.c_str(), fine.got, fine.expected, fine.dt, coarse_error, thickness,
               fine.fit_error);
  rows.push_back(MakeEstimatedRow(kName, quantity, fine.expected,
                                  std::isfinite(coarse_error) ? fine.got : NAN, estimate,
                                  fine.wall + coarse.wall));
}

void BulkViscosityRow(const FoamData& f, std::vector<CheckRow>& rows) {
  const double h = 1e-3, strain = 0.01, T = 2e-3, v = strain * h / T;
  Model m;
  const AxisymMesh mesh = AddAxisymMesh(m, SingleElement(), std::make_shared<CrushableFoam>(f.par));
  const AxisymQuadSettings qs;
  m.Fix("foam.bottom", 1);
  m.Fix("foam.outer", 0);  // no lateral strain whatever nu: the volumetric rate is the axial one
  const int top = m.Prescribe("foam.top", 1, -strain * h, {AmplitudeShape::kLinear, 0.0, T});
  m.AssembleMass();
  ExplicitSettings es;
  es.duration = T;
  es.output_interval = 1e-300;
  PreparedRun run = PrepareRun(std::move(m), {}, es);
  const AxisymQuadGroup& g = run.model.axisym[mesh.group];
  const double E = f.par.youngs_modulus, nu = f.par.poisson_ratio, rho = f.par.density;
  const double lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), G = E / (2.0 * (1.0 + nu));
  const double cd = std::sqrt((lambda + 2.0 * G) / rho);
  double worst = 0.0, t_prev = 0.0, q_min = INFINITY;
  long counted = 0;
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo& i) {
    const double t_mid = 0.5 * (t_prev + i.time);
    t_prev = i.time;
    if (i.step < 10 || i.final) return;  // the start's velocity jump; the shortened last step
    const double hm = h - v * t_mid;     // the height at the increment's mid-point
    const double rate = -v / hm;         // eps_v' there
    const double Le = h * hm / std::hypot(h, hm);  // A / longest diagonal
    const double q =
        rho * Le *
        (qs.bulk_linear * cd * rate - qs.bulk_quadratic * qs.bulk_quadratic * Le * rate * rate);
    const double s = -LabelSum(run.model, *i.reactions, top) / (M_PI * h * h);
    const double got = s + g.stress(0)[1];  // the reaction's part beyond sigma_zz: -q
    worst = std::max(worst, std::abs(-got / q - 1.0));
    q_min = std::min(q_min, std::abs(q));
    ++counted;
  });
  Stopwatch sw;
  const RunResult r = solver.Run();
  const bool ok = r.status == RunStatus::kCompleted && counted > 100;
  const double s_end = E * strain;  // the elastic stress the difference is taken from
  const double estimate = 4.0 * 2.2e-16 * s_end / q_min;
  std::fprintf(stderr, "  bulk viscosity: %ld steps, worst %.3g, |q| >= %.3g Pa, estimate %.3g\n",
               counted, worst, q_min, estimate);
  rows.push_back(MakeEstimatedRow(
      kName, "51WF 1 elem, 1 % in 2 ms: max |(s_reaction + sigma_zz)/(-q_bv) - 1|, ABAQUS law", 0.0,
      ok ? worst : NAN, estimate, sw.Seconds(), 1.0));
}

}  // namespace

void ElementTermRows(const FoamData& f, std::vector<CheckRow>& rows) {
  const double E = f.par.youngs_modulus, nu = f.par.poisson_ratio, rho = f.par.density;
  const double c0 = std::sqrt(E / rho), w = 1e-5;
  const double breathing[4] = {1.0, 1.0, 1.0, 1.0};
  for (const AxisymIntegration in : {AxisymIntegration::kReduced, AxisymIntegration::kFull}) {
    const char* label = in == AxisymIntegration::kFull ? "full" : "reduced";
    auto run = [&](double R) {
      return FreeElement(f, R, w, in, breathing, c0 / (2.0 * M_PI * R), 8.0);
    };
    ModeRow(std::string("51WF ring breathing (") + label + "), w/R=1e-3: f = c0/(2 pi R) [Hz]",
            run(1000.0 * w), run(500.0 * w), rows);
  }
  const double hourglass[4] = {1.0, -1.0, 1.0, -1.0};
  const double c_hg = AxisymQuadSettings{}.hourglass_stiffness, G = E / (2.0 * (1.0 + nu));
  const double h = 1e-3;
  const double f_hg = std::sqrt(32.0 * c_hg * G / rho) / h / (2.0 * M_PI);
  auto run = [&](double R) {
    return FreeElement(f, R, h, AxisymIntegration::kReduced, hourglass, f_hg, 40.0);
  };
  ModeRow("51WF hourglass mode, h/R=1e-3: f = sqrt(32 c_hg G/rho)/(2 pi h) [Hz]", run(1000.0 * h),
          run(500.0 * h), rows);
  BulkViscosityRow(f, rows);
}

}  // namespace stitchsim::cases::foam
