// Verification case implicit_bundle: the 7-fibre die bundle of the bundle case (thesis Section
// 5.3; cases/bundle.cc: closed hexagonal packing with 5 % clearance, fibre radius
// 0.5 mm / 3, 30 elements per fibre, mu = 0.3 on the die and between fibres, lead-in ends
// clamped, lead-out ends pulled 0.1 % of the length by a smooth step, free in z) solved by IDA
// (verification/implicit/ida_quasistatic.h) on the same Model: the same RigidContact and
// FibreContact contributors, the fibre contact's history (stick points per node and polyline)
// copied and restored around trial evaluations like the rigid contact's. The unknowns are
// interleaved by station along the fibres (verification/implicit/static_problem.h), so the
// band is 50 displacement unknowns (101 in IDA's (u, v)) instead of the whole bundle.
//
// Why IDA at mu = 0.3 and not KINSOL at mu = 0: five of the seven fibres are slack at the end
// of the pull, in the explicit run as in IDA (|T| < 1e-4 N against 0.2-0.3 N in the two fibres
// of the bottom row). The 5 % clearance lets each layer drop by up to 17 um, and a fibre one or
// two layers up shortens its wrap by that drop times alpha, 20 - 50 um, at least the 20 um
// pull: only the bottom row is stretched. A slack truss chain on frictionless contacts has no
// stiffness (a chain in slight compression is a mechanism), so the static problem at mu = 0 is
// singular: KINSOL's line search stalls at a residual of 1e-10 to 1e-7 N for every load step
// count tried (5, 10, 20, 40), with the band or the full Jacobian, with or without the
// predictor and with the z DOFs held (tests/verification/implicit_bundle_test.cc keeps the
// failure as the error path it is). IDA's inertia regularises the slack fibres.
//
// What the case exercises, then: the IDA adapter on a Model with fibre-fibre contact and its
// history (restored around trial evaluations), the two loaded fibres' capstan over the die, and
// the fibre contact holding the slack fibres on the loaded ones; not fibre-fibre friction
// between stretched fibres, whose law cases/contact_laws.cc checks directly (a fibre sliding
// on a fibre: mu sum F). A bundle pulled five times as far (0.5 % of the length, 100 um) does
// not load every fibre either: measured in IDA, T_in = 0.94, 0.73 and 0.94 N in three fibres
// and below 3e-3 N in the other four, the upper fibres being free in z to slide down beside the
// bottom row (a drop of up to a fibre diameter, 0.33 mm, shortens their wrap by up to 0.5 mm);
// that IDA solve took 36 s, so it is not a row.
//
// IDA: loading time 0.05 s (5 times the scene's, so inertia is (1/5)^2 of the explicit run's),
// rtol 1e-6, atol_u 1e-11 m (as the frictional die in cases/implicit_ida.cc: 1e-4 of a 0.1 %
// element stretch; a tighter atol only makes IDA resolve the leads' transverse vibration).
// Rows:
//  - IDA's sum T_out / sum T_in against exp(mu alpha): the 30-element chord error (outer radii
//    up to 1.6 times the inner), second order, estimated as 4/3 of the explicit ratio's change
//    from 30 to 60 elements (the bundle case measures 3.3e-3 and 9.5e-4);
//  - the explicit run at pull times 0.0025, 0.005 and 0.01 s (the bundle case's default) against
//    IDA: sum T_out / sum T_in and sum T_in, a bound of 5e-3 (not derived). Reason: the
//    explicit bundle carries, besides the one-fibre die's quasi-static error (2e-4), the
//    vibration of its five slack fibres, +-1e-4 N each against a sum of 0.4 N (up to 1.3e-3 of
//    the sum), and the stick-slip of the fibre-fibre contact between the loaded bottom row and
//    the slack fibres on it, which depends on the loading rate; measured 4e-4 to 2.8e-3, not
//    monotone in the pull time (the slack fibres' vibration does not fall with it), so no row
//    asserts a shrinking difference;
//  - the slack fibres: largest |T_in| of the five over the loaded fibres' mean, in IDA, against
//    0, tolerance 3 x the tension IDA resolves, E A atol_u / L_e (its error test holds each
//    displacement to atol_u) over the loaded mean: 1.5e-4 (before, 1e-3; measured 5.6e-8: IDA's
//    quasi-static state has no vibration left in them, and the error test is a bound).
// Wall times: IDA's in its row's wall_s and quantity, each explicit run's in its ratio row.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "scenes/die_bundle.h"
#include "verification/cases/cases.h"
#include "verification/implicit/ida_quasistatic.h"
#include "verification/oracles/capstan.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace {

const char kName[] = "implicit_bundle";
constexpr int kFibres = 7;
constexpr double kIdaTime = 0.05;    // [s], 5 x the scene's pull time (see the header)
constexpr double kIdaAtolU = 1e-11;  // [m], IDA's displacement tolerance (see the header)
const char kExplicitBasis[] =
    "the slack fibres' vibration and the fibre-fibre stick-slip, not monotone in the pull time: "
    "not derived (measured 4e-4 to 2.8e-3)";

struct BundleTensions {
  std::vector<double> t_in, t_out;  // per fibre, first and last element [N]
  double wall = 0.0;
  std::string stats;
  double SumIn() const {
    double s = 0.0;
    for (double t : t_in) s += t;
    return t_in.size() == kFibres ? s : NAN;
  }
  double SumOut() const {
    double s = 0.0;
    for (double t : t_out) s += t;
    return t_out.size() == kFibres ? s : NAN;
  }
};

scenes::DieSetup BundleDie(double pull_time, int refine = 1) {
  scenes::DieSetup d;  // the bundle case's: mu = 0.3, 30 elements of 0.67 mm per fibre
  d.mu = 0.3;
  d.pull_time = pull_time;
  d.elements *= refine;
  d.element_length /= refine;
  return d;
}

void Collect(const Model& m, BundleTensions* out) {
  for (const TrussGroup& g : m.trusses) {
    const std::vector<double> N = g.AxialForces(m.nodes);
    for (const TrussGroup::Chain& c : g.chains()) {
      out->t_in.push_back(N[c.first_element]);
      out->t_out.push_back(N[c.first_element + c.num_elements - 1]);
    }
  }
}

BundleTensions IdaBundle() {
  Model m = BuildModel(scenes::DieBundleScene(BundleDie(kIdaTime), kFibres, 1.05));
  IdaSettings s;
  s.time = kIdaTime;
  s.rtol = 1e-6;
  s.atol_u = kIdaAtolU;
  s.max_steps = 100000;
  const IdaResult r = SolveIda(m, s);
  BundleTensions out;
  Collect(m, &out);
  out.wall = r.wall_seconds;
  char buf[200];
  std::snprintf(buf, sizeof buf, " [%d unknowns, band %d, %ld steps, %ld f-evals, %ld J]",
                r.unknowns, r.bandwidth, r.steps, r.residual_evaluations, r.jacobian_evaluations);
  out.stats = buf;
  return out;
}

BundleTensions ExplicitBundle(double pull_time, int refine = 1) {
  const SceneSpec s = scenes::DieBundleScene(BundleDie(pull_time, refine), kFibres, 1.05);
  PreparedRun run = PrepareRun(s);
  run.settings.output_interval = s.solver.output_interval;  // no observers
  ExplicitSolver solver(run.model, run.settings);
  Stopwatch w;
  const RunResult r = solver.Run();
  BundleTensions out;
  out.wall = w.Seconds();
  if (r.status != RunStatus::kCompleted) return out;  // empty: NaN sums fail every row
  Collect(run.model, &out);
  out.stats = " [" + std::to_string(r.steps) + " explicit steps]";
  return out;
}

}  // namespace

std::vector<CheckRow> RunImplicitBundle() {
  std::vector<CheckRow> rows;
  BundleTensions imp;
  try {
    imp = IdaBundle();
  } catch (const Error& e) {
    rows.push_back(
        MakeRow(kName, std::string("7 fibres mu=0.3: IDA: ") + e.what(), 0.0, NAN, 0.0, 0.0));
    return rows;
  }
  const scenes::DieSetup d = BundleDie(0.01);
  const double pull_times[3] = {0.0025, 0.005, 0.01};
  BundleTensions exp[3];
  for (int i = 0; i < 3; ++i) exp[i] = ExplicitBundle(pull_times[i]);
  char q[260];
  std::snprintf(q, sizeof q,
                "7 fibres mu=0.3: IDA (pull %.3g s) sum T_out / sum T_in vs exp(mu alpha) "
                "(wall: IDA %.3g s, explicit %.3g s)%s",
                kIdaTime, imp.wall, exp[2].wall, imp.stats.c_str());
  const double ratio = imp.SumOut() / imp.SumIn();
  // IDA's error is the 30-element mesh's: second order, so 4/3 of the change to 60 elements,
  // measured on the explicit pair (whose quasi-static errors are alike).
  const BundleTensions fine = ExplicitBundle(0.01, 2);
  const double mesh =
      4.0 / 3.0 * std::abs(fine.SumOut() / fine.SumIn() / (exp[2].SumOut() / exp[2].SumIn()) - 1.0);
  std::fprintf(
      stderr, "  7 fibres: explicit ratio error %.3g (30 elements), %.3g (60); IDA %.3g\n",
      std::abs(exp[2].SumOut() / exp[2].SumIn() / oracles::CapstanRatio(d.mu, d.alpha) - 1.0),
      std::abs(fine.SumOut() / fine.SumIn() / oracles::CapstanRatio(d.mu, d.alpha) - 1.0),
      std::abs(ratio / oracles::CapstanRatio(d.mu, d.alpha) - 1.0));
  rows.push_back(MakeEstimatedRow(kName, q, oracles::CapstanRatio(d.mu, d.alpha), ratio, mesh,
                                  imp.wall + fine.wall));
  for (int i = 0; i < 3; ++i) {
    std::snprintf(q, sizeof q,
                  "7 fibres mu=0.3: explicit (pull %.4g s) sum T_out / sum T_in vs IDA%s",
                  pull_times[i], exp[i].stats.c_str());
    rows.push_back(MakeBoundRow(kName, q, ratio, exp[i].SumOut() / exp[i].SumIn(), 5e-3,
                                exp[i].wall, kExplicitBasis));
    std::snprintf(q, sizeof q, "7 fibres mu=0.3: explicit (pull %.4g s) sum T_in vs IDA [N]",
                  pull_times[i]);
    rows.push_back(MakeBoundRow(kName, q, imp.SumIn(), exp[i].SumIn(), 5e-3, 0.0, kExplicitBasis));
  }
  // The loaded fibres are those above the mean tension; the rest are slack (see the header).
  const double mean = imp.SumIn() / kFibres;
  double loaded = 0.0, slack = 0.0;
  int n_loaded = 0;
  for (double t : imp.t_in) {
    if (t > mean) {
      loaded += t;
      ++n_loaded;
    } else {
      slack = std::max(slack, std::abs(t));
    }
  }
  std::snprintf(q, sizeof q,
                "7 fibres mu=0.3: IDA slack fibres max |T_in| / loaded mean (%d loaded, %d slack)",
                n_loaded, kFibres - n_loaded);
  // Estimate: the tension IDA resolves, E A atol_u / L_e (its error test holds each
  // displacement to atol_u), over the loaded mean.
  const ChainSpec& chain = scenes::DieBundleScene(d, kFibres, 1.05).chains.at(0);
  const double length = std::sqrt(std::pow(chain.end[0] - chain.start[0], 2) +
                                  std::pow(chain.end[1] - chain.start[1], 2) +
                                  std::pow(chain.end[2] - chain.start[2], 2));
  const double resolved =
      chain.material.youngs_modulus * chain.material.area * kIdaAtolU / (length / chain.elements);
  const double estimate = n_loaded > 0 ? resolved / (loaded / n_loaded) : NAN;
  std::fprintf(stderr, "  slack fibres: IDA resolves %.3g N of tension, %.3g of the loaded mean\n",
               resolved, estimate);
  rows.push_back(MakeEstimatedRow(kName, q, 0.0, n_loaded > 0 ? slack / (loaded / n_loaded) : NAN,
                                  estimate, 0.0, 1.0));
  return rows;
}

}  // namespace stitchsim::cases
