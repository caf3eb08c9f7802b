// Verification case implicit_ida: the path-dependent quasi-static cases solved by IDA
// (verification/implicit/ida_quasistatic.h: BDF of order <= 2 on the same operator, inertia
// kept, large steps, friction and plasticity history committed only at accepted steps) against
// their oracles and against the explicit runs of the same Model.
//
// The IDA twin runs the scene's own loading shape (the smooth step) stretched over a loading
// time T_ida long against the explicit default: the inertia forces then fall as (T / T_ida)^2,
// and the vibration modes (periods of 1e-7 to 1e-5 s on the die, microseconds in the disc) are
// below IDA's steps, which BDF damps, so IDA follows the quasi-static path; friction and the foam's
// plasticity are rate independent, so the quasi-static answer does not depend on T_ida (the
// contact damping and the bulk viscosity, both rate forms, fall with 1 / T_ida).
// Tolerances of IDA: atol_u 1e-9 of the mean element size in the disc (1.2e-12 m), 1e-11 m on
// the die (below), v not in the error test; the Newton iterations converge to 0.33 of it.
// rtol 1e-6 in the disc (the stress is a smooth function of a uniform strain: measured 1.3e-5
// from the oracle); on the die rtol 1e-7, because a tension is a difference of displacements:
// rtol |u| with |u| up to the 20 um pull against an element stretch of 0.17 mm x 1e-3 gives
// ~1e-5 per unit rtol-step (measured with the old atol at T_ida = 0.05 s: the ratio moved by
// 7e-3 from rtol 1e-4 to 1e-6 and by 3e-4 from 1e-6 to 1e-7).
//
// Step size on the die (measured, and why). IDA's absolute displacement tolerance is 1e-11 m
// here, not the automatic 1e-9 of the element size (1.7e-13 m): with that, IDA resolved the
// leads' transverse vibration (periods ~1e-4 s, amplitudes far below any tension's resolution)
// and took 86,000 steps of ~6e-7 s with one Newton iteration each, whatever rtol (73,000 at
// 1e-6) and whatever the Newton settings (measured at T_ida = 0.05 s: IDASetMaxNonlinIters 10:
// 84,800 steps; 20 with IDASetNonlinConvCoef 1.0: 78,900; coefficient 0.1: 114,000;
// IDASetDeltaCjLSetup 0.02: 97,400; BDF order 1: 75,500; mu = 0: 85,500, so neither stick/slip
// nor the Newton iteration set the step). 1e-11 m is 6e-5 of the 0.1 % element stretch
// (0.17 mm x 1e-3); at T_ida = 0.25 s it changes T_low by 7e-7 and the ratio by 4e-6 from
// atol 3e-12 m (measured), so IDA's own error is ~1e-6, far below the explicit differences.
// T_ida = 0.25 s (25 x the scene's pull time; inertia (1/25)^2 = 0.16 % of the explicit
// default's): 15,500 steps, 3.3 s, against 86,000 steps and 7.4 s before at 0.05 s. At
// T_ida = 0.05 s and atol 1e-11 m it is 8,600 steps, but there the atol changes T_low by 6e-5
// (the inertia of the 5x loading time, which the looser tolerance damps): the longer loading
// time is the honest twin. A smoothed (C1) penalty onset for the implicit path only was not
// tried: it would be another contact law than the explicit run's, so not the same discrete
// model, and the step count did not come from the kinks.
// 1. Frictional die benchmark (mu = 0.3 at 120 elements of 0.1675 mm, the capstan case's former
//    fine mesh, whose wrap ends fall inside an element (see cases/capstan.cc), segment contact,
//    k_n = k_t = E A / L0, contact damping 0.2, pulled by 0.1 % of the length with a smooth
//    step), IDA with T_ida = 0.25 s (25 times the scene's 0.01 s). Rows:
//    - IDA's T_high / T_low against the capstan oracle exp(mu alpha): the mesh's error, second
//      order (the capstan case), estimated as the explicit run's on 60 elements over 4, plus
//      IDA's own (kIdaRatio); there is no quasi-static error to add here;
//    - the explicit run at pull times 0.0025, 0.005 and 0.01 s (the scene's default) against
//      IDA: T_high / T_low and T_low, tolerance 3 x an estimate of the explicit run's
//      quasi-static error from the explicit runs alone: it falls as 1 / T (below), e(T) = C / T,
//      so |x(T/2) - x(T)| = e(T), plus IDA's own error (its tolerance change, 4e-6 on the
//      ratio, 7e-7 on T_low). Measured T_low 5.1e-5, 2.9e-5, 1.3e-5 against tolerances 1.3e-4,
//      6.9e-5, 4.9e-5; the ratio 1.08e-4, 6.0e-5, 2.8e-5 against 1.4e-4, 1.0e-4, 7.3e-5 (at
//      0.0025 s the ratio's error is 2.3 x its estimate: the ratio converges more slowly than
//      1 / T there; before, 2e-4 and 2e-3 for every pull time);
//    - |explicit / IDA - 1| of T_low must shrink each time the pull is slowed down, over
//      0.000625 -> 0.00125 -> 0.0025 -> 0.005 -> 0.01 s (ratio of successive differences
//      >= 1; measured 1.2e-4, 9.2e-5, 5.1e-5, 2.9e-5, 1.3e-5: about 1 / T, the contact damping
//      and the explicit run's rate terms), and by at least 2 over the fourfold slow-down
//      0.0025 -> 0.01 s (measured 3.95; first order in 1 / T predicts 4), all far above IDA's
//      own ~1e-6; and |explicit / IDA - 1| of T_high / T_low must shrink over 0.0025 -> 0.005
//      -> 0.01 s (measured 6.8e-5, 3.8e-5, 1.7e-5).
// 2., 3. The foam discs, held and free: implicit_ida_disc.cc.
// Wall times: the quantity of each first row of a part names IDA's and the explicit run's wall
// time side by side; the wall_s column holds IDA's on IDA rows and the explicit run's on explicit
// rows.
#include "verification/cases/implicit_ida.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "scenes/die.h"
#include "verification/cases/cases.h"
#include "verification/implicit/ida_quasistatic.h"
#include "verification/oracles/capstan.h"
#include "verification/suite.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace implicit_ida {

namespace {

// ---------------------------------------------------------------------------------------------
// 1. The frictional die.

struct DieTensions {
  double t_low = NAN, t_high = NAN;  // first and last element [N]
  double wall = 0.0;
  std::string stats;
};

scenes::DieSetup FrictionalDie(double pull_time, int elements = 120) {
  scenes::DieSetup d;  // mu = 0.3, 120 elements of 0.1675 mm (see the header)
  d.mu = 0.3;
  d.elements = elements;
  d.element_length = 0.67e-3 / 4 * 120 / elements;
  d.pull_time = pull_time;
  return d;
}

// IDA's absolute displacement tolerance on the die [m]; see the header.
constexpr double kDieAtolU = 1e-11;
// IDA's own error on the die at T_ida = 0.25 s: the change of T_low and of T_high / T_low when
// its displacement tolerance goes from 1e-11 m to 3e-12 m (measured, see the header).
constexpr double kIdaLow = 7e-7, kIdaRatio = 4e-6;

DieTensions IdaDie(double pull_time) {
  scenes::DieGeometry g;
  Model m = BuildModel(scenes::DieScene(FrictionalDie(pull_time), &g));
  IdaSettings s;
  s.time = pull_time;  // the end of the smooth step: the full pull
  s.rtol = 1e-7;       // see the header: 1e-6 moves the ratio by 3e-4
  s.atol_u = kDieAtolU;
  s.max_steps = 400000;
  const IdaResult r = SolveIda(m, s);
  const std::vector<double> N = m.trusses[0].AxialForces(m.nodes);
  return {N.front(), N.back(), r.wall_seconds, Stats(r)};
}

DieTensions ExplicitDie(double pull_time, int elements = 120) {
  scenes::DieGeometry g;
  const SceneSpec s = scenes::DieScene(FrictionalDie(pull_time, elements), &g);
  PreparedRun run = PrepareRun(s);
  run.settings.output_interval = s.solver.output_interval;  // no observers
  const Model& m = run.model;
  Stopwatch w;
  ExplicitSolver solver(run.model, run.settings);
  const RunResult r = solver.Run();
  DieTensions out;
  out.wall = w.Seconds();
  if (r.status != RunStatus::kCompleted) return out;  // NaN fails every row that uses it
  const std::vector<double> N = m.trusses[0].AxialForces(m.nodes);
  out.t_low = N.front();
  out.t_high = N.back();
  out.stats = " [" + std::to_string(r.steps) + " explicit steps]";
  return out;
}

}  // namespace

void DieRows(std::vector<CheckRow>* rows) {
  const double t_ida = 0.25;  // 25 x the scene's pull time (see the header)
  DieTensions imp;
  try {
    imp = IdaDie(t_ida);
  } catch (const Error& e) {
    rows->push_back(FailedRow("die mu=0.3: IDA", e.what()));
    return;
  }
  // Tolerance rows at 0.0025, 0.005 and the scene's 0.01 s; the shrinking difference over the
  // faster 0.000625, 0.00125 and 0.0025 s, where the explicit error is above IDA's own
  // (~3e-5, see the header): at 0.005 and 0.01 s the differences (1e-5 to 7e-5, measured) are
  // at that floor and do not order.
  const double pull_times[5] = {0.000625, 0.00125, 0.0025, 0.005, 0.01};
  DieTensions exp[5];
  for (int i = 0; i < 5; ++i) exp[i] = ExplicitDie(pull_times[i]);
  const scenes::DieSetup d = FrictionalDie(0.01);
  char q[240];
  std::snprintf(q, sizeof q, "die mu=0.3: IDA (pull %.3g s) T_high/T_low vs exp(mu alpha)%s%s",
                t_ida, Walls(imp.wall, exp[4].wall).c_str(), imp.stats.c_str());
  // IDA solves the quasi-static problem of the same discrete model, so its error against the
  // oracle is the mesh's: second order (the capstan case), estimated as the explicit run's on
  // the mesh twice as coarse over 4, plus IDA's own.
  const DieTensions coarse = ExplicitDie(0.01, 60);
  const double ratio = oracles::CapstanRatio(d.mu, d.alpha);
  const double e60 = std::abs(coarse.t_high / coarse.t_low / ratio - 1.0);
  rows->push_back(MakeEstimatedRow(kName, q, ratio, imp.t_high / imp.t_low, e60 / 4.0 + kIdaRatio,
                                   imp.wall + coarse.wall));
  double diff[5];
  for (int i = 0; i < 5; ++i) {
    diff[i] = std::abs(exp[i].t_low / imp.t_low - 1.0);
    if (i < 2) continue;
    // The explicit run's quasi-static error, first order in 1 / T (see the header), estimated
    // from the explicit runs alone: e(T) = C / T, so |x(T/2) - x(T)| = C / T = e(T). Plus
    // IDA's own error, measured by its tolerance change (kIdaRatio, kIdaLow).
    const double ratio = exp[i].t_high / exp[i].t_low;
    const double e_ratio = std::abs(exp[i - 1].t_high / exp[i - 1].t_low / ratio - 1.0) + kIdaRatio;
    const double e_low = std::abs(exp[i - 1].t_low / exp[i].t_low - 1.0) + kIdaLow;
    std::snprintf(q, sizeof q, "die mu=0.3: explicit (pull %.4g s) T_high/T_low vs IDA%s",
                  pull_times[i], exp[i].stats.c_str());
    rows->push_back(
        MakeEstimatedRow(kName, q, imp.t_high / imp.t_low, ratio, e_ratio, exp[i].wall, 1.0));
    std::snprintf(q, sizeof q, "die mu=0.3: explicit (pull %.4g s) T_low vs IDA [N]",
                  pull_times[i]);
    rows->push_back(MakeEstimatedRow(kName, q, imp.t_low, exp[i].t_low, e_low, 0.0));
  }
  for (int i = 0; i + 1 < 5; ++i) {
    std::snprintf(q, sizeof q,
                  "die mu=0.3: |explicit/IDA - 1| of T_low shrinks, pull %.4g -> %.4g s "
                  "(ratio; %.2g -> %.2g)",
                  pull_times[i], pull_times[i + 1], diff[i], diff[i + 1]);
    rows->push_back(MakeAtLeastRow(kName, q, 1.0, diff[i] / diff[i + 1], i < 2 ? exp[i].wall : 0.0,
                                   RowKind::kBound,
                                   "the difference shrinks as the load slows (one-sided)"));
  }
  std::snprintf(q, sizeof q,
                "die mu=0.3: |explicit/IDA - 1| of T_low, pull 0.0025 -> 0.01 s (ratio >= 2; "
                "%.2g -> %.2g)",
                diff[2], diff[4]);
  rows->push_back(MakeAtLeastRow(kName, q, 2.0, diff[2] / diff[4], 0.0, RowKind::kBound,
                                 "one-sided: the difference at least halves over the range"));
  double ratio_diff[3];
  for (int i = 2; i < 5; ++i)
    ratio_diff[i - 2] = std::abs(exp[i].t_high / exp[i].t_low / (imp.t_high / imp.t_low) - 1.0);
  for (int i = 0; i + 1 < 3; ++i) {
    std::snprintf(q, sizeof q,
                  "die mu=0.3: |explicit/IDA - 1| of T_high/T_low shrinks, pull %.4g -> %.4g s "
                  "(ratio; %.2g -> %.2g)",
                  pull_times[i + 2], pull_times[i + 3], ratio_diff[i], ratio_diff[i + 1]);
    rows->push_back(MakeAtLeastRow(kName, q, 1.0, ratio_diff[i] / ratio_diff[i + 1], 0.0,
                                   RowKind::kBound,
                                   "the difference shrinks as the load slows (one-sided)"));
  }
}

}  // namespace implicit_ida

std::vector<CheckRow> RunImplicitIda() {
  std::vector<CheckRow> rows;
  implicit_ida::DieRows(&rows);
  implicit_ida::DiscRows(&rows);
  return rows;
}

}  // namespace stitchsim::cases
