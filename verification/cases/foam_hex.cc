// Verification case foam_hex: the crushable foam of thesis Chapter 6 (data/foam/*.toml) through
// ONE 8-node hexahedron (core/elements/hex/hex.h), one-point (C3D8R-like) and 2 x 2 x 2 points
// (C3D8-like), and the explicit solver: the single-element rows of the foam case (foam.cc 1.,
// foam_points.cc 3.) against the same oracles (verification/oracles/foam_uniaxial.h, the
// material's own pc0 and pt), with the same error estimates.
//
// The element: the cube [0, h]^3, h = 1 mm, damage dropped.
// 1. Uniaxial compression between frictionless plates, both foams: bottom u_z = 0, top u_z =
//    -0.8 h by a smooth step over T = 5 ms, bulk viscosity off (b1 = b2 = 0); symmetry planes
//    u_x = 0 on x = 0 and u_y = 0 on y = 0 (the quad's axis), the faces x = h and y = h free.
//    ORACLE: the model's uniaxial response from its input table (foam.cc's header: nu = 0 and
//    plastic Poisson's ratio 0 keep the cross-section, s = sigma_c(eps_pl) with eps = -ln(1 - e)
//    = eps_pl + sigma_c / E), at the first step at or past e = 0.1, ..., 0.8; a row is the
//    largest relative error over the eight. A homogeneous deformation: the hexahedron's one
//    point and its eight points see the same strain, and no hourglass mode is excited (the
//    field is linear). Rows, as the quad's:
//    - the reaction over h^2 against the oracle plus the top nodes' lumped mass (rho h^3 / 2)
//      times their prescribed acceleration over h^2 (Newton's law on the lumped top nodes);
//    - the element's -sigma_zz (kFull: the mean of its points) against the oracle;
//    both with the estimate of the element's mid-point log strain, sum dh / h_(n+1/2) against
//    ln(h / h0), whose error sum |dh / h_mid|^3 / 12 the oracle's slope d sigma / d eps carries to
//    the stress, plus the return's 1e-12; tolerance 3 x the estimate;
//    - max |u_x|, |u_y| of the free faces over |u_z| of the top: zero in exact arithmetic, so
//      round-off (estimate 8 epsilon, the quad's: a node's 2 rounded terms of 4 nodes).
// 2. Hydrostatic compression and tension, 51 WF: every DOF prescribed, u = -e X (e = 0.02 by a
//    smooth step over 10 ms; tension e = -0.01), the rates d_xx = d_yy = d_zz exact. Rows: the
//    pressure of the first step with eps_vol_pl > 0 against pc0 = sigma_c0 / k, and in tension
//    of the first step with eps_vol_pl < 0 against -pt and the largest |p + pt| / pt over the
//    later plastic steps; the bound of foam_points.cc 3. (the return's |F| / B <= 1e-12 puts p
//    within 1e-12 (pc + pt) / 2 of the surface, the first table segment being flat, plus 16
//    epsilon of round-off): a strict bound, the tolerance.
// Run time about 1 s on one core.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/elements/hex/hex.h"
#include "core/materials/crushable_foam.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "io/material_reader.h"
#include "verification/cases/cases.h"
#include "verification/oracles/foam_uniaxial.h"
#include "verification/suite.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace {

constexpr char kName[] = "foam_hex";
constexpr double kH = 1e-3;  // element size [m]

CrushableFoamParameters LoadFoam(const char* file) {
  CrushableFoamParameters p = ReadFoamMaterial(DataPath(std::string("foam/") + file)).parameters;
  p.damage.reset();
  return p;
}

const char* Label(HexIntegration i) { return i == HexIntegration::kFull ? "C3D8" : "C3D8R"; }

// The cube [0, h]^3 as one element of group "hex" with the node sets hex.{x0, x1, y0, y1,
// bottom, top}.
Model OneHexModel(const CrushableFoamParameters& par, HexSettings settings) {
  Model m;
  const double xi[8] = {0, 1, 1, 0, 0, 1, 1, 0}, eta[8] = {0, 0, 1, 1, 0, 0, 1, 1};
  const double zeta[8] = {0, 0, 0, 0, 1, 1, 1, 1};
  std::array<int, 8> n;
  for (int a = 0; a < 8; ++a) {
    n[a] = m.nodes.Add(kH * xi[a], kH * eta[a], kH * zeta[a]);
    m.node_sets[xi[a] > 0 ? "hex.x1" : "hex.x0"].push_back(n[a]);
    m.node_sets[eta[a] > 0 ? "hex.y1" : "hex.y0"].push_back(n[a]);
    m.node_sets[zeta[a] > 0 ? "hex.top" : "hex.bottom"].push_back(n[a]);
  }
  HexGroup g("hex", std::make_shared<CrushableFoam>(par), settings);
  g.AddElement(m.nodes, n);
  m.hex.push_back(std::move(g));
  return m;
}

double LabelSum(const Model& m, const std::vector<double>& reactions, int label) {
  double s = 0.0;
  for (std::size_t k = 0; k < m.constraints.size(); ++k)
    if (m.constraints[k].label == label) s += reactions[k];
  return s;
}

struct Uniaxial {
  double worst_dynamic = 0.0, worst_element = 0.0, worst_lateral = 0.0;
  double estimate = 0.0;  // the strain-integration estimate carried to the stress
  bool completed = false;
  double wall = 0.0;
};

Uniaxial RunUniaxial(const CrushableFoamParameters& par, HexIntegration integ) {
  HexSettings hs;
  hs.integration = integ;
  hs.bulk_linear = hs.bulk_quadratic = 0.0;
  Model m = OneHexModel(par, hs);
  const double strain = 0.8, T = 5e-3, area = kH * kH;
  m.Fix("hex.bottom", 2);
  m.Fix("hex.x0", 0);
  m.Fix("hex.y0", 1);
  const int top = m.Prescribe("hex.top", 2, -strain * kH, {AmplitudeShape::kSmoothStep, 0.0, T});
  m.AssembleMass();
  double top_mass = 0.0;
  for (int n : m.NodeSet("hex.top")) top_mass += m.nodes.mass[n];
  const int top_node = m.NodeSet("hex.top").front();
  const std::vector<int> x1 = m.NodeSet("hex.x1"), y1 = m.NodeSet("hex.y1");
  ExplicitSettings es;
  es.duration = T;
  es.output_interval = 1e-300;  // every step
  PreparedRun run = PrepareRun(std::move(m), {}, es);
  const HexGroup& g = run.model.hex[0];
  Uniaxial out;
  int next = 1;
  double strain_error = 0.0, h_prev = kH;
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo& i) {
    const Nodes& nd = run.model.nodes;
    const double uz = -nd.u[2][top_node], e = uz / kH;
    const double h_now = kH - uz, x = (h_now - h_prev) / (0.5 * (h_now + h_prev));
    strain_error += std::abs(x * x * x) / 12.0;
    h_prev = h_now;
    if (uz > 0.0) {
      for (int n : x1) out.worst_lateral = std::max(out.worst_lateral, std::abs(nd.u[0][n]) / uz);
      for (int n : y1) out.worst_lateral = std::max(out.worst_lateral, std::abs(nd.u[1][n]) / uz);
    }
    if (!(next <= 8 && e >= 0.1 * next * (1.0 - 1e-12))) return;
    const double s = -LabelSum(run.model, *i.reactions, top) / area;
    const double o = oracles::FoamUniaxialStress(par, e);
    const double xi = std::min(1.0, i.time / T);
    const double a2 = (60.0 * xi - 180.0 * xi * xi + 120.0 * xi * xi * xi) / (T * T);
    const double inertia = top_mass * strain * kH * a2 / area;
    out.worst_dynamic = std::max(out.worst_dynamic, std::abs(s / (o + inertia) - 1.0));
    out.worst_element = std::max(out.worst_element, std::abs(-g.stress(0)[2] / o - 1.0));
    const double eps = -std::log(1.0 - e), de = 1e-6;
    const double slope = (oracles::FoamUniaxialStress(par, 1.0 - std::exp(-(eps + de))) -
                          oracles::FoamUniaxialStress(par, 1.0 - std::exp(-(eps - de)))) /
                         (2.0 * de);
    out.estimate = std::max(out.estimate, slope * strain_error / o);
    ++next;
  });
  Stopwatch w;
  const RunResult r = solver.Run();
  out.wall = w.Seconds();
  out.completed = r.status == RunStatus::kCompleted && next == 9;
  return out;
}

void UniaxialRows(const CrushableFoamParameters& par, const char* foam, HexIntegration integ,
                  std::vector<CheckRow>& rows) {
  const Uniaxial a = RunUniaxial(par, integ);
  const double estimate = a.estimate + 1e-12;
  std::fprintf(stderr,
               "  %s %s 1 elem: max |s/oracle-1| reaction (with the top's m a) %.3g, element "
               "%.3g; estimate %.3g; lateral %.3g\n",
               foam, Label(integ), a.worst_dynamic, a.worst_element, a.estimate, a.worst_lateral);
  char q[160];
  std::snprintf(q, sizeof q,
                "%s %s 1 elem: max |s/(oracle + top m a/h^2)-1| e=0.1..0.8, reaction/h^2", foam,
                Label(integ));
  rows.push_back(
      MakeEstimatedRow(kName, q, 0.0, a.completed ? a.worst_dynamic : NAN, estimate, a.wall, 1.0));
  std::snprintf(q, sizeof q, "%s %s 1 elem: max |s/oracle-1| e=0.1..0.8, element -sigma_zz", foam,
                Label(integ));
  rows.push_back(
      MakeEstimatedRow(kName, q, 0.0, a.completed ? a.worst_element : NAN, estimate, 0.0, 1.0));
  std::snprintf(q, sizeof q, "%s %s 1 elem: max |u_x|,|u_y| free faces / |u_z top|", foam,
                Label(integ));
  rows.push_back(MakeEstimatedRow(kName, q, 0.0, a.completed ? a.worst_lateral : NAN,
                                  RoundoffEstimate(8.0), 0.0, 1.0));
}

void HydrostaticRows(const CrushableFoamParameters& par, HexIntegration integ,
                     std::vector<CheckRow>& rows) {
  const CrushableFoam mat(par);
  for (int tension = 0; tension < 2; ++tension) {
    HexSettings hs;
    hs.integration = integ;
    Model m = OneHexModel(par, hs);
    const double sign = tension ? 1.0 : -1.0, strain = tension ? 0.01 : 0.02, T = 10e-3;
    const Amplitude amp{AmplitudeShape::kSmoothStep, 0.0, T};
    m.Fix("hex.x0", 0);
    m.Fix("hex.y0", 1);
    m.Fix("hex.bottom", 2);
    m.Prescribe("hex.x1", 0, sign * strain * kH, amp);
    m.Prescribe("hex.y1", 1, sign * strain * kH, amp);
    m.Prescribe("hex.top", 2, sign * strain * kH, amp);
    m.AssembleMass();
    ExplicitSettings es;
    es.duration = T;
    es.output_interval = 1e-300;
    PreparedRun run = PrepareRun(std::move(m), {}, es);
    const HexGroup& g = run.model.hex[0];
    double p_first = NAN, worst_after = 0.0;
    bool yielded = false;
    ExplicitSolver solver(run.model, run.settings);
    solver.AddObserver([&](const StepInfo&) {
      // kFull: every point has the same state (a homogeneous field), so the mean is the point's.
      const double p = g.pressure(0), ev = g.state(0)[CrushableFoam::kEpsVolPl];
      const bool plastic = tension ? ev < 0.0 : ev > 0.0;
      if (plastic && !yielded) {
        yielded = true;
        p_first = p;
      } else if (plastic && tension) {
        worst_after = std::max(worst_after, std::abs(p + mat.pt()) / mat.pt());
      }
    });
    Stopwatch w;
    const RunResult r = solver.Run();
    const bool ok = r.status == RunStatus::kCompleted && yielded;
    const double reference = tension ? mat.pt() : mat.pc0();
    const double bound = 1e-12 * 0.5 * (mat.pc0() + mat.pt()) / reference + RoundoffEstimate(16.0);
    char q[160];
    if (!tension) {
      std::snprintf(q, sizeof q, "51WF %s hydrostatic compression: p at first eps_vol_pl>0 [MPa]",
                    Label(integ));
      rows.push_back(MakeBoundedErrorRow(kName, q, 1e-6 * mat.pc0(), ok ? 1e-6 * p_first : NAN,
                                         bound, w.Seconds()));
    } else {
      std::snprintf(q, sizeof q, "51WF %s hydrostatic tension: p at first eps_vol_pl<0 [MPa]",
                    Label(integ));
      rows.push_back(MakeBoundedErrorRow(kName, q, -1e-6 * mat.pt(), ok ? 1e-6 * p_first : NAN,
                                         bound, w.Seconds()));
      std::snprintf(q, sizeof q, "51WF %s hydrostatic tension: max |p+pt|/pt after yield",
                    Label(integ));
      rows.push_back(MakeBoundedErrorRow(kName, q, 0.0, ok ? worst_after : NAN, bound, 0.0, 1.0));
    }
  }
}

}  // namespace

std::vector<CheckRow> RunFoamHex() {
  std::vector<CheckRow> rows;
  const CrushableFoamParameters wf = LoadFoam("rohacell_51wf.toml");
  const CrushableFoamParameters rist = LoadFoam("rohacell_71rist.toml");
  for (HexIntegration integ : {HexIntegration::kReduced, HexIntegration::kFull}) {
    UniaxialRows(wf, "51WF", integ, rows);
    UniaxialRows(rist, "71RIST", integ, rows);
    HydrostaticRows(wf, integ, rows);
  }
  return rows;
}

}  // namespace stitchsim::cases
