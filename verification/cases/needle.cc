// Verification case needle: a rigid needle pushed into a Rohacell 71 RIST disc (thesis Section
// 6.3; oracles in verification/oracles/needle.h: Eqs. 6.4-6.6, Section 6.3.2), rows that hold
// whatever the calibration of the foam. Built in code (no scene file). Run time about 2.5 s on
// one core: blunt 1200 elements x 10474 steps (0.5 s), cone 1500 x 29486 (1.9 s), 41-42 ns per
// element-step.
//
// SCENE, both needles. The foam of data/foam/rohacell_71rist.toml with its damage (eps_D = 1.1,
// G_f = 1 J/m^2, elements deleted at D = 1; inverted ones deleted too), an axisymmetric disc of
// radius 7.5 mm (5 needle radii; the thesis's 20 mm costs cells and no row depends on it), its
// outer cylindrical surface fixed (u_r = u_z = 0), its bottom supported (u_z = 0), u_r = 0 on the
// axis. Mesh (AddAxisymMesh) 30 elements radially, graded 4 towards the axis (0.115 mm there, 0.19
// mm at the needle's wall r = 1.5 mm, 10 elements under the face; 0.46 mm at the rim), graded
// towards the top (below). Contact on every foam node ("disc.all", so surfaces exposed by
// deletion are in contact), mu = 0.3, the contact's defaults otherwise. The needle (R = 1.5 mm)
// starts 60 um above the top and is driven down at the thesis's 5 m/s, started by kSpeedRamp
// over 20 us (the start covers 50 um: contact begins at full speed). Mass scaling x2 (150 kg/m^3,
// the row of Table 6.5 with the unscaled maximum force). Measured at x1, x2, x5 (blunt): crushing
// part 8.65, 8.52, 8.75 N, KE/IE over the second half 2.7, 2.8, 3.7 %, body nodes all sliding at
// 68, 87, 94 % of the plateau steps (below): x2 halves the cost of x1 and keeps KE/IE where x1
// has it. Penetration d: depth of the face (blunt) or of the sharp virtual apex (cone, as the
// oracle) below the top. Energy rates dE/dy: ledger differences over windows of 0.5 mm of d (3
// element layers: element deletion makes the rates saw-toothed layer by layer), centres every
// 0.05 mm; the per-step reaction scatters by 30 % (blunt) and 7 % (cone) about its mean, F_W over
// the windows by 4-5 %: the thesis's "less noise" of Eq. 6.7 (Figure 6.24) is this averaging.
//
// 1. BLUNT: a flat face with an edge fillet of 0.15 mm (R / 10); height 8 mm, 40 elements graded
//    2 (0.14 mm at the top, 0.28 mm at the bottom). Plateau d = 1..4 mm: the face is fully in
//    contact from d = 0.15 mm and the crushing rate settles by 0.4 mm; the body then wets >= 0.85
//    mm; the bottom starts to matter near d = 4.5 mm (the viscous rate rises there; Eq. 6.6's
//    push-out, with f_shear = 0.54 MPa, the pure-shear yield of the ellipse, starts at H - sigma_c
//    r / (2 f_shear) = 5.8 mm). Split over the plateau: F_W 11.75 N = friction 2.39 + crushing
//    8.52 + kinetic 0.06 + viscous 0.45 + artificial 0.34 N.
// 2. CONE: R = 1.5 mm, tip L = 6 mm (half-angle 14 degrees), the default apex sphere (0.05 mm)
//    and junction fillet (R); height 10 mm, 50 elements graded 1.5 (0.16 mm at the top, 0.24 mm at
//    the bottom). Window d = 6.5..9 mm: the whole tip is inside from d = L + 0.19 mm (the
//    fillet's tangent point), and at d = 9 mm the apex is 1 mm (4 elements) above the bottom.
//    Split: F_W 20.84 N = friction 11.46 (tip 10.2, body growing) + crushing 8.17 + kinetic 0.17
//    + viscous 0.22 + artificial 0.81 N (friction dominates, as in the thesis's Figure 6.25).
//
// ROWS (each for both needles unless said), and why each tolerance:
//  (a) Coulomb sliding on the body. The contact's forces are split node by node (SplitContact,
//      scenes/needle.h): the body nodes (nearest profile piece the body cylinder, normal exactly
//      radial) give N_body and their axial friction. At every step of the plateau at which every
//      body node slides (|f_t| = mu f_n, pulling the needle up): |friction / (mu N_body) - 1|, its
//      largest value: the return mapping puts |f_t| at mu f_n to round-off and the normal is
//      radial, so f_t is axial; what is left is round-off, about 2 u per node and sqrt(n) u
//      for each sum over the n body nodes; tolerance 3 (2 + 2 sqrt(n)) u with the largest n of
//      the plateau (3.7e-15 and 3.3e-15; measured 6.7e-16). Not asserted, printed: the share of
//      steps in full sliding (blunt 87 %, cone 100 %) and the plateau's mean ratio (0.967, 1.000).
//      The blunt wall sticks at times because each deletion under the face releases a 1.6 MPa
//      column (particle velocity 1.6 MPa / rho c = 13 m/s at x2, more than the needle's 5 m/s)
//      and the wall rings (68 % / 94 % full sliding at x1 / x5; 100 % without damage).
//      Note: the contact's own rigid_fy_friction is NOT mu N_body: it holds the axial friction of
//      every node, the blunt fillet's (0.72 N, 1.36 mu N_body in all) and the cone's tip (10.2 N).
//  (b) The energy split (Eq. 6.7, Figure 6.25): F_W = dE_W/dy, friction dE_FD/dy, crushing
//      dE_I/dy, and the kinetic, viscous, artificial and contact rates. Row: the largest
//      |F_W - their sum| / mean F_W over the windows, and |balance error| / largest energy at the
//      end; bounds of 3e-3 for both: the difference is the balance error's rate, and what the
//      ledger cannot hold is the removal of elements still under stress (deletion at D = 1
//      closes to about 0.3 % of the eroded energy, measured, not derived), with eroded <= E_I
//      <= E_W (eroded / E_I = 0.82 blunt, 0.87 cone). Measured 8e-4 and 5e-4 (blunt), 6e-5 and
//      5e-5 (cone).
//  (c) The reaction (the contact's force on the needle, y) against the energy-derived force:
//      its displacement average over the plateau (trapezoidal, step by step) against dE_W/dy
//      over the same steps: the contact books E_W as the trapezoid of exactly that force over
//      the needle's steps, so Eq. 6.7 holds exactly in the discrete sense, and the two differ
//      by round-off: sqrt(n) u for the window's trapezoid sum and for E_W, a sum over every step
//      since t = 0 whose difference loses W(b) / (W(b) - W(a)); tolerance 3 x that (7.2e-14 and
//      1.4e-13; measured 3.0e-15 and 9.7e-15).
//  (d) Quasi-static: KE / IE over the second half, below the thesis's 5 % (measured 2.8 %, 2.2 %).
//  (e) Cone only: the crushing part is constant while the whole tip is inside (Section 6.3.2):
//      dE_I / dd over the two halves of the window, |difference| / mean; a bound of 2 %: the oracle
//      predicts 0 (a steady, self-similar crushing zone; the hardening does not enter, every
//      slice being crushed along the same path); the mesh: crushing advances layer by layer
//      (0.2-0.24 mm) and the rate over 0.5 mm windows varies by +-2 % about its mean (measured),
//      which a half of 1.25 mm averages further; the elements grow by 11 % between the halves'
//      centres and a 1.5 x finer mesh (45 x 75) moves the crushing part by 0.5 % (8.17 -> 8.13 N),
//      so <= 0.2 %; the scatter is not an error estimate, so the row is a bound. Measured 0.53 %
//      (8.146 and 8.190 N).
// REPORTED, NOT ASSERTED: the blunt crushing part against Eq. 6.5, sigma_c pi r^2. The band the
// hardening table allows is sigma_c0 = 1.600 MPa (the virgin foam, where crushing starts; the
// plateau rises 0.1 % by eps_vol_pl = 0.3) to sigma_c(eps_D = 1.1) = 1.738 MPa (the most compacted
// foam under the face before deletion; in uniaxial compaction PEEQ = eps_vol_pl): 11.31-12.29 N.
// Measured 8.52 N = 0.753 sigma_c0 pi r^2 (at x1 0.765, and 0.739 on a 45 x 60 mesh): outside the
// band, and no tolerance we could justify covers it. Why: the oracle's crushed foam ends under
// the face compacted to no volume, so each unit of advance costs sigma_c per unit area; here it
// is deleted at the engineering strain e_D = 1 - exp(-1.1) = 0.667 and the face then crosses the
// residue for free, so the work per unit advance is pi r^2 int_0^e_D sigma de = 7.62 N (0.674);
// the measured value lies between, the excess being foam beyond the face crushed and sheared by
// the fillet (not separated here). The cone's crushing part, 8.17 N = 0.72 sigma_c pi R^2, shows
// the same. A fillet of 0.05 mm instead loses the body contact (x1: friction 0.13 N against 2.25 N:
// the wall is cut, not pushed aside), the mesh sensitivity of the thesis's Figure 6.22.
// WITHOUT DAMAGE (blunt, measured with this scene): no plateau. The crushed plug stays under the
// face, densifies and drags a growing column: crushing part 11.8 N at d = 0.2-0.7 mm (1.04
// sigma_c0 pi r^2: Eq. 6.5 holds before densification), then rising steadily to 22 N at 3.5-4 mm;
// body friction 1.1-1.5 N, every body node sliding at every step; the distorted elements at the
// face's edge cut the stable increment 14-fold (6e-9 s), 76625 steps, 3.9 s. So the rows above
// need the damage, as the thesis found.
// CSV: with STITCHSIM_VERIFY_OUT set, needle_blunt.csv and needle_cone.csv (penetration, the
// smoothed rates and the window-averaged reaction) are written there.
// The scene is built by scenes/needle.h, shared with the implicit twin of the
// blunt needle (verification/cases/implicit_needle.cc, on a coarser mesh).
#include "verification/oracles/needle.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/contact/needle_surface.h"
#include "core/contact/solid.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "io/material_reader.h"
#include "scenes/needle.h"
#include "verification/cases/cases.h"
#include "verification/needle_sim.h"
#include "verification/suite.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace {

using Vec = RigidSurface::Vec;

// The scene (scenes/needle.h, shared with the implicit twin).
using scenes::needle::kMu;
using scenes::needle::kRadius;
using scenes::needle::kSpeed;
using scenes::needle::kTipLength;
using scenes::needle::NeedleSetup;
using scenes::needle::SplitContact;

const char* const kName = "needle";
constexpr double kWindow = 0.5e-3;      // smoothing window of the energy rates [m]
constexpr double kStep = 0.05e-3;       // spacing of the smoothed rates' centres [m]
constexpr double kThesisWindow = 1e-3;  // smoothing window on the thesis's scene [m]

// One committed step.
struct Sample {
  double d = 0.0;                                // penetration [m]
  double W, FD, IE, KE, VD, AE, C, bal, eroded;  // ledger [J]
  double reaction = 0.0;                         // contact's rigid_fy [N]
  double friction_y = 0.0;                       // contact's rigid_fy_friction [N]
  SplitContact::Split split;
};

struct NeedleRun {
  std::vector<Sample> s;
  RunResult result;
  long elements = 0;
  int deleted = 0;
  double wall = 0.0;
  bool completed = false;
};

NeedleRun RunNeedle(const CrushableFoamParameters& foam, const NeedleSetup& c) {
  Model m;
  const SplitContact* split = nullptr;
  const scenes::needle::Scene scene = scenes::needle::Build(
      foam, c, kSpeed, m,
      [&split](const Model& model, const std::string& set,
               std::shared_ptr<const NeedleSurface> needle,
               const SolidNodeContact::Settings& cs) -> std::unique_ptr<ForceContributor> {
        auto contact = std::make_unique<SplitContact>(model, set, std::move(needle), cs);
        split = contact.get();
        return contact;
      });
  const SplitContact& sc = *split;
  ExplicitSettings es;
  es.duration = scene.duration;
  es.output_interval = 1e-300;  // every step
  // No mass scaling here: Build has scaled the foam's density already.
  PreparedRun run = PrepareRun(std::move(m), {}, es);
  NeedleRun out;
  out.elements = run.model.axisym[0].num_elements();
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo& i) {
    const EnergyLedger& L = *i.ledger;
    const std::vector<double> h = sc.HistoryValues();
    Sample s;
    s.d = scene.Penetration(i.time);
    s.W = L.external_work;
    s.FD = L.frictional;
    s.IE = L.internal;
    s.KE = L.kinetic;
    s.VD = L.viscous;
    s.AE = L.artificial;
    s.C = L.contact;
    s.bal = L.balance_error;
    s.eroded = L.eroded;
    s.reaction = h[2];
    s.friction_y = h[5];
    s.split = sc.split();
    out.s.push_back(s);
  });
  Stopwatch w;
  out.result = solver.Run();
  out.wall = w.Seconds();
  out.deleted = run.model.axisym[0].num_deleted();
  out.completed = out.result.status == RunStatus::kCompleted && out.s.size() > 2;
  return out;
}

// The energy rates dE/dy [N] over [a, b].
struct Rates {
  double W = 0, FD = 0, IE = 0, KE = 0, VD = 0, AE = 0, C = 0;
  double Others() const { return KE + VD + AE + C; }
  double Sum() const { return FD + IE + Others(); }
};

Rates RatesOver(const std::vector<Sample>& s, double a, double b) {
  Rates r;
  const double l = b - a;
  auto rate = [&](double Sample::*m) {
    return (scenes::needle::AtPenetration(s, b, [m](const Sample& x) { return x.*m; }) -
            scenes::needle::AtPenetration(s, a, [m](const Sample& x) { return x.*m; })) /
           l;
  };
  r.W = rate(&Sample::W);
  r.FD = rate(&Sample::FD);
  r.IE = rate(&Sample::IE);
  r.KE = rate(&Sample::KE);
  r.VD = rate(&Sample::VD);
  r.AE = rate(&Sample::AE);
  r.C = rate(&Sample::C);
  return r;
}

// What a plateau [a, b] gives.
struct Plateau {
  Rates mean;                                          // over [a, b]
  double split_error = 0.0;                            // max over windows |F_W - sum| / mean F_W
  double crush_min = INFINITY, crush_max = -INFINITY;  // windowed dE_I/dy [N]
  double fw_sd = 0.0;                                  // std of the windowed F_W over its mean
  double reaction_mean = 0.0;   // displacement average of the reaction (trapezoid) [N]
  double reaction_sd = 0.0;     // std of the per-step reaction over its mean
  double coulomb_error = 0.0;   // max |body friction / (mu N_body) - 1| over sliding steps
  int steps = 0, sliding = 0;   // steps in [a, b], those with every body node sliding
  double max_body_nodes = 0.0;  // the most body nodes in contact at a step of [a, b]
  double body_ratio = 0.0;      // sum body friction / sum mu N_body over all steps
  double contact_ratio = 0.0;   // sum contact's axial friction / sum mu N_body
  double tip_friction = 0.0;    // mean axial friction of the non-body nodes [N]
  double ke_ie = 0.0;           // max KE / IE over [a, b]
};

Plateau Analyse(const std::vector<Sample>& s, double a, double b) {
  Plateau p;
  p.mean = RatesOver(s, a, b);
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (double c = a + 0.5 * kWindow; c <= b - 0.5 * kWindow + 1e-12; c += kStep) {
    const Rates r = RatesOver(s, c - 0.5 * kWindow, c + 0.5 * kWindow);
    p.split_error = std::max(p.split_error, std::abs(r.W - r.Sum()) / p.mean.W);
    p.crush_min = std::min(p.crush_min, r.IE);
    p.crush_max = std::max(p.crush_max, r.IE);
    sum += r.W;
    sum2 += r.W * r.W;
    ++n;
  }
  p.fw_sd = std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n))) / (sum / n);
  double integral = 0.0, rs = 0.0, rs2 = 0.0, body = 0.0, contact = 0.0, mun = 0.0, tip = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Sample& x = s[k];
    if (x.d < a || x.d > b) continue;
    if (k > 0 && s[k - 1].d >= a)
      integral += 0.5 * (x.reaction + s[k - 1].reaction) * (x.d - s[k - 1].d);
    ++p.steps;
    rs += x.reaction;
    rs2 += x.reaction * x.reaction;
    body += x.split.body_friction_y;
    contact += x.friction_y;
    mun += kMu * x.split.body_normal;
    tip += x.split.tip_friction_y;
    p.ke_ie = std::max(p.ke_ie, x.IE > 0.0 ? x.KE / x.IE : 0.0);
    p.max_body_nodes = std::max(p.max_body_nodes, static_cast<double>(x.split.body_nodes));
    if (x.split.body_nodes > 0 && x.split.body_sliding == x.split.body_nodes) {
      ++p.sliding;
      p.coulomb_error = std::max(
          p.coulomb_error, std::abs(x.split.body_friction_y / (kMu * x.split.body_normal) - 1.0));
    }
  }
  // The first and last steps inside [a, b] bound the integral.
  double d0 = b, d1 = a;
  for (const Sample& x : s)
    if (x.d >= a && x.d <= b) {
      d0 = std::min(d0, x.d);
      d1 = std::max(d1, x.d);
    }
  p.reaction_mean = integral / (d1 - d0);
  const double rm = rs / p.steps;
  p.reaction_sd = std::sqrt(std::max(0.0, rs2 / p.steps - rm * rm)) / rm;
  p.body_ratio = body / mun;
  p.contact_ratio = contact / mun;
  p.tip_friction = tip / p.steps;
  return p;
}

// dE_W/dy over [d0, d1] from the ledger, the interval the reaction's integral covers.
double WorkRate(const std::vector<Sample>& s, double a, double b) {
  double d0 = b, d1 = a, w0 = 0.0, w1 = 0.0;
  for (const Sample& x : s) {
    if (x.d < a || x.d > b) continue;
    if (x.d < d0) {
      d0 = x.d;
      w0 = x.W;
    }
    if (x.d > d1) {
      d1 = x.d;
      w1 = x.W;
    }
  }
  return (w1 - w0) / (d1 - d0);
}

// The smoothed force curves, every kStep of penetration: d [mm], F_W, friction, crushing, the
// other rates, the reaction averaged over the same window [N].
void WriteCurves(const NeedleRun& r, const char* file) {
  if (!CaseOutputWanted() || !r.completed) return;
  std::string text =
      "penetration_mm,force_energy_n,friction_n,crushing_n,kinetic_n,viscous_n,artificial_n,"
      "contact_stored_n,reaction_n\n";
  char line[256];
  for (double c = 0.5 * kWindow; c + 0.5 * kWindow <= r.s.back().d; c += kStep) {
    const Rates x = RatesOver(r.s, c - 0.5 * kWindow, c + 0.5 * kWindow);
    double rs = 0.0;
    int n = 0;
    for (const Sample& y : r.s)
      if (std::abs(y.d - c) <= 0.5 * kWindow) {
        rs += y.reaction;
        ++n;
      }
    std::snprintf(line, sizeof line, "%.3f,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g\n", c * 1e3, x.W,
                  x.FD, x.IE, x.KE, x.VD, x.AE, x.C, n ? rs / n : 0.0);
    text += line;
  }
  WriteCaseFile(file, text);
}

void PrintRun(const char* label, const NeedleRun& r) {
  const double es = static_cast<double>(r.elements) * static_cast<double>(r.result.steps);
  std::fprintf(stderr,
               "  %s: %s, %ld elements (%d deleted), %ld steps, dt %.3g..%.3g s, %.2f s, "
               "%.1f ns per element-step, KE/IE second half %.4f, balance %.2e, at the end "
               "E_AE/E_I %.3f, eroded/E_I %.3f\n",
               label, ToString(r.result.status), r.elements, r.deleted, r.result.steps,
               r.result.dt_min, r.result.dt_max, r.wall, 1e9 * r.wall / es,
               r.result.kinetic_over_internal_late, r.result.ledger.relative_error(),
               r.result.ledger.artificial / r.result.ledger.internal,
               r.result.ledger.eroded / r.result.ledger.internal);
  if (!r.result.message.empty())
    std::fprintf(stderr, "  %s: %s\n", label, r.result.message.c_str());
}

void PrintSplit(const char* label, const Plateau& p, double a, double b) {
  const Rates& m = p.mean;
  std::fprintf(stderr,
               "  %s d=%.1f..%.1f mm: F_W %.3f N = friction %.3f + crushing %.3f + kinetic %.3f + "
               "viscous %.3f + artificial %.3f + contact %.3f; reaction %.3f N (per-step sd %.0f "
               "%%, F_W over %.1f mm windows sd %.1f %%)\n",
               label, a * 1e3, b * 1e3, m.W, m.FD, m.IE, m.KE, m.VD, m.AE, m.C, p.reaction_mean,
               100.0 * p.reaction_sd, kWindow * 1e3, 100.0 * p.fw_sd);
  std::fprintf(
      stderr,
      "  %s: body nodes all sliding at %.1f %% of the steps; sum body friction / mu N_body "
      "%.4f; contact's axial friction / mu N_body %.4f (tip/face/fillet part %.3f N); "
      "windowed crushing %.3f..%.3f N; max KE/IE %.4f\n",
      label, 100.0 * p.sliding / std::max(1, p.steps), p.body_ratio, p.contact_ratio,
      p.tip_friction, p.crush_min, p.crush_max, p.ke_ie);
}

// Rows common to both needles over the plateau [a, b].
void CommonRows(const std::string& who, const NeedleRun& r, const Plateau& p, double a, double b,
                double wall, std::vector<CheckRow>& rows) {
  const bool ok = r.completed;
  char q[160];
  std::snprintf(q, sizeof q, "%s: body friction/(mu N_body)-1, steps with all body nodes sliding",
                who.c_str());
  // Round-off: each node's |f_t| = mu f_n to about 2 u, and the sums over the body's n nodes
  // add sqrt(n) u each (2 + 2 sqrt(n)) u.
  const double coulomb_estimate = (2.0 + 2.0 * std::sqrt(p.max_body_nodes)) * 0.5 * DBL_EPSILON;
  rows.push_back(MakeEstimatedRow(kName, q, 0.0, ok && p.sliding > 0 ? p.coulomb_error : NAN,
                                  coulomb_estimate, wall, 1.0));
  std::snprintf(q, sizeof q, "%s: max |F_W - sum of ledger rates| / F_W, %.1f mm windows",
                who.c_str(), kWindow * 1e3);
  // The ledger's closure in a scene with contact and deletion has no derived estimate (the
  // energy_balance case derives it for an elastic string): bounds.
  rows.push_back(MakeBoundRow(kName, q, 0.0, ok ? p.split_error : NAN, 3e-3, 0.0,
                              "the ledger's rates against the needle's work rate with contact "
                              "and deletion: no derived estimate",
                              1.0));
  std::snprintf(q, sizeof q, "%s: |balance error| / largest energy at the end", who.c_str());
  rows.push_back(MakeBoundRow(kName, q, 0.0, ok ? r.result.ledger.relative_error() : NAN, 3e-3, 0.0,
                              "the ledger's balance with contact and deletion: no derived "
                              "estimate",
                              1.0));
  std::snprintf(q, sizeof q, "%s: mean reaction vs dE_W/dy, d=%.1f..%.1f mm [N]", who.c_str(),
                a * 1e3, b * 1e3);
  rows.push_back(MakeEstimatedRow(kName, q, WorkRate(r.s, a, b), ok ? p.reaction_mean : NAN,
                                  scenes::needle::ReactionRoundOff(r.s, a, b), 0.0));
  std::snprintf(q, sizeof q, "%s: KE/IE over the second half (thesis: 5 %%)", who.c_str());
  rows.push_back(MakeCriterionRow(kName, q, ok ? r.result.kinetic_over_internal_late : NAN, 0.05,
                                  "thesis Section 6.3: KE/IE below 5 % (quasi-static)", 0.0));
}

}  // namespace

std::vector<CheckRow> RunNeedle() {
  std::vector<CheckRow> rows;
  const FoamMaterialFile f = ReadFoamMaterial(DataPath("foam/rohacell_71rist.toml"));
  const CrushableFoamParameters& foam = f.parameters;
  const double area = M_PI * kRadius * kRadius;

  // 1. Blunt needle.
  const NeedleSetup blunt = scenes::needle::Blunt();
  const double ba = 1.0e-3, bb = 4.0e-3;
  const NeedleRun br = RunNeedle(foam, blunt);
  PrintRun("blunt", br);
  if (br.completed) {
    const Plateau p = Analyse(br.s, ba, bb);
    PrintSplit("blunt", p, ba, bb);
    CommonRows("blunt", br, p, ba, bb, br.wall, rows);
    // Reported, not asserted (see the header): the crushing part against Eq. 6.5, with
    // sigma_c0 and sigma_c(eps_D), and the shear strength of Eq. 6.6 taken as the pure-shear
    // yield of the ellipse (p = 0: q^2 = B^2 - alpha^2 p0^2, tau = q / sqrt 3).
    const double eps_d = foam.damage ? foam.damage->initiation_strain : 0.0;
    const double s0 = foam.hardening.sigma_c.front(), sd = foam.hardening.Evaluate(eps_d);
    const CrushableFoam material(foam);
    const double a = material.alpha(), pt = material.pt(), pc0 = material.pc0();
    const double p0 = 0.5 * (pc0 - pt), big_b = 0.5 * a * (pc0 + pt);
    oracles::BluntNeedleLaw law;
    law.radius = kRadius;
    law.thickness = blunt.mesh.height;
    law.friction = kMu;
    law.crush_strength = s0;
    law.shear_strength = std::sqrt((big_b * big_b - a * a * p0 * p0) / 3.0);
    double w = 0.0;  // integral of sigma_c de (engineering) up to deletion, uniaxial [Pa]
    for (int k = 0; k < 1000; ++k) {
      const double e = (k + 0.5) * eps_d / 1000;
      w += foam.hardening.Evaluate(e) * std::exp(-e) * eps_d / 1000;
    }
    const double face = law.Face(0.5 * (ba + bb));
    std::fprintf(stderr,
                 "  blunt: crushing part %.3f N = %.3f x Eq. 6.5 with sigma_c0 %.3f MPa (%.3f N); "
                 "with sigma_c(eps_D=%.2f) %.3f MPa %.3f N; deletion estimate pi r^2 int sigma "
                 "de to e_D %.3f N; Eq. 6.6 push-out from d = %.2f mm (f_shear %.3f MPa)\n",
                 p.mean.IE, p.mean.IE / face, s0 * 1e-6, face, eps_d, sd * 1e-6, sd * area,
                 w * area, law.PushOutDepth() * 1e3, law.shear_strength * 1e-6);
    WriteCurves(br, "needle_blunt.csv");
  } else {
    CommonRows("blunt", br, Plateau{}, ba, bb, br.wall, rows);
  }

  // 2. Sharp (cone) needle.
  NeedleSetup cone;
  cone.profile.tip = NeedleProfile::Tip::kCone;
  cone.profile.radius = kRadius;
  cone.profile.tip_length = kTipLength;
  cone.profile.length = 30e-3;
  cone.mesh = scenes::needle::Disc(10e-3, 50, 1.5);
  cone.d_end = 9.2e-3;
  const double ca = 6.5e-3, cb = 9.0e-3, cm = 0.5 * (ca + cb);
  const NeedleRun cr = RunNeedle(foam, cone);
  PrintRun("cone", cr);
  const Plateau p = cr.completed ? Analyse(cr.s, ca, cb) : Plateau{};
  if (cr.completed) PrintSplit("cone", p, ca, cb);
  const double h1 = cr.completed ? RatesOver(cr.s, ca, cm).IE : NAN;
  const double h2 = cr.completed ? RatesOver(cr.s, cm, cb).IE : NAN;
  oracles::SharpNeedleLaw sharp;
  sharp.radius = kRadius;
  sharp.tip_length = kTipLength;
  sharp.thickness = cone.mesh.height;
  sharp.friction = kMu;
  sharp.crush_strength = foam.hardening.sigma_c.front();
  std::fprintf(stderr,
               "  cone: crushing part %.4f N (d=%.2f..%.3f mm) and %.4f N (%.3f..%.2f mm); "
               "Section 6.3.2 with sigma_c0: %.3f N\n",
               h1, ca * 1e3, cm * 1e3, h2, cm * 1e3, cb * 1e3, sharp.Crushing(cm));
  rows.push_back(MakeBoundRow(kName,
                              "cone: crushing part, tip inside: |2nd half - 1st half| / mean", 0.0,
                              std::abs(h2 - h1) / (0.5 * (h1 + h2)), 0.02, cr.wall,
                              "a steady crushing force; the deletions' saw-tooth scatters the "
                              "0.5 mm windows by about 4 % (max - min), no estimate derived",
                              1.0));
  CommonRows("cone", cr, p, ca, cb, 0.0, rows);  // the run's time is on the crushing row
  WriteCurves(cr, "needle_cone.csv");

  // 3. The thesis's scene against the experiment and the thesis's simulation (informational).
  const NeedleSimulation scene(DataPath("scenes/needle_71rist.toml"), {kThesisWindow},
                               kThesisWindow);
  const NeedleSimResult t = scene.Run(scene.scene_parameters());
  std::fprintf(stderr,
               "  thesis scene: peak F_W %.2f N at d = %.2f mm (%ld steps, %d deleted, %.2f s)\n",
               t.peak_force, t.peak_d * 1e3, t.steps, t.deleted, t.wall_s);
  rows.push_back(MakeInfoRow(kName, "thesis scene: peak F_W [N] vs experiment (Fig. 6.18)", 60.3,
                             t.peak_force, t.wall_s));
  rows.push_back(MakeInfoRow(kName, "thesis scene: d at the peak [mm] vs experiment", 29.0,
                             t.peak_d * 1e3, 0.0));
  rows.push_back(MakeInfoRow(kName, "thesis scene: peak F_W [N] vs the thesis's simulation", 52.0,
                             t.peak_force, 0.0));
  return rows;
}

}  // namespace stitchsim::cases
