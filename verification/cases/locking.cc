// Verification case locking: a yarn pulled over a sharp rigid edge (thesis Section 8.3.1,
// "truss element locking": ABAQUS's node spheres made the yarn surface wavy, so trusses caught
// on sharp needle edges and the tension stuttered). The edge is a rigid cylinder of fillet
// radius rho = 0.1 or 0.02 mm (smaller than every element length used), wrapped by
// alpha = pi/2; the yarn (fibre radius 0.5 mm, E = 3 GPa, rho = 1153 kg/m^3, mu = 0.3) is fed
// over it: the lead-in end is free along the lead-in and held back by 1 N plus a dashpot of
// half the axial impedance rho c A (so axial waves are absorbed at the feed instead of ringing
// undamped between a force-held end and a pulled one: undamped, the yarn stick-slips at its
// quarter-wave frequency with +-20 % tension), and the lead-out end is pulled 8 elements at
// 0.1 m/s. Quasi-static: at 0.01 m/s every ratio below agrees to 1e-4 and every oscillation to
// 10 % of itself. Measured over the last three quarters of the pull: the mean T_out / T_in and
// the tension oscillation, peak-to-peak over mean of T_out averaged over a tenth of the
// element-passing time a / v (which removes the ringing of the contact springs, 1e5 Hz and up,
// and keeps the passing period). Rows, and why each tolerance:
//  - no locking: the yarn never stops on the edge: the feed speed (averaged like the tension)
//    stays above 0.1 of the pull speed at every element length and in both variants (a lock,
//    the yarn held behind the edge for part of a passing time, takes it to 0; the path length
//    over the edge changes with the polygon's phase, so it dips, to 0.53 of the pull speed at
//    worst, segment contact at 0.67 mm elements over the 0.02 mm fillet).
//  - node variant (a node sphere on the edge at a time): its mean ratio at a = 0.2 and 0.1 mm
//    against the polygon chain with its leads (verification/oracles/polygon_wrap.h: this
//    scene's own elements as a chain of straight elements whose contact nodes lie on the
//    circle R = rho + r_f, pulled quasi-statically, Coulomb friction along the radius's
//    normal at each contact node, the leads straight and of their real length, the stretch
//    T / E A; the time mean over the same span of the pull). The leads matter: the polygon
//    capstan of capstan.h (kinks beta = 2 asin(a / 2R), infinitely long leads) is 1.7e-4 (a =
//    0.1 mm) and 6.5e-4 (0.2 mm) above the model, which realises only 0.86-0.87 of its excess
//    over exp(mu alpha). A lead runs from its end to the first (last) contact node, which sits
//    up to beta / 2 past the tangent point, so it tilts towards the edge by R (1 - cos theta)
//    / L: a turning at the yarn's end, without friction, of mu R beta^2 / 24 (1 / L_in + 1 /
//    L_out) in the log-ratio on average, 14 % of the excess at the case's 2-3 mm leads
//    (checked: leads of 1, 4 and 8 mm give 0.75, 0.93 and 0.97 of the excess, as predicted to
//    1.8e-7, 7.7e-6 and 1.4e-5; the longer leads' transverse waves are slower than the
//    element passing). Against the chain the model is 4.3e-6 / 2.8e-6 (a = 0.1 mm) and 1.5e-5
//    (0.2 mm) above. Estimate: the explicit run's quasi-static error as its IDA twin measures
//    it (cases/implicit_locking.cc: 2.4e-6 and 4.0e-6; kQuasiStaticError), plus the size of the
//    oracle's elastic part (the stretch it includes, 4.1e-6 and 1.2e-5), for what remains is
//    of that size and about half of it scales with 1 / E (E x 10: 1.2e-6 and 9.5e-6 above):
//    the elastic effects the rigid-node oracle leaves out (the contact's compliance, the
//    stretch's effect on the phase), not derived further.
//  - segment variant (capsules): its mean ratio falls below exp(mu alpha) by a second-order
//    amount (1.0 % at a / R = 0.33, 0.24 % at 0.17): the chord polygon touched at each chord's
//    midpoint only, whose nodes' balance gives exp((alpha / b) asinh(mu sin b)) with b the kink
//    at a node (verification/oracles/capstan.h, SegmentCapstanRatio, derived for the capstan
//    case), below exp(mu alpha) by mu (1 + mu^2) alpha b^2 / 6; chords tangent to the circle R
//    at their midpoints kink by b = 2 atan(a / 2R). Three meshes, a = 0.2, 0.1 and 0.05 mm: the
//    observed order on both pairs within 1.8 .. 2.2 (a criterion; measured 2.09, 1.88 at rho =
//    0.1 mm and 1.99, 2.02 at 0.02 mm; with a = 0.4 mm too, 2.05 and 1.91), the error constant
//    at a = 0.05 mm within a factor 2 of that one (a criterion; measured 1.08 and 1.07 times
//    it: the leads' tilt of the node rows and the sliding's phase average add their share),
//    and the finest ratio against exp(mu alpha), estimate the a = 0.1 mm error over 4 plus the
//    quasi-static error (measured 6.4e-4 against 5.9e-4, 8.4e-4 against 8.6e-4).
//  - smoothness: with elements no longer than R / 5 (a = 0.1 mm), the tension oscillation of
//    both variants is below 1 % of the mean (a requirement, not a derived bound).
// Found, and reported in docs/design.md rather than asserted: at the thesis's 0.67 mm elements,
// longer than R, both variants stutter, by 33 % (node) and 35 % (segment) peak-to-peak over the
// 0.1 mm fillet and 20 % and 50 % over the 0.02 mm one; neither locks. The stutter comes from
// the chord polygon itself, which cannot follow an edge sharper than its element: the capsule
// removes the node spheres' waviness (0.13 mm dips between nodes against 7 um between samples)
// but not the polygon, so the remedy is elements shorter than the edge radius plus the fibre
// radius, or a rounded needle profile, as the thesis concluded.
// The scene, the dashpot and the explicit run are in cases/locking_scene.{h,cc}, shared with the
// IDA twin cases/implicit_locking.cc (whose header reports what the twin found: this run's
// quasi-static error in the ratio is ~2e-6 at 0.1 m/s; see the node rows above). The oracle
// of the node rows is computed from the scene (locking::NodeChainOracle).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "verification/cases/cases.h"
#include "verification/oracles/capstan.h"
#include "verification/support/common.h"
#include "verification/support/locking_edge.h"

namespace stitchsim::cases {

using locking::EdgeRun;
using locking::kMu;
using locking::RunExplicitEdge;

// The explicit run's quasi-static error in the node variant's ratio at 0.1 m/s, as its IDA twin
// measures it (cases/implicit_locking.cc: 2.4e-6 at a = 0.1 mm, 4.0e-6 at 0.2 mm).
constexpr double kQuasiStaticError = 4e-6;

std::vector<CheckRow> RunLocking() {
  const std::string name = "locking";
  std::vector<CheckRow> rows;
  const double capstan = oracles::CapstanRatio(kMu, M_PI / 2);
  char q[128];
  for (double rho : {0.1e-3, 0.02e-3}) {
    const double R = rho + 0.5e-3;
    for (auto variant : {ContactSpec::Variant::kNode, ContactSpec::Variant::kSegment}) {
      const bool node = variant == ContactSpec::Variant::kNode;
      const char* v = node ? "node" : "segment";
      const EdgeRun thesis = RunExplicitEdge(0.67e-3, rho, variant);
      const EdgeRun coarse = RunExplicitEdge(0.2e-3, rho, variant);
      const EdgeRun fine = RunExplicitEdge(0.1e-3, rho, variant);
      const double wall = thesis.wall + coarse.wall + fine.wall;
      const bool ok = thesis.completed && coarse.completed && fine.completed;
      double slowest = INFINITY;
      for (const EdgeRun* r : {&thesis, &coarse, &fine})
        slowest = std::min(slowest, r->slowest_feed);
      // Reported, not asserted (see the header): the stutter at each element length.
      std::fprintf(stderr,
                   "  rho %.2f mm %s, a = 0.67 / 0.2 / 0.1 mm: T_out/T_in %.4f %.4f %.4f, "
                   "oscillation %.4f %.4f %.4f\n",
                   rho * 1e3, v, thesis.ratio, coarse.ratio, fine.ratio, thesis.oscillation,
                   coarse.oscillation, fine.oscillation);
      std::snprintf(q, sizeof q, "rho=%.2fmm %s: slowest feed / pull speed, a=0.67,0.2,0.1mm",
                    rho * 1e3, v);
      rows.push_back(MakeAtLeastRow(name, q, 0.1, ok ? slowest : NAN, wall, RowKind::kCriterion,
                                    "the project's no-lock requirement: feed >= 0.1 pull"));
      if (node) {
        for (const auto& [a, r] : {std::pair{0.2e-3, &coarse}, std::pair{0.1e-3, &fine}}) {
          const double beta = oracles::PolygonKink(a, R);
          const double formula = oracles::PolygonCapstanRatio(kMu, M_PI / 2, beta);
          const locking::NodeOracle oracle = locking::NodeChainOracle(a, rho, r->t_in);
          std::fprintf(stderr,
                       "  rho %.2f mm node a = %.1f mm: T_out/T_in %.7f; polygon chain with its "
                       "leads %.7f (elastic part %.2g); infinite-lead polygon capstan %.7f\n",
                       rho * 1e3, a * 1e3, r->ratio, oracle.ratio, oracle.elastic, formula);
          std::snprintf(q, sizeof q,
                        "rho=%.2fmm node a=%.1fmm: T_out/T_in vs polygon chain with its leads",
                        rho * 1e3, a * 1e3);
          rows.push_back(MakeEstimatedRow(name, q, oracle.ratio, r->completed ? r->ratio : NAN,
                                          kQuasiStaticError + oracle.elastic, 0.0));
        }
      } else {
        // Three meshes, a = 0.2, 0.1, 0.05 mm: the order two-sided on both pairs, and the
        // finest ratio against exp(mu alpha) with the middle mesh's error over 4 as estimate.
        const EdgeRun finest = RunExplicitEdge(0.05e-3, rho, variant);
        const double e[3] = {coarse.ratio / capstan - 1.0, fine.ratio / capstan - 1.0,
                             finest.ratio / capstan - 1.0};
        const bool all = ok && finest.completed;
        std::fprintf(stderr,
                     "  rho %.2f mm segment: ratio error %+.4e %+.4e %+.4e (a = 0.2 / 0.1 / "
                     "0.05 mm)\n",
                     rho * 1e3, e[0], e[1], e[2]);
        for (int k = 0; k < 2; ++k) {
          std::snprintf(q, sizeof q,
                        "rho=%.2fmm segment: |order of the ratio error - 2| / 2, a=%.2g->%.2gmm",
                        rho * 1e3, 0.2 / (1 << k), 0.1 / (1 << k));
          rows.push_back(MakeCriterionRow(
              name, q, all ? std::abs(std::log2(e[k] / e[k + 1]) - 2.0) / 2.0 : NAN, 0.1,
              kOrderBand, k == 0 ? finest.wall : 0.0));
        }
        const double kink = 2.0 * std::atan(0.5 * 0.05e-3 / R);
        const double predicted = oracles::SegmentCapstanConstant(kMu, M_PI / 2) * kink * kink;
        std::snprintf(q, sizeof q,
                      "rho=%.2fmm segment a=0.05mm: |log2(error / (-mu(1+mu^2)alpha b^2/6))|",
                      rho * 1e3);
        rows.push_back(MakeCriterionRow(name, q, all ? std::abs(std::log2(e[2] / predicted)) : NAN,
                                        1.0, kOrderBand, 0.0));
        std::snprintf(q, sizeof q, "rho=%.2fmm segment a=0.05mm: T_out/T_in vs exp(mu alpha)",
                      rho * 1e3);
        rows.push_back(MakeEstimatedRow(name, q, capstan, all ? finest.ratio : NAN,
                                        std::abs(e[1]) / 4.0 + kQuasiStaticError, 0.0));
      }
      std::snprintf(q, sizeof q, "rho=%.2fmm %s a=0.1mm: tension oscillation p-p/mean", rho * 1e3,
                    v);
      rows.push_back(MakeCriterionRow(name, q, fine.completed ? fine.oscillation : NAN, 1e-2,
                                      "the project's smoothness requirement: below 1 % of the mean",
                                      0.0));
    }
  }
  return rows;
}

}  // namespace stitchsim::cases
