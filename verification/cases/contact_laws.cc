// Verification case contact_laws: the contacts' own laws. First the penalty laws, each on a body
// resting on a rigid plane under gravity until it is at rest. At rest the plane carries the whole
// weight, so whatever the distribution over the nodes, sum_i k_n,i delta_i = M g (delta_i the
// node's penetration, the contact damping and friction vanishing with the velocity). Oracle: that
// statics, with k_n,i from the law each contact states (not from the code's own numbers):
//  - rigid contact of a truss chain, node variant (core/contact/rigid.h): k_n = penalty_factor
//    E A / L0, the same at every node; a 10-element chain lying on the plane;
//  - solid-node contact of the axisymmetric foam (core/contact/solid.h): k_n,i = penalty_factor
//    m_i omega_i^2, omega_i = 2 c_d / L_e of its element, c_d = sqrt((lambda + 2 G) / rho), L_e
//    the element's characteristic length; one 51 WF element on the axis standing on the plane.
// Estimate: how far the run is from rest, the largest change of sum k delta / (M g) over the
// last quarter of the run (the contact damping, and mass-proportional damping for the foam's
// undamped hourglass mode, make it decay exponentially), plus the round-off of the
// penetrations, eps r / delta for the chain (its nodes sit at y = r_f, delta ~ 1e-9 r_f).
// Then the friction of fibre-fibre contact: a fibre pulled along a fibre it is pressed onto,
// against mu sum F (FibreSlidingRow).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>

#include "core/contact/rigid_surface.h"
#include "core/contact/solid.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "io/material_reader.h"
#include "verification/cases/cases.h"
#include "verification/suite.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace {

constexpr char kName[] = "contact_laws";
constexpr double kG = 9.81;  // [m/s^2]

// Runs the model to its duration and returns sum k_i delta_i / (M g) at the end, with the
// largest change over the last quarter in *settling.
template <class Ratio>
double Settle(PreparedRun& run, Ratio ratio, double* settling, double* wall) {
  run.settings.output_interval = 1e-300;
  const double duration = run.settings.duration;
  std::vector<double> late;
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo& i) {
    if (i.time >= 0.75 * duration) late.push_back(ratio());
  });
  Stopwatch w;
  const RunResult r = solver.Run();
  *wall = w.Seconds();
  if (r.status != RunStatus::kCompleted || late.size() < 4) {
    std::fprintf(stderr, "  the run stopped: %s\n", r.message.c_str());
    return NAN;
  }
  const auto [lo, hi] = std::minmax_element(late.begin(), late.end());
  *settling = *hi - *lo;
  return late.back();
}

// A soft yarn for the chains here: E = 1 GPa, rho = 1000 kg/m^3, A = 1 mm^2.
TrussMaterial Yarn() {
  TrussMaterial m;
  m.youngs_modulus = 1e9;
  m.density = 1000.0;
  m.area = 1e-6;
  return m;
}

void ChainRow(std::vector<CheckRow>& rows) {
  SceneSpec s;
  s.name = "chain_on_plane";
  const TrussMaterial yarn = Yarn();
  const double rf = 0.5e-3, L = 0.1, f = 0.01;
  const int n = 10;
  s.chains.push_back({"yarn", {0.0, rf, 0.0}, {L, rf, 0.0}, {}, n, yarn, 0.0});
  RigidSpec plane;
  plane.name = "plane";
  s.rigids.push_back(plane);  // y = 0, normal +y
  ContactSpec c;
  c.chain = "yarn";
  c.rigid = "plane";
  c.variant = ContactSpec::Variant::kNode;
  c.fibre_radius = rf;
  c.penalty_factor = f;
  s.contacts.push_back(c);
  s.gravity = {0.0, -kG, 0.0};
  s.solver.duration = 15e-3;
  PreparedRun run = PrepareRun(s);
  const Model& m = run.model;
  const double kn = f * yarn.youngs_modulus * yarn.area / (L / n);
  double M = 0.0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) M += m.nodes.mass[i];
  double smallest = INFINITY;
  auto ratio = [&] {
    double sum = 0.0;
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
      const double delta = rf - (m.nodes.X[1][i] + m.nodes.u[1][i]);
      smallest = std::min(smallest, delta);
      sum += kn * delta;
    }
    return sum / (M * kG);
  };
  // The contact's own frequency sqrt(k_n / m) is 1e4 rad/s (omega dt = 0.09: at penalty_factor
  // 1 it would be 0.9 and the ledger's O((omega dt)^2) error would trip the energy guard); 0.2
  // of critical damping decays it by exp(-30) in 15 ms.
  double settling = NAN, wall = 0.0;
  const double got = Settle(run, ratio, &settling, &wall);
  const double round_off = 4.0 * 2.2e-16 * rf / smallest;
  std::fprintf(stderr, "  chain: sum k delta / M g = %.15g, settling %.3g, round-off %.3g\n", got,
               settling, round_off);
  rows.push_back(MakeEstimatedRow(kName,
                                  "chain on a plane, node contact: sum k_n delta_i / (M g), "
                                  "k_n = penalty_factor E A / L0",
                                  1.0, got, settling + round_off + 1e-14, wall));
}

void FoamRow(std::vector<CheckRow>& rows) {
  const CrushableFoamParameters par =
      ReadFoamMaterial(DataPath("foam/rohacell_51wf.toml")).parameters;
  Model m;
  AxisymMeshSpec spec;
  spec.name = "foam";
  spec.r_outer = 1e-3;
  spec.height = 1e-3;
  AddAxisymMesh(m, spec, std::make_shared<CrushableFoam>(par));
  m.AssembleMass();
  const double f = SolidNodeContact::Settings{}.penalty_factor;
  auto plane = std::make_shared<PlaneSurface>("plane", Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 1.0, 0.0},
                                              Vec3{0.0, 0.0, 0.0}, Amplitude{});
  m.rigids.push_back(plane);
  m.contributors.push_back(
      std::make_unique<SolidNodeContact>(m, "foam.bottom", plane, SolidNodeContact::Settings{}));
  m.gravity = {0.0, -kG, 0.0};
  const double E = par.youngs_modulus, nu = par.poisson_ratio, rho = par.density;
  const double cd = std::sqrt(E * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu)) / rho);
  const AxisymQuadGroup& g = m.axisym[0];
  const double omega = 2.0 * cd / g.CharacteristicLengthOf(m.nodes, 0);
  const std::vector<int> bottom = m.NodeSet("foam.bottom");
  double M = 0.0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) M += m.nodes.mass[i];
  // The hourglass mode has no damping of its own: mass-proportional damping at 1e5 / s takes
  // every mode down by exp(-30) in 0.6 ms.
  m.damping_alpha = 1e5;
  ExplicitSettings es;
  es.duration = 0.6e-3;
  PreparedRun run = PrepareRun(std::move(m), {}, es);
  const Nodes& nodes = run.model.nodes;
  auto ratio = [&] {
    double sum = 0.0;
    for (int i : bottom)
      sum += f * nodes.mass[i] * omega * omega * -(nodes.X[1][i] + nodes.u[1][i]);
    return sum / (M * kG);
  };
  double settling = NAN, wall = 0.0;
  const double got = Settle(run, ratio, &settling, &wall);
  std::fprintf(stderr, "  foam: sum k delta / M g = %.15g, settling %.3g\n", got, settling);
  rows.push_back(MakeEstimatedRow(kName,
                                  "51WF element on a plane, solid-node contact: sum k_n,i "
                                  "delta_i / (M g), k_n,i = f m_i (2 c_d / L_e)^2",
                                  1.0, got, settling + 1e-12, wall));
}

// Coulomb sliding of a fibre on a fibre: fibre b (20 elements, 20 mm) lies on fibre a (held,
// 40 mm), pressed onto it by a force F on every node, and is pulled along its length at
// v = 0.1 m/s by its start node. Once every node slides, the pull is mu sum F (the friction of
// fibre contact, core/contact/fibre.h, opposing the slip at every contact point) plus the drag
// alpha M v of the mass-proportional damping alpha that settles the start's waves (b's inertia
// is zero at a constant speed). The load comes on smoothly over 5 ms, the pull starts smoothly
// over the next 10 ms. The pull ripples as b's contact points pass a's nodes, once per element
// length, i.e. with the period L_e / v = 10 ms. Measured: the mean of the start node's x
// reaction over the last 10 ms (one ripple period, 2.5 mm after the start); estimate: its
// change from the period before (the approach to steady sliding) plus the ripple's amplitude
// over the window's sample count (the mean of a whole period up to one sample).
void FibreSlidingRow(std::vector<CheckRow>& rows) {
  constexpr double kAlpha = 300.0;  // mass-proportional damping [1/s]
  SceneSpec s;
  s.name = "fibre_on_fibre";
  const TrussMaterial yarn = Yarn();
  const double rf = 0.5e-3, mu = 0.3, F = 1e-3, v = 0.1, T = 0.05;
  s.chains.push_back({"a", {-10e-3, 0.0, 0.0}, {30e-3, 0.0, 0.0}, {}, 40, yarn, 0.0});
  s.chains.push_back({"b", {0.0, 2.0 * rf, 0.0}, {20e-3, 2.0 * rf, 0.0}, {}, 20, yarn, 0.0});
  s.boundaries.push_back({"a.all", {true, true, true}});
  s.boundaries.push_back({"b.all", {false, false, true}});
  // The load over 5 ms, then the pull's smooth start over 10 ms to v = 2 D / t_s = 0.1 m/s.
  s.prescribed.push_back(
      {"b.start", 0, 0.5 * v * 10e-3, {AmplitudeShape::kSpeedRamp, 5e-3, 15e-3}});
  LoadSpec load;
  load.node_set = "b.all";
  load.force = {0.0, -F, 0.0};
  load.amplitude = {AmplitudeShape::kSmoothStep, 0.0, 5e-3};
  s.loads.push_back(load);
  FibreContactSpec c;
  c.chains = {"a", "b"};
  c.fibre_radius = rf;
  c.friction = mu;
  s.fibre_contacts.push_back(c);
  s.damping_alpha = kAlpha;
  s.solver.duration = T;
  s.solver.output_interval = T / 4000.0;
  PreparedRun run = PrepareRun(s);
  const Model& m = run.model;
  std::vector<double> pulls;
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo& i) {
    if (i.time < 0.6 * T) return;  // two ripple periods
    double r = 0.0;
    for (std::size_t k = 0; k < m.constraints.size(); ++k)
      if (m.constraint_labels[m.constraints[k].label] == "b.start.x") r += (*i.reactions)[k];
    pulls.push_back(r);
  });
  Stopwatch w;
  const RunResult r = solver.Run();
  const double mass_b = yarn.density * yarn.area * 20e-3;
  const double expected = mu * F * 21.0 + kAlpha * mass_b * v;
  double mean = NAN, spread = NAN, ripple = NAN;
  if (r.status == RunStatus::kCompleted && pulls.size() > 10) {
    // Two windows of one ripple period each (the contact moving over one element of a).
    const std::size_t half = pulls.size() / 2;
    double before = 0.0;
    mean = 0.0;
    for (std::size_t k = 0; k < half; ++k) before += pulls[k];
    for (std::size_t k = half; k < pulls.size(); ++k) mean += pulls[k];
    before /= static_cast<double>(half);
    mean /= static_cast<double>(pulls.size() - half);
    const auto [lo, hi] = std::minmax_element(pulls.begin() + half, pulls.end());
    ripple = 0.5 * (*hi - *lo);
    spread = std::abs(mean - before) + ripple / static_cast<double>(pulls.size() - half);
  } else {
    std::fprintf(stderr, "  the run stopped (%s): %s\n", ToString(r.status), r.message.c_str());
  }
  std::fprintf(stderr,
               "  fibre on fibre: pull %.9g N (expected %.9g N), ripple %.3g N, estimate %.3g N, "
               "%ld steps\n",
               mean, expected, ripple, spread, r.steps);
  rows.push_back(MakeEstimatedRow(
      kName, "fibre sliding on a fibre: mean pull / (mu sum F + alpha M v), last 10 ms", 1.0,
      mean / expected, spread / expected + 1e-12, w.Seconds()));
}

}  // namespace

std::vector<CheckRow> RunContactLaws() {
  std::vector<CheckRow> rows;
  ChainRow(rows);
  FoamRow(rows);
  FibreSlidingRow(rows);
  return rows;
}

}  // namespace stitchsim::cases
