// Foam nodes against a rigid needle (SolidNodeContact): a flat-ended needle pressing an elastic
// block (against the same mesh with the face nodes prescribed, and against Sneddon's rigid flat
// punch with the finite depth's first-order correction), force and energy books, Coulomb
// sliding of a needle in a tube pressed onto it, free nodes of deleted elements, the stable
// increment bound, bad input and a solid starting inside the needle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/contact/needle_surface.h"
#include "core/contact/solid.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/solid_material.h"
#include "core/solver/explicit_solver.h"

namespace stitchsim {
namespace {

using Vec = RigidSurface::Vec;

constexpr double kE = 75e6, kNu = 0.3, kRho = 52.0;  // the foam, linear elastic [Pa, -, kg/m^3]
constexpr double kR = 1.5e-3;                        // needle radius [m]

std::shared_ptr<const SolidMaterial> Foam() {
  return std::make_shared<LinearElastic>(kE, kNu, kRho);
}

// Dilatational wave speed [m/s].
double WaveSpeed() { return std::sqrt(kE * (1 - kNu) / ((1 + kNu) * (1 - 2 * kNu)) / kRho); }

// Lines from 0: n_uniform elements of size h, then sizes growing by `growth` up to `end` (the
// growing part scaled to land on it).
std::vector<double> Lines(double h, int n_uniform, double growth, double end) {
  std::vector<double> x{0.0};
  for (int i = 0; i < n_uniform; ++i) x.push_back((i + 1) * h);
  std::vector<double> grow;
  double sum = 0.0, size = h;
  while (x.back() + sum < end) {
    size *= growth;
    grow.push_back(size);
    sum += size;
  }
  const double scale = (end - x.back()) / sum, base = x.back();
  double acc = 0.0;
  for (double g : grow) x.push_back(base + (acc += g * scale));
  x.back() = end;
  return x;
}

// A tensor-product r-z mesh over the lines r (from 0) and z (ascending): node (i, j) = first +
// j r.size() + i; node sets "<name>.top", ".bottom", ".outer", ".axis", ".all"; u_r = 0 on the
// axis.
struct Block {
  int first = 0, nr = 0, nz = 0;
  int node(int i, int j) const { return first + j * nr + i; }
};

Block TensorMesh(Model& m, const std::string& name, const std::vector<double>& r,
                 const std::vector<double>& z, std::shared_ptr<const SolidMaterial> mat) {
  Block b{static_cast<int>(m.nodes.size()), static_cast<int>(r.size()), static_cast<int>(z.size())};
  for (double zj : z)
    for (double ri : r) m.nodes.Add(ri, zj, 0.0);
  AxisymQuadGroup g(name, std::move(mat));
  for (int j = 0; j + 1 < b.nz; ++j)
    for (int i = 0; i + 1 < b.nr; ++i)
      g.AddElement(m.nodes,
                   {b.node(i, j), b.node(i + 1, j), b.node(i + 1, j + 1), b.node(i, j + 1)});
  m.axisym.push_back(std::move(g));
  std::vector<int> top, bottom, outer, axis, all;
  for (int i = 0; i < b.nr; ++i) {
    top.push_back(b.node(i, b.nz - 1));
    bottom.push_back(b.node(i, 0));
  }
  for (int j = 0; j < b.nz; ++j) {
    outer.push_back(b.node(b.nr - 1, j));
    axis.push_back(b.node(0, j));
  }
  for (int k = 0; k < b.nr * b.nz; ++k) all.push_back(b.first + k);
  m.node_sets[name + ".top"] = top;
  m.node_sets[name + ".bottom"] = bottom;
  m.node_sets[name + ".outer"] = outer;
  m.node_sets[name + ".axis"] = axis;
  m.node_sets[name + ".all"] = all;
  const int label = static_cast<int>(m.constraint_labels.size());
  m.constraint_labels.push_back(name + ".axis.x");
  for (int n : axis) m.constraints.push_back({n, 0, false, 0.0, {}, 0.0, label});
  return b;
}

// Fixes (or prescribes u * a(t)) the dof of the nodes; returns the constraint label.
int Constrain(Model& m, const std::vector<int>& nodes, int dof, const std::string& label_name,
              bool prescribed = false, double u = 0.0, Amplitude a = {}) {
  const int label = static_cast<int>(m.constraint_labels.size());
  m.constraint_labels.push_back(label_name);
  for (int n : nodes) m.constraints.push_back({n, dof, prescribed, u, a, 0.0, label});
  return label;
}

double LabelSum(const Model& m, const StepInfo& info, int label) {
  double s = 0.0;
  for (std::size_t k = 0; k < m.constraints.size(); ++k)
    if (m.constraints[k].label == label) s += (*info.reactions)[k];
  return s;
}

NeedleProfile Blunt(double fillet, double tip_y, double length) {
  NeedleProfile p;
  p.tip = NeedleProfile::Tip::kBlunt;
  p.radius = kR;
  p.fillet = fillet;
  p.tip_y = tip_y;
  p.length = length;
  return p;
}

// A block of radius and height 10 a0 (a0 = 1.35 mm, the needle's flat face) on a rigid base,
// held radially at its rim; elements of a0 / 12 under and around the face (20 of them from the
// axis and from the top, then growing by 1.2), 1296 in all. The face's edge lies 1e-3 h beyond
// node 12 of the top, so the nodes r <= r_12 are under the face; the next node is h from it,
// where the fillet (the rest of R = 1.5 mm) has risen h^2 / (2 fillet) = 42 um, 4 times the
// indentation: it stays free.
struct Punch {
  double h = 0.1125e-3, depth = 13.5e-3, a0 = 0.0, fillet = 0.0;
  int edge = 12;
  double delta = 0.01e-3;  // indentation [m], 0.7 % of a0: linear
  double t_ramp = 0.0;     // smooth step [s]
  Model m;
  Block b;
  int bottom_label = -1;
  Punch() {
    const std::vector<double> r = Lines(h, 20, 1.2, depth), d = Lines(h, 20, 1.2, depth);
    std::vector<double> z;
    for (auto it = d.rbegin(); it != d.rend(); ++it) z.push_back(-*it);
    b = TensorMesh(m, "foam", r, z, Foam());
    a0 = r[edge] + 1e-3 * h;
    fillet = kR - a0;
    bottom_label = Constrain(m, m.NodeSet("foam.bottom"), 1, "foam.bottom.y");
    Constrain(m, m.NodeSet("foam.outer"), 0, "foam.outer.x");
    // Quasi-static: a smooth step over 10 periods of the lowest mode (omega_1 ~ pi c / 2 H),
    // mass-proportional damping alpha = omega_1 (half critical) and a hold of 30 % of the ramp:
    // doubling the ramp changes the force by < 1e-7.
    const double w1 = M_PI / 2 * WaveSpeed() / depth;
    t_ramp = 10 * 2 * M_PI / w1;
    m.damping_alpha = w1;
  }
};

TEST(SolidContact, AFlatEndedNeedleIndentsABlockAsTheRigidPunchOfTheSameMesh) {
  // (a) The face nodes prescribed, u_z = -delta (u_r free: frictionless): the discrete rigid
  // punch, stiffness K_a = F / delta.
  Punch a;
  std::vector<int> face;
  for (int i = 0; i <= a.edge; ++i) face.push_back(a.b.node(i, a.b.nz - 1));
  const int face_label =
      Constrain(a.m, face, 1, "face", true, -a.delta, {AmplitudeShape::kSmoothStep, 0.0, a.t_ramp});
  a.m.AssembleMass();
  ExplicitSettings es;
  es.duration = 1.3 * a.t_ramp;
  double f_a = 0.0;
  ExplicitSolver sa(a.m, es);
  sa.AddObserver([&](const StepInfo& i) {
    if (i.final) f_a = -LabelSum(a.m, i, face_label);
  });
  ASSERT_EQ(sa.Run().status, RunStatus::kCompleted);
  const double k_a = f_a / a.delta;

  // (b) The needle, frictionless, penalty_factor 1 (its compliance 2 % of the indentation).
  Punch p;
  const auto needle =
      std::make_shared<NeedleSurface>("punch", Blunt(p.fillet, 0.0, 10e-3), Vec{0.0, -p.delta, 0.0},
                                      Amplitude{AmplitudeShape::kSmoothStep, 0.0, p.t_ramp});
  SolidNodeContact::Settings cs;
  cs.penalty_factor = 1.0;
  p.m.contributors.push_back(std::make_unique<SolidNodeContact>(p.m, "foam.top", needle, cs));
  const auto& contact = static_cast<const SolidNodeContact&>(*p.m.contributors[0]);
  p.m.AssembleMass();
  double f_needle = 0.0, f_bottom = 0.0;
  ExplicitSolver sb(p.m, es);
  sb.AddObserver([&](const StepInfo& i) {
    if (!i.final) return;
    f_needle = contact.HistoryValues()[2];  // rigid_fy: the foam pushes the needle up
    f_bottom = LabelSum(p.m, i, p.bottom_label);
  });
  const RunResult r = sb.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_EQ(contact.HistoryValues()[4], p.edge + 1.0);  // the face's nodes, no more

  // The contact forces node by node, from the gaps: k_i <-g_i> along n = (0, -1, 0). The
  // foam's displacement under the face, weighted by them: w_F = sum f_i w_i / sum f_i.
  const std::vector<int>& top = p.m.NodeSet("foam.top");
  const Vec off = needle->Offset(es.duration);
  double sum_f = 0.0, sum_fw = 0.0, pen_min = 1.0, pen_max = 0.0;
  for (std::size_t j = 0; j < top.size(); ++j) {
    const int i = top[j];
    Vec n;
    const double g = needle->Distance(
        {p.m.nodes.Position(i, 0) - off[0], p.m.nodes.Position(i, 1) - off[1], 0.0}, &n);
    if (g >= 0.0) continue;
    const double f = -g * contact.normal_stiffness(static_cast<int>(j)) * -n[1];
    sum_f += f;
    sum_fw += f * -p.m.nodes.u[1][i];
    pen_min = std::min(pen_min, -g);
    pen_max = std::max(pen_max, -g);
  }
  const double w_f = sum_fw / sum_f;
  // The needle's axial force is the sum of the normal forces' axial components: they differ by
  // the contact damping only, c v_n at nodes at rest to 1e-9 after the hold.
  EXPECT_NEAR(f_needle, sum_f, 1e-9 * sum_f);
  // Equilibrium: the base carries the needle's force, less the inertia and the damping force
  // alpha M v of a block at rest to 1e-7 (measured 2e-9).
  EXPECT_NEAR(f_bottom, f_needle, 1e-6 * f_needle);
  // The contact against the prescribed punch, at the same foam displacement: with w_i = w_F +
  // e_i (the penalty's penetrations differ node to node by pen_max - pen_min), Cauchy-Schwarz
  // in the stiffness's inner product gives F <= K_a w_F, the deficit of second order,
  // <= ((pen_max - pen_min) / w_F)^2 (2e-4 here); the quasi-static residual adds < 1e-7.
  const double spread = (pen_max - pen_min) / w_f;
  EXPECT_LT(spread * spread, 1e-3);
  EXPECT_NEAR(f_needle / (k_a * w_f), 1.0, spread * spread + 1e-6);
  RecordProperty("contact_over_prescribed", std::to_string(f_needle / (k_a * w_f)));
  // Sneddon's rigid flat punch on a half-space, F = 2 E* a delta, E* = E / (1 - nu^2), stiffened
  // by the rigid base at depth H: to first order the base removes the half-space's settlement
  // at that depth under the axis, the Boussinesq u_z(H) = F (1 + nu) (3 - 2 nu) / (2 pi E H),
  // i.e. F = 2 E* a delta (1 + kappa a / H), kappa = (1 + nu)(3 - 2 nu) / (pi (1 - nu^2)) = 1.09
  // (a refinement study of the block, H = 10, 20, 40 a, gave 1.03, 1.02, 1.08 a / H: the
  // first-order term). Tolerance 2 %: the second-order term (kappa a / H)^2 = 1.2 %, the mesh
  // 0.4 % (h = a / 12 against a / 48: +0.38 %), the penalty's second-order deficit above.
  const double e_star = kE / (1 - kNu * kNu);
  const double kappa = (1 + kNu) * (3 - 2 * kNu) / (M_PI * (1 - kNu * kNu));
  const double sneddon = 2 * e_star * p.a0 * (1 + kappa * p.a0 / p.depth);
  EXPECT_NEAR(f_needle / w_f / sneddon, 1.0, 0.02);
  RecordProperty("over_sneddon_corrected", std::to_string(f_needle / w_f / sneddon));
  RecordProperty("over_sneddon_half_space", std::to_string(f_needle / w_f / (2 * e_star * p.a0)));
  // The needle's work (the contact's external work) is what the foam and the springs store,
  // F delta / 2 for a linear response, plus what the damping took (E_VD, 0.8 % of it here):
  // to 1e-3, the response being linear to O(delta / a0) = 0.7 % (measured 4e-4).
  EXPECT_NEAR(contact.ExternalWork(), 0.5 * f_needle * p.delta + r.ledger.viscous,
              1e-3 * contact.ExternalWork());
  EXPECT_NEAR(r.ledger.external_work, contact.ExternalWork(), 1e-15);
  // The ledger closes (measured 1e-10: a slow, damped, linear run).
  EXPECT_LT(r.ledger.relative_error(), 1e-6);
  EXPECT_GT(r.ledger.contact, 0.0);
}

// A foam tube (inner radius R + 20 um, wall 3 mm, height 6 mm, 12 x 24 elements of 0.25 mm)
// around the needle's body, its base held axially; its outer surface is pushed in by 50 um
// (smooth step over t_press), closing the gap and pressing the tube onto the needle; then the
// needle moves down at speed v (kSpeedRamp after t_press, start t_s), mu = 0.3.
struct Tube {
  double t_press = 0.0, t_s = 20e-6, v = 1.0;
  double t_end = 0.0;
  Model m;
  AxisymMesh mesh;
  int bottom_label = -1;
  std::shared_ptr<NeedleSurface> needle;
  explicit Tube(double r_inner = kR + 20e-6) {
    AxisymMeshSpec s;
    s.name = "tube";
    s.r_inner = r_inner;
    s.r_outer = kR + 3e-3;
    s.height = 6e-3;
    s.elements_r = 12;
    s.elements_z = 24;
    mesh = AddAxisymMesh(m, s, Foam());
    bottom_label = Constrain(m, m.NodeSet("tube.bottom"), 1, "tube.bottom.y");
    const double w1 = M_PI / 2 * WaveSpeed() / s.height;
    t_press = 10 * 2 * M_PI / w1;
    m.damping_alpha = w1;
    Constrain(m, m.NodeSet("tube.outer"), 0, "tube.outer.x", true, -50e-6,
              {AmplitudeShape::kSmoothStep, 0.0, t_press});
    t_end = t_press + t_s + 300e-6;  // 0.3 mm of steady sliding
    // The body covers the tube throughout: tip 3 mm below its base, body up to 17 mm.
    needle = std::make_shared<NeedleSurface>(
        "needle", Blunt(0.3e-3, -3e-3, 20e-3), Vec{0.0, -0.5 * v * t_s, 0.0},
        Amplitude{AmplitudeShape::kSpeedRamp, t_press, t_press + t_s});
  }
};

TEST(SolidContact, ANeedleSlidingInAPressedTubeCarriesMuTimesTheNormalForce) {
  Tube tube;
  SolidNodeContact::Settings cs;
  cs.friction = 0.3;
  tube.m.contributors.push_back(
      std::make_unique<SolidNodeContact>(tube.m, "tube.all", tube.needle, cs));
  const auto& contact = static_cast<const SolidNodeContact&>(*tube.m.contributors[0]);
  tube.m.AssembleMass();
  ExplicitSettings es;
  es.duration = tube.t_end;
  es.output_interval = 5e-6;
  const double t_steady = tube.t_end - 200e-6;  // after 0.1 mm of sliding
  double worst_ratio = 0.0, worst_sum = 0.0, worst_axial = 0.0, worst_support = 0.0;
  double fd0 = 0.0, y0 = 0.0, fric_mean = 0.0;
  int samples = 0, points = 0;
  ExplicitSolver solver(tube.m, es);
  solver.AddObserver([&](const StepInfo& i) {
    const std::vector<double> h = contact.HistoryValues();
    const double normal = h[0], fy = h[2], fric_y = h[5], fric_sum = h[6];
    if (i.time < t_steady) {
      fd0 = contact.DissipatedEnergy();
      y0 = tube.needle->Offset(i.time)[1];
      return;
    }
    // Full sliding: every node at the limit, |f_t| = mu f_n exactly (the return mapping), and
    // along the axis (the body's normal is radial): so the ratios are 1 to round-off, 1e-9.
    worst_ratio = std::max(worst_ratio, std::abs(fric_y / (0.3 * normal) - 1.0));
    worst_sum = std::max(worst_sum, std::abs(fric_sum / (0.3 * normal) - 1.0));
    worst_axial = std::max(worst_axial, std::abs(fy - fric_y) / std::abs(fy));
    // The tube is at rest while the needle slides: its base carries the friction, to the
    // inertia and damping of its small motions (the friction force varies as the nodes slide
    // over the needle's ~ nothing: measured 1e-4).
    worst_support = std::max(worst_support,
                             std::abs(LabelSum(tube.m, i, tube.bottom_label) - fy) / std::abs(fy));
    fric_mean += fric_y;
    ++samples;
    points = static_cast<int>(h[4]);
  });
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  ASSERT_GT(samples, 10);
  EXPECT_EQ(points, 25);  // the inner surface's nodes, and no other node of "tube.all"
  EXPECT_LT(worst_ratio, 1e-9);
  EXPECT_LT(worst_sum, 1e-9);
  EXPECT_LT(worst_axial, 1e-12);
  EXPECT_LT(worst_support, 1e-2);
  fric_mean /= samples;
  // The needle pulls the foam down (friction on the needle points up) ...
  EXPECT_GT(fric_mean, 0.0);
  // ... and the frictional dissipation over the steady stretch is the friction force times the
  // sliding distance (the tube at rest: its nodes' slip is the needle's motion), to the
  // variation of the force over the stretch (measured 1e-3) and the sampling of its mean.
  const double slide = y0 - tube.needle->Offset(tube.t_end)[1];
  EXPECT_NEAR(contact.DissipatedEnergy() - fd0, fric_mean * slide, 1e-2 * fric_mean * slide);
  // The ledger closes; the friction books most of the needle's work during sliding.
  EXPECT_LT(r.ledger.relative_error(), 1e-3);
  EXPECT_GT(r.ledger.frictional, 0.0);
  RecordProperty("balance", std::to_string(r.ledger.relative_error()));
  RecordProperty("support_vs_needle", std::to_string(worst_support));
}

// A material whose points have failed from the start: every element is deleted at the first
// update and its nodes are free masses.
class Gone final : public SolidMaterial {
 public:
  std::string name() const override { return "gone (test)"; }
  double density() const override { return kRho; }
  double bulk_modulus() const override { return elastic_.bulk_modulus(); }
  double shear_modulus() const override { return elastic_.shear_modulus(); }
  int num_state() const override { return 1; }
  void Update(int, const double*, const double*, double*, double*) const override {}
  bool Failed(const double*) const override { return true; }

 private:
  LinearElastic elastic_{kE, kNu, kRho};
};

TEST(SolidContact, FreeNodesOfDeletedElementsAreStillPushedAside) {
  Model m;
  AxisymMeshSpec s;
  s.r_outer = 2e-3;
  s.height = 1e-3;
  s.z_bottom = -1e-3;
  s.elements_r = 8;
  s.elements_z = 4;
  AddAxisymMesh(m, s, std::make_shared<Gone>());
  // The needle 50 um above, down by 0.55 mm over 1 ms (smooth step).
  const auto needle = std::make_shared<NeedleSurface>(
      "needle", Blunt(0.3e-3, 50e-6, 10e-3), Vec{0.0, -0.55e-3, 0.0},
      Amplitude{AmplitudeShape::kSmoothStep, 0.0, 1e-3});
  m.contributors.push_back(
      std::make_unique<SolidNodeContact>(m, "foam.all", needle, SolidNodeContact::Settings{}));
  const auto& contact = static_cast<const SolidNodeContact&>(*m.contributors[0]);
  m.AssembleMass();
  ExplicitSettings es;
  es.duration = 1e-3;
  ExplicitSolver solver(m, es);
  const RunResult r = solver.Run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_EQ(m.axisym[0].num_deleted(), m.axisym[0].num_elements());
  EXPECT_GT(contact.HistoryValues()[4], 0.0);
  // The top nodes under the face (r < 1.2 mm) were pushed ahead of it: none passed into the
  // needle by more than its penalty penetration (a few um at most).
  const Vec off = needle->Offset(es.duration);
  int pushed = 0;
  for (int i : m.NodeSet("foam.top")) {
    if (m.nodes.X[0][i] > 1.1e-3) continue;
    Vec n;
    const double d = needle->Distance(
        {m.nodes.Position(i, 0) - off[0], m.nodes.Position(i, 1) - off[1], 0.0}, &n);
    EXPECT_GT(d, -5e-6) << "node " << i;
    EXPECT_LT(m.nodes.u[1][i], -0.45e-3) << "node " << i;
    ++pushed;
  }
  EXPECT_EQ(pushed, 5);
  // The needle's work went into the nodes' motion, the springs and the contact damping. The
  // balance of impacts on penalty springs is off by up to (omega dt)^2 / 8 of the energy that
  // cycles through them: the springs' omega dt is 0.51 here (the increment is the contact's
  // bound, no element is left), so 3 % (measured 0.9 %).
  EXPECT_GT(r.ledger.external_work, 0.0);
  EXPECT_LT(r.ledger.relative_error(), 3e-2);
  RecordProperty("balance", std::to_string(r.ledger.relative_error()));
}

TEST(SolidContact, TheStableIncrementIsTheElementsBoundOverSqrtOnePlusF) {
  for (const double f : {0.1, 1.0}) {
    Tube tube;
    SolidNodeContact::Settings cs;
    cs.friction = 0.3;
    cs.penalty_factor = f;
    tube.m.contributors.push_back(
        std::make_unique<SolidNodeContact>(tube.m, "tube.all", tube.needle, cs));
    const auto& contact = static_cast<const SolidNodeContact&>(*tube.m.contributors[0]);
    tube.m.AssembleMass();
    const AxisymQuadGroup& g = tube.m.axisym[0];
    // Every element is adjacent to a node of "tube.all": the bound of the whole group.
    const double dt_solid = g.ComputeStableIncrement(tube.m.nodes).dt;
    const double ze = 0.2 * std::sqrt(f / (1 + f));
    const double expected = dt_solid * (std::sqrt(1 + ze * ze) - ze) / std::sqrt(1 + f);
    EXPECT_NEAR(contact.StableIncrement(tube.m), expected, 1e-14 * expected);
    if (f == 0.1) {
      EXPECT_GT(contact.StableIncrement(tube.m), 0.89 * dt_solid);  // 0.898
    }
    // The stiffnesses: k_i = f m_i omega_i^2 with omega_i the largest 2 c / L_e about node i
    // (after the first AddForces).
    tube.m.contributors[0]->AddForces(0.0, tube.m);
    const int j = 5, node = contact.nodes()[j];
    EXPECT_NEAR(contact.normal_stiffness(j),
                f * tube.m.nodes.mass[node] * std::pow(contact.reference_omega(j), 2),
                1e-12 * contact.normal_stiffness(j));
    // Run at the bound itself (safety factor 1): pressed, sliding with friction, every inner
    // node in contact, stable, the ledger closed as at the default 0.9.
    ExplicitSettings es;
    es.duration = tube.t_end;
    es.safety_factor = 1.0;
    ExplicitSolver solver(tube.m, es);
    const RunResult r = solver.Run();
    ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
    EXPECT_EQ(r.critical_element, contact.name());
    EXPECT_LT(r.ledger.relative_error(), 1e-3);
    EXPECT_EQ(contact.HistoryValues()[4], 25.0);
  }
}

void ExpectError(const Model& m, const std::string& set, SolidNodeContact::Settings s,
                 std::shared_ptr<const RigidSurface> surface, const std::string& part) {
  try {
    SolidNodeContact c(m, set, surface, s);
    FAIL() << "no error for " << part;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(SolidContact, BadSettingsAreRefusedNamingTheValueAndWhatIsAllowed) {
  Tube tube;
  tube.m.node_sets["lone"] = {tube.m.nodes.Add(0.0, 10.0, 0.0)};
  using S = SolidNodeContact::Settings;
  const auto n = tube.needle;
  ExpectError(tube.m, "tube.all", S{-0.1}, n, "friction = -0.1, must be >= 0");
  ExpectError(tube.m, "tube.all", S{0.3, 0.0}, n, "penalty_factor = 0, must be > 0");
  ExpectError(tube.m, "tube.all", S{0.3, 0.1, -1.0}, n, "stick_factor = -1, must be > 0");
  ExpectError(tube.m, "tube.all", S{0.3, 0.1, 1.0, 1.0}, n, "damping_ratio = 1, must be in [0, 1)");
  ExpectError(tube.m, "tube.all", S{0.3, 0.1, 1.0, 0.2, -1.0}, n,
              "overlap_tolerance = -1, must be >= 0");
  ExpectError(tube.m, "tube.nope", S{}, n, "tube.nope");
  ExpectError(tube.m, "lone", S{}, n, "belongs to no solid element");
  ExpectError(tube.m, "tube.all", S{}, nullptr, "no rigid surface");
  EXPECT_NO_THROW(SolidNodeContact(tube.m, "tube.all", n, S{}));
}

TEST(SolidContact, ASolidStartingInsideTheNeedleIsRefusedWithTheNodeAndDepth) {
  // The tube's bore 0.1 mm smaller than the needle: its inner nodes start 0.1 mm inside, 40 %
  // of their element size (0.254 mm), far beyond 1 %.
  Tube inside(kR - 0.1e-3);
  try {
    SolidNodeContact c(inside.m, "tube.all", inside.needle, {});
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("contact tube.all-needle: node 0 at (1.4, 0, 0) mm starts 0.1 mm inside "
                       "the surface (more than 1 % of its element size 0.2541 mm)"),
              std::string::npos)
        << msg;
  }
  // 1 um inside (0.4 % of the element) is accepted: meshing round-off, not an overlap.
  Tube touching(kR - 1e-6);
  EXPECT_NO_THROW(SolidNodeContact(touching.m, "tube.all", touching.needle, {}));
}

}  // namespace
}  // namespace stitchsim
