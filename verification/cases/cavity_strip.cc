// The cavity case's part 1 (verification/cases/cavity.cc's header): the strip, a plane-strain
// ring of the foam disc with its hole pushed out, against the cavity-expansion slice; its order
// study on the n + n family.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "scenes/needle.h"
#include "verification/cases/cavity.h"
#include "verification/oracles/cavity_expansion.h"
#include "verification/suite.h"
#include "verification/support/common.h"

namespace stitchsim::cases::cavity {

namespace {

struct StripResult {
  double pressure = NAN, work = NAN;  // [Pa], [N]
  long steps = 0;
  double wall = 0.0;
};

// n elements uniform over [a0, R] and `outer` graded 8 to b0 (2 n when 0).
StripResult RunStrip(const CrushableFoamParameters& foam_in, int n, double push_time,
                     int outer = 0) {
  CrushableFoamParameters foam = foam_in;
  foam.density *= scenes::needle::kMassScaling;
  Model m;
  AxisymMeshSpec s;
  s.name = "strip";
  s.r_inner = kA0;
  s.r_outer = kB0;
  s.height = kStripHeight;
  s.elements_r = n + (outer > 0 ? outer : 2 * n);
  s.r_core = kR;
  s.elements_core = n;
  s.elements_z = 1;
  s.grading_r = 8.0;
  AddAxisymMesh(m, s, std::make_shared<CrushableFoam>(foam));
  m.Fix("strip.outer", 0);
  m.Fix("strip.outer", 1);
  m.Fix("strip.bottom", 1);
  m.Fix("strip.top", 1);
  const int wall = m.Prescribe("strip.inner", 0, kR - kA0,
                               Amplitude{AmplitudeShape::kSmoothStep, 0.0, push_time});
  m.AssembleMass();
  ExplicitSettings es;
  es.duration = push_time;
  // No mass scaling here: the foam's density is scaled above.
  PreparedRun run = PrepareRun(std::move(m), {}, es);
  ExplicitSolver solver(run.model, run.settings);
  double reaction = 0.0;
  solver.AddObserver([&](const StepInfo& i) {
    if (!i.final) return;
    reaction = 0.0;
    for (std::size_t k = 0; k < run.model.constraints.size(); ++k)
      if (run.model.constraints[k].label == wall) reaction += (*i.reactions)[k];
  });
  Stopwatch w;
  const RunResult r = solver.Run();
  StripResult out;
  out.wall = w.Seconds();
  out.steps = r.steps;
  if (r.status != RunStatus::kCompleted) return out;
  out.pressure = reaction / (2.0 * M_PI * kR * kStripHeight);
  out.work = r.ledger.internal / kStripHeight;
  return out;
}

// The slice's W(R) finer than the plane slice's, for the strip's extrapolated W: 400 elements
// and 3200 increments, its error bounded by the changes from 1600 increments and from 200
// elements (each converges: 3200 -> 6400 and 400 -> 800 change it by a quarter of that).
struct FineSlice {
  double work = NAN, error = NAN;  // [N]
  double wall = 0.0;
};

FineSlice RunFineSlice(const CrushableFoamParameters& foam) {
  Stopwatch w;
  oracles::CavityExpansionSpec spec;
  spec.initial_radius = kA0;
  spec.final_radius = kR;
  spec.outer_radius = kB0;
  auto work = [&](int elements, int increments) {
    spec.elements = elements;
    spec.increments = increments;
    return oracles::ExpandCavity(foam, spec).work.back();
  };
  FineSlice out;
  out.work = work(400, 3200);
  const double fewer_increments = work(400, 1600), fewer_elements = work(200, 3200);
  out.error = std::abs(out.work - fewer_increments) + std::abs(out.work - fewer_elements);
  out.wall = w.Seconds();
  std::fprintf(stderr,
               "  slice 400 x 3200: W(R) %.6f N; 400 x 1600 %.6f, 200 x 3200 %.6f (%.2f s)\n",
               out.work, fewer_increments, fewer_elements, out.wall);
  return out;
}

// Part 1's order study: the family of n elements over [a0, R] and n graded 8 outside, n = 20,
// 40, 80, with the quasi-static error removed: W per mesh extrapolated in the push time (order
// 1: 2 W(4 ms) - W(2 ms)), its remainder O(1/T^2) estimated from 1 ms; then extrapolated in the
// mesh at order 2, that order asserted in the project's band and the error constant against the
// slice.
void AddStripOrderRows(const CrushableFoamParameters& foam, std::vector<CheckRow>* rows) {
  const int meshes[3] = {20, 40, 80};
  double w[3][3];  // [mesh][push 1, 2, 4 ms]
  double wall = 0.0;
  for (int k = 0; k < 3; ++k)
    for (int t = 0; t < 3; ++t) {
      const StripResult r =
          RunStrip(foam, meshes[k], 0.5 * kPushTime * std::ldexp(1.0, t), meshes[k]);
      wall += r.wall;
      w[k][t] = r.work;
    }
  double value[3], corrected[3];  // 2 W(4) - W(2), and with its O(1/T^2) remainder
  for (int k = 0; k < 3; ++k) {
    value[k] = 2.0 * w[k][2] - w[k][1];
    corrected[k] = value[k] + (value[k] - (2.0 * w[k][1] - w[k][0])) / 3.0;
    std::fprintf(stderr,
                 "  strip n = %d + %d, W over 1, 2, 4 ms: %.6f %.6f %.6f N; extrapolated %.6f, "
                 "with the 1/T^2 remainder %.6f\n",
                 meshes[k], meshes[k], w[k][0], w[k][1], w[k][2], value[k], corrected[k]);
  }
  auto order = [](const double* v) { return std::log2((v[0] - v[1]) / (v[1] - v[2])); };
  auto limit = [](const double* v, double p) {
    return v[2] - (v[1] - v[2]) / (std::exp2(p) - 1.0);
  };
  const double p_obs = order(value);
  const double w_inf = limit(value, 2.0);
  const FineSlice slice = RunFineSlice(foam);
  wall += slice.wall;
  // The extrapolation's error is bounded by the change to the observed order; the push's
  // remainder by the change when every mesh takes its 1/T^2 correction.
  const double mesh_error = std::abs(limit(value, p_obs) - w_inf);
  const double push_error = std::abs(limit(corrected, 2.0) - w_inf);
  std::fprintf(stderr,
               "  strip W extrapolated to h -> 0 at order 2: %.6f N (observed order %.3f, with "
               "it %.6f; with the 1/T^2 remainders %.6f)\n",
               w_inf, p_obs, limit(value, p_obs), limit(corrected, 2.0));
  rows->push_back(MakeBoundedErrorRow(kName,
                                      "strip n + n: W(R) extrapolated to h -> 0 at order 2 from "
                                      "n = 20, 40, 80 [N] vs slice 400 x 3200",
                                      slice.work, w_inf,
                                      (mesh_error + push_error + slice.error) / slice.work, wall));
  rows->push_back(MakeCriterionRow(
      kName, "strip n + n: observed order of W, n = 20, 40, 80, push-extrapolated: |p - 2| / 2",
      std::abs(p_obs - 2.0) / 2.0, 0.1, kOrderBand, 0.0));
  // The error constant: n = 40's error against the slice over the order-2 estimate from the
  // coarser pair, n = 20, 40 (NaN, so failing, when the signs differ).
  const double estimate = (value[0] - value[1]) / 3.0;
  rows->push_back(MakeCriterionRow(
      kName, "strip n + n, n=40: |log2(W error vs slice / order-2 estimate from n = 20, 40)|",
      std::abs(std::log2((value[1] - slice.work) / estimate)), 1.0, kOrderBand, 0.0));
}

}  // namespace

// Part 1: the strip at two meshes and pushed twice as slowly, its rows against the slice.
void AddStripRows(const CrushableFoamParameters& foam, double sc0, const PlaneSlice& plane,
                  std::vector<CheckRow>* rows) {
  const int meshes[2] = {10, 20};
  StripResult st[2];
  double strip_wall = 0.0;
  for (int k = 0; k < 2; ++k) {
    st[k] = RunStrip(foam, meshes[k], kPushTime);
    strip_wall += st[k].wall;
  }
  const StripResult slow = RunStrip(foam, meshes[0], 2.0 * kPushTime);
  strip_wall += slow.wall;
  std::fprintf(stderr,
               "  oracle (400 elements, 200 increments, %.2f s): p(R) %.6f sigma_c0, W(R) %.5f N, "
               "plastic radius %.3f mm, wall eps_vol_pl %.3f, lambda_r %.4f\n",
               plane.wall, plane.p0 / sc0, plane.w0, plane.result.plastic_radius * 1e3,
               plane.result.eps_vol_pl[0], plane.result.stretch_r[0]);
  for (int k = 0; k < 2; ++k)
    std::fprintf(stderr, "  strip n = %d: p %.6f sigma_c0, W %.5f N (%ld steps, %.2f s)\n",
                 meshes[k], st[k].pressure / sc0, st[k].work, st[k].steps, st[k].wall);
  std::fprintf(stderr, "  strip n = %d pushed over %.0f ms: p %.6f sigma_c0, W %.5f N\n", meshes[0],
               2e3 * kPushTime, slow.pressure / sc0, slow.work);
  // The quasi-static error is first order in 1/T (header): the 2 ms push's is twice its change
  // to the push over 4 ms.
  const double qs_p = 2.0 * std::abs(slow.pressure - st[0].pressure) / plane.p0;
  const double qs_w = 2.0 * std::abs(slow.work - st[0].work) / plane.w0;
  const double tol_p = std::abs(st[1].pressure - st[0].pressure) / plane.p0 + qs_p + 5e-4;
  const double tol_w = std::abs(st[1].work - st[0].work) / plane.w0 + qs_w + 1e-4;
  rows->push_back(MakeBoundedErrorRow(kName, "strip n=20: wall pressure p(R) [sigma_c0] vs oracle",
                                      plane.p0 / sc0, st[1].pressure / sc0, tol_p,
                                      strip_wall + plane.wall));
  rows->push_back(MakeBoundedErrorRow(kName, "strip n=20: work per length W(R) [N] vs oracle",
                                      plane.w0, st[1].work, tol_w, 0.0));
  AddStripOrderRows(foam, rows);
}

// The slice's radial fields at the end, a = R (cavity_strip.csv).
void WriteStripFields(const oracles::CavityExpansionResult& plane) {
  std::string text =
      "reference_radius_mm,radius_mm,sigma_r_mpa,sigma_theta_mpa,sigma_z_mpa,eps_vol_pl,"
      "stretch_r\n";
  char line[256];
  for (std::size_t e = 0; e < plane.centre.size(); ++e) {
    std::snprintf(line, sizeof line, "%.6f,%.6f,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                  plane.reference_centre[e] * 1e3, plane.centre[e] * 1e3, plane.sigma_r[e] * 1e-6,
                  plane.sigma_theta[e] * 1e-6, plane.sigma_z[e] * 1e-6, plane.eps_vol_pl[e],
                  plane.stretch_r[e]);
    text += line;
  }
  WriteCaseFile("cavity_strip.csv", text);
}

}  // namespace stitchsim::cases::cavity
