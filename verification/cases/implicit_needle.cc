// Verification case implicit_needle: the IDA twin (verification/implicit/ida_quasistatic.h) of
// the blunt needle of the needle case (verification/cases/needle.cc: read its header), element
// deletion included, against explicit runs of the same discrete model at three speeds.
//
// SCENE. The needle case's blunt scene, built by the same code (verification/cases/
// scenes/needle.h: Rohacell 71 RIST with its damage, deleted at D = 1 or when inverted, mass
// scaling x2, disc radius 7.5 mm and height 8 mm graded 4 radially and 2 axially, outer surface
// fixed, bottom supported, SolidNodeContact on every foam node with mu = 0.3, the needle R = 1.5
// mm with the 0.15 mm fillet starting 60 um above the top, kSpeedRamp start over 50 um at every
// speed), on a coarser mesh, 15 x 20 elements instead of 30 x 40 (0.25 mm radially at the axis,
// 0.28 mm axially at the top), pushed to d = 3 mm instead of 4.2 mm: on 30 x 40 IDA would have
// 4 times the unknowns with a band twice as wide (its banded LU 16 times dearer, each residual 4
// times) and 4-5 times the deletions, far beyond the 60 s budget. Every explicit run below is of
// this same 15 x 20 model (a plain SolidNodeContact: the needle case's SplitContact wrapper only
// reads forces). IDA: the needle at 0.05 m/s (1/100 of the case's 5 m/s: inertia falls as (v/V)^2 =
// 1e-4, the contact damping and bulk viscosity of the loading as v/V = 1e-2), rtol 1e-6, atol_u =
// 1e-8 m (IDA's default, 1e-9 of the mean element size, is ~4e-13 m: with it IDA resolved
// vibrations of that amplitude and took 200,000 steps of 4e-8 s to reach d = 0.37 mm; 1e-8 m is
// 4e-5 of the smallest element and 1e-5 of the 1 mm displacements under the face; 3e-9 m moves the
// plateau F_W by 9e-4 at 2.5 times the steps), v out of the error test, BDF order <= 2, and the
// reinitialisation after every step that deleted elements. Explicit: 5 m/s (the case's), 2.5 and
// 1.25 m/s.
// MEASURED (one core, load average 3.5 on the two): IDA 18,580 steps, 46 reinitialisations (46
// deletions), 525 Newton convergence failures and 214 error-test failures (all recovered by
// shorter steps), 229,000 residual evaluations, 1580 Jacobians, 20.4 s; explicit 4240 / 13,368 /
// 26,182 steps, 0.09 / 0.29 / 0.54 s. Case total 21.4 s (20.7 s CPU; 30-50 s measured while
// other runs shared the cores).
// The deletion sequence: 46 elements in IDA and at 2.5 and 1.25 m/s, 47 at 5 m/s; the first at
// d = 0.2449 mm (IDA), 0.2525 / 0.2445 / 0.2448 mm (explicit).
//
// ROWS and their tolerances.
//  1. IDA's books: the reaction's displacement average over the plateau against dE_W/dd over
//     the same accepted steps (as the needle case's row (c): the contact books E_W as the
//     trapezoid of that force over the committed steps, and IDA commits the contact once per
//     accepted step), estimate the same round-off as there (scenes::needle::ReactionRoundOff).
//  2. Before the first deletion, at d = 0.2 mm (NaN if any run has deleted by then): the work
//     less the speed-dependent energies, E_W - E_KE - E_VD (E_VD: bulk viscosity and contact
//     damping), explicit against IDA, which is what the crushing, friction, hourglass and contact
//     springs hold. Estimate: IDA's own uncertainty here, 7.2e-4 (E_W(0.2 mm) moved by 7.2e-4
//     from atol 1e-8 to 3e-9 m and by 2.5e-4 from 0.05 to 0.025 m/s; measured once, a constant
//     of the case), plus the explicit run's quasi-static error, which falls at least as v: at
//     most D = |x(2.5) - x(1.25)| at 1.25 m/s and 2 D at 2.5 m/s. Measured 3.5e-4 (2.5 m/s)
//     and 9.6e-5 (1.25 m/s). At the case's 5 m/s it is 2.8e-3 and reported only: there the impact's
//     inertia moves the crushing path itself (the contact starts at full speed; rho c v = 0.63 MPa,
//     40 % of the crush stress; E_I(0.2 mm) is 0.6 % below IDA's), and the difference falls 8-fold
//     to 2.5 m/s (asserted to shrink; from 2.5 to 1.25 m/s both are below IDA's 7e-4: not
//     asserted). The raw |E_W explicit / IDA - 1| (4.1e-2, 1.1e-2, 6.2e-3: the explicit's KE +
//     E_VD, 3.7e-2, 1.1e-2, 6.3e-3 of E_W, is nearly all of it) is asserted to shrink at each
//     halving.
//  3. The plateau d = 1..3 mm (the needle case's 1..4 mm, cut at this twin's end): the
//     energy-derived force F_W = dE_W/dd and its crushing part dE_I/dd, explicit against IDA.
//     The saw-tooth: each deletion releases a layer, and the rates over 0.5 mm windows scatter
//     about their mean by sd 6.5 % (F_W) and 9.2 % (crushing) in IDA as in every explicit run
//     (the needle case's 4-5 % on its finer mesh); two runs whose deletion sequences are shifted
//     against each other differ in a mean over the plateau, which averages (b - a) / 0.5 mm = 4
//     windows, by up to sd / sqrt 4: 3.3 % and 4.6 %, computed from IDA's run at every run of the
//     case. Rows: F_W at 5 m/s with the tolerance that plus the difference of the two runs' rate
//     terms (dE_VD + dE_KE)/dd over F_W (0.54 N explicit, 0.22 N IDA: 2.6 %); at every speed
//     F_W less its rate terms, and the crushing part, each with the saw-tooth tolerance (these
//     are sums of upper estimates, the row's estimate with no margin: MakeBoundedErrorRow).
//     Measured F_W +2.9 %, +1.05 %, +0.51 %; F_W less rate terms +0.30 %, -0.65 %, -0.90 %;
//     crushing +0.82 %, +1.06 %, +0.46 %. |F_W explicit / IDA - 1| is asserted to shrink at each
//     halving (ratios 2.8 and 2.1). IDA's own plateau F_W: 12.186 N; 12.203 at 0.025 m/s, 12.197
//     at atol 3e-9 m, 12.205 with a first step of 1e-9 s after each restart, 12.236 without
//     the restarts: 0.15 % (0.4 % with the last), so the 1.25 m/s difference (0.51 %) is near
//     IDA's floor; it shrank from 2.5 m/s against all five IDA variants (1.05 -> 0.51, 0.64 ->
//     0.10, 0.90 -> 0.35, 0.96 -> 0.41, 0.92 -> 0.37 %). The crushing part's difference does not
//     order with the speed (0.82, 1.06, 0.46 %: all within its 4.6 % saw-tooth): an INFO row, not
//     asserted.
//  4. INFO: the deletion counts and the first deletion's d, and what neither ledger books,
//     (E_W - E_I - E_FD - E_VD - E_KE - E_AE) / E_W at the end: explicit 0.21 % (contact stored +
//     balance error), IDA 1.1 %. IDA's extra 0.9 % is its BDF damping of the deletion
//     transients, below.
//
// DOES A DELETION SEQUENCE HAVE AN IMPLICIT TWIN? Here, yes, in the energy-rate sense, with one
// caveat. Each deletion at D = 1 removes an element whose stress is already ~0 (linear
// softening over u_f = 2 G_f / sigma_y = 1.2 um, far below a step), but the softening that
// precedes it is a snap-back (the elastic recovery of the foam around it exceeds u_f: sigma L /
// E = 4 um for one 0.28 mm element alone): the release is dynamic at any loading speed. The
// explicit run rings and damps it by bulk viscosity and contact damping (its rate terms stay 0.39 N
// at 1.25 m/s, not 1/4 of 5 m/s's 0.54 N); IDA resolves part of it (its own E_VD rate, 0.22 N at
// 0.05 m/s, and at 0.025 m/s too: it does not fall with v) and damps the rest numerically (BDF,
// unbooked: the 0.9 % of E_W in row 4; 0.6 % at atol 3e-9 m, which resolves more). So the
// quasi-static parts (E_I, E_FD, E_AE) agree within the saw-tooth, F_W converges to IDA's as the
// explicit run slows down, and the energy the transients dissipate is booked differently by the two
// solvers (viscous in one, partly numerical in the other): F_W less rate terms of the explicit runs
// ends 0.9 % below IDA's, which is that unbooked share. The restart after each deletion is not what
// carries IDA through: without it (IdaSettings::reinitialise_at_deletion = false) IDA also
// completes, with 21,575 steps and 590 Newton failures against 18,580 and 525, and a plateau
// F_W 0.4 % higher; IDA's error test and Newton failures absorb the small jump in F that a
// deletion at D = 1 leaves (the hourglass and bulk-viscosity forces of the element).
// The case's own 30 x 40 mesh was not run implicitly (its cost, see SCENE).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/base/error.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "io/material_reader.h"
#include "scenes/needle.h"
#include "verification/cases/cases.h"
#include "verification/implicit/ida_quasistatic.h"
#include "verification/suite.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace {

namespace ns = scenes::needle;

const char kName[] = "implicit_needle";
constexpr int kElementsR = 15, kElementsZ = 20;
constexpr double kDEnd = 3e-3;
constexpr double kIdaSpeed = 0.05;
constexpr double kExplicitSpeeds[3] = {5.0, 2.5, 1.25};
constexpr double kD1 = 0.2e-3;   // before the first deletion in every run [m]
constexpr double kAtolU = 1e-8;  // IDA's displacement tolerance [m] (see the header)
// IDA's own uncertainty of E_W - E_KE - E_VD at kD1 (relative): E_W(0.2 mm) moved by 7.2e-4 from
// atol 1e-8 to 3e-9 m (measured once; see the header).
constexpr double kIdaEnergyUncertainty = 7.2e-4;
constexpr double kA = 1.0e-3, kB = 3.0e-3;
constexpr double kWindow = 0.5e-3, kStep = 0.05e-3;

// One committed step (explicit) or accepted step (IDA).
struct Sample {
  double d = 0.0;         // penetration [m]
  double W = 0.0;         // the needle's work E_W [J]
  double FD = 0.0;        // friction dissipation [J]
  double IE = 0.0;        // solid internal energy E_I [J]
  double KE = 0.0;        // kinetic energy [J]
  double VD = 0.0;        // viscous: bulk viscosity + contact damping [J]
  double AE = 0.0;        // artificial (hourglass) [J]
  double reaction = 0.0;  // contact's rigid_fy [N]
  int deleted = 0;
};

struct Curve {
  std::vector<Sample> s;
  double wall = 0.0;
  bool completed = false;
  std::string stats, message;
  int deleted = 0;
  double first_deletion_d = NAN;  // penetration at the first deletion [m]
};

Sample Take(const Model& m, const ns::Scene& sc, double t) {
  Sample x;
  x.d = sc.Penetration(t);
  const ForceContributor& c = *m.contributors.at(0);
  x.W = c.ExternalWork();
  x.FD = c.DissipatedEnergy();
  const SolidEnergies& se = m.axisym[0].energies();
  x.IE = se.internal;
  x.AE = se.artificial;
  x.VD = se.viscous + c.ViscousEnergy();
  const std::vector<double> h = c.HistoryValues();
  x.reaction = h.at(2);
  x.deleted = m.axisym[0].num_deleted();
  double ke = 0.0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    for (int k = 0; k < 2; ++k) ke += 0.5 * m.nodes.mass[i] * m.nodes.v[k][i] * m.nodes.v[k][i];
  x.KE = ke;
  return x;
}

void Track(Curve* c, const Sample& x) {
  if (x.deleted > 0 && std::isnan(c->first_deletion_d)) c->first_deletion_d = x.d;
  c->s.push_back(x);
}

Curve RunExplicit(const CrushableFoamParameters& foam, const ns::NeedleSetup& setup, double speed) {
  Model m;
  const ns::Scene sc = ns::Build(foam, setup, speed, m);
  ExplicitSettings es;
  es.duration = sc.duration;
  es.output_interval = 1e-300;
  // No mass scaling here: Build has scaled the foam's density already.
  PreparedRun run = PrepareRun(std::move(m), {}, es);
  Curve out;
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo& i) { Track(&out, Take(run.model, sc, i.time)); });
  Stopwatch w;
  const RunResult r = solver.Run();
  out.wall = w.Seconds();
  out.completed = r.status == RunStatus::kCompleted;
  out.deleted = run.model.axisym[0].num_deleted();
  out.stats = " [" + std::to_string(r.steps) + " explicit steps]";
  out.message = r.message;
  return out;
}

Curve RunIda(const CrushableFoamParameters& foam, const ns::NeedleSetup& setup, double speed) {
  Model m;
  const ns::Scene sc = ns::Build(foam, setup, speed, m);
  IdaSettings s;
  s.time = sc.duration;
  s.rtol = 1e-6;
  s.atol_u = kAtolU;
  s.max_steps = 200000;  // 12,800 measured
  Curve out;
  try {
    const IdaResult r = SolveIda(m, s, [&](const IdaStep& st) { Track(&out, Take(m, sc, st.t)); });
    out.wall = r.wall_seconds;
    out.completed = true;
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  " [%d unknowns, band %d, %ld steps, %ld reinit, %ld Newton fails, %ld err-test "
                  "fails, %ld f-evals, %ld J]",
                  r.unknowns, r.bandwidth, r.steps, r.reinitialisations, r.newton_failures,
                  r.error_test_failures, r.residual_evaluations, r.jacobian_evaluations);
    out.stats = buf;
  } catch (const Error& e) {
    out.message = e.what();
  }
  out.deleted = m.axisym[0].num_deleted();
  return out;
}

double Rate(const std::vector<Sample>& s, double a, double b, double Sample::*m) {
  return (scenes::needle::AtPenetration(s, b, [m](const Sample& x) { return x.*m; }) -
          scenes::needle::AtPenetration(s, a, [m](const Sample& x) { return x.*m; })) /
         (b - a);
}

// The reaction's displacement average over the samples in [a, b] (trapezoidal) against
// dE_W/dd over the same samples: the contact books E_W as the trapezoid of exactly that force.
void ReactionVsWork(const std::vector<Sample>& s, double a, double b, double* reaction,
                    double* work_rate) {
  double integral = 0.0, d0 = NAN, d1 = NAN, w0 = 0.0, w1 = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Sample& x = s[k];
    if (x.d < a || x.d > b) continue;
    if (std::isnan(d0)) {
      d0 = x.d;
      w0 = x.W;
    } else {
      integral += 0.5 * (x.reaction + s[k - 1].reaction) * (x.d - s[k - 1].d);
    }
    d1 = x.d;
    w1 = x.W;
  }
  *reaction = integral / (d1 - d0);
  *work_rate = (w1 - w0) / (d1 - d0);
}

// The rates over the plateau [a, b] and the scatter of the windowed ones.
struct Plateau {
  double fw = NAN, crush = NAN;        // dE_W/dd, dE_I/dd [N]
  double rate_terms = NAN;             // (dE_VD + dE_KE)/dd [N]: what depends on the speed
  double fw_sd = NAN, crush_sd = NAN;  // std of the windowed rates over their mean
};

Plateau Analyse(const Curve& c, double a, double b) {
  Plateau p;
  if (!c.completed || c.s.empty() || c.s.back().d < b) return p;
  p.fw = Rate(c.s, a, b, &Sample::W);
  p.crush = Rate(c.s, a, b, &Sample::IE);
  p.rate_terms = Rate(c.s, a, b, &Sample::VD) + Rate(c.s, a, b, &Sample::KE);
  double sw = 0, sw2 = 0, sc = 0, sc2 = 0;
  int n = 0;
  for (double m = a + 0.5 * kWindow; m <= b - 0.5 * kWindow + 1e-12; m += kStep) {
    const double w = Rate(c.s, m - 0.5 * kWindow, m + 0.5 * kWindow, &Sample::W);
    const double i = Rate(c.s, m - 0.5 * kWindow, m + 0.5 * kWindow, &Sample::IE);
    sw += w;
    sw2 += w * w;
    sc += i;
    sc2 += i * i;
    ++n;
  }
  p.fw_sd = std::sqrt(std::max(0.0, sw2 / n - (sw / n) * (sw / n))) / (sw / n);
  p.crush_sd = std::sqrt(std::max(0.0, sc2 / n - (sc / n) * (sc / n))) / (sc / n);
  return p;
}

double WorkAt(const Curve& c, double d) {
  if (!c.completed || c.s.empty() || !(c.first_deletion_d > d)) return NAN;
  return scenes::needle::AtPenetration(c.s, d, [](const Sample& x) { return x.W; });
}
double RateEnergyAt(const Curve& c, double d) {
  return scenes::needle::AtPenetration(c.s, d, [](const Sample& x) { return x.KE + x.VD; });
}

// The case's four runs (IDA and the explicit speeds) and the names the rows give them.
struct Runs {
  Curve ida;
  Curve exp[3];
  char name[3][32];
  std::string who;
};

// Builds the coarse blunt scene and runs it by IDA and explicitly at the three speeds.
Runs RunAll() {
  Runs runs;
  const FoamMaterialFile f = ReadFoamMaterial(DataPath("foam/rohacell_71rist.toml"));
  const CrushableFoamParameters& foam = f.parameters;
  ns::NeedleSetup setup = ns::Blunt();
  setup.mesh = ns::Disc(setup.mesh.height, kElementsZ, setup.mesh.grading_z, kElementsR);
  setup.d_end = kDEnd;
  runs.ida = RunIda(foam, setup, kIdaSpeed);
  for (int k = 0; k < 3; ++k) runs.exp[k] = RunExplicit(foam, setup, kExplicitSpeeds[k]);
  for (int k = 0; k < 3; ++k)
    std::snprintf(runs.name[k], sizeof runs.name[k], "explicit %.3g m/s", kExplicitSpeeds[k]);
  runs.who = "blunt " + std::to_string(kElementsR) + "x" + std::to_string(kElementsZ);
  return runs;
}

// One line per run on stderr: completion, wall time, deletions and the solver's counts.
void ReportRuns(const Runs& runs) {
  auto report = [](const char* who, const Curve& c) {
    std::fprintf(stderr, "  %s: %s, %.2f s, %d deleted, first at d = %.4f mm%s%s%s\n", who,
                 c.completed ? "completed" : "FAILED", c.wall, c.deleted, c.first_deletion_d * 1e3,
                 c.stats.c_str(), c.message.empty() ? "" : ": ", c.message.c_str());
  };
  report("IDA 0.05 m/s", runs.ida);
  for (int k = 0; k < 3; ++k) report(runs.name[k], runs.exp[k]);
}

// The force curves over 0.25 mm windows (stderr).
void PrintForceCurves(const Runs& runs) {
  for (double a = 0.0; a + 0.25e-3 <= kDEnd + 1e-12; a += 0.25e-3) {
    const double b = a + 0.25e-3;
    std::fprintf(stderr, "  d %.2f..%.2f mm: F_W IDA %.3f, explicit", a * 1e3, b * 1e3,
                 Rate(runs.ida.s, a, b, &Sample::W));
    for (const Curve& c : runs.exp) std::fprintf(stderr, " %.3f", Rate(c.s, a, b, &Sample::W));
    std::fprintf(stderr, " N; crushing IDA %.3f, explicit", Rate(runs.ida.s, a, b, &Sample::IE));
    for (const Curve& c : runs.exp) std::fprintf(stderr, " %.3f", Rate(c.s, a, b, &Sample::IE));
    std::fprintf(stderr, " N\n");
  }
}

// Row 1, IDA's own books: the reaction's displacement average against dE_W/dd.
void AddBooksRow(const Runs& runs, std::vector<CheckRow>* rows) {
  char q[400];
  double reaction = NAN, work_rate = NAN;
  ReactionVsWork(runs.ida.s, kA, kB, &reaction, &work_rate);
  std::snprintf(q, sizeof q,
                "%s: IDA (%.3g m/s) mean reaction vs dE_W/dd, d=%.1f..%.1f mm [N] (wall: IDA %.3g "
                "s, explicit %.3g s)%s",
                runs.who.c_str(), kIdaSpeed, kA * 1e3, kB * 1e3, runs.ida.wall, runs.exp[0].wall,
                runs.ida.stats.c_str());
  rows->push_back(MakeEstimatedRow(kName, q, work_rate, reaction,
                                   ns::ReactionRoundOff(runs.ida.s, kA, kB), runs.ida.wall));
}

// Rows 2, before the first deletion: the work up to d1 less the rate-dependent energies,
// explicit against IDA, and how the differences shrink with the speed.
void AddPreDeletionRows(const Runs& runs, std::vector<CheckRow>* rows) {
  char q[400];
  const double w_ida = WorkAt(runs.ida, kD1);
  const double qs_ida = w_ida - RateEnergyAt(runs.ida, kD1);
  double diff_w[3], diff_qs[3], qs_exp[3];
  for (int k = 0; k < 3; ++k) qs_exp[k] = WorkAt(runs.exp[k], kD1) - RateEnergyAt(runs.exp[k], kD1);
  for (int k = 0; k < 3; ++k) {
    const double w = WorkAt(runs.exp[k], kD1);
    const double qs = w - RateEnergyAt(runs.exp[k], kD1);
    diff_w[k] = std::abs(w / w_ida - 1.0);
    diff_qs[k] = std::abs(qs / qs_ida - 1.0);
    std::fprintf(stderr,
                 "  E_W(%.2f mm): IDA %.6e J, %s %.6e J (%+.2e; KE + E_VD %.2e of E_W; "
                 "E_W - KE - E_VD %+.2e)\n",
                 kD1 * 1e3, w_ida, runs.name[k], w, w / w_ida - 1.0,
                 RateEnergyAt(runs.exp[k], kD1) / w, qs / qs_ida - 1.0);
    // At the case's speed the impact's inertia moves the crushing path (see the header):
    // reported, the slower runs asserted.
    std::snprintf(q, sizeof q,
                  "%s: %s vs IDA: E_W - E_KE - E_VD at d=%.1f mm, before the first deletion "
                  "[J]%s%s",
                  runs.who.c_str(), runs.name[k], kD1 * 1e3,
                  k == 0 ? " (inertia: not asserted)" : "", runs.exp[k].stats.c_str());
    // The estimate: IDA's own uncertainty here (kIdaEnergyUncertainty, measured: see the
    // header) plus the explicit run's quasi-static error. That falls at least as v, so with
    // D = |x(2.5 m/s) - x(1.25 m/s)| it is at most D at 1.25 m/s and at most 2 D at 2.5 m/s.
    const double change = std::abs(qs_exp[1] - qs_exp[2]) / qs_ida;
    rows->push_back(k == 0 ? MakeInfoRow(kName, q, qs_ida, qs, runs.exp[k].wall)
                           : MakeEstimatedRow(kName, q, qs_ida, qs,
                                              kIdaEnergyUncertainty + (k == 1 ? 2.0 : 1.0) * change,
                                              runs.exp[k].wall));
  }
  for (int k = 0; k + 1 < 3; ++k) {
    std::snprintf(q, sizeof q,
                  "%s: |(E_W - E_KE - E_VD) explicit/IDA - 1| at d=%.1f mm shrinks, %.3g -> %.3g "
                  "m/s (ratio; %.2g -> %.2g)%s",
                  runs.who.c_str(), kD1 * 1e3, kExplicitSpeeds[k], kExplicitSpeeds[k + 1],
                  diff_qs[k], diff_qs[k + 1],
                  k == 0 ? "" : " (below IDA's own 7e-4: not asserted)");
    // 2.5 -> 1.25 m/s: both below IDA's own uncertainty here (7e-4, see the header).
    rows->push_back(k == 0 ? MakeAtLeastRow(kName, q, 1.0, diff_qs[k] / diff_qs[k + 1], 0.0,
                                            RowKind::kBound,
                                            "the difference shrinks as the load slows (one-sided)")
                           : MakeInfoRow(kName, q, 1.0, diff_qs[k] / diff_qs[k + 1], 0.0));
  }
  for (int k = 0; k + 1 < 3; ++k) {
    std::snprintf(q, sizeof q,
                  "%s: |E_W explicit/IDA - 1| at d=%.1f mm shrinks, %.3g -> %.3g m/s (ratio; %.2g "
                  "-> %.2g)",
                  runs.who.c_str(), kD1 * 1e3, kExplicitSpeeds[k], kExplicitSpeeds[k + 1],
                  diff_w[k], diff_w[k + 1]);
    rows->push_back(MakeAtLeastRow(kName, q, 1.0, diff_w[k] / diff_w[k + 1], 0.0, RowKind::kBound,
                                   "the difference shrinks as the load slows (one-sided)"));
  }
}

// Rows 3, the plateau: F_W, F_W less its rate terms and the crushing part, explicit against IDA.
void AddPlateauRows(const Runs& runs, std::vector<CheckRow>* rows) {
  char q[400];
  const Plateau pi = Analyse(runs.ida, kA, kB);
  const double windows = std::sqrt((kB - kA) / kWindow);
  const double s_fw = pi.fw_sd / windows, s_crush = pi.crush_sd / windows;
  std::fprintf(stderr,
               "  plateau d=%.1f..%.1f mm, IDA: F_W %.4f N, crushing %.4f N, rate terms %.4f N; "
               "0.5 mm windows sd: F_W %.3f, crushing %.3f\n",
               kA * 1e3, kB * 1e3, pi.fw, pi.crush, pi.rate_terms, pi.fw_sd, pi.crush_sd);
  double diff_f[3], diff_c[3];
  for (int k = 0; k < 3; ++k) {
    const Plateau p = Analyse(runs.exp[k], kA, kB);
    diff_f[k] = std::abs(p.fw / pi.fw - 1.0);
    diff_c[k] = std::abs(p.crush / pi.crush - 1.0);
    std::fprintf(stderr,
                 "  plateau, %s: F_W %.4f N (%+.2e), crushing %.4f N (%+.2e), rate terms %.4f N, "
                 "F_W - rate terms %+.2e; windows sd %.3f, %.3f\n",
                 runs.name[k], p.fw, p.fw / pi.fw - 1.0, p.crush, p.crush / pi.crush - 1.0,
                 p.rate_terms, (p.fw - p.rate_terms) / (pi.fw - pi.rate_terms) - 1.0, p.fw_sd,
                 p.crush_sd);
    if (k == 0) {
      std::snprintf(q, sizeof q,
                    "%s: %s (the case's speed) vs IDA: F_W = dE_W/dd, d=%.1f..%.1f mm [N] (tol: "
                    "rate terms %.2g + saw-tooth %.2g)",
                    runs.who.c_str(), runs.name[k], kA * 1e3, kB * 1e3,
                    std::abs(p.rate_terms - pi.rate_terms) / pi.fw, s_fw);
      rows->push_back(MakeBoundedErrorRow(
          kName, q, pi.fw, p.fw, std::abs(p.rate_terms - pi.rate_terms) / pi.fw + s_fw, 0.0));
    }
    std::snprintf(q, sizeof q,
                  "%s: %s vs IDA: F_W - (dE_VD + dE_KE)/dd, d=%.1f..%.1f mm [N] (tol: saw-tooth)",
                  runs.who.c_str(), runs.name[k], kA * 1e3, kB * 1e3);
    rows->push_back(
        MakeBoundedErrorRow(kName, q, pi.fw - pi.rate_terms, p.fw - p.rate_terms, s_fw, 0.0));
    std::snprintf(q, sizeof q,
                  "%s: %s vs IDA: crushing part dE_I/dd, d=%.1f..%.1f mm [N] (tol: saw-tooth)",
                  runs.who.c_str(), runs.name[k], kA * 1e3, kB * 1e3);
    rows->push_back(MakeBoundedErrorRow(kName, q, pi.crush, p.crush, s_crush, 0.0));
  }
  for (int k = 0; k + 1 < 3; ++k) {
    std::snprintf(
        q, sizeof q, "%s: |F_W explicit/IDA - 1| shrinks, %.3g -> %.3g m/s (ratio; %.2g -> %.2g)",
        runs.who.c_str(), kExplicitSpeeds[k], kExplicitSpeeds[k + 1], diff_f[k], diff_f[k + 1]);
    rows->push_back(MakeAtLeastRow(kName, q, 1.0, diff_f[k] / diff_f[k + 1], 0.0, RowKind::kBound,
                                   "the difference shrinks as the load slows (one-sided)"));
  }
  std::snprintf(q, sizeof q,
                "%s: |crushing explicit/IDA - 1|, 5 -> 1.25 m/s: %.2g, %.2g, %.2g (within the "
                "saw-tooth %.2g: not asserted); ratio 5 / 1.25 m/s",
                runs.who.c_str(), diff_c[0], diff_c[1], diff_c[2], s_crush);
  rows->push_back(MakeInfoRow(kName, q, 1.0, diff_c[0] / diff_c[2], 0.0));
}

// Rows 4: the deletion sequence and what IDA does not book.
void AddDeletionRows(const Runs& runs, std::vector<CheckRow>* rows) {
  char q[400];
  const Curve& slow = runs.exp[2];
  std::snprintf(q, sizeof q, "%s: elements deleted by d=%.1f mm, IDA (got) vs %s (reference)",
                runs.who.c_str(), kDEnd * 1e3, runs.name[2]);
  rows->push_back(MakeInfoRow(kName, q, slow.deleted, runs.ida.deleted, 0.0));
  std::snprintf(q, sizeof q, "%s: d at the first deletion [mm], IDA (got) vs %s (reference)",
                runs.who.c_str(), runs.name[2]);
  rows->push_back(
      MakeInfoRow(kName, q, slow.first_deletion_d * 1e3, runs.ida.first_deletion_d * 1e3, 0.0));
  auto unbooked = [](const Curve& c) {
    const Sample& x = c.s.back();
    return (x.W - x.IE - x.FD - x.VD - x.KE - x.AE) / x.W;
  };
  std::snprintf(q, sizeof q,
                "%s: (E_W - E_I - E_FD - E_VD - E_KE - E_AE) / E_W at d=%.1f mm, IDA (got: contact "
                "stored + BDF damping of the deletion transients) vs %s (reference: contact stored "
                "+ balance error)",
                runs.who.c_str(), kDEnd * 1e3, runs.name[2]);
  rows->push_back(MakeInfoRow(kName, q, unbooked(slow), unbooked(runs.ida), 0.0));
}

}  // namespace

std::vector<CheckRow> RunImplicitNeedle() {
  std::vector<CheckRow> rows;
  const Runs runs = RunAll();
  ReportRuns(runs);
  if (!runs.ida.completed) {
    rows.push_back(MakeRow(kName, "blunt: IDA: " + runs.ida.message, 0.0, NAN, 0.0, runs.ida.wall));
    return rows;
  }
  PrintForceCurves(runs);
  AddBooksRow(runs, &rows);
  AddPreDeletionRows(runs, &rows);
  AddPlateauRows(runs, &rows);
  AddDeletionRows(runs, &rows);
  return rows;
}

}  // namespace stitchsim::cases
