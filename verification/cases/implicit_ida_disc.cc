// Verification case implicit_ida, the foam discs (the case and its die: implicit_ida.cc).
// 2. Foam disc compression held laterally (the foam case's 8 x 8 graded disc, radius and height
//    10 mm, u_r = 0 at every node, frictionless plates, top u_z = -0.8 h by a smooth step,
//    default bulk viscosity and hourglass control, Rohacell 51 WF without damage): the
//    crushable foam's plastic state is the history. Explicit at the foam case's 10 ms, IDA
//    with T_ida = 1 s, stepping onto e = 0.1, 0.2, ..., 0.8 (IDASetStopTime). Rows: IDA's
//    largest |s / oracle - 1| over those strains, s = sum of top reactions / (pi R^2), against
//    the model's uniaxial response from its own table (the foam case's oracle; exact for the
//    held disc, which strains uniformly); and the explicit run's largest |s_explicit / s_IDA
//    - 1| over the same strains. Estimates (RateError): the rate-dependent errors (IDA's
//    tolerance and bulk viscosity, q / sigma_c ~ 1e-5 at 1 s; the explicit run's bulk
//    viscosity, q / sigma_c ~ 7e-4, and the inertia of the 10 ms smooth step) from the same
//    disc loaded twice as slowly (IDA also at rtol 1e-7): they fall at least as 1 / T, so
//    e(T) <= 2 |x(T) - x(2 T)|; explicit against IDA adds the two.
// 3. Foam disc compression laterally FREE (the thesis's set-up; the foam case's free disc: the
//    held disc above without u_r = 0 off the axis). Explicit at 10 ms; IDA with T_ida = 1 s
//    up to the yield point only, stepping onto e = 1/4, 1/2, 3/4 and 1 of e_y = 1 - exp(-sigma_c0
//    / E) = 0.0106. Before yield the exact solution is the uniform one (nu = 0), the oracle
//    above. Rows, each the largest over the four strains, at each sample's own strain:
//    - IDA against the oracle (IDA's tolerance and the bulk viscosity at 1 s; measured 2e-6);
//    - the explicit run against the oracle: the inertia of the 10 ms smooth step, rho H^2 e'' /
//      (2 sigma) ~ 3e-4 at e = e_y / 4 (t = 0.07 T, where the acceleration is largest against
//      the stress), and the bulk viscosity, rho L b1 c_d e' / sigma ~ 2e-4 there (measured
//      4.3e-4 in all); both estimates from the runs twice as slow, as the held disc's;
//    - explicit against IDA, (s / oracle)_exp / (s / oracle)_IDA - 1 (the explicit sample
//      overshoots its target strain by one increment, ~1e-3 of e in the elastic range, which
//      the oracle's ratio removes), the two estimates added. The quantity names the lateral bulge
//      max |u_r outer| / |u_z top| of both (the bulk viscosity's lateral pressure, which falls with
//      the rate: measured 2e-4 explicit, 2e-6 IDA).
//    AFTER YIELD IDA at T_ida = 1 s does not get past the bifurcation (see the foam case: on
//    the plateau the non-associated flow's tangent fails Hill's condition and loses
//    ellipticity, so the uniform path is unstable with growth rates of the order of the mesh's
//    highest frequencies). Its error test resolves that growth: measured with the settings
//    of the held disc, the step falls from ~1e-3 s to 1.6e-7 s just past yield and 100,000
//    steps (~20 s) reach only e = 0.0155 (t = 0.134 s); atol_u 1e-9 to 1e-7 m, rtol 1e-4 or
//    BDF order 1 change that little (20,000 steps reach e = 0.02-0.04, steps 1e-7 to 6e-6 s).
//    At T_ida = 10 ms, the explicit loading time (inertia and all), IDA passes (rtol 1e-6,
//    stepping onto e = 0.1 .. 0.8): 167,000 steps, 6 times the explicit run's 28,400 (11.7 s
//    against 0.08 s). It bulges as the explicit run does (max |u_r| / |u_z| 0.081 against
//    0.075): it follows a bifurcated branch of the same shear-and-bulge type, not the uniform
//    one. Its reaction is 3.1-3.8 % off the oracle (explicit 4.0-4.2 %: round-off seeds the
//    bulge, see docs/verification.md) and up to 3.9 % off the
//    explicit one. That post-bifurcation response depends on what seeds the bifurcation (the
//    integrator's own error): the same run with the elastic stop times added gives 4.1 %
//    (bulge 0.073), rtol 1e-5 3.4 % (0.063), rtol 1e-4 10.6 % (0.078). So the rows after
//    yield are regression bounds, not verification: IDA's max |s / oracle - 1| over
//    e = 0.1 .. 0.8 below 10 % (the foam case's band for the explicit free disc, measured 3-8 %
//    there over load times and meshes), the explicit-vs-IDA max |s_exp / s_IDA - 1| below 10 %
//    (the same band; each response lies within 4 % of the oracle, on branches seeded
//    differently), and the bulge of both as an informational row (the branch indicator; it
//    has no oracle). They fail if IDA no longer gets past the bifurcation within 400,000
//    steps, or if either response leaves the band (a regression of the material, the element
//    or the adapter).
// Wall times: the quantity of each first row of a part names IDA's and the explicit run's wall
// time side by side; the wall_s column holds IDA's on IDA rows and the explicit run's on explicit
// rows.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "io/material_reader.h"
#include "verification/cases/implicit_ida.h"
#include "verification/implicit/ida_quasistatic.h"
#include "verification/oracles/foam_uniaxial.h"
#include "verification/suite.h"
#include "verification/support/common.h"

namespace stitchsim::cases::implicit_ida {

namespace {

// ---------------------------------------------------------------------------------------------
// 2. The laterally held foam disc.

constexpr int kStrainPoints = 8;  // e = 0.1 .. 0.8
constexpr double kFinalStrain = 0.8;

// The disc's labels and node sets (its model is BuildDisc's result).
struct Disc {
  int top_label = -1;
  int top_node = 0;
  std::vector<int> outer;           // the outer nodes (r = R)
  double height = 0.0, area = 0.0;  // [m], [m^2]
};

// The foam case's disc, its labels and node sets in d; hold_radial: u_r = 0 at every node (the
// axis has it already).
Model BuildDisc(const CrushableFoamParameters& par, double t_load, bool hold_radial, Disc* d) {
  AxisymMeshSpec s;
  s.r_outer = 10e-3;
  s.height = 10e-3;
  s.elements_r = s.elements_z = 8;
  s.grading_r = s.grading_z = 2.0;
  Model m;
  AddAxisymMesh(m, s, std::make_shared<CrushableFoam>(par), AxisymQuadSettings{});
  m.Fix(s.name + ".bottom", 1);
  if (hold_radial) {
    const std::vector<int>& axis = m.NodeSet(s.name + ".axis");
    std::vector<int>& off = m.node_sets[s.name + ".off_axis"];
    for (int n : m.NodeSet(s.name + ".all"))
      if (std::find(axis.begin(), axis.end(), n) == axis.end()) off.push_back(n);
    m.Fix(s.name + ".off_axis", 0);
  }
  d->top_label = m.Prescribe(s.name + ".top", 1, -kFinalStrain * s.height,
                             {AmplitudeShape::kSmoothStep, 0.0, t_load});
  m.AssembleMass();
  d->top_node = m.NodeSet(s.name + ".top").front();
  d->outer = m.NodeSet(s.name + ".outer");
  d->height = s.height;
  d->area = M_PI * s.r_outer * s.r_outer;
  return m;
}

double TopStress(const Model& m, const Disc& d, const std::vector<double>& reactions) {
  double sum = 0.0;
  for (std::size_t k = 0; k < m.constraints.size(); ++k)
    if (m.constraints[k].label == d.top_label) sum += reactions[k];
  return -sum / d.area;
}

// The branch indicator: max |u_r| of the outer nodes over |u_z| of the top (0 on the uniform
// solution; the explicit free disc's bulge reaches 5 % of R, i.e. ~0.06 at e = 0.8).
double Bulge(const Model& m, const Disc& d) {
  const double uz = std::abs(m.nodes.u[1][d.top_node]);
  double worst = 0.0;
  for (int n : d.outer) worst = std::max(worst, std::abs(m.nodes.u[0][n]));
  return uz > 0.0 ? worst / uz : 0.0;
}

// The time at which the smooth step over [0, T] reaches the fraction a (bisection).
double SmoothStepTime(double a, double t_load) {
  const Amplitude s{AmplitudeShape::kSmoothStep, 0.0, t_load};
  double lo = 0.0, hi = t_load;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (s.Value(mid) < a ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Samples at the target engineering strains (increasing): IDA steps onto them, the explicit run
// takes the first step at or past each.
struct DiscCurve {
  std::vector<double> strain;  // the sample's own engineering strain
  std::vector<double> stress;  // sum of top reactions / (pi R^2) [Pa]
  std::vector<double> bulge;   // Bulge() there
  double wall = 0.0;
  std::string stats;
};

void Sample(const Model& m, const Disc& d, const std::vector<double>& reactions, DiscCurve* out) {
  out->strain.push_back(-m.nodes.u[1][d.top_node] / d.height);
  out->stress.push_back(TopStress(m, d, reactions));
  out->bulge.push_back(Bulge(m, d));
}

// Integrates over [0, t_end] of the smooth step over [0, t_load] (t_end <= t_load; the targets
// reached by t_end).
DiscCurve IdaDisc(const CrushableFoamParameters& par, double t_load, double t_end, bool hold_radial,
                  const std::vector<double>& targets, long max_steps = 100000, double rtol = 1e-6) {
  Disc d;
  Model m = BuildDisc(par, t_load, hold_radial, &d);
  IdaSettings s;
  s.time = t_end;
  s.rtol = rtol;
  s.max_steps = max_steps;
  for (double e : targets)
    s.stop_times.push_back(std::min(SmoothStepTime(e / kFinalStrain, t_load), t_end));
  DiscCurve out;
  std::size_t next = 0;
  const IdaResult r = SolveIda(m, s, [&](const IdaStep& step) {
    if (step.at_stop_time && next < s.stop_times.size() && step.t == s.stop_times[next]) {
      Sample(m, d, step.reactions, &out);
      ++next;
    }
  });
  out.wall = r.wall_seconds;
  out.stats = Stats(r);
  return out;
}

DiscCurve ExplicitDisc(const CrushableFoamParameters& par, double t_load, bool hold_radial,
                       const std::vector<double>& targets) {
  Disc d;
  ExplicitSettings es;
  es.duration = t_load;
  es.output_interval = 1e-300;  // every step
  PreparedRun run = PrepareRun(BuildDisc(par, t_load, hold_radial, &d), {}, es);
  const Model& m = run.model;
  DiscCurve out;
  std::size_t next = 0;
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo& i) {
    const double e = -m.nodes.u[1][d.top_node] / d.height;
    if (next >= targets.size() || e < targets[next] * (1.0 - 1e-12)) return;
    // The first step at or past the target: its own strain is past it by one increment's
    // (< 1e-4 of e at e >= 0.1, ~1e-3 of e in the elastic range, where the rows compare at
    // each sample's own strain).
    Sample(m, d, *i.reactions, &out);
    ++next;
  });
  Stopwatch w;
  const RunResult r = solver.Run();
  out.wall = w.Seconds();
  if (r.status != RunStatus::kCompleted) out.stress.clear();
  out.stats = " [" + std::to_string(r.steps) + " explicit steps]";
  return out;
}

// e = 0.1 .. 0.8.
std::vector<double> PlasticTargets() {
  std::vector<double> e;
  for (int k = 1; k <= kStrainPoints; ++k) e.push_back(0.1 * k);
  return e;
}

// Largest |s / oracle - 1| over the samples [first, last) at each sample's own strain; NaN
// unless all are there.
double WorstAgainstOracle(const CrushableFoamParameters& par, const DiscCurve& c, std::size_t first,
                          std::size_t last) {
  if (c.stress.size() < last) return NAN;
  double worst = 0.0;
  for (std::size_t k = first; k < last; ++k)
    worst = std::max(worst,
                     std::abs(c.stress[k] / oracles::FoamUniaxialStress(par, c.strain[k]) - 1.0));
  return worst;
}

// The rate-dependent error of a disc curve (inertia, bulk viscosity; for IDA its tolerance too)
// from the same disc loaded twice as slowly (IDA also at rtol / 10): both fall at least as
// 1 / T, so e(T) <= 2 |x(T) - x(2 T)|, with x = s / oracle at each sample's own strain (the
// samples' overshoot of their targets differs between the runs); the largest over [first,
// last), plus the 1e-8 of the element's strain integration (the foam case's estimate). NaN
// unless both have every sample.
double RateError(const CrushableFoamParameters& par, const DiscCurve& c, const DiscCurve& slow,
                 std::size_t first, std::size_t last) {
  if (c.stress.size() < last || slow.stress.size() < last) return NAN;
  double worst = 0.0;
  for (std::size_t k = first; k < last; ++k) {
    const double x = c.stress[k] / oracles::FoamUniaxialStress(par, c.strain[k]);
    const double y = slow.stress[k] / oracles::FoamUniaxialStress(par, slow.strain[k]);
    worst = std::max(worst, std::abs(x / y - 1.0));
  }
  return 2.0 * worst + 1e-8;
}

double Largest(const std::vector<double>& v, std::size_t first, std::size_t last) {
  if (v.size() < last) return NAN;
  double worst = 0.0;
  for (std::size_t k = first; k < last; ++k) worst = std::max(worst, v[k]);
  return worst;
}

void HeldDiscRows(const CrushableFoamParameters& par, std::vector<CheckRow>* rows) {
  const double t_ida = 1.0, t_exp = 10e-3;
  const std::vector<double> targets = PlasticTargets();
  DiscCurve imp;
  try {
    imp = IdaDisc(par, t_ida, t_ida, /*hold_radial=*/true, targets);
  } catch (const Error& e) {
    rows->push_back(FailedRow("foam disc held: IDA", e.what()));
    return;
  }
  const DiscCurve exp = ExplicitDisc(par, t_exp, /*hold_radial=*/true, targets);
  DiscCurve imp_slow;
  try {
    imp_slow = IdaDisc(par, 2.0 * t_ida, 2.0 * t_ida, /*hold_radial=*/true, targets, 100000, 1e-7);
  } catch (const Error& e) {
    rows->push_back(FailedRow("foam disc held, twice as slow: IDA", e.what()));
    return;
  }
  const DiscCurve exp_slow = ExplicitDisc(par, 2.0 * t_exp, /*hold_radial=*/true, targets);
  const double e_ida = RateError(par, imp, imp_slow, 0, kStrainPoints);
  const double e_exp = RateError(par, exp, exp_slow, 0, kStrainPoints);
  std::fprintf(stderr, "  held disc: rate-dependent error estimate IDA %.3g, explicit %.3g\n",
               e_ida, e_exp);
  double worst_oracle = imp.stress.size() == kStrainPoints ? 0.0 : NAN;
  double worst_exp = exp.stress.size() == kStrainPoints && !std::isnan(worst_oracle) ? 0.0 : NAN;
  for (std::size_t k = 0; k < imp.stress.size(); ++k) {
    worst_oracle = std::max(
        worst_oracle, std::abs(imp.stress[k] / oracles::FoamUniaxialStress(par, targets[k]) - 1.0));
    if (k < exp.stress.size())
      worst_exp = std::max(worst_exp, std::abs(exp.stress[k] / imp.stress[k] - 1.0));
  }
  char q[240];
  std::snprintf(q, sizeof q,
                "51WF disc 8x8 u_r held: IDA (T %.3g s) max |s/oracle-1|, e=0.1..0.8%s%s", t_ida,
                Walls(imp.wall, exp.wall).c_str(), imp.stats.c_str());
  rows->push_back(
      MakeEstimatedRow(kName, q, 0.0, worst_oracle, e_ida, imp.wall + imp_slow.wall, 1.0));
  std::snprintf(q, sizeof q,
                "51WF disc 8x8 u_r held: explicit (T %.3g s) max |s_exp/s_IDA-1|, e=0.1..0.8%s",
                t_exp, exp.stats.c_str());
  rows->push_back(
      MakeEstimatedRow(kName, q, 0.0, worst_exp, e_exp + e_ida, exp.wall + exp_slow.wall, 1.0));
}

// The laterally free disc up to its yield point (see the header for why not beyond).
void FreeDiscRows(const CrushableFoamParameters& par, std::vector<CheckRow>* rows) {
  const double t_ida = 1.0, t_exp = 10e-3;
  // e = 1/4, 1/2, 3/4 and 1 of the yield strain e_y = 1 - exp(-sigma_c0 / E).
  const double e_y = 1.0 - std::exp(-par.hardening.sigma_c.front() / par.youngs_modulus);
  std::vector<double> targets = {0.25 * e_y, 0.5 * e_y, 0.75 * e_y, e_y};
  const std::size_t n = targets.size();
  DiscCurve imp;
  try {
    imp = IdaDisc(par, t_ida, SmoothStepTime(e_y / kFinalStrain, t_ida), /*hold_radial=*/false,
                  targets);
  } catch (const Error& e) {
    rows->push_back(FailedRow("foam disc free: IDA", e.what()));
    return;
  }
  for (double e : PlasticTargets()) targets.push_back(e);
  const std::size_t all = targets.size();
  const DiscCurve exp = ExplicitDisc(par, t_exp, /*hold_radial=*/false, targets);
  DiscCurve imp_slow;
  try {
    imp_slow = IdaDisc(par, 2.0 * t_ida, SmoothStepTime(e_y / kFinalStrain, 2.0 * t_ida),
                       /*hold_radial=*/false,
                       std::vector<double>(targets.begin(), targets.begin() + n), 100000, 1e-7);
  } catch (const Error& e) {
    rows->push_back(FailedRow("foam disc free, twice as slow: IDA", e.what()));
    return;
  }
  const DiscCurve exp_slow =
      ExplicitDisc(par, 2.0 * t_exp, /*hold_radial=*/false,
                   std::vector<double>(targets.begin(), targets.begin() + n));
  const double e_ida = RateError(par, imp, imp_slow, 0, n);
  const double e_exp = RateError(par, exp, exp_slow, 0, n);
  std::fprintf(stderr,
               "  free disc to e_y: rate-dependent error estimate IDA %.3g, explicit %.3g\n", e_ida,
               e_exp);
  // s / oracle at each sample's own strain, so that the explicit sample's overshoot of its
  // target (one increment) does not enter the difference.
  double diff = exp.stress.size() == all && imp.stress.size() == n ? 0.0 : NAN;
  for (std::size_t k = 0; k < std::min({n, exp.stress.size(), imp.stress.size()}); ++k) {
    const double r_exp = exp.stress[k] / oracles::FoamUniaxialStress(par, exp.strain[k]);
    const double r_imp = imp.stress[k] / oracles::FoamUniaxialStress(par, imp.strain[k]);
    diff = std::max(diff, std::abs(r_exp / r_imp - 1.0));
  }
  char q[300];
  std::snprintf(q, sizeof q,
                "51WF disc 8x8 free: IDA (T %.3g s, to e_y = %.4g) max |s/oracle-1|, "
                "e=0.25..1 e_y%s%s",
                t_ida, e_y, Walls(imp.wall, exp.wall).c_str(), imp.stats.c_str());
  rows->push_back(MakeEstimatedRow(kName, q, 0.0, WorstAgainstOracle(par, imp, 0, n), e_ida,
                                   imp.wall + imp_slow.wall, 1.0));
  std::snprintf(q, sizeof q,
                "51WF disc 8x8 free: explicit (T %.3g s) max |s/oracle-1|, e=0.25..1 e_y%s", t_exp,
                exp.stats.c_str());
  rows->push_back(MakeEstimatedRow(kName, q, 0.0, WorstAgainstOracle(par, exp, 0, n), e_exp,
                                   exp.wall + exp_slow.wall, 1.0));
  std::snprintf(q, sizeof q,
                "51WF disc 8x8 free: explicit vs IDA max |(s/oracle)_exp/(s/oracle)_IDA-1|, "
                "e=0.25..1 e_y (bulge |u_r|/|u_z|: IDA %.2g, explicit %.2g)",
                Largest(imp.bulge, 0, n), Largest(exp.bulge, 0, n));
  rows->push_back(MakeEstimatedRow(kName, q, 0.0, diff, e_exp + e_ida, 0.0, 1.0));

  // After yield: IDA at the explicit loading time (see the header).
  DiscCurve late;
  try {
    // 166,000 steps measured (see the header); 400,000 before it is an error.
    late = IdaDisc(par, t_exp, t_exp, /*hold_radial=*/false, PlasticTargets(), 400000);
  } catch (const Error& e) {
    rows->push_back(FailedRow("foam disc free after yield: IDA (T 0.01 s)", e.what()));
    return;
  }
  DiscCurve exp_late;  // the explicit samples at e = 0.1 .. 0.8
  for (std::size_t k = n; k < exp.stress.size(); ++k) {
    exp_late.strain.push_back(exp.strain[k]);
    exp_late.stress.push_back(exp.stress[k]);
    exp_late.bulge.push_back(exp.bulge[k]);
  }
  const std::size_t m = all - n;
  double late_diff = exp_late.stress.size() == m && late.stress.size() == m ? 0.0 : NAN;
  for (std::size_t k = 0; k < std::min(exp_late.stress.size(), late.stress.size()); ++k)
    late_diff = std::max(late_diff, std::abs(exp_late.stress[k] / late.stress[k] - 1.0));
  std::snprintf(q, sizeof q,
                "51WF disc 8x8 free: IDA (T %.3g s) max |s/oracle-1|, e=0.1..0.8 (bifurcates; "
                "bound only; explicit %.2g)%s%s",
                t_exp, WorstAgainstOracle(par, exp_late, 0, m), Walls(late.wall, exp.wall).c_str(),
                late.stats.c_str());
  rows->push_back(MakeBoundRow(kName, q, 0.0, WorstAgainstOracle(par, late, 0, m), 0.10, late.wall,
                               "a bifurcated response", 1.0));
  std::snprintf(q, sizeof q,
                "51WF disc 8x8 free: explicit max |s_exp/s_IDA-1|, e=0.1..0.8 (IDA T %.3g s; "
                "bound only)",
                t_exp);
  rows->push_back(MakeBoundRow(kName, q, 0.0, late_diff, 0.10, 0.0, "a bifurcated response", 1.0));
  rows->push_back(MakeInfoRow(kName,
                              "51WF disc 8x8 free: bulge max |u_r|/|u_z|, e=0.1..0.8, IDA "
                              "(got) vs explicit (reference): the branch",
                              Largest(exp_late.bulge, 0, m), Largest(late.bulge, 0, m), 0.0));
}

}  // namespace

void DiscRows(std::vector<CheckRow>* rows) {
  FoamMaterialFile f = ReadFoamMaterial(DataPath("foam/rohacell_51wf.toml"));
  f.parameters.damage.reset();
  HeldDiscRows(f.parameters, rows);
  FreeDiscRows(f.parameters, rows);
}

}  // namespace stitchsim::cases::implicit_ida
