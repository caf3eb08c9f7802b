// Verification case implicit_locking: the IDA twin (verification/implicit/ida_quasistatic.h) of
// the locking case (cases/locking.cc: a yarn of 0.5 mm fibre radius, mu = 0.3, fed over a rigid
// edge of fillet radius rho = 0.1 mm wrapped by pi/2, the feed end held back by 1 N, the
// lead-out end pulled 8 elements at constant speed; mean T_out / T_in over the last three
// quarters of the pull). Both solvers take the Model from the same builder
// (cases/locking_scene.h: EdgeDie, scenes::DieScene, BuildModel), so the elements, the RigidContact
// (node spheres or capsules, penalty, elastic-slip friction, contact damping) and the loading
// are the same code and the same numbers.
//
// The one difference, and why. The explicit scene adds a FeedDashpot (force -c v at the feed,
// c = rho c A / 2) that absorbs the axial waves the force-held feed would otherwise reflect;
// SolveIda refuses it (its history copy supports RigidContact, SolidNodeContact and
// FibreContact only; ida_quasistatic.* is not this case's to change). Without any damper IDA
// cannot take large steps: a force-held feed and a yarn sliding everywhere on the edge have no
// stiffness and no damping along the yarn (Coulomb sliding adds none), so the axial waves that
// the velocity step and each node's arrival at the edge excite ring undamped, and IDA's error
// test resolves them. Measured, node contact, a = 0.1 mm, pulled at 0.01 m/s, no damper: 400,000
// steps of ~7e-8 s (the explicit step is 4.5e-8 s) reached 60 % of the pull; for 10 % of it,
// atol_u 1e-11, 1e-10, 1e-9 m took 71,800, 62,300 and 159,000 steps (looser is worse: more
// Newton failures). The twin therefore damps with the model's mass-proportional damping
// alpha M v (Model::damping_alpha, which SolveIda supports), alpha = 1e3 1/s, and pulls at
// v_IDA = 3e-4 m/s (1/333 of the explicit 0.1 m/s): 10 % of the pull at 0.01 m/s with
// alpha = 1e4 took 8,200 steps instead of 71,800. Both dampers are rate forms that vanish in the
// quasi-static limit, but they act differently on the measured span:
//  - the dashpot acts outside it: T_in is the first element's tension, so in the quasi-static
//    limit the explicit T_in is IDA's plus c v_feed, and the ratio is the one of an edge fed
//    at a higher feed tension, which the capstan's homogeneity leaves unchanged; checked below
//    (T_in row), and by running the explicit case without the dashpot (rows "no dashpot");
//  - alpha M v acts along the whole yarn (M = 5.2e-6 kg) and biases the ratio upwards by about
//    alpha M v / T_out: 1e-6 at alpha v = 0.3 m/s^2. Measured slope at v = 1e-3 m/s: alpha 2e3
//    -> 1e4 raises the ratio by 3.4e-5, i.e. 4.2e-6 per unit alpha v: 1.3e-6 here.
// IDA's tolerances: rtol 1e-9, atol_u 1e-11 m (2.4e-4 of an element's stretch a T / EA =
// 4.2e-8 m). rtol weighs |u|, up to 1 mm here against that stretch, so rtol 1e-6 allowed ~2 % of
// the stretch per step: at v = 1e-4 m/s the ratio was 9e-5 low with rtol 1e-6, 2e-6 to 3.3e-6
// low with rtol 1e-8 and 5e-7 low with rtol 1e-9 (against the explicit run at 0.01 m/s); at
// v_IDA, rtol 1e-8 -> 1e-9 changes it by 4e-7. IDA's own initial step failed at t = 0 at 1e-4
// m/s (IDA_CONV_FAIL with h cut to 3e-8 s: the prestressed yarn starts at zero gap and snaps
// onto its contact springs within microseconds), so the first step is 1e-9 s. IDA's floor on
// the ratio is then ~3e-6: the alpha bias 1.3e-6, the rtol 4e-7, and 2.6e-6 between v = 1e-4
// and 3e-4 m/s at rtol 1e-9 (IDA at v_IDA is 2.1e-6 above the explicit run at 0.01 m/s).
// Means: IDA's accepted steps are uneven, so its means are trapezoidal time means over
// [T/4, T] (IDA steps onto T/4); the explicit steps are even, and its means are the locking
// case's step means.
//
// Rows, and why each tolerance (rho = 0.1 mm throughout):
//  - node a = 0.1 and 0.2 mm: IDA's ratio against the locking case's oracle, the polygon
//    chain with its leads (verification/oracles/polygon_wrap.h; see cases/locking.cc for why
//    the leads' length matters: the polygon capstan with infinite leads stood 1.7e-4 above
//    both solvers at a = 0.1 mm, the gap an earlier version of these rows covered with a pad
//    of 2e-4). Estimate: IDA's floor (kIdaFloor) plus the oracle's elastic part, as the
//    locking case's (measured 1.8e-6 and 1.1e-5 above the oracle).
//  - node a = 0.1 mm: the explicit run with the dashpot (the locking case's run) at 0.8, 0.4,
//    0.2, 0.1 (the locking case's speed), 0.05 and 0.025 m/s against IDA: the ratio, rows at
//    0.1, 0.05 and 0.025 m/s (measured 1.2e-7, 3.7e-7, 1.3e-6 without -march=native;
//    2.4e-6, 1.9e-6, 9.9e-7 in the release preset: both at IDA's ~3e-6 floor). These three are
//    oracle rows: tolerance 3 x (the change from the run at twice the speed, which bounds the
//    explicit run's rate error if it falls at least as v, plus IDA's floor 4.3e-6): 1.9e-5,
//    1.4e-5, 1.6e-5. The other explicit-against-IDA ratios (no dashpot, node a = 0.2 mm, the
//    segment variant) have no speed sweep and stay bounds at 1e-4, the locking case's quasi-static
//    statement (its ratios agree to 1e-4 from 0.1 to 0.01 m/s). |explicit / IDA - 1|
//    must shrink over 0.8 -> 0.4 -> 0.2 m/s (measured 8.4e-5, 1.4e-5, 2.0e-6: the explicit
//    run's rate error, 6 to 7 times smaller per halving), above IDA's floor (~3e-6); from 0.2 m/s
//    down it is at that floor, not ordered, so those are shown against the tolerance only.
//    The locking case's run at 0.1 m/s is thus quasi-static to a few 1e-6 in the ratio.
//  - the same runs' T_in against IDA's T_in + c v_feed (the dashpot's force): the feed moves
//    slower than the pull end, v_feed = v (1 + eps_in) / (1 + eps_out) (mass flux over the
//    edge; (ratio - 1) T_in / (E A) = 2.6e-4 slower, 1.8e-5 of T_in at 0.1 m/s), estimate the
//    change from the run at twice the speed plus IDA's floor.
//  - no dashpot, 0.025 m/s (the slowest): the explicit ratio without it against IDA, and against
//    the run with it, tolerance 1e-4 each (as above). Without the dashpot the axial waves ring
//    (the locking case's +-20 % stick-slip) and bias the mean ratio low: measured -4.9e-5,
//    -5.4e-5, -3.5e-5, -1.9e-5 against IDA at 0.1, 0.05, 0.025, 0.01 m/s (falling, not
//    monotonically), so the dashpot does not change the quasi-static ratio: it only removes
//    that ringing.
//  - segment variant (capsules), a = 0.2, 0.1 and 0.05 mm: IDA copes (293,000, 48,000 and
//    35,000 steps). The explicit run (0.1 m/s) against IDA, a bound of 1e-4 (as above;
//    measured 1.0e-5, 2.5e-7, 3.9e-6), and IDA's observed order of the ratio's error against
//    exp(mu alpha) on both pairs within 1.8 .. 2.2, the locking case's criterion (IDA 2.09 and
//    1.89, as the explicit run's 2.09 and 1.88).
// Wall time (one core): 17 s in all on an idle machine, up to 25 s on a shared one; IDA about
// 12 s (node a = 0.1, 0.2 mm: 2.9-4.5, 1.9 s; segment a = 0.2, 0.1, 0.05 mm: 3.8, 1.1, 1.6 s),
// the explicit runs 5 to 7 s (0.33-0.5 s
// at the locking case's 0.1 m/s, a = 0.1 mm; 1.3-2 s at 0.025 m/s). Each explicit row's wall_s is
// its run's, each IDA row's IDA's, and the rows that name an IDA run give both wall times.
//
// Found besides: the explicit ratio depends on the penalty through the contact's rattling, not
// monotonically: penalty_factor 1, 2, 3, 5, 10 give 1.603618, 1.603529, 1.603201, 1.603444,
// 1.603615 at 0.1 m/s; at factor 3 the run is not quasi-static (1.603350 at 0.025 m/s) and IDA
// gives 1.603594. The default factor 1 is the well-behaved one; the locking case uses it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/model/scene.h"
#include "scenes/die.h"
#include "verification/cases/cases.h"
#include "verification/implicit/ida_quasistatic.h"
#include "verification/oracles/capstan.h"
#include "verification/support/common.h"
#include "verification/support/locking_edge.h"

namespace stitchsim::cases {

namespace {

using locking::EdgeRun;
using Variant = ContactSpec::Variant;

const char kName[] = "implicit_locking";
constexpr double kFillet = 0.1e-3;   // rho [m]
constexpr double kIdaSpeed = 3e-4;   // [m/s]; see the header
constexpr double kIdaAlpha = 1e3;    // mass-proportional damping [1/s]
constexpr double kIdaRtol = 1e-9;    // see the header
constexpr double kIdaAtolU = 1e-11;  // [m]
// The locking case's statement of its quasi-static error on the ratio (its ratios agree to 1e-4
// from 0.1 to 0.01 m/s): the bound of the explicit-against-IDA ratios that have no speed sweep.
constexpr double kQuasiStatic = 1e-4;
// IDA's floor on the ratio (see the header: the alpha bias 1.3e-6, the rtol 4e-7, and 2.6e-6
// between v = 1e-4 and 3e-4 m/s at rtol 1e-9).
constexpr double kIdaFloor = 4.3e-6;

struct IdaEdge {
  double ratio = NAN;  // time mean T_out / time mean T_in over [T/4, T]
  double t_in = NAN;   // time mean T_in [N]
  double wall = 0.0;
  std::string stats, error;
};

IdaEdge RunIdaEdge(double a, Variant variant) {
  const scenes::DieSetup d = locking::EdgeDie(a, kFillet, variant, kIdaSpeed);
  scenes::DieGeometry g;
  Model m = BuildModel(scenes::DieScene(d, &g));  // no FeedDashpot: SolveIda refuses it
  m.damping_alpha = kIdaAlpha;
  IdaSettings s;
  s.time = d.pull_time;
  s.rtol = kIdaRtol;
  s.atol_u = kIdaAtolU;
  s.initial_step = 1e-9;  // see the header
  s.max_steps = 1000000;  // 290,000 measured (segment, a = 0.2 mm)
  const double t0 = 0.25 * d.pull_time;
  s.stop_times = {t0};
  std::vector<double> time, t_out, t_in;
  IdaEdge out;
  try {
    const IdaResult r = SolveIda(m, s, [&](const IdaStep& step) {
      if (step.t < t0) return;
      const std::vector<double> N = m.trusses[0].AxialForces(m.nodes);
      time.push_back(step.t);
      t_out.push_back(N.back());
      t_in.push_back(N.front());
    });
    out.wall = r.wall_seconds;
    char buf[200];
    std::snprintf(buf, sizeof buf, " [%d unknowns, band %d, %ld steps, %ld f-evals, %ld J]",
                  r.unknowns, r.bandwidth, r.steps, r.residual_evaluations, r.jacobian_evaluations);
    out.stats = buf;
  } catch (const Error& e) {
    out.error = e.what();
    return out;
  }
  if (time.size() < 2) return out;
  double int_out = 0.0, int_in = 0.0;
  for (std::size_t k = 1; k < time.size(); ++k) {
    const double dt = time[k] - time[k - 1];
    int_out += 0.5 * dt * (t_out[k] + t_out[k - 1]);
    int_in += 0.5 * dt * (t_in[k] + t_in[k - 1]);
  }
  out.ratio = int_out / int_in;
  out.t_in = int_in / (time.back() - time.front());
  return out;
}

std::string Walls(double ida, double explicit_s) {
  char buf[120];
  std::snprintf(buf, sizeof buf, " (wall: IDA %.3g s, explicit %.3g s)", ida, explicit_s);
  return buf;
}

std::string Steps(const EdgeRun& e) { return " [" + std::to_string(e.steps) + " explicit steps]"; }

double ExplicitRatio(const EdgeRun& e) { return e.completed ? e.ratio : NAN; }

// A row that fails with the solver's message as its quantity (an IDA Error is a failed check).
bool IdaFailed(const std::string& what, const IdaEdge& imp, std::vector<CheckRow>* rows) {
  if (imp.error.empty()) return false;
  rows->push_back(MakeRow(kName, what + ": IDA: " + imp.error, 0.0, NAN, 0.0, 0.0));
  return true;
}

// IDA's ratio against the polygon chain with its leads, the locking case's oracle (see the
// header): estimate IDA's floor plus the oracle's elastic part.
CheckRow PolygonRow(double a, const IdaEdge& imp, const std::string& walls) {
  const locking::NodeOracle oracle = locking::NodeChainOracle(a, kFillet, imp.t_in);
  char q[260];
  std::snprintf(q, sizeof q,
                "node a=%.1fmm: IDA (v %.2g m/s) T_out/T_in vs polygon chain with its leads%s%s",
                a * 1e3, kIdaSpeed, walls.c_str(), imp.stats.c_str());
  return MakeEstimatedRow(kName, q, oracle.ratio, imp.ratio, kIdaFloor + oracle.elastic, imp.wall);
}

// The explicit ratio against IDA's: a bound (kQuasiStatic) when no faster run is given; with
// the run at twice the speed, an oracle row whose estimate is the explicit run's rate error,
// bounded by the change from that run (it falls at least as v: e(v) <= |x(2 v) - x(v)|), plus
// IDA's floor.
CheckRow AgainstIdaRow(const std::string& what, const IdaEdge& imp, const EdgeRun& e,
                       const std::string& suffix = "", const EdgeRun* faster = nullptr) {
  const std::string q = what + " T_out/T_in vs IDA" + Steps(e) + suffix;
  if (!faster)
    return MakeBoundRow(kName, q, imp.ratio, ExplicitRatio(e), kQuasiStatic, e.wall,
                        "the locking case's quasi-static statement: its ratios agree to 1e-4 "
                        "from 0.1 to 0.01 m/s");
  const double estimate = std::abs(ExplicitRatio(*faster) / ExplicitRatio(e) - 1.0) + kIdaFloor;
  return MakeEstimatedRow(kName, q, imp.ratio, ExplicitRatio(e), estimate, e.wall);
}

void NodeFine(std::vector<CheckRow>* rows) {
  const double a = 0.1e-3;
  const IdaEdge imp = RunIdaEdge(a, Variant::kNode);
  if (IdaFailed("node a=0.1mm", imp, rows)) return;
  constexpr int kSpeeds = 6;
  const double speeds[kSpeeds] = {0.8, 0.4, 0.2, locking::kSpeed, 0.05, 0.025};
  EdgeRun exp[kSpeeds];
  for (int i = 0; i < kSpeeds; ++i)
    exp[i] = locking::RunExplicitEdge(a, kFillet, Variant::kNode, speeds[i]);
  rows->push_back(PolygonRow(a, imp, Walls(imp.wall, exp[3].wall)));
  // The dashpot's coefficient [N s/m] (it does not depend on the speed given to EdgeDie).
  const scenes::DieSetup die = locking::EdgeDie(a, kFillet, Variant::kNode, kIdaSpeed);
  const double c = locking::FeedDashpotCoefficient(die);
  scenes::DieGeometry geometry;
  const TrussMaterial yarn = scenes::DieScene(die, &geometry).chains.at(0).material;
  const double ea = yarn.youngs_modulus * yarn.area;
  char q[260];
  double diff[kSpeeds];
  for (int i = 0; i < kSpeeds; ++i) {
    diff[i] = std::abs(ExplicitRatio(exp[i]) / imp.ratio - 1.0);
    if (i < 3) continue;  // faster than the locking case's: the shrinking rows only
    std::snprintf(q, sizeof q, "node a=0.1mm: explicit (v %.3g m/s%s)", speeds[i],
                  i == 3 ? ", the locking case's run" : "");
    rows->push_back(AgainstIdaRow(q, imp, exp[i], "", &exp[i - 1]));
  }
  for (int i = 0; i + 1 < 3; ++i) {
    std::snprintf(q, sizeof q,
                  "node a=0.1mm: |explicit/IDA - 1| of T_out/T_in shrinks, v %.3g -> %.3g m/s "
                  "(ratio; %.2g -> %.2g)",
                  speeds[i], speeds[i + 1], diff[i], diff[i + 1]);
    rows->push_back(MakeAtLeastRow(kName, q, 1.0, diff[i] / diff[i + 1], 0.0, RowKind::kBound,
                                   "the difference shrinks as the load slows (one-sided)"));
  }
  for (int i : {3, 5}) {
    std::snprintf(q, sizeof q,
                  "node a=0.1mm: explicit (v %.3g m/s) T_in vs IDA T_in + c v_feed [N]", speeds[i]);
    // The dashpot's force is c times the feed's speed, which is the pull's times (1 + eps_in) /
    // (1 + eps_out) (the yarn's mass flux over the edge, eps = T / E A). The explicit run's rate
    // error in T_in - c v_feed falls at least as v: at most its change from the run at twice
    // the speed; plus IDA's floor.
    const auto feed = [&](double v) {
      return v * (1.0 + imp.t_in / ea) / (1.0 + imp.ratio * imp.t_in / ea);
    };
    const double expected = imp.t_in + c * feed(speeds[i]);
    const double change = std::abs((exp[i - 1].t_in - c * feed(speeds[i - 1])) -
                                   (exp[i].t_in - c * feed(speeds[i]))) /
                          expected;
    rows->push_back(MakeEstimatedRow(kName, q, expected, exp[i].completed ? exp[i].t_in : NAN,
                                     change + kIdaFloor, 0.0));
  }
  // The dashpot check at the slowest speed.
  const double slow = speeds[kSpeeds - 1];
  const EdgeRun bare = locking::RunExplicitEdge(a, kFillet, Variant::kNode, slow, false);
  std::snprintf(q, sizeof q, "node a=0.1mm: explicit (v %.3g m/s) no dashpot", slow);
  rows->push_back(AgainstIdaRow(q, imp, bare));
  std::snprintf(q, sizeof q,
                "node a=0.1mm: explicit (v %.3g m/s) T_out/T_in, no dashpot vs dashpot", slow);
  rows->push_back(MakeBoundRow(kName, q, ExplicitRatio(exp[kSpeeds - 1]), ExplicitRatio(bare),
                               kQuasiStatic, 0.0,
                               "the locking case's quasi-static statement (1e-4); the undamped "
                               "feed's ringing biases the mean, not derived"));
}

void NodeCoarse(std::vector<CheckRow>* rows) {
  const double a = 0.2e-3;
  const IdaEdge imp = RunIdaEdge(a, Variant::kNode);
  if (IdaFailed("node a=0.2mm", imp, rows)) return;
  const EdgeRun e = locking::RunExplicitEdge(a, kFillet, Variant::kNode);
  rows->push_back(PolygonRow(a, imp, Walls(imp.wall, e.wall)));
  rows->push_back(AgainstIdaRow("node a=0.2mm: explicit (v 0.1 m/s)", imp, e));
}

void Segment(std::vector<CheckRow>* rows) {
  const double capstan = oracles::CapstanRatio(locking::kMu, M_PI / 2);
  double error[3] = {NAN, NAN, NAN};
  double wall = 0.0;
  int k = 0;
  for (double a : {0.2e-3, 0.1e-3, 0.05e-3}) {
    const IdaEdge imp = RunIdaEdge(a, Variant::kSegment);
    char q[260];
    std::snprintf(q, sizeof q, "segment a=%.2gmm", a * 1e3);
    if (IdaFailed(q, imp, rows)) return;
    const EdgeRun e = locking::RunExplicitEdge(a, kFillet, Variant::kSegment);
    std::snprintf(q, sizeof q, "segment a=%.2gmm: explicit (v 0.1 m/s)", a * 1e3);
    rows->push_back(AgainstIdaRow(q, imp, e, Walls(imp.wall, e.wall) + imp.stats));
    error[k++] = std::abs(imp.ratio / capstan - 1.0);
    wall += imp.wall;
  }
  // The order on both pairs, two-sided (as the locking case's explicit one).
  for (int i = 0; i < 2; ++i) {
    char q[200];
    std::snprintf(q, sizeof q,
                  "segment: IDA |order of the ratio error vs exp(mu alpha) - 2| / 2, "
                  "a=%.2g->%.2gmm (%.3g -> %.3g)",
                  0.2 / (1 << i), 0.1 / (1 << i), error[i], error[i + 1]);
    rows->push_back(MakeCriterionRow(kName, q,
                                     std::abs(std::log2(error[i] / error[i + 1]) - 2.0) / 2.0, 0.1,
                                     kOrderBand, i == 0 ? wall : 0.0));
  }
}

}  // namespace

std::vector<CheckRow> RunImplicitLocking() {
  std::vector<CheckRow> rows;
  NodeFine(&rows);
  NodeCoarse(&rows);
  Segment(&rows);
  return rows;
}

}  // namespace stitchsim::cases
