// Axisymmetric quads in explicit runs: the mesh generator, an elastic wave in a foam column
// (arrival time and energy balance), uniaxial-strain compression against the analytical
// stress, free hourglass oscillations, element deletion and inversion, mass scaling.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/error.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/solver/explicit_solver.h"
#include "core/solver/mass_scaling.h"
#include "tests/core/axisym_test_util.h"

namespace stitchsim {
namespace {

using testing::Foam;

constexpr double kE = 75e6, kRho = 52.0;  // the foam of the thesis [Pa, kg/m^3]

TEST(AxisymMesh, GradedRectangleWithNodeSetsAndAxisConstraints) {
  Model m;
  AxisymMeshSpec s;
  s.r_outer = 0.01;
  s.height = 0.02;
  s.z_bottom = -0.02;
  s.elements_r = 6;
  s.elements_z = 5;
  s.grading_r = 4.0;
  s.grading_z = 3.0;
  const AxisymMesh mesh = AddAxisymMesh(m, s, Foam());
  const AxisymQuadGroup& g = m.axisym.at(mesh.group);
  EXPECT_EQ(g.num_elements(), 30);
  EXPECT_EQ(m.nodes.size(), 42u);
  // Sizes grow geometrically away from the axis and from the top; ratio = grading.
  const double first_r = mesh.r[1] - mesh.r[0], last_r = mesh.r[6] - mesh.r[5];
  const double top_z = mesh.z[5] - mesh.z[4], bottom_z = mesh.z[1] - mesh.z[0];
  EXPECT_NEAR(last_r / first_r, 4.0, 1e-12);
  EXPECT_NEAR(bottom_z / top_z, 3.0, 1e-12);
  EXPECT_EQ(mesh.r.back(), 0.01);
  EXPECT_EQ(mesh.z.front(), -0.02);
  EXPECT_EQ(mesh.z.back(), 0.0);
  EXPECT_EQ(m.NodeSet("foam.axis").size(), 6u);
  EXPECT_EQ(m.NodeSet("foam.outer").size(), 6u);
  EXPECT_EQ(m.NodeSet("foam.bottom").size(), 7u);
  EXPECT_EQ(m.NodeSet("foam.top").size(), 7u);
  EXPECT_EQ(m.NodeSet("foam.all").size(), 42u);
  for (int n : m.NodeSet("foam.axis")) EXPECT_EQ(m.nodes.X[0][n], 0.0);
  for (int n : m.NodeSet("foam.top")) EXPECT_EQ(m.nodes.X[1][n], 0.0);
  ASSERT_EQ(m.constraints.size(), 6u);  // u_r = 0 on the axis
  for (const ConstrainedDof& c : m.constraints) {
    EXPECT_EQ(c.dof, 0);
    EXPECT_FALSE(c.prescribed);
    EXPECT_EQ(m.constraint_labels[c.label], "foam.axis.x");
  }
  // The whole mass is rho pi R^2 H, and every node, on the axis too, has some.
  m.AssembleMass();
  const double total = kRho * M_PI * 0.01 * 0.01 * 0.02;
  EXPECT_NEAR(m.TotalMass(), total, 1e-14 * total);
  for (double mass : m.nodes.mass) EXPECT_GT(mass, 0.0);
  // A hollow cylinder: an inner set instead of the axis, nothing constrained.
  Model hollow;
  s.name = "ring";
  s.r_inner = 0.002;
  AddAxisymMesh(hollow, s, Foam());
  EXPECT_EQ(hollow.NodeSet("ring.inner").size(), 6u);
  EXPECT_TRUE(hollow.constraints.empty());
  EXPECT_THROW(hollow.NodeSet("ring.axis"), Error);
  s.grading_r = 0.5;
  EXPECT_THROW(AddAxisymMesh(hollow, s, Foam()), Error);
}

// A core line at r_core (a needle's radius): uniform elements inside, graded ones outside,
// the smallest at r_core; bad core settings are refused naming the key.
TEST(AxisymMesh, CoreLineAtAGivenRadius) {
  Model m;
  AxisymMeshSpec s;
  s.r_outer = 0.02;
  s.height = 0.01;
  s.elements_r = 10;
  s.elements_z = 2;
  s.grading_r = 5.0;
  s.r_core = 0.0015;
  s.elements_core = 4;
  const AxisymMesh mesh = AddAxisymMesh(m, s, Foam());
  ASSERT_EQ(mesh.r.size(), 11u);
  EXPECT_EQ(mesh.r[4], 0.0015);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(mesh.r[i + 1] - mesh.r[i], 0.0015 / 4, 1e-15);
  EXPECT_NEAR((mesh.r[10] - mesh.r[9]) / (mesh.r[5] - mesh.r[4]), 5.0, 1e-12);
  EXPECT_EQ(mesh.r.back(), 0.02);
  for (auto [rc, nc] : {std::pair{0.03, 4}, std::pair{0.0015, 0}, std::pair{0.0015, 10}}) {
    Model bad;
    s.r_core = rc;
    s.elements_core = nc;
    try {
      AddAxisymMesh(bad, s, Foam());
      ADD_FAILURE() << "accepted r_core " << rc << ", elements_core " << nc;
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr(rc > 0.02 ? "r_core" : "elements_core"));
    }
  }
}

// A foam column r in [0, R], z in [0, H], bottom held in z, the top moved down by u_top with a
// smooth step over t_ramp.
Model Column(double R, double H, int nr, int nz, double nu, double u_top, double t_ramp,
             AxisymMesh* mesh = nullptr) {
  Model m;
  AxisymMeshSpec s;
  s.r_outer = R;
  s.height = H;
  s.elements_r = nr;
  s.elements_z = nz;
  const AxisymMesh built = AddAxisymMesh(m, s, Foam(nu));
  if (mesh) *mesh = built;
  m.Fix("foam.bottom", 1);
  m.Prescribe("foam.top", 1, -u_top, {AmplitudeShape::kSmoothStep, 0.0, t_ramp});
  m.AssembleMass();
  return m;
}

TEST(AxisymRun, ElasticWaveInAFoamColumnArrivesOnTimeAndTheLedgerCloses) {
  // nu = 0: the column carries a plane wave at c = sqrt(E / rho) = 1201 m/s. The top moves by
  // a smooth step over t_ramp, a velocity pulse symmetric about t_ramp / 2, whose peak reaches
  // the depth d at t_ramp / 2 + d / c.
  const double R = 2e-3, H = 60e-3, h = 0.25e-3;  // 4 x 240 elements
  const double c = std::sqrt(kE / kRho);
  const double t_ramp = 40.0 * h / c;  // the pulse spans 40 elements
  AxisymMesh mesh;
  Model m = Column(R, H, 4, 240, 0.0, 1e-6, t_ramp, &mesh);
  const int probe = mesh.first_node + 120 * mesh.nodes_r + 2;  // z = 30 mm, r = 1 mm
  const double depth = H - m.nodes.X[1][probe];
  ExplicitSettings s;
  s.duration = t_ramp / 2 + 1.3 * depth / c;  // before the reflection from the bottom returns
  s.output_interval = 1e-300;                 // observe every step
  std::vector<double> ts, vs;
  double late_error = 0.0;  // largest balance error once the pulse is in (t > t_ramp)
  ExplicitSolver solver(m, s);
  solver.AddObserver([&](const StepInfo& i) {
    ts.push_back(i.time);
    vs.push_back((*i.velocity)[1][probe]);
    if (i.time > t_ramp) late_error = std::max(late_error, i.ledger->relative_error());
  });
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  // The peak (most negative velocity), refined by the parabola through its neighbours.
  const std::size_t k = std::min_element(vs.begin(), vs.end()) - vs.begin();
  ASSERT_GT(k, 0u);
  ASSERT_LT(k + 1, vs.size());
  const double a = vs[k - 1], b = vs[k], cc = vs[k + 1];
  const double t_peak = ts[k] + 0.5 * (a - cc) / (a - 2 * b + cc) * (ts[k + 1] - ts[k]);
  const double expected = t_ramp / 2 + depth / c;
  // Tolerance half an element's transit time h / (2c): the lumped-mass dispersion delays a
  // pulse 40 elements long by about (k h)^2 / 24 (1 - (c dt / h)^2) of its travel over 120
  // elements, k h = 2 pi / 40, i.e. < 0.1 h / c, and the parabola locates the sampled peak
  // to a small part of dt < h / c.
  EXPECT_NEAR(t_peak, expected, 0.5 * h / c);
  RecordProperty("arrival_error_in_h_over_c", std::to_string((t_peak - expected) / (h / c)));
  // The ledger: central differences conserve a shadow energy that differs from
  // E_KE(v_n) + E_I by up to (omega dt)^2 / 4 of an oscillation's energy, and by half that on
  // average for a travelling wave (kinetic and strain energy equal); for the pulse's dominant
  // frequency omega = 2 pi / t_ramp, dt / t_ramp = 0.85 / 40 gives (omega dt)^2 / 8 = 2e-3.
  // (While the ramp starts, the trapezoidal work of a power ~ t^4 is O(1) off on energies of
  // 1e-20 J, so the run's maximum is not the measure; from t_ramp on it is.)
  const double omega_dt = 2 * M_PI * r.dt_max / t_ramp;
  EXPECT_LT(late_error, omega_dt * omega_dt / 8);
  EXPECT_GT(r.ledger.internal, 0.1 * r.ledger.external_work);
  EXPECT_GT(r.ledger.viscous, 0.0);  // bulk viscosity dissipates a little
  EXPECT_LT(r.ledger.artificial, 1e-3 * r.ledger.internal);
  RecordProperty("ledger_relative_error", std::to_string(late_error));
}

TEST(AxisymRun, UniaxialStrainCompressionGivesTheAnalyticalStress) {
  // Outer surface held radially, bottom axially, top pressed down by 5 % of H over 200 axial
  // transit times. The rate form with an objective update integrates d = ln stretch exactly
  // here, so sigma_zz = (lambda + 2G) ln(1 - delta/H), sigma_rr = sigma_tt = lambda ln(...),
  // in every element of a graded mesh, and the top reaction is sigma_zz pi R^2 (360 deg).
  const double R = 5e-3, H = 10e-3, nu = 0.3, delta = 0.05 * H;
  Model m;
  AxisymMeshSpec s;
  s.r_outer = R;
  s.height = H;
  s.elements_r = 4;
  s.elements_z = 6;
  s.grading_r = 3.0;
  s.grading_z = 2.0;
  AddAxisymMesh(m, s, Foam(nu));
  m.Fix("foam.outer", 0);
  m.Fix("foam.bottom", 1);
  const double M = kE * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
  const double t_ramp = 200.0 * H / std::sqrt(M / kRho);
  m.Prescribe("foam.top", 1, -delta, {AmplitudeShape::kSmoothStep, 0.0, t_ramp});
  const int top_label = static_cast<int>(m.constraint_labels.size()) - 1;
  m.AssembleMass();
  ExplicitSettings es;
  es.duration = t_ramp;
  double reaction = 0.0;
  ExplicitSolver solver(m, es);
  solver.AddObserver([&](const StepInfo& i) {
    if (!i.final) return;
    for (std::size_t k = 0; k < m.constraints.size(); ++k)
      if (m.constraints[k].label == top_label) reaction += (*i.reactions)[k];
  });
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  const double eps = std::log(1.0 - delta / H), lambda = kE * nu / ((1 + nu) * (1 - 2 * nu));
  const double szz = M * eps, srr = lambda * eps;
  // Quasi-static error: the smooth step leaves the first axial mode (period 4 H / c_d) an
  // amplitude of order (4 / 200)^3 ~ 1e-5 of the load; 1e-4 of sigma_zz covers it. (The
  // engineering strain would be 2.5 % off, the small-strain formula fails this test.)
  const AxisymQuadGroup& g = m.axisym[0];
  for (int e = 0; e < g.num_elements(); ++e) {
    EXPECT_NEAR(g.stress(e)[1], szz, 1e-4 * std::abs(szz)) << "element " << e;
    EXPECT_NEAR(g.stress(e)[0], srr, 1e-4 * std::abs(szz)) << "element " << e;
    EXPECT_NEAR(g.stress(e)[2], srr, 1e-4 * std::abs(szz)) << "element " << e;
    EXPECT_NEAR(g.stress(e)[3], 0.0, 1e-4 * std::abs(szz)) << "element " << e;
  }
  // The reaction on the top, the force the support applies to the foam (downward: sigma_zz
  // pi R^2 < 0); the radius does not change.
  EXPECT_NEAR(reaction, szz * M_PI * R * R, 1e-4 * std::abs(szz) * M_PI * R * R);
  EXPECT_LT(r.ledger.relative_error(), 1e-4);
}

TEST(AxisymRun, FreeHourglassOscillationIsBookedAsArtificialEnergy) {
  // A free element far from the axis, started in the hourglass mode v_r = v0 h_a: it
  // oscillates against the hourglass stiffness (stiffness form, elastic: E_KE + E_AE stays
  // constant), or the viscous form damps it (E_AE grows as E_KE decays).
  for (HourglassForm form : {HourglassForm::kStiffness, HourglassForm::kViscous}) {
    Model m;
    const double h = 1e-3, R = 0.1;
    for (auto [r, z] : {std::pair{R, 0.0}, {R + h, 0.0}, {R + h, h}, {R, h}}) m.nodes.Add(r, z, 0);
    AxisymQuadSettings st;
    st.hourglass = form;
    m.axisym.emplace_back("q", Foam(0.0), st);
    m.axisym[0].AddElement(m.nodes, {0, 1, 2, 3});
    m.AssembleMass();
    const double hv[4] = {1, -1, 1, -1};
    for (int a = 0; a < 4; ++a) m.nodes.v[0][a] = 0.01 * hv[a];
    ExplicitSettings s;
    s.duration = 100e-6;  // about 5 hourglass periods of the stiffness form
    ExplicitSolver solver(m, s);
    const RunResult r = solver.Run();
    ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
    const double ke0 = 0.5 * m.TotalMass() * 0.01 * 0.01;
    EXPECT_GT(r.ledger.artificial, 1e-3 * ke0);
    EXPECT_LT(std::abs(r.ledger.internal), 1e-3 * r.ledger.artificial);  // no real strain
    // The balance error of an oscillator is up to (omega dt)^2 / 4 of its energy (the shadow
    // energy of central differences), omega^2 = k gamma^T M^-1 gamma = 16 k / m_node for the
    // hourglass mode (omega dt = 0.24 here); the viscous form decays at beta = 4 kappa c_d / h,
    // its trapezoidal booking off by the same order (beta dt)^2 / 4 (beta dt = 0.34).
    const double G = kE / 2.0, V = 2 * M_PI * (R + h / 2) * h * h;
    const double k = 0.005 * G * V * 2.0 / (h * h), m_node = m.TotalMass() / 4;
    const double beta = 4 * 0.1 * std::sqrt(kE / kRho) / h;
    const double x =
        (form == HourglassForm::kStiffness ? std::sqrt(16 * k / m_node) : beta) * r.dt_max;
    EXPECT_LT(r.max_relative_error, 1.1 * x * x / 4)
        << (form == HourglassForm::kViscous ? "viscous" : "stiffness");
    if (form == HourglassForm::kViscous) {
      EXPECT_LT(r.ledger.kinetic, 0.5 * ke0);
    }
  }
}

// Linear elastic with a damage D growing linearly from 0 to 1 while the volumetric
// compression -tr(eps) goes from e1 to e2, stress (1 - D) sigma_bar, failed at D = 1 (state
// [0] = tr(eps) accumulated, [1] = D): the shape of ABAQUS's damage evolution, minimal. As in
// the crushable foam, sigma_bar = stress / (1 - D) on entry, so the element may rotate the
// stress between updates; a failed point is no longer updated.
class SofteningElastic final : public SolidMaterial {
 public:
  SofteningElastic(double e1, double e2) : elastic_(kE, 0.0, kRho), e1_(e1), e2_(e2) {}
  std::string name() const override { return "softening elastic (test)"; }
  double density() const override { return kRho; }
  double bulk_modulus() const override { return elastic_.bulk_modulus(); }
  double shear_modulus() const override { return elastic_.shear_modulus(); }
  int num_state() const override { return 2; }
  void Update(int n, const double* deps, const double* len, double* stress,
              double* state) const override {
    for (int i = 0; i < n; ++i) {
      double* z = state + 2 * i;
      double* s = stress + 6 * i;
      if (z[1] >= 1.0) continue;
      for (int c = 0; c < 6; ++c) s[c] /= 1.0 - z[1];
      elastic_.Update(1, deps + 6 * i, len + i, s, nullptr);
      z[0] += deps[6 * i] + deps[6 * i + 1] + deps[6 * i + 2];
      z[1] = std::max(z[1], std::clamp((-z[0] - e1_) / (e2_ - e1_), 0.0, 1.0));
      for (int c = 0; c < 6; ++c) s[c] *= 1.0 - z[1];
    }
  }
  bool Failed(const double* state) const override { return state[1] >= 1.0; }

 private:
  LinearElastic elastic_;
  double e1_, e2_;
};

TEST(AxisymRun, FailedElementsAreDeletedAndTheLedgerStillCloses) {
  // A column pressed at the top by a smooth step whose velocity peaks at 6e-3 c: the wave
  // front compresses by up to 6e-3, past the failure strain 4e-3 (damage from 2e-3), so
  // elements fail and are deleted; their energy stays in E_I, reported as eroded.
  Model m;
  AxisymMeshSpec s;
  s.r_outer = 2e-3;
  s.height = 10e-3;
  s.elements_r = 2;
  s.elements_z = 20;
  AddAxisymMesh(m, s, std::make_shared<SofteningElastic>(2e-3, 4e-3));
  m.Fix("foam.bottom", 1);
  const double c = std::sqrt(kE / kRho), t_end = 32e-6, u = 6e-3 * c * t_end / 1.875;
  m.Prescribe("foam.top", 1, -u, {AmplitudeShape::kSmoothStep, 0.0, t_end});
  m.AssembleMass();
  const double mass = m.TotalMass();
  ExplicitSettings es;
  es.duration = 1.5 * t_end;
  ExplicitSolver solver(m, es);
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  const AxisymQuadGroup& g = m.axisym[0];
  ASSERT_GT(g.num_deleted(), 0);
  EXPECT_LT(g.num_deleted(), g.num_elements());
  const std::vector<int> gone = g.DeletedElements();
  EXPECT_EQ(static_cast<int>(gone.size()), g.num_deleted());
  for (int e : gone) {
    EXPECT_TRUE(g.deleted(e));
    EXPECT_EQ(g.stress(e)[1], 0.0);
    EXPECT_EQ(g.pressure(e), 0.0);
  }
  EXPECT_NEAR(m.TotalMass(), mass, 1e-15 * mass);  // the mass stays on the nodes
  EXPECT_GT(r.ledger.eroded, 0.0);
  EXPECT_LE(r.ledger.eroded, r.ledger.internal);
  const int critical = g.ComputeStableIncrement(m.nodes).element;
  EXPECT_FALSE(g.deleted(critical));  // deleted elements do not set the increment
  // Without deletion this run balances to 2e-6. A deleted element's last half step of work is
  // taken back (its force at t_n is never applied), so what remains is the ledger's
  // (omega dt)^2 term, -(f_n dt)^2 / (8 m) in E_KE(v_n): removing an element's (viscous)
  // force at once changes it by a small part of the energy released, measured 0.3 % of the
  // eroded energy here; 1 % of it is the tolerance.
  EXPECT_LT(std::abs(r.ledger.balance_error), 0.01 * r.ledger.eroded);
  RecordProperty("deleted", std::to_string(g.num_deleted()));
  RecordProperty("balance_over_eroded",
                 std::to_string(std::abs(r.ledger.balance_error) / r.ledger.eroded));
}

// One element squashed by its top, driven down by two element heights (every DOF is held or
// prescribed): its area passes through zero half way and it inverts.
Model Crushed(AxisymQuadSettings settings) {
  Model m;
  AxisymMeshSpec s;
  s.r_outer = 1e-3;
  s.height = 1e-3;
  AddAxisymMesh(m, s, Foam(0.0), settings);
  m.Fix("foam.outer", 0);
  m.Fix("foam.bottom", 1);
  m.Prescribe("foam.top", 1, -2e-3, {AmplitudeShape::kLinear, 0.0, 5e-6});
  m.AssembleMass();
  return m;
}

TEST(AxisymRun, AnInvertingElementStopsTheRunNamingItsStepAndPosition) {
  Model m = Crushed({});
  ExplicitSettings es;
  es.duration = 5e-6;
  ExplicitSolver solver(m, es);
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kInverted) << ToString(r.status);
  EXPECT_STREQ(ToString(r.status), "inverted");
  const std::string& msg = r.message;
  EXPECT_NE(msg.find("element foam[0] inverted at step "), std::string::npos) << msg;
  EXPECT_NE(msg.find("t = "), std::string::npos) << msg;
  EXPECT_NE(msg.find("(r, z) = ("), std::string::npos) << msg;
  EXPECT_NE(msg.find("cannot fail"), std::string::npos) << msg;
  EXPECT_LT(r.end_time, es.duration);  // stopped there
  ASSERT_FALSE(m.axisym[0].inversions().empty());
  EXPECT_EQ(m.axisym[0].inversions()[0].element, 0);
  EXPECT_LE(m.axisym[0].inversions()[0].area, 0.0);
}

TEST(AxisymRun, AnInvertingElementThatMayFailIsDeletedWithAWarning) {
  AxisymQuadSettings st;
  st.delete_inverted = true;
  Model m = Crushed(st);
  ExplicitSettings es;
  es.duration = 5e-6;
  ExplicitSolver solver(m, es);
  const RunResult r = solver.Run();
  // The run reaches its end, but the ledger does not close: the element inverts within one
  // step (its mid-step configuration is inverted too), so the work the forces of the step
  // before did over that step is not booked (25 % of the largest energy here), and the
  // end-of-run energy check reports it. A known defect: when the inverting step
  // is booked this must become kCompleted with the balance closed.
  ASSERT_EQ(r.status, RunStatus::kEnergyBalance) << ToString(r.status) << ": " << r.message;
  EXPECT_EQ(m.axisym[0].num_deleted(), 1);
  EXPECT_TRUE(m.axisym[0].deleted(0));
  EXPECT_EQ(m.axisym[0].inversions().size(), 1u);  // reported once, then skipped
  const auto w = std::find_if(r.warnings.begin(), r.warnings.end(), [](const std::string& s) {
    return s.find("element foam[0] inverted at step") != std::string::npos &&
           s.find("deleted") != std::string::npos;
  });
  EXPECT_NE(w, r.warnings.end());
}

TEST(AxisymRun, MassScalingToATargetIncrementScalesTheSmallElements) {
  Model m;
  AxisymMeshSpec s;
  s.r_outer = 5e-3;
  s.height = 5e-3;
  s.elements_r = 8;
  s.elements_z = 8;
  s.grading_r = 5.0;
  s.grading_z = 5.0;
  AddAxisymMesh(m, s, Foam(0.1));
  m.AssembleMass();
  const double dt0 = m.axisym[0].ComputeStableIncrement(m.nodes).dt;
  const MassScalingReport rep = ApplyMassScaling(m, {1.0, 2.0 * dt0});
  EXPECT_GT(rep.elements_scaled, 0);
  EXPECT_LT(rep.elements_scaled, 64);
  EXPECT_NEAR(rep.dt_min_before, dt0, 1e-18);
  EXPECT_NEAR(rep.dt_min_after, 2.0 * dt0, 1e-12 * dt0);  // dt_e ~ 1/sqrt(density) at rest
  EXPECT_GT(rep.added_mass, 0.0);
  EXPECT_NEAR(m.TotalMass(), rep.mass_after, 1e-15 * rep.mass_after);
  // A uniform factor scales every element.
  Model u;
  AddAxisymMesh(u, s, Foam(0.1));
  const MassScalingReport f = ApplyMassScaling(u, {4.0, 0.0});
  EXPECT_EQ(f.elements_scaled, 64);
  EXPECT_NEAR(f.mass_after, 4.0 * f.mass_before, 1e-14 * f.mass_after);
  EXPECT_NEAR(f.dt_min_after, 2.0 * f.dt_min_before, 1e-12 * f.dt_min_after);
}

}  // namespace
}  // namespace stitchsim
