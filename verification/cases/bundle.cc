// Verification case bundle: the die benchmark with the yarn as a bundle of 7 and of 19 fibres
// (thesis Section 5.3), closed hexagonal packing (5 % clearance, see bundle.h), fibre radius
// 0.5 mm / 3 and / 5, 30 elements per fibre, mu = 0.3 on the die and between fibres, the
// lead-in ends clamped and the lead-out ends pulled 0.1 % of the length in 0.01 s.
// Oracle: the capstan relation for the whole bundle. The forces between fibres are internal to
// the bundle, so the sum of the fibres' tensions obeys d(sum T)/d(theta) = mu * (the die's
// normal force per angle) = mu * sum T, and sum T_out / sum T_in = exp(mu alpha).
// Rows:
//  - 7 fibres: the ratio with 60 elements per fibre; estimate: the error with 30 over 4
//    (order 2, as the one-fibre die's chord error; the bundle's outer fibres wrap at up to 1.6
//    times the inner radius and start their wraps at other nodes) plus the quasi-static 1e-5
//    of the one-fibre die (measured 3.3e-3 with 30 elements, 9.5e-4 with 60).
//  - 19 fibres: the ratio with 30 elements, a bound of 1e-2: its error does not fall with
//    the element length (4.37e-3 with 30, 3.97e-3 with 60), so it is not the chord error; what
//    it is (the slack upper layers, the fibre-fibre stick) is not found.
//  - energy balance with 30 elements: first order in dt, not (omega dt)^2 (see
//    BalanceEstimate), so the estimate is twice its change when the increment is halved.
//  - KE/IE over the second half: the thesis's 5 % quasi-static criterion.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/solver/explicit_solver.h"
#include "scenes/die_bundle.h"
#include "verification/cases/cases.h"
#include "verification/oracles/capstan.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace {

struct BundleRun {
  double ratio = NAN;    // sum T_out / sum T_in, NaN when the run did not complete
  double balance = NAN;  // |balance error| / largest energy
  double ke_ie = NAN;    // KE/IE over the second half
  double wall = 0.0;
};

// The balance error's estimate from the run at half the increment: the error is first order in
// dt (halving dt halves it: measured 6.88e-6 -> 3.44e-6 for 7 fibres, 5.36e-6 -> 2.88e-6 for
// 19), so e(dt) = 2 |e(dt) - e(dt/2)|.
double BalanceEstimate(double e, double e_half) { return 2.0 * std::abs(e - e_half) + 1e-12; }

BundleRun RunOne(int fibres, int refine, double safety) {
  scenes::DieSetup d;
  d.mu = 0.3;
  d.elements *= refine;
  d.element_length /= refine;
  SceneSpec s = scenes::DieBundleScene(d, fibres, 1.05);
  s.solver.safety_factor *= safety;
  PreparedRun run = PrepareRun(s);
  Model& m = run.model;
  ExplicitSolver solver(m, run.settings);
  Stopwatch w;
  const RunResult r = solver.Run();
  BundleRun out;
  out.wall = w.Seconds();
  if (r.status != RunStatus::kCompleted) return out;
  double in = 0.0, sum_out = 0.0;
  for (const TrussGroup& g : m.trusses) {
    const std::vector<double> N = g.AxialForces(m.nodes);
    in += N.front();
    sum_out += N.back();
  }
  out.ratio = sum_out / in;
  out.balance = r.ledger.relative_error();
  out.ke_ie = r.kinetic_over_internal_late;
  return out;
}

const char kNineteenBasis[] =
    "not derived: the 19-fibre error does not fall with the element length (4.37e-3 with 30 "
    "elements per fibre, 3.97e-3 with 60), so it is not the chord error, and its cause is not "
    "found";

}  // namespace

std::vector<CheckRow> RunBundle() {
  const std::string name = "bundle";
  std::vector<CheckRow> rows;
  const scenes::DieSetup d;
  const double oracle = oracles::CapstanRatio(0.3, d.alpha);
  for (int fibres : {7, 19}) {
    const BundleRun run = RunOne(fibres, 1, 1.0);      // 30 elements per fibre
    const BundleRun half_dt = RunOne(fibres, 1, 0.5);  // 30, the increment halved
    const double e_run = std::abs(run.ratio / oracle - 1.0);
    char q[96];
    if (fibres == 7) {
      const BundleRun fine = RunOne(fibres, 2, 1.0);  // 60
      std::snprintf(q, sizeof q, "%d fibres, 60 elements: sum T_out / sum T_in vs exp(mu alpha)",
                    fibres);
      rows.push_back(
          MakeEstimatedRow(name, q, oracle, fine.ratio, e_run / 4.0 + 1e-5, run.wall + fine.wall));
    } else {
      std::snprintf(q, sizeof q, "%d fibres, 30 elements: sum T_out / sum T_in vs exp(mu alpha)",
                    fibres);
      rows.push_back(MakeBoundRow(name, q, oracle, run.ratio, 1e-2, run.wall, kNineteenBasis));
    }
    std::fprintf(stderr,
                 "  %d fibres: ratio error %.3g at 30 elements; balance %.3g (half dt: %.3g)\n",
                 fibres, e_run, run.balance, half_dt.balance);
    std::snprintf(q, sizeof q, "%d fibres, 30 elements: |balance error| / largest energy", fibres);
    rows.push_back(MakeEstimatedRow(name, q, 0.0, run.balance,
                                    BalanceEstimate(run.balance, half_dt.balance), half_dt.wall,
                                    1.0));
    std::snprintf(q, sizeof q, "%d fibres, 30 elements: KE/IE, second half (quasi-static)", fibres);
    rows.push_back(MakeCriterionRow(
        name, q, run.ke_ie, 0.05,
        "thesis Section 5.3.2: quasi-static while KE stays below 5-10 % of IE", 0.0));
  }
  return rows;
}

}  // namespace stitchsim::cases
