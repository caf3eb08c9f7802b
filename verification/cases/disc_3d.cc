// Verification case disc_3d: "model only what a scene needs" checked the other way round. The
// same elastic disc compressed between clamped plates, once as the axisymmetric model (CAX4R-like
// quads, core/elements/axisymmetric/) and once as a quarter of the cylinder in 8-node
// hexahedra (C3D8R-like, core/elements/hex/; the butterfly O-grid of `shape =
// "quarter_cylinder"`, symmetry planes x = 0 and y = 0): four times the quarter's reaction
// against the axisymmetric one.
//
// The disc: radius R = 10 mm, height H = 10 mm, E = 75 MPa and rho = 52 kg/m^3 (Rohacell 51
// WF's) with nu = 0.3 (so that the clamped faces' lateral restraint matters), linear elastic:
// the two element families are compared, not the foam; bottom clamped, top clamped and pushed down
// 0.1 mm (1 %) by a smooth step over 2 ms (240 axial transit times), the reaction read 0.2 ms after
// the step. Both models run the same dynamic problem, so its small quasi-static error is common to
// both and drops out of the comparison; what remains are the two meshes' errors. The meshes:
// axisymmetric n x n quads (n = 12, 24); the quarter with k elements around its arc, k / 2 across
// the ring and k layers (k = 6, 8, 12: the full section is the inscribed 4k-gon). Rows:
//  - ORACLE: 4 F_quarter(k = 12) against F_axisym(n = 24). Estimate: the hexahedral mesh's error
//    by Richardson from k = 8 and 12 at order 2, |F_12 - F_8| / (1.5^2 - 1), plus the
//    axisymmetric reference's own, |F_24 - F_12| / 3 (it is converged to ~3e-5: n = 48 gives
//    265.970 N against 265.976 N at n = 24).
//  - CRITERION: the observed order of the quarter's error (against the reference) on the last
//    pair, k = 8 -> 12, within 1.8 .. 2.2 (measured from three meshes; kOrderBand).
//  - CRITERION: its error constant against an estimate independent of the runs: the section is the
//    inscribed 4k-gon, whose area falls short of the circle's by 1 - (4k / 2 pi) sin(2 pi / 4k)
//    ~ (2 pi / 4k)^2 / 6 (2.9e-3 at k = 12); if the reaction follows the area, the quarter's
//    error is that deficit. Measured 0.84-0.91 of it (the rest is the elements' own error,
//    opposite in sign): within the factor 2 of kOrderBand.
// Run time about 15 s on one core (the k = 12 quarter is 1296 hexahedra, 10^4 increments).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/solver/explicit_solver.h"
#include "io/scene_reader.h"
#include "verification/cases/cases.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace {

constexpr char kName[] = "disc_3d";
constexpr char kMaterial[] =
    "youngs_modulus_mpa = 75.0\npoisson_ratio = 0.3\ndensity_kg_m3 = 52.0\n";
constexpr char kLoading[] =
    "amplitude = \"smooth_step\"\nstart_s = 0.0\nend_s = 2.0e-3\n"
    "[solver]\nduration_s = 2.2e-3\n";

std::string AxisymScene(int n) {
  char b[512];
  std::snprintf(b, sizeof b,
                "[scene]\nname = \"disc_axisym\"\n"
                "[[axisym_solid]]\nname = \"disc\"\nr_outer_mm = 10.0\nheight_mm = 10.0\n"
                "elements_r = %d\nelements_z = %d\n",
                n, n);
  return std::string(b) + kMaterial +
         "[[boundary]]\nnode_set = \"disc.bottom\"\nfix = [\"x\", \"y\"]\n"
         "[[boundary]]\nnode_set = \"disc.top\"\nfix = [\"x\"]\n"
         "[[prescribed]]\nnode_set = \"disc.top\"\ndof = \"y\"\ndisplacement_mm = -0.1\n" +
         kLoading;
}

std::string QuarterScene(int k) {
  char b[512];
  std::snprintf(b, sizeof b,
                "[scene]\nname = \"disc_quarter\"\n"
                "[[solid]]\nname = \"disc\"\nshape = \"quarter_cylinder\"\nradius_mm = 10.0\n"
                "height_mm = 10.0\nelements_around = %d\nelements_radial = %d\n"
                "elements_z = %d\n",
                k, k / 2, k);
  return std::string(b) + kMaterial +
         "[[boundary]]\nnode_set = \"disc.xmin\"\nfix = [\"x\"]\n"
         "[[boundary]]\nnode_set = \"disc.ymin\"\nfix = [\"y\"]\n"
         "[[boundary]]\nnode_set = \"disc.zmin\"\nfix = [\"x\", \"y\", \"z\"]\n"
         "[[boundary]]\nnode_set = \"disc.zmax\"\nfix = [\"x\", \"y\"]\n"
         "[[prescribed]]\nnode_set = \"disc.zmax\"\ndof = \"z\"\ndisplacement_mm = -0.1\n" +
         kLoading;
}

struct DiscRun {
  double force = NAN;  // the pushed face's reaction at the end, compressive positive [N]
  double wall = 0.0;
};

// Runs the scene and returns minus the reaction of constraint label `label` at the last step.
DiscRun RunDisc(const std::string& text, const std::string& label) {
  PreparedRun run = PrepareRun(ParseScene(text, std::string(kName) + " (verification/cases)"));
  int id = -1;
  for (std::size_t k = 0; k < run.model.constraint_labels.size(); ++k)
    if (run.model.constraint_labels[k] == label) id = static_cast<int>(k);
  DiscRun out;
  if (id < 0) return out;
  double sum = NAN;
  ExplicitSolver solver(run.model, run.settings);
  solver.AddObserver([&](const StepInfo& i) {
    sum = 0.0;
    for (std::size_t c = 0; c < run.model.constraints.size(); ++c)
      if (run.model.constraints[c].label == id) sum += (*i.reactions)[c];
  });
  Stopwatch w;
  const RunResult r = solver.Run();
  out.wall = w.Seconds();
  if (r.status == RunStatus::kCompleted) out.force = -sum;
  return out;
}

// The relative area deficit of the regular n-gon inscribed in a circle.
double PolygonDeficit(int n) { return 1.0 - n / (2.0 * M_PI) * std::sin(2.0 * M_PI / n); }

}  // namespace

std::vector<CheckRow> RunDisc3d() {
  std::vector<CheckRow> rows;
  const DiscRun a12 = RunDisc(AxisymScene(12), "disc.top.y");
  const DiscRun a24 = RunDisc(AxisymScene(24), "disc.top.y");
  const int ks[3] = {6, 8, 12};
  DiscRun q[3];
  double wall = a12.wall + a24.wall, error[3];
  for (int i = 0; i < 3; ++i) {
    q[i] = RunDisc(QuarterScene(ks[i]), "disc.zmax.z");
    q[i].force *= 4.0;
    error[i] = q[i].force / a24.force - 1.0;
    wall += q[i].wall;
  }
  const double ref = a24.force;
  std::fprintf(stderr,
               "  axisymmetric F %.6f N (n = 12), %.6f N (n = 24); 4 x quarter F %.6f %.6f %.6f N "
               "(k = 6, 8, 12): errors %.3e %.3e %.3e; the 4k-gon's area deficit %.3e %.3e "
               "%.3e\n",
               a12.force, a24.force, q[0].force, q[1].force, q[2].force, error[0], error[1],
               error[2], PolygonDeficit(24), PolygonDeficit(32), PolygonDeficit(48));
  const double estimate = std::abs(q[2].force - q[1].force) / (1.5 * 1.5 - 1.0) / ref +
                          std::abs(a24.force - a12.force) / 3.0 / ref;
  rows.push_back(MakeEstimatedRow(kName,
                                  "4 x quarter reaction (C3D8R, 1296 el) vs axisymmetric "
                                  "(CAX4R, 24 x 24) [N]",
                                  ref, q[2].force, estimate, wall));
  const double p_first = std::log(error[0] / error[1]) / std::log(8.0 / 6.0);
  const double p_last = std::log(error[1] / error[2]) / std::log(12.0 / 8.0);
  std::fprintf(stderr, "  observed orders %.3f (k = 6 -> 8), %.3f (8 -> 12)\n", p_first, p_last);
  rows.push_back(MakeCriterionRow(kName,
                                  "observed order of the quarter's error, k = 8 -> 12: "
                                  "|p - 2| / 2",
                                  std::abs(p_last - 2.0) / 2.0, 0.1, kOrderBand, 0.0));
  rows.push_back(MakeCriterionRow(kName,
                                  "the quarter's error at k = 12 over the 48-gon's area "
                                  "deficit: |log2|",
                                  std::abs(std::log2(-error[2] / PolygonDeficit(48))), 1.0,
                                  kOrderBand, 0.0));
  return rows;
}

}  // namespace stitchsim::cases
