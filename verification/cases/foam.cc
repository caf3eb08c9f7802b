// Verification case foam: the crushable foam of thesis Chapter 6 (data/foam/*.toml, model
// curves built by core/materials/foam_curve.h, see data/foam/README.md) run through the CAX4R-like
// element group (core/elements/axisymmetric/quad.h) and the explicit solver. Sections, rows and why
// each tolerance:
//
// ORACLE of the uniaxial rows: the model's own uniaxial response from its input table. With
// nu = 0 and plastic Poisson's ratio 0 the cross-section stays constant, so the engineering
// stress s equals the true stress; an engineering strain e gives the log strain
// eps = -ln(1 - e) = eps_pl + sigma_c(eps_pl) / E (solved for eps_pl by bisection on the table),
// s = sigma_c(eps_pl). Compared at the first step at or past e = 0.1, 0.2, ..., 0.8, with the
// oracle at that step's e; a row is the largest relative error over the eight.
//
// 1. One element on the axis, nodes (0,0), (h,0), (h,h), (0,h), h = 1 mm, between frictionless
//    plates: bottom u_z = 0, top u_z = -0.8 h by a smooth step over T, u_r = 0 on the axis (from
//    the mesh generator), the outer nodes free. Both foams, damage dropped.
//    - Bulk viscosity off (b1 = b2 = 0), T = 5 ms. Every axial DOF is prescribed, so the only
//      inertia in the reaction is the top nodes' m a: m = rho pi h^3 / 2, peak smooth-step
//      acceleration 5.77 x 0.8 h / T^2, i.e. 2.3 rho h^2 / (T^2 sigma_c0) = 6e-6 of the force
//      (measured 5.7e-6 for 51 WF); KE / IE is of that order too. The reaction row's expected
//      value carries it: the oracle plus the top nodes' lumped mass times their prescribed
//      acceleration -U A''(t) over pi h^2 (Newton's law on those nodes). The only free DOFs,
//      the outer u_r, feel no force: with nu = 0 and the flow along the load sigma_rr =
//      sigma_tt = sigma_rz = 0 to round-off. What remains is the element's mid-point log
//      strain, sum dh / h_(n+1/2) against ln(h / h0), whose error sum |dh / h_mid|^3 / 12 the
//      run accumulates and the oracle's slope d sigma / d eps carries to the stress (the
//      estimate; measured equal to the element's error, 8.5e-9 and 8.8e-9), and the return's
//      1e-12. Rows: reaction over pi h^2 against the oracle with the top's m a (measured 9.2e-9,
//      9.0e-9), and the element's -sigma_zz against the oracle, tolerance 3 x the estimate
//      (2.6e-8; the project's specification asks 0.5 %); the largest |u_r| of the outer nodes
//      over |u_z| of the top (plastic Poisson's ratio 0): zero in exact arithmetic, so
//      round-off, which does not accumulate over the run's 10,600 steps (the element's
//      stiffness pulls u_r back: u_r / h is the radial force's rounding over E A / h, sigma / E
//      < 1 times epsilon per rounded term); estimate 8 epsilon, the 4 nodes' 2 terms (measured
//      3-4 epsilon).
//    - With the default bulk viscosity (b1 = 0.06, b2 = 1.2), T = 20 ms: the bulk viscosity is a
//      pressure q = rho L_b b1 c_d eps_v' added to the force only, so it enters the reaction
//      and, as a lateral pressure, pushes the outer nodes out; q / sigma_c ~ rho h b1 c_d
//      (2.5 / T) / sigma_c = 6e-4 (51 WF; 4e-4 for 71 RIST). Row: the reaction, tolerance 0.5 %.
//    - The Eq. 6.3 lag, asserted with its derivation: the table subtracts the constant
//      sigma_c0 / E where the material has sigma / E, so the response lies below the Avalle law
//      s(e) the table was built from by about s'(e) (sigma - sigma_c0) / E (plus the table's
//      linear interpolation of the law, rows 0.025 apart: up to about 1 % near e = 0.8). Row:
//      1 - s_run / s_law at e = 0.8 against 1 - s_table / s_law, the table's own response
//      (0.79 % for 51 WF, 1.13 % for 71 RIST, as data/foam/README.md prints); tolerance the
//      element row's, times s_table / s_law (absolute on the lag; 1.2e-6 and 7.9e-7 of it
//      measured against 3.2e-6 and 2.1e-6).
// 2. The thesis's disc compression (Figures 6.7-6.8, 6.12; data/scenes/disc_compression_51wf.toml):
//    radius 10 mm, height 10 mm, 8 x 8 elements graded 2 towards the axis and the top, plates
//    frictionless (top nodes u_z prescribed, bottom u_z = 0), default bulk viscosity and
//    hourglass control, T = 10 ms (1200 axial wave transits; q / sigma_c ~ 7e-4), both foams.
//    - LATERALLY HELD (u_r = 0 at every node, a frictionless die): for nu = 0 and plastic
//      Poisson's ratio 0 the free disc's exact solution has zero lateral strain, so this is the
//      same solution with its bifurcation (below) suppressed. Row: sum of top reactions /
//      (pi R^2) against the oracle, tolerance 0.5 % (the issue's; measured < 1e-3, the bulk
//      viscosity).
//    - LATERALLY FREE (the thesis's set-up). Rows: hourglass share max E_AE / E_I for
//      e >= 0.1 below 5 % (the limit); |balance error| / largest energy at the end, a
//      bound of 1e-4: the ledger books the central difference's own products, and an error of
//      O((omega dt)^2) of the vibration energy was expected, but halving the increment twice
//      (safety factor 0.45, 0.225) does not lower it as dt^2 (51 WF 3.0e-7, 1.2e-7, 1.1e-7; 71
//      RIST 2.2e-7, 4.4e-7, 9.9e-8): a floor near 1e-7 whose cause is not known, so no estimate
//      is stated; KE / IE over the second half below 1 % (the thesis's quasi-static criterion
//      is 5 %).
//      Its engineering stress does NOT meet the 0.5 %: after yield the uniform solution
//      bifurcates into a shear and bulging mode (u_z varying with r, the outer top corner moving
//      out by 5 % of R, element sigma_zz spread over +-20 % of the oracle, the reaction off by
//      up to 4-5 %). This comes from the constitutive model on its near-flat plateau, not from
//      the element: (i) the finite-difference tangent of CrushableFoam at a uniaxial plateau
//      point has d sigma_zz / d eps_rr = d sigma_zz / d eps_tt = 0.73 E but d sigma_rr /
//      d eps_zz = 0 (non-associated flow with plastic Poisson's ratio 0); its symmetric part
//      has the eigenvalue -0.22 E (Hill's stability condition fails below a hardening modulus
//      of ~0.25 E), and the acoustic tensor, det = c^2 G E (c^2 - 0.73 s^2) for a wave normal
//      (c, s) in (r, z), is negative within 40 degrees of the axis (loss of ellipticity);
//      (ii) the linearised M^-1 K of the mesh on the uniform plastic path has a negative
//      eigenvalue (e-folding time 3-4 us, shorter on finer meshes: localisation), and at a
//      hardening of 0.3 E still complex ones (flutter, ~25 us), equally for 8 columns far off
//      the axis (r = 100-110 mm), so the axis is not the cause; (iii) slower loading does not
//      help (50 ms: 3 %), holding u_r removes it (above), and a single element with its axial
//      DOFs prescribed cannot show it (1.). The row asserts the error against 10 %: a
//      regression bound on a bifurcated response (measured 3-8 % over load times 2-50 ms,
//      uniform and graded meshes), not a verification.
//    CSV: if the environment variable STITCHSIM_VERIFY_OUT is set, foam_disc_51wf.csv and
//    foam_disc_71rist.csv are written there (the directory created; each file written to a
//    temporary name and renamed): engineering strain, stress of the free disc from its
//    reaction [MPa], oracle [MPa], Avalle law [MPa], stress of the held disc [MPa], every 0.01
//    of strain. Otherwise no file is written.
// 3.-6. (hydrostatic yield, the foam-column wave, objectivity, damage): foam_points.cc.
// Run time about 0.4 s on one core.
#include "verification/cases/foam.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/materials/foam_curve.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "io/material_reader.h"
#include "verification/cases/cases.h"
#include "verification/oracles/foam_uniaxial.h"
#include "verification/suite.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

using foam::FoamData;
using foam::kName;
using foam::LabelSum;
using foam::SingleElement;

namespace {

FoamData LoadFoam(const char* file, const char* label, bool keep_damage) {
  const FoamMaterialFile f = ReadFoamMaterial(DataPath(std::string("foam/") + file));
  FoamData d;
  d.label = label;
  d.par = f.parameters;
  if (!keep_damage) d.par.damage.reset();
  d.law.youngs_modulus = d.par.youngs_modulus;
  d.law.sigma_c0 = d.par.hardening.sigma_c.front();
  d.law.densification_strain = f.densification_strain;
  d.law.exponent = f.densification_exponent;
  d.b = FoamDensificationCoefficient(d.law);
  return d;
}

// Volume 2 pi r_c A of element e at the current positions [m^3].
struct CompressionSetup {
  AxisymMeshSpec mesh;
  double strain = 0.8;  // final engineering strain
  double t_load = 0.0;  // smooth step [s]
  bool bulk_viscosity = true;
  bool hold_radial = false;  // u_r = 0 at every node
  bool curve = false;        // sample the curve every 0.01 of strain
};

struct Compression {
  double worst_reaction = 0.0, worst_element = 0.0;  // max |s / oracle - 1| at e = 0.1 .. 0.8
  // max |s / (oracle + top inertia) - 1|: the reaction with the prescribed nodes' m a added to
  // the oracle (Newton's law on the lumped top nodes)
  double worst_dynamic = 0.0;
  // max over the targets of the element's strain-integration error carried to the stress:
  // d sigma / d eps of the oracle times sum |dh / h_mid|^3 / 12 (the mid-point log strain's
  // error against ln(h / h0)), over sigma
  double estimate_element = 0.0;
  double worst_radial = 0.0;     // max |u_r outer| / |u_z top|
  double s_end = 0.0;            // reaction stress at e = 0.8 [Pa]
  double hourglass_share = 0.0;  // max E_AE / E_I for e >= 0.1
  double ke_ie = 0.0, balance = 0.0;
  std::vector<std::array<double, 3>> curve;  // e, s from the reaction, oracle [Pa]
  bool completed = false;
  double wall = 0.0;
};

Compression RunCompression(const FoamData& f, const CompressionSetup& c) {
  Model m;
  AxisymQuadSettings qs;
  if (!c.bulk_viscosity) qs.bulk_linear = qs.bulk_quadratic = 0.0;
  const AxisymMeshSpec& spec = c.mesh;
  const AxisymMesh mesh = AddAxisymMesh(m, spec, std::make_shared<CrushableFoam>(f.par), qs);
  m.Fix(spec.name + ".bottom", 1);
  if (c.hold_radial) {  // every node off the axis (the axis has u_r = 0 already)
    const std::vector<int>& axis = m.NodeSet(spec.name + ".axis");
    std::vector<int>& off = m.node_sets[spec.name + ".off_axis"];
    for (int n : m.NodeSet(spec.name + ".all"))
      if (std::find(axis.begin(), axis.end(), n) == axis.end()) off.push_back(n);
    m.Fix(spec.name + ".off_axis", 0);
  }
  const int top = m.Prescribe(spec.name + ".top", 1, -c.strain * spec.height,
                              {AmplitudeShape::kSmoothStep, 0.0, c.t_load});
  m.AssembleMass();
  const int top_node = m.NodeSet(spec.name + ".top").front();
  double top_mass = 0.0;  // of the prescribed nodes [kg]
  for (int n : m.NodeSet(spec.name + ".top")) top_mass += m.nodes.mass[n];
  double strain_error = 0.0, h_prev = spec.height;  // sum |dh / h_mid|^3 / 12
  const std::vector<int> outer = m.NodeSet(spec.name + ".outer");
  const double area = M_PI * spec.r_outer * spec.r_outer;
  ExplicitSettings es;
  es.duration = c.t_load;
  es.output_interval = 1e-300;  // every step
  PreparedRun run = PrepareRun(std::move(m), {}, es);
  const AxisymQuadGroup& g = run.model.axisym[mesh.group];
  Compression out;
  int next = 1;            // next target e = 0.1 next
  double next_csv = 0.01;  // next curve sample
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo& i) {
    const double uz = -run.model.nodes.u[1][top_node];
    const double e = uz / spec.height;
    const double h_now = spec.height - uz, x = (h_now - h_prev) / (0.5 * (h_now + h_prev));
    strain_error += std::abs(x * x * x) / 12.0;
    h_prev = h_now;
    if (uz > 0.0)
      for (int n : outer)
        out.worst_radial = std::max(out.worst_radial, std::abs(run.model.nodes.u[0][n]) / uz);
    if (e >= 0.1 && i.ledger->internal > 0.0)
      out.hourglass_share =
          std::max(out.hourglass_share, i.ledger->artificial / i.ledger->internal);
    const bool target = next <= 8 && e >= 0.1 * next * (1.0 - 1e-12);
    const bool sample = c.curve && e >= next_csv - 1e-12;
    if (!target && !sample) return;
    const double s = -LabelSum(run.model, *i.reactions, top) / area;
    const double o = oracles::FoamUniaxialStress(f.par, e);
    if (sample) {
      out.curve.push_back({e, s, o});
      next_csv += 0.01;
    }
    if (target) {
      out.worst_reaction = std::max(out.worst_reaction, std::abs(s / o - 1.0));
      // The top's prescribed acceleration, -U A''(t) of the quintic smooth step over t_load.
      const double xi = std::min(1.0, i.time / c.t_load);
      const double a2 =
          (60.0 * xi - 180.0 * xi * xi + 120.0 * xi * xi * xi) / (c.t_load * c.t_load);
      const double inertia = top_mass * c.strain * spec.height * a2 / area;
      out.worst_dynamic = std::max(out.worst_dynamic, std::abs(s / (o + inertia) - 1.0));
      const double eps = -std::log(1.0 - e), de = 1e-6;
      const double slope = (oracles::FoamUniaxialStress(f.par, 1.0 - std::exp(-(eps + de))) -
                            oracles::FoamUniaxialStress(f.par, 1.0 - std::exp(-(eps - de)))) /
                           (2.0 * de);
      out.estimate_element = std::max(out.estimate_element, slope * strain_error / o);
      if (g.num_elements() == 1)
        out.worst_element = std::max(out.worst_element, std::abs(-g.stress(0)[1] / o - 1.0));
      if (next == 8) out.s_end = s;
      ++next;
    }
  });
  Stopwatch w;
  const RunResult r = solver.Run();
  out.wall = w.Seconds();
  out.completed = r.status == RunStatus::kCompleted && next == 9;
  out.ke_ie = r.kinetic_over_internal_late;
  out.balance = r.ledger.relative_error();
  return out;
}

AxisymMeshSpec Disc() {
  AxisymMeshSpec s;
  s.r_outer = 10e-3;
  s.height = 10e-3;
  s.elements_r = s.elements_z = 8;
  s.grading_r = s.grading_z = 2.0;
  return s;
}

void UniaxialRows(const FoamData& f, std::vector<CheckRow>& rows) {
  char q[160];
  // Bulk viscosity off, T = 5 ms.
  CompressionSetup c;
  c.mesh = SingleElement();
  c.t_load = 5e-3;
  c.bulk_viscosity = false;
  const Compression a = RunCompression(f, c);
  // The estimate: the element's strain-integration error carried to the stress, plus
  // the return mapping's 1e-12 (see the header).
  const double estimate_element = a.estimate_element + 1e-12;
  std::fprintf(stderr,
               "  %s 1 elem: max |s/oracle-1| reaction %.3g (static oracle), %.3g (with the top's "
               "m a), element %.3g; estimate %.3g\n",
               f.label.c_str(), a.worst_reaction, a.worst_dynamic, a.worst_element,
               a.estimate_element);
  std::snprintf(q, sizeof q,
                "%s 1 elem: max |s/(oracle + top m a/(pi h^2))-1| e=0.1..0.8, reaction/(pi h^2)",
                f.label.c_str());
  rows.push_back(MakeEstimatedRow(kName, q, 0.0, a.completed ? a.worst_dynamic : NAN,
                                  estimate_element, a.wall, 1.0));
  std::snprintf(q, sizeof q, "%s 1 elem: max |s/oracle-1| e=0.1..0.8, element -sigma_zz",
                f.label.c_str());
  rows.push_back(MakeEstimatedRow(kName, q, 0.0, a.completed ? a.worst_element : NAN,
                                  estimate_element, 0.0, 1.0));
  std::snprintf(q, sizeof q, "%s 1 elem: max |u_r outer| / |u_z top| (plastic Poisson 0)",
                f.label.c_str());
  rows.push_back(MakeEstimatedRow(kName, q, 0.0, a.completed ? a.worst_radial : NAN,
                                  RoundoffEstimate(8.0), 0.0, 1.0));
  // The Eq. 6.3 lag at e = 0.8: how far the table's own uniaxial response (the oracle) lies
  // below the law it was built from, against the run's. The run's s at e = 0.8 (the end of the
  // smooth step, where the top's acceleration is 0) meets the oracle as the element does, so the
  // estimate on the lag is the element's, times s_table / s_law.
  const double e_app = 0.8, law = FoamEngineeringStress(f.law, f.b, e_app);
  const double s_table = oracles::FoamUniaxialStress(f.par, e_app);
  const double predicted = 1.0 - s_table / law;
  std::snprintf(q, sizeof q, "%s 1 elem: Eq. 6.3 lag 1 - s/s_law at e=0.8 vs the table's",
                f.label.c_str());
  rows.push_back(MakeEstimatedRow(kName, q, predicted, a.completed ? 1.0 - a.s_end / law : NAN,
                                  estimate_element * s_table / law / predicted, 0.0));
  // Default bulk viscosity, T = 20 ms.
  c.t_load = 20e-3;
  c.bulk_viscosity = true;
  const Compression b = RunCompression(f, c);
  std::snprintf(q, sizeof q, "%s 1 elem, bulk viscosity on, T=20ms: max |s/oracle-1|, reaction",
                f.label.c_str());
  rows.push_back(MakeCriterionRow(kName, q, b.completed ? b.worst_reaction : NAN, 5e-3,
                                  "the project's foam-element specification: 0.5 %", b.wall));
}

void DiscRows(const FoamData& f, std::vector<CheckRow>& rows) {
  char q[160];
  CompressionSetup c;
  c.mesh = Disc();
  c.t_load = 10e-3;
  c.curve = true;
  const Compression free = RunCompression(f, c);
  c.hold_radial = true;
  const Compression held = RunCompression(f, c);
  const double wall = free.wall + held.wall;
  std::snprintf(q, sizeof q, "%s disc 8x8 u_r held: max |s/oracle-1|, sum R_top/(pi R^2)",
                f.label.c_str());
  rows.push_back(MakeCriterionRow(kName, q, held.completed ? held.worst_reaction : NAN, 5e-3,
                                  "the project's foam-element specification: 0.5 %", wall));
  std::snprintf(q, sizeof q, "%s disc 8x8 free: max |s/oracle-1| (bifurcates; bound only)",
                f.label.c_str());
  rows.push_back(MakeBoundRow(kName, q, 0.0, free.completed ? free.worst_reaction : NAN, 0.10, 0.0,
                              "a bifurcated response: 3-8 % measured over load times 2-50 ms",
                              1.0));
  std::snprintf(q, sizeof q, "%s disc 8x8 free: hourglass share max E_AE/E_I, e>=0.1",
                f.label.c_str());
  rows.push_back(MakeCriterionRow(kName, q, free.completed ? free.hourglass_share : NAN, 0.05,
                                  "the project's foam-element specification: E_AE/E_I below 5 %",
                                  0.0));
  std::snprintf(q, sizeof q, "%s disc 8x8 free: |balance error| / largest energy", f.label.c_str());
  rows.push_back(MakeBoundRow(kName, q, 0.0, free.completed ? free.balance : NAN, 1e-4, 0.0,
                              "not derived: the error does not fall as dt^2 (safety factor 0.9, "
                              "0.45, 0.225: 3.0e-7, 1.2e-7, 1.1e-7 for 51 WF; 2.2e-7, 4.4e-7, "
                              "9.9e-8 for 71 RIST)",
                              1.0));
  std::snprintf(q, sizeof q, "%s disc 8x8 free: KE/IE, second half", f.label.c_str());
  rows.push_back(MakeCriterionRow(
      kName, q, free.completed ? free.ke_ie : NAN, 1e-2,
      "stricter than the thesis's 5 % (Section 5.3.2), so the oracle rows see no inertia", 0.0));

  if (CaseOutputWanted() && free.completed && held.completed) {
    std::string text =
        "engineering_strain,stress_free_disc_mpa,oracle_mpa,avalle_law_mpa,"
        "stress_held_disc_mpa\n";
    const std::size_t n = std::min(free.curve.size(), held.curve.size());
    char line[200];
    for (std::size_t k = 0; k < n; ++k) {
      const double e = free.curve[k][0];
      std::snprintf(line, sizeof line, "%.4f,%.6f,%.6f,%.6f,%.6f\n", e, 1e-6 * free.curve[k][1],
                    1e-6 * free.curve[k][2], 1e-6 * FoamEngineeringStress(f.law, f.b, e),
                    1e-6 * held.curve[k][1]);
      text += line;
    }
    std::string file = "foam_disc_" + f.label + ".csv";
    std::transform(file.begin(), file.end(), file.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    WriteCaseFile(file, text);
  }
}

// ---------------------------------------------------------------------------------------------
// 3: hydrostatic compression and tension.

}  // namespace

std::vector<CheckRow> RunFoam() {
  std::vector<CheckRow> rows;
  const FoamData foams[2] = {LoadFoam("rohacell_51wf.toml", "51WF", false),
                             LoadFoam("rohacell_71rist.toml", "71RIST", false)};
  for (const FoamData& f : foams) UniaxialRows(f, rows);
  for (const FoamData& f : foams) DiscRows(f, rows);
  foam::HydrostaticRows(foams[0], rows);
  foam::WaveRows(foams[0], rows);
  foam::ObjectivityRows(foams[1], rows);
  foam::DamageRows(LoadFoam("rohacell_71rist.toml", "71RIST", true), rows);
  foam::ElementTermRows(foams[0], rows);
  return rows;
}

}  // namespace stitchsim::cases
