// Verification case denting: a long rigid cylinder, and then a taut yarn of the same radius,
// pressed into the flat top of a crushable-foam layer in plane strain, meshed in 8-node
// hexahedra, against the denting oracle of verification/oracles/denting.h (thesis Section
// 5.2.4, Figure 5.6: the yarn denting the foam under its tension). Rohacell 71 RIST
// (data/foam/rohacell_71rist.toml, nu = 0, plastic Poisson's ratio 0) without damage: under the
// cylinder each column crushes uniaxially at sigma_c, so the force per unit length is sigma_c
// times the contact width, F / L = sigma_c 2 sqrt(2 R d - d^2), less the columns at the
// contact's edges that are still elastic (the column model's edge, DentingElasticEdge).
//
// SCENE: a layer of height H = 2 mm bonded to a rigid base (its bottom fixed), the cylinder's
// axis along y, pushed down by d = 0.3 mm (strain 0.15, the plateau: sigma_c there is 5e-5 above
// sigma_c0) with a smooth step over 2 ms, frictionless, penalty_factor 10 (the nodes' sink is
// then about 1.5e-3 h, 0.1 % of d at most). Half of it: the symmetry plane x = 0, the layer to x_c
// + 1.5 H (the free surface beside the contact dips over about H / sqrt 6, a Pasternak estimate),
// one element thick in y with u_y = 0 everywhere (plane strain). One-point hexahedra with the
// default hourglass control, cubes of side h = 0.2, 0.1, 0.05 mm; the foam's density x 1000 (KE / W
// at the end 1e-5).
//
// THE QUANTITY is the work per unit length W = (E_W - E_contact - E_VD) / t x 2 (t the slab's
// thickness, both halves): the force law integrated over the depth, smooth in the mesh where
// the force itself jumps as each node enters the contact (up to 1.2 % at h = 0.05 mm, where
// about 280 nodes touch). The bulk viscosity's dissipation E_VD (0.3 to 1 % of W, a rate effect) is
// left out; the hourglass energy stays in (the one-point element's share of the work: 0.1 %
// here, and full 2 x 2 x 2 integration gives the same W within 0.01 % of it at h = 0.1 mm).
// Its oracle: the column model's work DentingColumnWork (sigma_c x the dent's area,
// DentingWorkPerLength, less the elastic edge, -7.5 % of it here).
//
// THE COLUMN MODEL'S OWN ERROR is the shear between the columns (it lets each column carry
// its own load; the continuum's neighbours drag each other), a term of the contact's edges
// whose share falls as the contact widens against H: W's limit h -> 0 over the column model,
// measured (h = 0.2, 0.1, 0.05 mm, mass x 100) at R = 5, 20, 80 mm (H / w = 0.59, 0.29,
// 0.14): +2.7 % (one point), +0.78 % (full integration), -0.00 % (full; one point, mass x
// 1000: +0.09 %): ratios 3.5 and >= 8 when H / w halves, at least first order in H / w. So the case
// runs R = 80 mm (w = 13.9 mm) for the row and R = 20 mm for that error: at order >= 1 in H / w the
// R = 80 mm share is at most the fall from R = 20 to 80, |g(20) - g(80)|, g = W_lim / W_column - 1
// (in the case: +0.886 % and +0.090 %, so 0.80 %; with the solver's sigma_c x 1.05 it reads
// 1.25 %). Assuming the measured order 2 would make it a third of that; the bound does not
// need it.
//
// MESH: W at each radius extrapolated h -> 0 with its observed order (in the case R = 80 mm:
// 1.13, R = 20 mm: 1.00; node contact resolves the contact's edge to O(h), so the expected order is
// 1, but not derived: R = 80 mm's rises to 1.32 over h = 0.1, 0.05, 0.025 mm (measured outside
// the case, 6 min), while its limit moves only from +0.090 % to +0.119 % of the column model,
// about the extrapolation's error bound below (2.7e-4). So R = 20 mm's order is kept within 0.9
// .. 1.1 as a regression bound and R = 80 mm's is reported). The extrapolation's error is bounded
// by the change to order 1. QUASI-STATIC: the R = 80 mm, h = 0.2 mm run pushed twice as slowly; the
// error is first order in 1 / T, so twice that change: 0.17 % (mass x 100 instead of x 1000,
// i.e. 3.2 times slower, raises W by 0.14 % at h = 0.2 mm, the same error).
//
// THE TAUT YARN: the same layer pressed by a straight yarn of the same radius R = 80 mm through
// the surface contact's surface pass (the foam's boundary nodes against the yarn's capsule; the
// yarn's nodes prescribed, the limit of infinite tension). On each mesh its W is the rigid
// cylinder's within run-to-run noise (h = 0.2, 0.1, 0.05 mm: -8e-5, +5.9e-4, -6.3e-4 relative;
// the two runs take different increments), which leaves its three meshes outside an asymptotic
// range (observed order 0.05). So it is extrapolated at the expected order 1, with the whole
// last step |W(0.05) - W(0.1)| as that extrapolation's error; its quasi-static error from its
// own push at half speed, and the column model's shear bound as above. Measured: 4.094787 N,
// -1.23e-3 of the column model, tolerance 3.88e-2 (3 x: mesh 2.9e-3, quasi-static 2.1e-3, shear
// 8.0e-3, relative); about 54 s more. The solver's sigma_c x 1.05 fails it: +4.79 % against
// 4.41 %.
//
// Rows: (oracle) R = 80 mm: W extrapolated h -> 0 against the column model, estimate the sum of
// the three errors above; (oracle) the taut yarn's W extrapolated at order 1 against the
// column model, likewise; (info) the taut yarn against the rigid cylinder at h = 0.05 mm, and
// its observed order; (bound) R = 20 mm's observed order; (info) R = 20 mm against the
// column model, R = 80 mm's observed order, and R = 80 mm, h =
// 0.05 mm against sigma_c times the dent's area (the plateau law integrated, which leaves the
// elastic edge out).
// Measured: the R = 80 mm limit 4.103508 N against the column model's 4.099819 N (+9.0e-4),
// tolerance 3.0e-2 (3 x: mesh 2.7e-4, quasi-static 1.7e-3, the shear bound 8.0e-3, relative).
// A factor 1.05 on the solver's sigma_c (the hardening table and pc0; the oracle's unchanged)
// fails it: +4.86 % against 4.20 %.
// Run time about 66 s on one core (each radius's three meshes 32 s, the slow push 1 s).
#include "verification/oracles/denting.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/solver/explicit_solver.h"
#include "io/material_reader.h"
#include "io/scene_reader.h"
#include "verification/cases/cases.h"
#include "verification/suite.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace {

constexpr char kName[] = "denting";
constexpr double kHeight = 2e-3;    // H [m]
constexpr double kDepth = 0.3e-3;   // d [m]
constexpr double kPushTime = 2e-3;  // [s]

// The indenter: the analytical rigid cylinder against the layer's top nodes, or a straight yarn
// of the same radius (its nodes prescribed: a taut yarn in the limit of infinite tension; one
// element across the slab, of density 1 kg/m^3 so that its kinetic energy, which the
// prescribed motion puts in and takes out again, stays far below W) against the layer's
// boundary through the surface contact's surface pass.
enum class Indenter { kRigid, kYarn };

// The scene of radius R [m] and element size h [m], pushed over push_time [s].
std::string DentScene(double radius, double h, double push_time, Indenter indenter) {
  const double xc = 0.5 * oracles::DentingWidth(radius, kDepth);
  const double width = std::ceil((xc + 1.5 * kHeight) / 1e-3) * 1e-3;
  const double axis = (kHeight + radius) * 1e3;  // [mm]
  char solid[700], body[1200];
  std::snprintf(solid, sizeof solid,
                "[scene]\nname = \"denting\"\n"
                "[[solid]]\nname = \"foam\"\nshape = \"block\"\norigin_mm = [0.0, 0.0, 0.0]\n"
                "size_mm = [%.17g, %.17g, %.17g]\nelements_x = %d\nelements_y = 1\n"
                "elements_z = %d\nmaterial_file = \"%s\"\ndamage = \"off\"\n",
                width * 1e3, h * 1e3, kHeight * 1e3, static_cast<int>(std::lround(width / h)),
                static_cast<int>(std::lround(kHeight / h)),
                DataPath("foam/rohacell_71rist.toml").c_str());
  if (indenter == Indenter::kRigid)
    std::snprintf(body, sizeof body,
                  "[[rigid]]\nname = \"cyl\"\nshape = \"cylinder\"\n"
                  "axis_start_mm = [0.0, -1.0, %.17g]\naxis_end_mm = [0.0, 1.0, %.17g]\n"
                  "radius_mm = %.17g\ndisplacement_mm = [0.0, 0.0, %.17g]\n"
                  "amplitude = \"smooth_step\"\nstart_s = 0.0\nend_s = %.17g\n"
                  "[[contact]]\nnode_set = \"foam.zmax\"\nrigid = \"cyl\"\nfriction = 0.0\n"
                  "penalty_factor = 10.0\n",
                  axis, axis, radius * 1e3, -kDepth * 1e3, push_time);
  else
    std::snprintf(body, sizeof body,
                  "[[chain]]\nname = \"yarn\"\nstart_mm = [0.0, -1.0, %.17g]\n"
                  "end_mm = [0.0, 1.0, %.17g]\nelements = 1\narea_mm2 = %.17g\n"
                  "youngs_modulus_gpa = 73.0\ndensity_kg_m3 = 1.0\n"
                  "[[surface_contact]]\nchains = [\"yarn\"]\nsolid = \"foam\"\n"
                  "yarn_radius_mm = %.17g\nfriction = 0.0\npenalty_factor = 10.0\n"
                  "passes = \"surface\"\nsamples_per_segment = 1\n"
                  "[[boundary]]\nnode_set = \"yarn.all\"\nfix = [\"x\", \"y\"]\n"
                  "[[prescribed]]\nnode_set = \"yarn.all\"\ndof = \"z\"\n"
                  "displacement_mm = %.17g\namplitude = \"smooth_step\"\nstart_s = 0.0\n"
                  "end_s = %.17g\n",
                  axis, axis, M_PI * radius * radius * 1e6, radius * 1e3, -kDepth * 1e3, push_time);
  char tail[400];
  std::snprintf(tail, sizeof tail,
                "[[boundary]]\nnode_set = \"foam.zmin\"\nfix = [\"x\", \"y\", \"z\"]\n"
                "[[boundary]]\nnode_set = \"foam.xmin\"\nfix = [\"x\"]\n"
                "[[boundary]]\nnode_set = \"foam.all\"\nfix = [\"y\"]\n"
                "[solver]\nduration_s = %.17g\nmass_scaling_factor = 1000.0\n",
                push_time);
  return std::string(solid) + body + tail;
}

struct DentRun {
  double work = NAN;  // W per unit length, both halves [N]
  double wall = 0.0;
};

DentRun RunDent(double radius, double h, double push_time, Indenter indenter) {
  PreparedRun run = PrepareRun(
      ParseScene(DentScene(radius, h, push_time, indenter), "denting (verification/cases)"));
  ExplicitSolver solver(run.model, run.settings);
  Stopwatch w;
  const RunResult r = solver.Run();
  DentRun out;
  out.wall = w.Seconds();
  if (r.status != RunStatus::kCompleted) return out;
  const EnergyLedger& e = r.ledger;
  out.work = 2.0 * (e.external_work - e.contact - e.viscous) / h;
  return out;
}

struct Sequence {
  double work[3] = {NAN, NAN, NAN};  // h = 0.2, 0.1, 0.05 mm [N]
  double order = NAN, limit = NAN, limit_order_1 = NAN;
  double wall = 0.0;
};

Sequence RunSequence(double radius, Indenter indenter) {
  Sequence s;
  const double hs[3] = {0.2e-3, 0.1e-3, 0.05e-3};
  for (int k = 0; k < 3; ++k) {
    const DentRun r = RunDent(radius, hs[k], kPushTime, indenter);
    s.work[k] = r.work;
    s.wall += r.wall;
  }
  const double* w = s.work;
  s.order = std::log2((w[0] - w[1]) / (w[1] - w[2]));
  s.limit = w[2] - (w[1] - w[2]) / (std::exp2(s.order) - 1.0);
  s.limit_order_1 = w[2] - (w[1] - w[2]);
  return s;
}

}  // namespace

std::vector<CheckRow> RunDenting() {
  std::vector<CheckRow> rows;
  const CrushableFoamParameters foam =
      ReadFoamMaterial(DataPath("foam/rohacell_71rist.toml")).parameters;
  const double sc = foam.hardening.sigma_c.front();
  const double nu = foam.poisson_ratio;
  const double m = foam.youngs_modulus * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu));
  const double radii[2] = {80e-3, 20e-3};
  Sequence seq[2];
  double column[2], g[2];
  for (int i = 0; i < 2; ++i) {
    seq[i] = RunSequence(radii[i], Indenter::kRigid);
    column[i] = oracles::DentingColumnWork(sc, m, kHeight, radii[i], kDepth);
    g[i] = seq[i].limit / column[i] - 1.0;
    std::fprintf(stderr,
                 "  R = %.0f mm: W %.6f %.6f %.6f N (h = 0.2, 0.1, 0.05 mm), observed order "
                 "%.3f, limit %.6f N (order 1: %.6f); column model %.6f N (sigma_c x area "
                 "%.6f): limit %+.3e of it (%.1f s)\n",
                 radii[i] * 1e3, seq[i].work[0], seq[i].work[1], seq[i].work[2], seq[i].order,
                 seq[i].limit, seq[i].limit_order_1, column[i],
                 oracles::DentingWorkPerLength(sc, radii[i], kDepth), g[i], seq[i].wall);
  }
  const DentRun slow = RunDent(radii[0], 0.2e-3, 2.0 * kPushTime, Indenter::kRigid);
  const Sequence yarn = RunSequence(radii[0], Indenter::kYarn);
  const DentRun yarn_slow = RunDent(radii[0], 0.2e-3, 2.0 * kPushTime, Indenter::kYarn);
  const double quasi_static = 2.0 * std::abs(slow.work - seq[0].work[0]);
  const double mesh = std::abs(seq[0].limit - seq[0].limit_order_1);
  const double shear = std::abs(g[1] - g[0]) * column[0];
  std::fprintf(stderr,
               "  R = 80 mm, h = 0.2 mm pushed over 4 ms: W %.6f N; errors: mesh %.2e N, "
               "quasi-static %.2e N, the column model's shear %.2e N\n",
               slow.work, mesh, quasi_static, shear);
  const double yarn_qs = 2.0 * std::abs(yarn_slow.work - yarn.work[0]);
  // The yarn's sequence is not in an asymptotic range (its W differs from the rigid cylinder's
  // on the same mesh by run-to-run noise of up to 6e-4): extrapolated at the expected order 1,
  // with the whole last step |W(0.05) - W(0.1)| as that extrapolation's error bound.
  const double yarn_mesh = std::abs(yarn.work[2] - yarn.work[1]);
  std::fprintf(stderr,
               "  taut yarn, R = 80 mm: W %.6f %.6f %.6f N, observed order %.3f, limit %.6f N "
               "(order 1: %.6f, %+.3e of the column model, %+.3e of the rigid cylinder's); "
               "pushed over 4 ms at h = 0.2 mm: W %.6f N; errors: mesh %.2e N, quasi-static "
               "%.2e N (%.1f s)\n",
               yarn.work[0], yarn.work[1], yarn.work[2], yarn.order, yarn.limit, yarn.limit_order_1,
               yarn.limit_order_1 / column[0] - 1.0,
               yarn.limit_order_1 / seq[0].limit_order_1 - 1.0, yarn_slow.work, yarn_mesh, yarn_qs,
               yarn.wall + yarn_slow.wall);
  const double wall = seq[0].wall + seq[1].wall + slow.wall;
  rows.push_back(MakeEstimatedRow(kName,
                                  "R = 80 mm, H = 2 mm, d = 0.3 mm: W extrapolated h -> 0 vs "
                                  "column model [N]",
                                  column[0], seq[0].limit,
                                  (mesh + quasi_static + shear) / column[0], wall));
  rows.push_back(MakeEstimatedRow(kName,
                                  "taut yarn R = 80 mm (surface pass): W extrapolated h -> 0 at "
                                  "order 1 vs column model [N]",
                                  column[0], yarn.limit_order_1,
                                  (yarn_mesh + yarn_qs + shear) / column[0],
                                  yarn.wall + yarn_slow.wall));
  rows.push_back(MakeInfoRow(kName,
                             "taut yarn R = 80 mm, h = 0.05 mm: W vs the rigid cylinder's on "
                             "the same mesh [N]",
                             seq[0].work[2], yarn.work[2], 0.0));
  rows.push_back(MakeInfoRow(kName,
                             "taut yarn R = 80 mm: observed order of W, h = 0.2, 0.1, 0.05 mm", 1.0,
                             yarn.order, 0.0));
  rows.push_back(MakeInfoRow(kName, "R = 20 mm: W extrapolated h -> 0 vs column model [N]",
                             column[1], seq[1].limit, 0.0));
  rows.push_back(MakeInfoRow(kName, "R = 80 mm: observed order of W, h = 0.2, 0.1, 0.05 mm", 1.0,
                             seq[0].order, 0.0));
  rows.push_back(MakeBoundRow(kName,
                              "R = 20 mm: observed order of W, h = 0.2, 0.1, 0.05 mm, "
                              "within 0.9 .. 1.1",
                              1.0, seq[1].order, 0.1, 0.0,
                              "a regression bound: the asymptotic order is not derived (R = 80 "
                              "mm's rises from 1.13 to 1.32 with h = 0.025 mm)"));
  rows.push_back(MakeInfoRow(kName,
                             "R = 80 mm, h = 0.05 mm: W vs sigma_c x the dent's area (no "
                             "elastic edge) [N]",
                             oracles::DentingWorkPerLength(sc, radii[0], kDepth), seq[0].work[2],
                             0.0));
  return rows;
}

}  // namespace stitchsim::cases
