// Verification case implicit: the same discrete Model that the explicit stepper integrates,
// solved statically by KINSOL (verification/implicit/kinsol_static.h: Newton with line search,
// band LU, load stepping along the model's own time), against closed forms.
//
// 1. Point-loaded string: the Table 5.5 string (eps0 = 1e-3, T = 57.3 N, 100 elements) with
//    10 N at its middle node, ramped over 10 load steps: a nonlinear equilibrium (the tension
//    doubles to 113 N; the linear string would deflect 4.4 mm, this one 2.2 mm). Oracle:
//    PointLoadedStringDeflection, the exact equilibrium of the same discrete system (two
//    straight halves of equal elements), so only the Newton tolerance separates them: the
//    residual is <= 1e-10 of the 57.3 N force scale (5.7e-9 N) and the softest stiffness of the
//    loaded string is ~ pi^2 N / L = 1.1e4 N/m, so the displacement error is <= 5e-13 m, 2.3e-10
//    of d: the estimate of the displacement rows (plus 1e-13, the round-off of the strain from
//    displacement differences; measured 1.7e-10); the reactions' estimate is the residual over
//    the reaction (plus twice the displacement's for N a / l, N ~ d^2). Rows: the middle
//    deflection, the
//    largest node error over all nodes / d, the support reactions (P / 2 and the horizontal
//    N a / l), and the same solve with KINSOL's banded difference-quotient Jacobian instead of
//    the analytic one (the same answer to the same tolerance: the Jacobian changes only the
//    Newton path).
// 2. Elastic catenary: a soft cord (E A = 20 N, w = 1.03 N/m, L0 = 1 m, strains of a few per
//    cent) pinned at A and at B = (0.8, 0, 0.2) m, reached by moving B from the straight taut
//    start over 20 load steps (gravity ramped along). Oracle: oracles::SolveElasticCatenary
//    (Irvine 1981), the continuous cable, with the same w, E A, L0. The truss chain with lumped
//    nodal weights is its discretisation: each segment carries the tension and direction of the
//    continuous cable at its midpoint, so node positions are a midpoint-rule quadrature of
//    dp/ds: errors O(h^2), h = L0 / N (and the support force H inherits O(h^2)). Rows for
//    N = 10, 20, 40: |H - H_oracle| / H and max node distance / L0, each with the estimate
//    e(N / 2) / 4 (order 2, the constant measured on the mesh twice as coarse; N = 5 is run for
//    N = 10's); the observed orders between successive N, two-sided (2 +- 0.2, a criterion),
//    and the position error's constant e N^2 at N = 40 against the midpoint rule's
//    (h^2 / 24) max |p''(s) - p''(0)| (within a factor 2: the ends' closure adds a term of the
//    same order that the estimate leaves out; measured 0.141 against 0.106); Richardson's
//    extrapolation (4 H_40 - H_20) / 3, whose O(h^4) remainder is estimated as its change from
//    (4 H_20 - H_10) / 3 over 15 (measured 1.14e-7 against 1.17e-7). Then the explicit solver on
//    the same Model (mass-proportional damping 20 / s, run to rest over 5 s): its H against the
//    catenary with KINSOL's measured discretisation error as the estimate (the two solve the same
//    discrete equations), and its H and nodes against KINSOL's, estimate the run's change over its
//    last quarter plus KINSOL's residual (1e-10); they agree to 1e-14.
// 3. Frictionless die benchmark (the capstan case's mu = 0 run: 120 elements of 0.1675 mm,
//    segment contact, penalty k_n = E A / L0, pulled by 0.1 % of the length with a smooth step):
//    the same Model (same RigidContact contributor) solved by KINSOL at the end of the pull
//    (10 load steps along the smooth step; the Jacobian by KINSOL's banded difference quotient,
//    as contact has no analytic tangent). At v = 0 and mu = 0 the contact force is a function
//    of the displacement alone (no damping, no friction state), so the static problem is
//    well posed. Rows: KINSOL's T_low against Hooke's law (the penalty penetration shrinks the
//    wrap by 1.6e-3 of the pull, see cases/capstan.cc; second order in the element length:
//    estimate the 60-element solution's deviation over 4, measured 6.1e-3 -> 1.6e-3); 5
//    against 20 load steps (a frictionless elastic problem has no path dependence, only the
//    Newton tolerance separates them: a strict bound, the nodes' count times the two
//    solutions' max |r_i| over T_low); T_high / T_low = 1, a bound of 2e-4: the static
//    deviation, 1.1e-5 at 60 elements and 1.9e-5 at 120, does not fall with the mesh (not
//    derived). Then the explicit run at
//    pull times 0.0025, 0.005 and 0.01 s (the scene's default) against KINSOL: T_low,
//    tolerance 3 x an estimate of the explicit run's quasi-static error from the explicit runs
//    alone (inertia falls as 1 / T^2, the contact damping as 1 / T: e(T) = C T^-p with p >= 1
//    gives e(T) <= |x(T/2) - x(T)|; a run at 0.00125 s serves the first) plus KINSOL's 5 vs 20
//    load steps: measured 4.1e-5, 1.3e-5, 4.9e-6 against 2.6e-4, 1.6e-4, 2.3e-5; T_high /
//    T_low, a bound of 2e-4: its difference from KINSOL has a floor, 1.6e-5, 1.2e-5, 1.0e-5,
//    that slower pulls do not lower (not derived); and the T_low difference must shrink each
//    time the pull is slowed down (ratio >= 1; the explicit error is inertia, which KINSOL does
//    not have).
// Wall times: the wall_s column of each first row is the KINSOL solve alone, and that of each
// explicit row the explicit run alone.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "scenes/die.h"
#include "verification/cases/cases.h"
#include "verification/implicit/kinsol_static.h"
#include "verification/implicit/scenes.h"
#include "verification/oracles/catenary.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace {

const char kName[] = "implicit";

std::string Stats(const StaticResult& r) {
  char buf[160];
  std::snprintf(buf, sizeof buf, " [%d dof, band %d, %d steps, %ld Newton it, %ld f-evals]",
                r.unknowns, r.bandwidth, static_cast<int>(r.steps.size()), r.iterations,
                r.residual_evaluations);
  return buf;
}

// Sum of the reactions of one constraint label [N].
double Reaction(const Model& m, const StaticResult& r, const std::string& label) {
  double sum = 0.0;
  for (std::size_t k = 0; k < m.constraints.size(); ++k)
    if (m.constraints[k].label >= 0 && m.constraint_labels[m.constraints[k].label] == label)
      sum += r.reactions[k];
  return sum;
}

void StringRows(std::vector<CheckRow>* rows) {
  implicit::PointLoadedString setup;
  const SceneSpec scene = implicit::PointLoadedStringScene(setup);
  const ChainSpec& chain = scene.chains.at(0);
  const double L = chain.end[0] - chain.start[0];
  const double ea = chain.material.youngs_modulus * chain.material.area;
  const double a = 0.5 * L, a0 = a / (1.0 + setup.prestrain);
  const double d = implicit::PointLoadedStringDeflection(a, a0, ea, setup.load);
  const int half = setup.elements / 2;

  StaticSettings settings;
  settings.time = 1.0;
  settings.load_steps = 10;
  for (const auto jac :
       {StaticSettings::Jacobian::kAnalyticTruss, StaticSettings::Jacobian::kBandDifference}) {
    const bool analytic = jac == StaticSettings::Jacobian::kAnalyticTruss;
    const std::string tag = analytic ? " (analytic J)" : " (band DQ J)";
    Model model = BuildModel(scene);
    settings.jacobian = jac;
    const StaticResult r = SolveStatic(model, settings);
    const Nodes& n = model.nodes;
    // Estimates from KINSOL's stopping test: every residual below tol x the force scale, over
    // the loaded string's softest stiffness pi^2 N / L (N the loaded tension, from the same
    // closed form) for the displacements; the residual itself for the reactions, and for the
    // x reaction N a / l also its expected value's sensitivity to d (N ~ d^2: twice the
    // relative error of d); plus the round-off of strains from displacement differences.
    const double l_loaded = std::hypot(a, d), n_loaded = ea * (l_loaded / a0 - 1.0);
    const double residual = settings.residual_tolerance * r.force_scale;
    const double est_u = residual / (M_PI * M_PI * n_loaded / L) / d + 1e-13;
    rows->push_back(MakeEstimatedRow(kName, "string: middle deflection [m]" + tag + Stats(r), d,
                                     -n.u[1][half], est_u, r.wall_seconds));
    if (!analytic) continue;
    double worst = 0.0;
    for (int j = 0; j <= setup.elements; ++j) {
      const int k = std::min(j, setup.elements - j);
      worst = std::max(
          {worst, std::abs(n.u[0][j]), std::abs(n.u[1][j] + d * k / half), std::abs(n.u[2][j])});
    }
    rows->push_back(MakeEstimatedRow(kName, "string: max node error / d, all nodes" + tag, 0.0,
                                     worst / d, est_u, 0.0, 1.0));
    rows->push_back(MakeEstimatedRow(kName, "string: support reaction y [N]" + tag,
                                     0.5 * setup.load, Reaction(model, r, "yarn.start.y"),
                                     residual / (0.5 * setup.load) + 1e-13, 0.0));
    rows->push_back(MakeEstimatedRow(kName, "string: support reaction x = N a / l [N]" + tag,
                                     -n_loaded * a / l_loaded, Reaction(model, r, "yarn.start.x"),
                                     residual / n_loaded + 2.0 * est_u, 0.0));
  }
}

struct CordResult {
  double h_error = 0.0;   // |H - H_oracle| / H_oracle
  double p_error = 0.0;   // max node distance / L0
  double H = 0.0;         // [N]
  double H_oracle = 0.0;  // [N]
  double wall = 0.0;
  std::string stats;
  // The explicit run of the same Model, damped to rest.
  double H_explicit = NAN;  // [N]
  double p_explicit = NAN;  // max node distance / L0 from the catenary
  double p_twin = NAN;      // max node distance / L0 from KINSOL's nodes
  double settling = NAN;    // (max - min) of H over the run's last quarter / H
  double p_settling = NAN;  // largest node motion over the last quarter / L0
  double wall_explicit = 0.0;
};

// Largest node distance from the elastic catenary's point at the same unstretched arc length,
// over L0.
double CatenaryDistance(const Model& model, const oracles::ElasticCatenary& c, double rest) {
  double worst = 0.0, s = 0.0;
  const Nodes& n = model.nodes;
  const int elements = model.trusses[0].num_elements();
  for (int j = 0; j <= elements; ++j) {
    const double dx = n.Position(j, 0) - c.X(s), dy = n.Position(j, 1),
                 dz = n.Position(j, 2) - c.Z(s);
    worst = std::max(worst, std::sqrt(dx * dx + dy * dy + dz * dz) / rest);
    if (j < elements) s += model.trusses[0].rest_length(j);
  }
  return worst;
}

// The cord's explicit run: B moved over the scene's 1 s with gravity on from the start,
// mass-proportional damping alpha = 20 / s (about twice the lowest mode's 8 rad/s: every mode
// decays at least as exp(-8 t)), held until t = 5 s; H and the nodes at the end.
void ExplicitCord(const implicit::HangingCord& setup, const oracles::ElasticCatenary& c,
                  double rest, const Model& kinsol, CordResult* out) {
  SceneSpec scene = implicit::HangingCordScene(setup);
  scene.damping_alpha = 20.0;
  scene.solver.duration = 5.0;
  scene.solver.output_interval = scene.solver.duration / 2000.0;
  PreparedRun run = PrepareRun(scene);
  Model& model = run.model;
  const double duration = run.settings.duration;
  int label = -1;
  for (std::size_t k = 0; k < model.constraint_labels.size(); ++k)
    if (model.constraint_labels[k] == "cord.start.x") label = static_cast<int>(k);
  std::vector<double> late;
  std::vector<std::array<double, 3>> snapshot;  // the nodes at the last quarter's start
  ExplicitSolver solver(model, run.settings);
  solver.AddObserver([&](const StepInfo& i) {
    if (i.time < 0.75 * duration) return;
    if (snapshot.empty())
      for (std::size_t j = 0; j < model.nodes.size(); ++j)
        snapshot.push_back(
            {model.nodes.Position(j, 0), model.nodes.Position(j, 1), model.nodes.Position(j, 2)});
    double h = 0.0;
    for (std::size_t k = 0; k < model.constraints.size(); ++k)
      if (model.constraints[k].label == label) h -= (*i.reactions)[k];
    late.push_back(h);
  });
  Stopwatch w;
  const RunResult r = solver.Run();
  out->wall_explicit = w.Seconds();
  if (r.status != RunStatus::kCompleted || late.size() < 4) return;
  const auto [lo, hi] = std::minmax_element(late.begin(), late.end());
  out->H_explicit = late.back();
  out->settling = (*hi - *lo) / std::abs(late.back());
  out->p_explicit = CatenaryDistance(model, c, rest);
  double twin = 0.0, moved = 0.0;
  for (std::size_t j = 0; j < model.nodes.size(); ++j)
    for (int d = 0; d < 3; ++d) {
      twin = std::max(twin, std::abs(model.nodes.Position(j, d) - kinsol.nodes.Position(j, d)));
      moved = std::max(moved, std::abs(model.nodes.Position(j, d) - snapshot[j][d]));
    }
  out->p_twin = twin / rest;
  out->p_settling = moved / rest;
}

CordResult SolveCord(int elements) {
  implicit::HangingCord setup;
  setup.elements = elements;
  Model model = BuildModel(implicit::HangingCordScene(setup));
  double rest = 0.0;
  for (int e = 0; e < model.trusses.at(0).num_elements(); ++e)
    rest += model.trusses[0].rest_length(e);
  const double w = model.TotalMass() * 9.81 / rest;  // per unstretched length [N/m]
  const double ea = setup.youngs_modulus * setup.area;
  const oracles::ElasticCatenary c =
      oracles::SolveElasticCatenary(setup.span, setup.height, rest, w, ea);
  StaticSettings settings;
  settings.time = 1.0;
  settings.load_steps = 20;
  settings.ramp_gravity = true;
  const StaticResult r = SolveStatic(model, settings);
  CordResult out;
  out.wall = r.wall_seconds;
  out.stats = Stats(r);
  out.H = -Reaction(model, r, "cord.start.x");
  out.H_oracle = c.H;
  out.h_error = std::abs(out.H - c.H) / c.H;
  out.p_error = CatenaryDistance(model, c, rest);
  ExplicitCord(setup, c, rest, model, &out);
  return out;
}

// The midpoint rule's constant for the node positions: the nodes sum chords h p'(s_mid), where
// the cable has p(s_k+1) - p(s_k) = h p'(s_mid) + (h^3 / 24) p'''(s_mid) + ..., so the node at
// s is off by (h^2 / 24) (p''(s) - p''(0)) to leading order: the largest of that over s, over
// L0, times N^2 (p'' by central differences of the oracle, step L0 / 2000). The closure at the
// ends (the discrete H and V adjusting so that the last node lands on B) adds a part linear in
// s of the same order, so this estimates the constant; it is not its value.
double PositionConstant(const oracles::ElasticCatenary& c, double rest) {
  const double d = rest / 2000.0;
  auto curvature = [&](double s, int k) {
    const auto f = [&](double x) { return k ? c.Z(x) : c.X(x); };
    return (f(s + d) - 2.0 * f(s) + f(s - d)) / (d * d);
  };
  const double x0 = curvature(d, 0), z0 = curvature(d, 1);
  double worst = 0.0;
  for (int j = 1; j < 2000; ++j)
    worst = std::max(worst, std::hypot(curvature(j * d, 0) - x0, curvature(j * d, 1) - z0));
  return rest * worst / 24.0;
}

void CatenaryRows(std::vector<CheckRow>* rows) {
  // N = 5 only as the coarse mesh of N = 10's estimate.
  const int counts[4] = {5, 10, 20, 40};
  CordResult res[4];
  for (int i = 0; i < 4; ++i) res[i] = SolveCord(counts[i]);
  for (int i = 1; i < 4; ++i) {
    const std::string tag = " N=" + std::to_string(counts[i]);
    // Order 2 (observed 2.00 +- 0.01 below): the error on the mesh twice as coarse, over 4.
    rows->push_back(
        MakeEstimatedRow(kName, "catenary: H vs elastic catenary [N]" + tag + res[i].stats,
                         res[i].H_oracle, res[i].H, 0.25 * res[i - 1].h_error, res[i].wall));
    rows->push_back(MakeEstimatedRow(kName, "catenary: max node distance / L0" + tag, 0.0,
                                     res[i].p_error, 0.25 * res[i - 1].p_error, 0.0, 1.0));
  }
  for (int i = 1; i + 1 < 4; ++i) {
    const std::string tag =
        " N=" + std::to_string(counts[i]) + "->" + std::to_string(counts[i + 1]);
    const double ph = std::log2(res[i].h_error / res[i + 1].h_error);
    const double pp = std::log2(res[i].p_error / res[i + 1].p_error);
    rows->push_back(MakeCriterionRow(kName, "catenary: |observed order of H - 2| / 2" + tag,
                                     std::abs(ph - 2.0) / 2.0, 0.1, kOrderBand, 0.0));
    rows->push_back(MakeCriterionRow(kName, "catenary: |observed order of positions - 2| / 2" + tag,
                                     std::abs(pp - 2.0) / 2.0, 0.1, kOrderBand, 0.0));
  }
  {
    implicit::HangingCord setup;
    Model model = BuildModel(implicit::HangingCordScene(setup));
    double rest = 0.0;
    for (int e = 0; e < model.trusses.at(0).num_elements(); ++e)
      rest += model.trusses[0].rest_length(e);
    const double w = model.TotalMass() * 9.81 / rest;
    const oracles::ElasticCatenary c = oracles::SolveElasticCatenary(
        setup.span, setup.height, rest, w, setup.youngs_modulus * setup.area);
    const double predicted = PositionConstant(c, rest), measured = res[3].p_error * 40.0 * 40.0;
    std::fprintf(stderr, "  catenary: position error constant %.4g (N = 40), midpoint rule %.4g\n",
                 measured, predicted);
    rows->push_back(MakeCriterionRow(
        kName, "catenary: |log2(position error N^2 (N=40) / midpoint-rule constant)|",
        std::abs(std::log2(measured / predicted)), 1.0, kOrderBand, 0.0));
  }
  // The explicit solver on the same discrete Model, damped to rest: against the elastic
  // catenary with the discretisation error that KINSOL measures on that Model as the estimate
  // (the two solve the same equations), plus the run's distance from rest; and against KINSOL
  // directly (twin rows: the distance from rest plus KINSOL's residual, 1e-10 of the forces).
  for (int i = 1; i < 4; ++i) {
    const CordResult& c = res[i];
    const std::string tag = " N=" + std::to_string(counts[i]);
    std::fprintf(stderr,
                 "  catenary%s explicit: H %.9g N (KINSOL %.9g, oracle %.9g), settling %.3g, "
                 "nodes from KINSOL %.3g L0\n",
                 tag.c_str(), c.H_explicit, c.H, c.H_oracle, c.settling, c.p_twin);
    rows->push_back(MakeEstimatedRow(
        kName, "catenary, explicit damped to rest: H vs elastic catenary [N]" + tag, c.H_oracle,
        c.H_explicit, c.h_error + c.settling, c.wall_explicit));
    rows->push_back(MakeEstimatedRow(kName,
                                     "catenary, explicit damped to rest: H vs KINSOL's [N]" + tag,
                                     c.H, c.H_explicit, c.settling + 1e-10, 0.0));
    rows->push_back(
        MakeEstimatedRow(kName, "catenary, explicit: max node distance from KINSOL's / L0" + tag,
                         0.0, c.p_twin, c.settling + 1e-10, 0.0, 1.0));
  }
  // Richardson's extrapolation removes the h^2 term; what is left is fourth order, so the
  // estimate is the change from the extrapolation one mesh coarser, over 15.
  const double richardson = (4.0 * res[3].H - res[2].H) / 3.0;
  const double richardson_coarse = (4.0 * res[2].H - res[1].H) / 3.0;
  std::fprintf(stderr, "  catenary: Richardson H error %.3g (N=20,40), %.3g (N=10,20)\n",
               std::abs(richardson / res[3].H_oracle - 1.0),
               std::abs(richardson_coarse / res[3].H_oracle - 1.0));
  rows->push_back(MakeEstimatedRow(kName, "catenary: Richardson H (N=20,40) [N]", res[3].H_oracle,
                                   richardson,
                                   std::abs(richardson / richardson_coarse - 1.0) / 15.0, 0.0));
}

struct DieTensions {
  double t_low = 0.0, t_high = 0.0;  // first and last element [N]
  double residual = 0.0;             // KINSOL's max |r_i| at the solution [N]
  int nodes = 0;
  double wall = 0.0;
  std::string stats;
};

scenes::DieSetup FrictionlessDie(double pull_time, int elements = 120) {
  scenes::DieSetup d;  // the capstan case's frictionless run: 120 elements of 0.1675 mm
  d.mu = 0.0;
  d.elements = elements;
  d.element_length = 0.67e-3 / 4 * 120 / elements;
  d.pull_time = pull_time;
  return d;
}

DieTensions ImplicitDie(int load_steps, int elements = 120) {
  const scenes::DieSetup d = FrictionlessDie(0.01, elements);
  scenes::DieGeometry g;
  Model m = BuildModel(scenes::DieScene(d, &g));
  StaticSettings settings;
  settings.time = d.pull_time;  // the end of the smooth step: the full pull
  settings.load_steps = load_steps;
  settings.jacobian = StaticSettings::Jacobian::kBandDifference;  // contact has no analytic J
  const StaticResult r = SolveStatic(m, settings);
  const std::vector<double> N = m.trusses[0].AxialForces(m.nodes);
  DieTensions out;
  out.t_low = N.front();
  out.t_high = N.back();
  out.residual = r.residual;
  out.nodes = static_cast<int>(m.nodes.size());
  out.wall = r.wall_seconds;
  out.stats = Stats(r);
  return out;
}

DieTensions ExplicitDie(double pull_time) {
  const SceneSpec s = [&] {
    scenes::DieGeometry g;
    return scenes::DieScene(FrictionlessDie(pull_time), &g);
  }();
  PreparedRun run = PrepareRun(s);
  run.settings.output_interval = s.solver.output_interval;  // no observers
  const Model& m = run.model;
  Stopwatch w;
  ExplicitSolver solver(run.model, run.settings);
  const RunResult r = solver.Run();
  DieTensions out;
  out.wall = w.Seconds();
  if (r.status != RunStatus::kCompleted) {
    out.t_low = out.t_high = NAN;  // fails every row that uses it
    return out;
  }
  const std::vector<double> N = m.trusses[0].AxialForces(m.nodes);
  out.t_low = N.front();
  out.t_high = N.back();
  out.stats = " [" + std::to_string(r.steps) + " explicit steps]";
  return out;
}

void DieRows(std::vector<CheckRow>* rows) {
  const DieTensions imp = ImplicitDie(10);
  const DieTensions imp5 = ImplicitDie(5), imp20 = ImplicitDie(20);
  const DieTensions imp60 = ImplicitDie(10, 60);  // the mesh twice as coarse
  const scenes::DieSetup d = FrictionlessDie(0.01);
  scenes::DieGeometry g, g60;
  scenes::DieScene(d, &g);
  scenes::DieScene(FrictionlessDie(0.01, 60), &g60);
  const double ea = 3e9 * M_PI * d.fibre_radius * d.fibre_radius;
  const double hooke = ea * g.delta / g.length, hooke60 = ea * g60.delta / g60.length;
  // KINSOL's own error: both solutions meet max |r_i| <= 1e-10 force_scale; the tension of the
  // first element balances the residuals of the nodes beyond it, so the difference is at most
  // the nodes' count times the two residuals (a strict bound), plus the tensions' round-off.
  const double kinsol_bound =
      imp5.nodes * (imp5.residual + imp20.residual) / imp20.t_low + RoundoffEstimate(16.0);
  const double kinsol = std::abs(imp5.t_low / imp20.t_low - 1.0);
  // The static answer differs from Hooke's law by the penalty penetration (see the capstan
  // case), second order in the element length: the estimate is the 60-element solution's
  // deviation over 4, plus KINSOL's own error. Its deviation from a uniform tension does not
  // fall with the element length (printed): a bound.
  const double e60_hooke = std::abs(imp60.t_low / hooke60 - 1.0);
  const double e60_ratio = std::abs(imp60.t_high / imp60.t_low - 1.0);
  std::fprintf(stderr,
               "  die mu=0 KINSOL: |T_low/Hooke - 1| %.3g (120), %.3g (60); |T_high/T_low - 1| "
               "%.3g (120), %.3g (60); 5 vs 20 load steps %.3g (bound %.3g)\n",
               std::abs(imp.t_low / hooke - 1.0), e60_hooke, std::abs(imp.t_high / imp.t_low - 1.0),
               e60_ratio, kinsol, kinsol_bound);
  rows->push_back(
      MakeEstimatedRow(kName, "die mu=0: KINSOL T_low vs Hooke E A delta/L [N]" + imp.stats, hooke,
                       imp.t_low, e60_hooke / 4.0 + kinsol_bound, imp.wall + imp60.wall));
  rows->push_back(MakeBoundedErrorRow(kName, "die mu=0: KINSOL T_low, 5 vs 20 load steps [N]",
                                      imp20.t_low, imp5.t_low, kinsol_bound,
                                      imp5.wall + imp20.wall));
  rows->push_back(MakeBoundRow(kName, "die mu=0: KINSOL T_high/T_low", 1.0, imp.t_high / imp.t_low,
                               2e-4, 0.0,
                               "a static deviation from a uniform tension that does not fall with "
                               "the element length (1.1e-5 at 60 elements, 1.9e-5 at 120): not "
                               "derived"));
  // The explicit runs' quasi-static error falls at least as 1 / T (inertia as 1 / T^2, the
  // contact damping as 1 / T): e(T) = C T^-p with p >= 1 gives e(T) = |x(T/2) - x(T)| /
  // (2^p - 1) <= |x(T/2) - x(T)|, the estimate, from the explicit runs alone; KINSOL's own error
  // is the change from 5 to 20 load steps (the Newton tolerance). The first run (0.00125 s) only
  // serves the estimate of the second.
  const double pull_times[4] = {0.00125, 0.0025, 0.005, 0.01};
  DieTensions exp[4];
  double diff[3];
  for (int i = 0; i < 4; ++i) {
    exp[i] = ExplicitDie(pull_times[i]);
    if (i == 0) continue;
    const double e_low = std::abs(exp[i - 1].t_low / exp[i].t_low - 1.0) + kinsol;
    char q[160];
    std::snprintf(q, sizeof q, "die mu=0: explicit (pull %.4g s) T_low vs KINSOL [N]%s",
                  pull_times[i], exp[i].stats.c_str());
    rows->push_back(MakeEstimatedRow(kName, q, imp.t_low, exp[i].t_low, e_low,
                                     exp[i].wall + (i == 1 ? exp[0].wall : 0.0)));
    std::snprintf(q, sizeof q, "die mu=0: explicit (pull %.4g s) T_high/T_low vs KINSOL",
                  pull_times[i]);
    rows->push_back(MakeBoundRow(kName, q, imp.t_high / imp.t_low, exp[i].t_high / exp[i].t_low,
                                 2e-4, 0.0,
                                 "a floor of 1e-5 that slower pulls do not lower (1.6e-5, "
                                 "1.2e-5, 1.0e-5 measured): not derived",
                                 1.0));
    diff[i - 1] = std::abs(exp[i].t_low / imp.t_low - 1.0);
  }
  for (int i = 0; i + 1 < 3; ++i) {
    char q[160];
    std::snprintf(q, sizeof q,
                  "die mu=0: |explicit/KINSOL - 1| shrinks, pull %.4g -> %.4g s (ratio)",
                  pull_times[i + 1], pull_times[i + 2]);
    rows->push_back(MakeAtLeastRow(kName, q, 1.0, diff[i] / diff[i + 1], 0.0, RowKind::kBound,
                                   "the difference shrinks as the load slows (one-sided)"));
  }
}

}  // namespace

std::vector<CheckRow> RunImplicit() {
  std::vector<CheckRow> rows;
  StringRows(&rows);
  CatenaryRows(&rows);
  DieRows(&rows);
  return rows;
}

}  // namespace stitchsim::cases
