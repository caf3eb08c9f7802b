// Verification case bundle: the die benchmark with the yarn as a bundle of 7 and of 19 fibres
// (thesis Section 5.3), closed hexagonal packing (5 % clearance, see bundle.h), fibre radius
// 0.5 mm / 3 and / 5, 30 elements per fibre, mu = 0.3 on the die and between fibres, the
// lead-in ends clamped and the lead-out ends pulled 0.1 % of the length in 0.01 s.
// Oracle: the capstan relation for the whole bundle. The forces between fibres are internal to
// the bundle, so the sum of the fibres' tensions obeys d(sum T)/d(theta) = mu * (the die's
// normal force per angle) = mu * sum T, and sum T_out / sum T_in = exp(mu alpha).
// Tolerances:
//  - ratio: 1e-2. The one-fibre yarn with 30 elements is 4.4e-3 below exp(mu alpha) (case
//    capstan: the chord error); the bundle's outer fibres wrap at up to 1.6 times the inner
//    radius with the same 30 elements, and their paths start their wraps at other nodes.
//  - energy balance: 1e-3 of the largest energy (quasi-static, penalty contacts tracked to
//    O((omega dt)^2); measured about 5e-6).
//  - KE/IE over the second half: the thesis's 5 % quasi-static criterion.
#include <cmath>
#include <cstdio>

#include "core/explicit_solver.h"
#include "verification/cases/bundle.h"
#include "verification/cases/cases.h"
#include "verification/cases/common.h"
#include "verification/oracles/capstan.h"

namespace stitchsim::cases {

std::vector<CheckRow> RunBundle() {
  const std::string name = "bundle";
  std::vector<CheckRow> rows;
  for (int fibres : {7, 19}) {
    DieSetup d;
    d.mu = 0.3;
    const SceneSpec s = DieBundleScene(d, fibres, 1.05);
    Model m = BuildModel(s);
    ExplicitSolver solver(m, s.solver);
    Stopwatch w;
    const RunResult r = solver.Run();
    double in = 0.0, out = 0.0;
    for (const TrussGroup& g : m.trusses) {
      const std::vector<double> N = g.AxialForces(m.nodes);
      in += N.front();
      out += N.back();
    }
    const bool ok = r.status == RunStatus::kCompleted;
    char q[96];
    std::snprintf(q, sizeof q, "%d fibres: sum T_out / sum T_in vs exp(mu alpha)", fibres);
    rows.push_back(MakeRow(name, q, oracles::CapstanRatio(d.mu, d.alpha), ok ? out / in : NAN, 1e-2,
                           w.Seconds()));
    std::snprintf(q, sizeof q, "%d fibres: |balance error| / largest energy", fibres);
    rows.push_back(MakeRow(name, q, 0.0, ok ? r.ledger.relative_error() : NAN, 1e-3, 0.0, 1.0));
    std::snprintf(q, sizeof q, "%d fibres: KE/IE, second half (quasi-static)", fibres);
    rows.push_back(MakeCriterionRow(
        name, q, ok ? r.kinetic_over_internal_late : NAN, 0.05,
        "thesis Section 5.3.2: quasi-static while KE stays below 5-10 % of IE", 0.0));
  }
  return rows;
}

}  // namespace stitchsim::cases
