#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/contact/rigid.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/model/scene.h"
#include "core/solver/operator.h"
#include "io/material_reader.h"
#include "tests/verification/implicit_test_util.h"
#include "verification/implicit/ida_quasistatic.h"
#include "verification/implicit/scenes.h"
#include "verification/oracles/foam_uniaxial.h"
#include "verification/suite.h"

namespace stitchsim {
namespace {

using implicit::FrictionSpringMass;

using testing_util::ErrorText;

// rtol 1e-6 and atol_u 1e-11 m (1e-7 of the 1e-4 m peak displacement), BDF order <= 2: IDA's
// own error is then ~1e-7 of the displacements (measured 5e-8 at the end, 1575 steps);
// what separates IDA from the quasi-static closed form beyond it is inertia: m u'' / F_s ~
// m (6 u_max / T^2) / F_s = 6e-7 (T = 1 s per phase), and the free vibration that the kinks of
// the load path (slip onset, sticking again) start, of amplitude dv / omega ~ 3e-8 m (3e-4 of
// u_max) if undamped, which BDF damps within a few steps of h >> 1 / omega.
IdaSettings SpringMassSettings() {
  IdaSettings s;
  s.time = 3.0;
  s.rtol = 1e-6;
  s.atol_u = 1e-11;
  s.stop_times = {1.5, 2.0, 2.5};
  return s;
}

// Node 1's displacement against the closed form at the stop times and at the end, tolerance
// 1e-5 of the peak displacement (the inertia above, 6e-7, with a margin of 10 for the damped kink
// vibration); the dissipation at the end, F_s times the slip, tolerance 1e-5 relative (the
// return mapping books F_s times each accepted slip increment exactly: only IDA's error on u
// enters; measured 3e-8).
TEST(SolveIda, FrictionSpringMassFollowsTheClosedFormThroughSlipAndUnloading) {
  const FrictionSpringMass c;
  Model m = BuildModel(implicit::FrictionSpringMassScene(c));
  const double u_peak = implicit::FrictionSpringMassOracle(c, 2.0).u1;
  int checked = 0;
  const IdaResult r = SolveIda(m, SpringMassSettings(), [&](const IdaStep& s) {
    if (!s.at_stop_time) return;
    EXPECT_NEAR(m.nodes.u[0][1], implicit::FrictionSpringMassOracle(c, s.t).u1, 1e-5 * u_peak)
        << "t = " << s.t;
    ++checked;
  });
  EXPECT_EQ(checked, 4);
  const implicit::FrictionSpringMassState end = implicit::FrictionSpringMassOracle(c, 3.0);
  EXPECT_GT(end.u1, 0.2 * u_peak);  // history: an elastic model would return to 0
  EXPECT_NEAR(m.nodes.u[0][1], end.u1, 1e-5 * u_peak);
  EXPECT_NEAR(m.contributors.at(0)->DissipatedEnergy(), end.dissipated, 1e-5 * end.dissipated);
  EXPECT_LT(r.steps, 5000);  // large steps: a few hundred, not the 1e-3 s periods
  EXPECT_GT(r.wall_seconds, 0.0);
}

// The same run with every trial evaluation advancing the friction history (a naive adapter:
// Evaluate(t, commit = false) at (u, v) without restoring the contact). The contact's own clock
// hides repeated evaluations at one t (its step t - t_prev is then 0: Newton iterations and the
// difference-quotient columns of one step leave f_t alone), but the first evaluation of every
// attempt (with IDA's predicted v) and every attempt that IDA rejects and retries shorter
// advance f_t by increments that were never taken. Measured: the locked-in displacement
// off by 6e-4 (2e-4 in the dissipation) against 5e-8 with the isolation; asserted > 1e-4, ten
// times the isolated run's tolerance.
TEST(SolveIda, CommittingTrialEvaluationsCorruptsTheFrictionHistory) {
  const FrictionSpringMass c;
  const double u_end = implicit::FrictionSpringMassOracle(c, 3.0).u1;
  Model m = BuildModel(implicit::FrictionSpringMassScene(c));
  IdaSettings s = SpringMassSettings();
  s.isolate_trials = false;
  double error = 0.0;
  const std::string what = ErrorText([&] {
    SolveIda(m, s);
    error = std::abs(m.nodes.u[0][1] / u_end - 1.0);
  });
  // Either IDA cannot converge on a residual that changes under it, or it converges to a
  // wrong history.
  if (what.empty()) {
    EXPECT_GT(error, 1e-4);
  } else {
    EXPECT_NE(what.find("IDA"), std::string::npos) << what;
  }
}

TEST(SolveIda, SolverFailureIsAnErrorNamingIdaCallFlagTimeAndResidual) {
  const FrictionSpringMass c;
  Model m = BuildModel(implicit::FrictionSpringMassScene(c));
  IdaSettings s = SpringMassSettings();
  m.nodes.u[0][1] = 1e-6;  // a non-zero state, so the weighted norm of y is not 0
  s.rtol = 1e-300;         // far below round-off: IDA refuses to try
  s.atol_u = 1e-300;
  const std::string what = ErrorText([&] { SolveIda(m, s); });
  EXPECT_NE(what.find("IDA: IDASolve returned IDA_TOO_MUCH_ACC"), std::string::npos) << what;
  EXPECT_NE(what.find("t = "), std::string::npos) << what;
  EXPECT_NE(what.find("max |m v' - f|"), std::string::npos) << what;
}

TEST(SolveIda, TooFewStepsIsAnErrorNotAReturnedLastIterate) {
  const FrictionSpringMass c;
  Model m = BuildModel(implicit::FrictionSpringMassScene(c));
  IdaSettings s = SpringMassSettings();
  s.max_steps = 5;
  const std::string what = ErrorText([&] { SolveIda(m, s); });
  EXPECT_NE(what.find("max_steps = 5"), std::string::npos) << what;
  EXPECT_NE(what.find("without reaching t = 3 s"), std::string::npos) << what;
}

class ConstantPush : public ForceContributor {
 public:
  double AddForces(double, Model& m) override {
    m.nodes.f[0][1] += 1.0;
    return 0.0;
  }
  std::string name() const override { return "push"; }
};

TEST(SolveIda, RefusesContributorsWhoseHistoryItCannotSaveAndBadSettings) {
  const FrictionSpringMass c;
  Model m = BuildModel(implicit::FrictionSpringMassScene(c));
  m.contributors.push_back(std::make_unique<ConstantPush>());
  EXPECT_NE(ErrorText([&] { SolveIda(m, SpringMassSettings()); }).find("contributor 'push'"),
            std::string::npos);
  Model m2 = BuildModel(implicit::FrictionSpringMassScene(c));
  IdaSettings s = SpringMassSettings();
  s.max_order = 6;
  EXPECT_NE(ErrorText([&] { SolveIda(m2, s); }).find("max_order = 6; allowed: 1 .. 5"),
            std::string::npos);
  s = SpringMassSettings();
  s.stop_times = {2.0, 1.0};
  EXPECT_NE(ErrorText([&] { SolveIda(m2, s); }).find("stop_times entry = 1"), std::string::npos);
}

// The reinitialisation at an element deletion (SolveIda's header). A column of two Rohacell 71
// RIST quads with the foam's ductile damage (eps_D = 1.1, deleted at D = 1) on the axis, radius
// 5 mm, height 10 mm graded 2 (the lower element 2/3 of it), u_r = 0 at every node, bottom
// supported, the top pushed down to e = 0.8 by a smooth step over T = 1 s. Both elements strain
// uniformly (same stress, same material, positive hardening) until damage initiates in both at
// PEEQ = eps_D, i.e. at the oracle's e_init = 1 - exp(-(eps_D + sigma_c(eps_D) / E)) (in uniaxial
// compaction PEEQ = eps_vol_pl). Before it: the top stress against the model's uniaxial
// response (FoamUniaxialStress) at e = 0.1 .. 0.6, tolerance 1e-3 (as the held disc of the
// implicit_ida case: IDA's tolerance and the bulk viscosity at T = 1 s).
struct ColumnRun {
  IdaResult result;
  int flagged = 0;                          // steps flagged reinitialised
  long flagged_step = -1, count_step = -1;  // the last of those; the last whose count rose
  int count_changes = 0;                    // steps whose commit raised the deletion count
  double worst_before = 0.0;                // max |s / oracle - 1| at e = 0.1 .. 0.6
  int stops = 0;
  double e_init = 0.0;                                  // the oracle's strain at initiation
  double e_at_deletion = NAN, e_before_deletion = NAN;  // top strain at that step, the one before
  double end_strain = 0.0;
  double end_force = NAN;    // top reaction at T [N]
  double force_scale = 0.0;  // sigma_c0 pi R^2 [N]
  // E_I after the first deletion: its least value and its largest rise above it [J].
  double ie_after = NAN, ie_rise = 0.0;
  double work_at_deletion = NAN, energy_at_deletion = NAN;  // top work; E_I + E_AE + E_VD + KE
  bool lower_deleted = false, upper_deleted = false;
};

// upper_damage false: the upper element is its own group with the same foam without damage (so
// it cannot be deleted), the lower one keeps the damage (see the second test for why).
ColumnRun RunColumn(double fracture_energy, bool reinitialise = true, bool upper_damage = true) {
  CrushableFoamParameters par = ReadFoamMaterial(DataPath("foam/rohacell_71rist.toml")).parameters;
  par.damage->fracture_energy = fracture_energy;
  Model m;
  AxisymMeshSpec spec;
  spec.name = "col";
  spec.r_outer = 5e-3;
  spec.height = 10e-3;
  spec.elements_r = 1;
  spec.elements_z = 2;
  spec.grading_z = 2.0;  // smallest at the top
  AxisymQuadSettings qs;
  qs.delete_inverted = true;
  if (upper_damage) {
    AddAxisymMesh(m, spec, std::make_shared<CrushableFoam>(par), qs);
  } else {
    const std::vector<double> z = GradedLine(0.0, spec.height, 2, spec.grading_z, false);
    AxisymMeshSpec lower = spec;
    lower.elements_z = 1;
    lower.height = z[1];
    const AxisymMesh low = AddAxisymMesh(m, lower, std::make_shared<CrushableFoam>(par), qs);
    CrushableFoamParameters plain = par;
    plain.damage.reset();
    // The lower element's top: node (i, j) = first_node + 2 j + i, i = 0 on the axis.
    const int axis1 = low.first_node + 2, outer1 = low.first_node + 3;
    const int axis2 = m.nodes.Add(0.0, z[2], 0.0), outer2 = m.nodes.Add(spec.r_outer, z[2], 0.0);
    AxisymQuadGroup up("col_upper", std::make_shared<CrushableFoam>(plain), qs);
    up.AddElement(m.nodes, {axis1, outer1, outer2, axis2});  // counter-clockwise in (r, z)
    m.axisym.push_back(std::move(up));
    m.node_sets["col.top"] = {axis2, outer2};
    m.node_sets["col.outer"] = {low.first_node + 1, outer1, outer2};
    m.node_sets["col.upper_axis"] = {axis2};
    m.Fix("col.upper_axis", 0);
  }
  m.Fix("col.bottom", 1);
  m.Fix("col.outer", 0);
  const double final_strain = 0.8, t_end = 1.0;
  const Amplitude step{AmplitudeShape::kSmoothStep, 0.0, t_end};
  const int top = m.Prescribe("col.top", 1, -final_strain * spec.height, step);
  m.AssembleMass();
  const int top_node = m.NodeSet("col.top").front();
  const std::vector<int> top_nodes = m.NodeSet("col.top");
  const double area = M_PI * spec.r_outer * spec.r_outer;
  ColumnRun out;
  out.force_scale = par.hardening.sigma_c.front() * area;
  const double eps_d = par.damage->initiation_strain;
  out.e_init = 1.0 - std::exp(-(eps_d + par.hardening.Evaluate(eps_d) / par.youngs_modulus));
  IdaSettings s;
  s.time = t_end;
  s.rtol = 1e-6;
  s.reinitialise_at_deletion = reinitialise;
  for (int k = 1; k <= 6; ++k) {  // e = 0.1 .. 0.6 on the smooth step
    double lo = 0.0, hi = t_end;
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (step.Value(mid) < 0.1 * k / final_strain ? lo : hi) = mid;
    }
    s.stop_times.push_back(0.5 * (lo + hi));
  }
  auto top_force = [&](const std::vector<double>& reactions) {
    double sum = 0.0;
    for (std::size_t k = 0; k < m.constraints.size(); ++k)
      if (m.constraints[k].label == top) sum += reactions[k];
    return -sum;  // compressive positive [N]
  };
  double e_prev = 0.0, f_prev = 0.0, work = 0.0;
  int deleted_prev = 0;
  out.result = SolveIda(m, s, [&](const IdaStep& st) {
    const double e = -m.nodes.u[1][top_node] / spec.height;
    const double f = top_force(st.reactions);
    work += 0.5 * (f + f_prev) * (e - e_prev) * spec.height;
    int deleted = 0;
    for (const AxisymQuadGroup& g : m.axisym) deleted += g.num_deleted();
    if (st.reinitialised) {
      ++out.flagged;
      out.flagged_step = st.step;
    }
    SolidEnergies se;
    for (const AxisymQuadGroup& g : m.axisym) {
      se.internal += g.energies().internal;
      se.artificial += g.energies().artificial;
      se.viscous += g.energies().viscous;
    }
    if (deleted != deleted_prev) {
      ++out.count_changes;
      out.count_step = st.step;
      if (std::isnan(out.e_at_deletion)) {
        out.e_at_deletion = e;
        out.e_before_deletion = e_prev;
        double ke = 0.0;
        for (std::size_t i = 0; i < m.nodes.size(); ++i)
          ke += 0.5 * m.nodes.mass[i] *
                (m.nodes.v[0][i] * m.nodes.v[0][i] + m.nodes.v[1][i] * m.nodes.v[1][i]);
        out.work_at_deletion = work;
        out.energy_at_deletion = se.internal + se.artificial + se.viscous + ke;
      }
    }
    if (st.at_stop_time && st.t < t_end) {
      out.worst_before = std::max(out.worst_before,
                                  std::abs(f / area / oracles::FoamUniaxialStress(par, e) - 1.0));
      ++out.stops;
    }
    if (deleted > 0) {
      if (!std::isnan(out.ie_after))
        out.ie_rise = std::max(out.ie_rise, se.internal - out.ie_after);
      out.ie_after = std::isnan(out.ie_after) ? se.internal : std::min(out.ie_after, se.internal);
    }
    deleted_prev = deleted;
    e_prev = e;
    f_prev = f;
    out.end_force = f;
  });
  out.end_strain = -m.nodes.u[1][top_node] / spec.height;
  out.lower_deleted = m.axisym[0].deleted(0);
  out.upper_deleted = upper_damage ? m.axisym[0].deleted(1) : m.axisym[1].deleted(0);
  std::printf(
      "column G_f = %g J/m^2: %ld steps, %ld reinit, %ld deleted, %ld Newton failures, %ld "
      "error-test failures; e at the first deletion %.6f (step before %.6f, oracle "
      "initiation %.6f), worst before %.2e, top force at T %.3e N, work %.10e J vs "
      "energies %.10e J at the deletion\n",
      fracture_energy, out.result.steps, out.result.reinitialisations, out.result.deleted_elements,
      out.result.newton_failures, out.result.error_test_failures, out.e_at_deletion,
      out.e_before_deletion, out.e_init, out.worst_before, out.end_force, out.work_at_deletion,
      out.energy_at_deletion);
  return out;
}

// The foam's own G_f = 1 J/m^2: the softening (over u_f = 2 G_f / sigma_y = 1.2 um of plastic
// displacement) is far below one step's ~45 um of the top, so both elements go from initiation
// to D = 1 within the step that crosses e_init and are deleted by the same commit: one
// reinitialisation, two deletions. The deletion falls in the step that crosses e_init. After it
// no element is left: the top reaction is exactly zero and E_I never rises (eroded).
TEST(SolveIda, ReinitialisesOnceWhenOneCommitDeletesTheWholeColumn) {
  const ColumnRun c = RunColumn(1.0);
  EXPECT_EQ(c.result.reinitialisations, 1);
  EXPECT_EQ(c.result.deleted_elements, 2);
  EXPECT_EQ(c.flagged, 1);
  EXPECT_EQ(c.count_changes, 1);
  EXPECT_EQ(c.flagged_step, c.count_step);
  EXPECT_EQ(c.stops, 6);
  EXPECT_LT(c.worst_before, 1e-3);
  EXPECT_LE(c.e_before_deletion, c.e_init);
  EXPECT_GE(c.e_at_deletion, c.e_init);
  EXPECT_NEAR(c.end_strain, 0.8, 1e-9);
  EXPECT_EQ(c.end_force, 0.0);
  EXPECT_LE(c.ie_rise, 0.0);
  EXPECT_NEAR(c.work_at_deletion, c.energy_at_deletion, 1e-6 * c.work_at_deletion);
}

// G_f = 200 J/m^2 (u_f = 0.23 mm): the softening is resolved. Only the lower element has the
// damage (the upper one is the same foam without it, a group of its own): with both damageable
// the column bifurcates at initiation (the softening law is in plastic displacement, so both
// elements soften alike and the uniform path and the one localised in either element are all
// equilibria) and round-off chose the branch: with -march=native both softened together and
// were deleted in one commit, without it the lower one alone. Here the softening localises in
// the lower element while the upper one unloads elastically (its elastic shortening, sigma L / E
// = 53 um, is below u_f: no snap-back, so the quasi-static path exists through the softening).
// The lower element reaches D = 1 and is deleted, the column's load path is cut, and the upper
// one cannot be: exactly one deletion and one reinitialisation. After it the top reaction vanishes
// but for the inertia of the upper element and its free lower nodes, m a < 2e-5 kg x 0.05 m/s^2 =
// 1e-6 N, and what is left of the release's vibration: asserted below 1e-6 of sigma_c0 pi R^2
// (1.3e-4 N; measured 5e-8 N with -march=native and 3e-6 N without, and 6e-8 and 1.2e-6 N
// without the restart: the restart's effect here is below the build's round-off). Balance (both
// tests): up to the step of the first deletion the work of the top reaction (trapezoid over the
// accepted steps) against E_I (eroded included) + E_AE + E_VD + KE, tolerance 1e-6: the element
// books E_I by the trapezoid of the same committed states over the same increments, so what
// separates the two is the residual IDA leaves at each accepted state (Newton converged to 0.33 of
// the error test, rtol 1e-6) and the second-order difference of the two trapezoids' configurations;
// measured 2e-8 (G_f = 1) and 2e-9 (G_f = 200).
TEST(SolveIda, ReinitialisesOnceWhenOneElementIsDeletedAndTheLoadPathIsCut) {
  const ColumnRun c = RunColumn(200.0, /*reinitialise=*/true, /*upper_damage=*/false);
  EXPECT_EQ(c.result.reinitialisations, 1);
  EXPECT_EQ(c.result.deleted_elements, 1);
  EXPECT_EQ(c.flagged, 1);
  EXPECT_EQ(c.flagged_step, c.count_step);
  EXPECT_TRUE(c.lower_deleted);
  EXPECT_FALSE(c.upper_deleted);
  EXPECT_EQ(c.stops, 6);
  EXPECT_LT(c.worst_before, 1e-3);
  EXPECT_GE(c.e_at_deletion, c.e_init);
  EXPECT_NEAR(c.end_strain, 0.8, 1e-9);
  EXPECT_NEAR(c.work_at_deletion, c.energy_at_deletion, 1e-6 * c.work_at_deletion);
  EXPECT_LT(std::abs(c.end_force), 1e-6 * c.force_scale);
  // Without the restart (reinitialise_at_deletion = false): no reinitialisation is counted and
  // the same element is deleted.
  const ColumnRun n = RunColumn(200.0, /*reinitialise=*/false, /*upper_damage=*/false);
  EXPECT_EQ(n.result.reinitialisations, 0);
  EXPECT_EQ(n.flagged, 0);
  EXPECT_EQ(n.result.deleted_elements, 1);
  EXPECT_TRUE(n.lower_deleted);
}

}  // namespace
}  // namespace stitchsim
