// Verification case cavity: the foam a needle pushes aside, against the quasi-static cylindrical
// cavity expansion of verification/oracles/cavity_expansion.h (computed independently of the
// solver: a 1D large-strain slice with its own forward integration of the foam law). The
// continuum model with no damage: nothing is deleted, so what the rows compare is the solver's
// element, material and contact on the foam law alone.
//
// FOAM: data/foam/rohacell_71rist.toml without its damage, density x 2 (the needle case's mass
// scaling). HOLE: predrilled, a0 = R / 4 = 0.375 mm, widened to R = 1.5 mm in a disc of outer
// radius b0 = 7.5 mm whose outer surface is fixed (as the needle discs').
//
// 1. STRIP (cavity_strip.cc): a ring of the disc, height 0.1 mm, its top and bottom held axially
//    (plane strain, the oracle's slice), the hole's surface pushed out by 1.125 mm (prescribed u_r,
//    smooth step over 2 ms: the wall at most 1.1 m/s; KE/IE at the end 5e-5), n elements uniform
//    over [a0, R] (the crushed layer) and 2 n graded 8 to b0. The wall pressure is the prescribed
//    nodes' reaction over 2 pi R h, the work per unit length E_I / h. Meshes n = 5, 10, 20 (and
//    40) measured; the rows below take 10 and 20.
//    Measured (this machine, release): p/sigma_c0 1.12397, 1.12465, 1.12440 (40: 1.12438);
//    W 11.6949, 11.6804, 11.6782 N (40: 11.6778); the oracle 1.12436, 11.6772.
//    Rows (oracle): p(R) and W(R) of n = 20 against the oracle's. Tolerance: the FE's mesh error
//    at n = 20, bounded by |value(20) - value(10)| (it converges: at order >= 1 the finer mesh's
//    error is at most the difference), plus the quasi-static error, twice the change when the
//    push takes twice as long (measured n = 10: 8e-5 in p, 4e-5 in W; the error is first order
//    in 1/T, below, so the change is half of it), plus the oracle's own error: W to 1e-4 (400
//    elements, 200 increments; its sequence converges at second order to within 1e-4), p to
//    5e-4 (its scatter with the increments, tests/verification/cavity_expansion_test.cc).
//    (A one-sided bound, the observed order of W over n = 5, 10, 20 at least 1.5, measured 2.79,
//    stood here before the order study below asserted the order two-sided.) At the 2 ms push the
//    sequence meets a floor after n = 20 (10, 20, 40: 2.17; 20, 40, 80: 1.34; W 11.67777 N at
//    n = 40, 11.67758 at 80): the push's quasi-static error, which changes with the mesh.
//    THE QUASI-STATIC ERROR is first order in 1/T, not O(1/T^2): halving the push's speed (T =
//    1, 2, 4, 8, 16 ms) changes W at n = 10 by -9.6e-4, -4.6e-4, -2.2e-4, -1.1e-4 N (ratios
//    2.10, 2.05, 2.03; n = 5 and 20 alike), p by -1.9e-4, -9.3e-5, -4.0e-5, -2.1e-5 sigma_c0. It
//    is the linear bulk viscosity's (b1 = 0.06, a stress proportional to the strain rate that
//    shifts the foam's stress path): with b1 = 0 W changes by -1.2e-4, -1.7e-5, +1.4e-6 N (and p
//    rings, by 2e-4: the damping is needed). So per mesh W_T = 2 W(4 ms) - W(2 ms); its
//    remainder is O(1/T^2): the same from 1, 2 ms differs by 4.7e-5 N at n = 10, from 4, 8 ms
//    by 1.1e-5 and from 8, 16 ms by 2.8e-6 (ratios 4.1, 4.0), so it is estimated as
//    (W_T - W_T(1, 2 ms)) / 3 (n = 10: 1.6e-5 N, against 1.4e-5 measured from 8, 16 ms).
//    W_T at n = 5, 10, 20, 40 (80, not in the case): 11.694355, 11.679437, 11.677568, 11.677379
//    (11.677358) N; differences -1.49e-2, -1.87e-3, -1.89e-4 (-2.1e-5); observed orders 3.00,
//    3.30 (3.15). p the same way: 1.12369, 1.12446, 1.12428, 1.12432 (1.12429) sigma_c0, no
//    order (differences +7.8e-4, -1.8e-4, +3.6e-5, -3.4e-5): from n = 20 on it stays within
//    3.2e-5 of the slice's 1.12429 (400 x 3200); its row stays the n = 20 one above.
//    THE ORDER IS 3, NOT 2, over n = 5 .. 80, and it belongs to this mesh family: with the same
//    core and the outer part graded 1 (uniform) the orders read 1.83, 2.39 (n = 5, 10, 20, 40, W_T
//    from 1, 2 ms); graded 4: 2.74, 2.98; 4 n outer elements: 3.62, then W turns (it rises from n =
//    20 to 40); the core alone refined (160 outer elements): 4.2, then turns; with full integration
//    (2 x 2 points): 2.49, 2.25 and 2.15 to n = 80 (W_T 11.677391 N), towards 2 (not affordable
//    here: 90 s for n = 80); with sigma_c x 1.05: 3.00. The error is the core's (the crushed layer)
//    plus the outer part's, of opposite signs on the fine meshes (at n = 40 refining the outer part
//    to 160 lowers W by 9.5e-5 N, refining the core to 80 raises it by 7e-5): their O(h^2) terms
//    largely cancel here, and the observed order is the remainder's. The order 2 of the sum would
//    show only where W changes by less than 2e-5 N per refinement, the size of the push's remainder
//    and of the slice's error. So the order study uses another family.
//    THE ORDER STUDY: n elements over [a0, R] and n (not 2 n) graded 8 outside. The outer part's
//    error is then four times the one above (its elements twice as wide), about +5e-4 N at n = 40
//    (4 x 9.5e-5 x 4 / 3), against the core's -9e-5 (7e-5 x 4 / 3, the core unchanged; the sum
//    4.1e-4, measured below 3.8e-4): the outer part's dominates, and the sum no longer cancels.
//    W_T at n = 5, 10, 20, 40, 80 (160, not in the case): 11.725496, 11.685739, 11.678980,
//    11.677736, 11.677452 (11.677379) N; observed orders 2.56, 2.44, 2.13 (40, 80, 160: 1.95),
//    falling to 2; (W_T - 11.677358) n^2 = 0.65, 0.60, 0.60 at n = 20, 40, 80. Other families,
//    W_T likewise, none within 1.8 .. 2.2 on the last three meshes run: n / 2 graded 8 outside
//    2.30, 2.21 (n = 10 .. 80); n graded 4 2.38, 2.44 (10 .. 80); 2 n graded 1 1.83, 2.39, 2.94
//    (5 .. 80); full integration with n graded 8 2.42, with 2 n 2.26 (10, 20, 40), three times
//    the one-point element's cost (n = 40's three pushes 22.7 and 33.9 s against 7.6 s for
//    n + n). Cost of the n + n family's three pushes, one core: 1.9, 7.6, 31.0 s at n = 20, 40,
//    80 (123 s at 160); `threads` = 2 gains nothing (bit-identical, 2.16 against 2.35 s for one
//    push at n = 40): the strip is far below one piece of the threaded loops (4096 elements), so
//    it runs on the calling thread.
//    Row (oracle): W_T of n = 20, 40, 80 extrapolated to h -> 0 at order 2 (11.677358 N) against
//    the slice at 400 elements and 3200 increments (11.677382 N). Tolerance, no margin: the
//    extrapolation's error, bounded by the change to the observed order (11.677369: 1.1e-5 N;
//    from 40, 80, 160 at order 2 the limit is 11.677354, 3.4e-6 from 20, 40, 80's); the push's
//    remainder, the change when every mesh takes its 1/T^2 estimate (1.6e-5 N); the slice's
//    error, bounded by its changes from 1600 increments (1.4e-5 N) and from 200 elements
//    (1.6e-5), each converging (3200 -> 6400 increments -3.6e-6, 400 -> 800 elements -3.7e-6, a
//    quarter of those); together 5.7e-5 N, 4.9e-6 of W. Measured 2.1e-6 (2.4e-5 N).
//    Row (criterion, the project's order band): the observed order of W_T over n = 20, 40, 80,
//    2.13, within 1.8 .. 2.2 (|p - 2| / 2 = 0.066 against 0.1).
//    Row (criterion, the same band): the error constant, n = 40's W_T against the slice (3.54e-4
//    N, the slice known to 3e-5) over the order-2 estimate from the coarser pair n = 20, 40,
//    (W_T(20) - W_T(40)) / 3 = 4.15e-4 N: ratio 0.85, |log2| 0.23 against 1. (n = 80's error,
//    7.1e-5 N, the slice resolves only to about 40 %.)
//    The study's nine runs and the finer slice's three take about 50 s of one core (41 s and
//    8.6 s); with it the case's CPU time rose from 127 to 153 s (the study it replaced, n + 2 n
//    at n = 10, 20, 40, reused three runs of the rows above).
// 2. CONE: the thesis's cone (R = 1.5 mm, tip 6 mm, half-angle 14 degrees, apex sphere and
//    fillet R as default) widening the same hole frictionless at 5 m/s to d = 11.2 mm through a
//    disc 1.5 mm deeper, n = 4 and 6 core elements (graded 6 outside, square elements), the
//    contact's penalty_factor 1 (see below). Row (oracle): the crushing part dE_I/dd once the
//    whole tip is inside (d = 8..11 mm) against the slice's W(R). The slice has no gradient
//    along the axis; it cannot say which part of the tip's axial push (its wall slanted by
//    tan phi = da/dz, the normal pressure's axial part tan phi p) the foam carries by shear to
//    the outer surface and which by axial stresses, so the oracle is the bracket between none
//    (plane strain, W0) and all (the wall traction ratio c = tan phi(a) of the profile, W1):
//    expected W0, tolerance (W1 - W0) / W0 (measured 2.1 %) plus the mesh error bounded by the
//    difference of the two meshes. Measured: 11.834 N (n = 4), 11.842 (6); 11.864 (8), 11.897
//    (12) in longer runs; between W0 = 11.677 and W1 = 11.918.
//    REPORTED (INFO): the pressure on the body 2..4 mm below the top against the slice's p(R):
//    0.845 sigma_c0 (n = 4 and 6) against 1.124 (plane strain) and 1.108 (c = tan phi). Behind
//    a 14 degree cone the foam at the wall carries axial tension instead of the slice's hoop
//    tension and the whole plastic zone's radial stress is about a third lower than the
//    slice's: the slice is the slender limit (part 3), not the pressure behind this cone. In
//    longer runs (3..8 mm below the top) this 2D value was not converged in the mesh: 0.84, 0.81,
//    0.70 sigma_c0 at n = 4, 8, 12 (full integration at 8: 0.73; hourglass stiffness 0.05: 0.76).
// 3. SLENDER CONES: the same with tips of 12, 24 and 48 mm (half-angles 7.1, 3.6 and 1.8
//    degrees; density x 10, KE/IE late <= 1e-4), n = 4. Row (oracle): the body pressure at the
//    slender limit against the slice's p(R) (the c = tan phi bracket closes as tan^2: 0.4 % at
//    3.6 degrees). The pressure is a smooth function of t = tan(theta), p0 + a1 t + a2 t^2 +
//    O(t^3): the three tips (t halved each time) give p0 with a1 and a2 eliminated. Tolerance:
//    1.25 (Roache's factor) times the change from the order-1-only extrapolation of the two
//    slimmest, plus the mesh error (the 12 mm tip at n = 6 against 4), plus the quasi-static
//    error (the 12 mm tip at density x 2 against x 10: the widest cone pushes the foam fastest),
//    plus the oracle's 5e-4. Measured: 0.9127, 1.0099, 1.0674 sigma_c0 (observed order 0.76);
//    p0 = 1.1308 (order 1 only: 1.1249) against 1.1244; n = 6: 0.9223; x 2: 0.9143; the 24 mm
//    tip at n = 8: 1.0097 against 1.0130 at n = 4 (3..8 mm, density x 2). (A density x 160 at
//    48 mm, the same inertia as x 10 at 12 mm by the radial speed v tan(theta), lowered its
//    pressure by 0.8 %: KE/IE says little about this error, the runs at two densities do.)
// 4. FRICTION (cavity_friction.cc): the three slender cones of part 3 with the contact's
//    friction mu = 0.3 (the needle case's), n = 4, density x 10, and the 12 mm tip at n = 6 and
//    at density x 2. The
//    oracle is the same slice with the wall shear of the foam sliding along the needle: axial
//    traction c p at the wall, c = WallShearRatio(tan phi, mu) = (tan phi + mu) / (1 - mu
//    tan phi), at the slender limit c = mu while the wall moves and after (200 elements, 100
//    increments; 100 x 50 for its own error).
//    DOES FRICTION CHANGE THE WALL PRESSURE? Yes, far beyond the errors. The same scenes and
//    meshes, body pressure 2..4 mm below the top, mu = 0 -> 0.3: 0.9127 -> 0.6446, 1.0099 ->
//    0.7468, 1.0674 -> 0.8273 sigma_c0 (12, 24, 48 mm; -29, -26, -22 %); the 12 mm tip at n = 6
//    0.9223 -> 0.6807, at density x 2 0.9143 -> 0.6458; the errors: mesh 1.1 % (mu = 0) and
//    5.6 % (0.3), quasi-static 0.2 %. The slice: 1.1244 (plane strain) -> 0.9773 sigma_c0
//    (-13 %): the wall foam is at yield and the shear mu p adds to q. So the oracle of every row
//    below is the slice with the wall shear, not part 1's. (With 12.2 mm of body instead of 5.2
//    the friction runs' body pressure is flat from 2 to 11 mm below the top, 0.632..0.645 at
//    12 mm, 0.741..0.751 at 24 mm: the band is not in a boundary layer of the free top.)
//    Row (oracle): the TIP'S FRICTION. On a cone of slope t = tan(theta) = R / L with the foam
//    sliding, the normal pressure p_n on the slant drags it by mu p_n, axially 2 pi a mu p_n per
//    unit depth, and the slice's radial pressure is p = p_n (1 - mu t); with dz = da / t the axial
//    tip friction is F_tip = mu / (t (1 - mu t)) int_a0^R 2 pi a p(a) da (the tip inside the
//    predrilled hole touches nothing): the thesis law's mu sigma_N1 A_tip cos(theta) with
//    sigma_N1 from the oracle. So t (1 - mu t) F_tip tends to mu int 2 pi a p(a) da of the slice
//    (its radial work; 10.1732 N, 400 x 200: 10.1742, 100 x 50: 10.1661; mu times it 3.0520 N).
//    F_tip: the axial friction on every contact node off the body, averaged over the last 1 mm
//    of travel (one step's value oscillates by about 1 %: at 12 mm 3.173 N at the end against
//    3.105 averaged; the n = 4 -> 6 change is 2.2 % in the end values and 0.5 % averaged).
//    Extrapolated in t as in part 3; tolerance: 1.25 x the change from the order-1-only value,
//    plus the mesh error (12 mm, n = 4 -> 6), the quasi-static one (density x 10 -> x 2) and the
//    slice's (100 x 50 against 200 x 100), no margin. Measured: 3.1052, 3.0469, 3.0421 N;
//    limit 3.0535 (order 1 only 3.0373; observed order 3.6: near the limit from 24 mm on)
//    against 3.0520 (5e-4); n = 6: 3.0899; x 2: 3.1016; tolerance 1.35 % (0.66, 0.50, 0.12, 0.07).
//    Row (oracle): COULOMB ON THE BODY, the law's assumption: on the 48 mm cone every body node
//    slides (else NaN) and the band's friction traction is mu times its pressure (0.2482 / 0.8273
//    sigma_c0), exact to round-off (bound 100 eps: per node the contact law's few operations,
//    the split's subtractions, summed over about 8 nodes); measured exactly 0.3.
//    REPORTED (INFO): the BODY'S FRICTION TRACTION at the slender limit against mu p(R) of the
//    slice: 0.1934, 0.2240, 0.2482 sigma_c0, limit 0.2783 (order 1 only 0.2724) against 0.2932
//    (-5.1 %). Not a check: its tolerance by the rules above would be 6.4 % (extrapolation
//    2.5 %, the 12 mm tip's mesh change 3.7 %), and the breaks below move it by 3.7 % (mu) and
//    5.3 % (sigma_c; see below), both towards the oracle (0.2885, 0.2930): it cannot fail. With
//    friction n = 4 is too coarse for the body pressure, and the three cones do not fix its
//    slender limit. Longer runs, not in the case: the 12 mm tip at n = 6 and 8 0.6807, 0.6809
//    sigma_c0 (n = 4: 0.6446); at n = 6 the three cones 0.6807, 0.7804, 0.8532, limit 0.9413
//    (order 1 only 0.9260), 3.7 % below the slice's 0.9773 where the estimate above would be
//    2.2 %; but the observed order in t is 0.45 at n = 6 (0.34 at n = 4, 0.76 without
//    friction), far from the order 1 the extrapolation assumes, and with that order the limit
//    reads 1.05: somewhere in 0.94..1.05, the slice's value inside, not measured better. (The
//    tip's friction at n = 6: 3.0899, 3.0423, 3.0371 N, limit 3.0444, -0.25 %; at n = 8 the
//    12 mm tip 3.0908 N.)
// Each oracle row's tolerance is a sum of bounds, each the bound of one error (the mesh's by
// the change from the coarser mesh, the quasi-static one by the change at half the speed or
// twice the density, the oracle's own, the bracket's width), stated as the row's estimate with
// no margin (MakeBoundedErrorRow).
// A factor 1.05 on the solver's sigma_c (core/materials/crushable_foam.cc: the table and pc0;
// the oracle's unchanged) fails the five oracle rows of parts 1-3 (4.9, 4.8, 6.3, 5.4 % against
// tolerances of 0.04 to 2.1 %, the strip's extrapolated W 4.8 % against 4.9e-6), the strip's
// error constant (|log2| 10.2 against 1) and the tip's friction (4.9 % against 1.4 %; the
// Coulomb row does not depend on it); the strip's observed order stays in its band (2.12: a
// factor on the stresses scales every mesh's error alike). A hoop strain rate from the inner
// edge's two nodes only (core/elements/axisymmetric/quad_reduced.cc, sdr = 2 (dur[0] + dur[3]):
// an inconsistent element, an O(h) error) fails all three strip order rows (measured with the
// study's nine runs alone: order 0.95, |p - 2| / 2 = 0.52; the error constant 3.1 times its
// estimate, |log2| 1.65; the extrapolated W 2.6e-3 off). A factor 1.05 on the solid
// contact's mu (core/contact/solid.cc; the oracle's and the rows' mu unchanged) fails the tip's
// friction (3.5 % against 1.2 %) and the Coulomb row (5 %).
// THE CONTACT PENALTY: the foam at the wall is crushed radially about 30 times (lambda_r = 0.03
// at the wall, oracle), so the wall elements are microns thick; at the default penalty_factor
// 0.1 the nodes sink about 6 um into the needle, more than that, and at n = 12 three rows of
// nodes touched the body; with 1 they sink 0.6 um (the contact's stable increment falls by
// sqrt(2 / 1.1) = 1.35).
// Run time: 153 s of one core's CPU time (127 s before the strip's order study took the n + n
// family, of which it is now about 50 s). Earlier, in wall time with both cores busy, about
// 190 s: parts 1-3 about 127 s (the 48 mm tip 29 s, the thesis cone at n = 6 19 s, the strip's
// order study then 32 s, the oracle 4 s), part 4 about 65 s (the 48 mm tip with friction 29 s,
// the 12 mm tip at n = 6 14 s, at density x 2 9 s, the other two cones 14 s, its slices 2 s).
// CSV: with STITCHSIM_VERIFY_OUT set, cavity_strip.csv (the oracle's radial fields) and
// cavity_cone.csv (the thesis cone's body pressure along the depth, n = 4 and 6).
#include "verification/cases/cavity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/contact/needle_surface.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "io/material_reader.h"
#include "scenes/needle.h"
#include "verification/cases/cases.h"
#include "verification/oracles/cavity_expansion.h"
#include "verification/suite.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

// The pieces the case shares with cavity_strip.cc and cavity_friction.cc (cavity.h).
using namespace cavity;

namespace {

CrushableFoamParameters Foam() {
  CrushableFoamParameters f = ReadFoamMaterial(DataPath("foam/rohacell_71rist.toml")).parameters;
  f.damage.reset();
  return f;
}

// The needle profile's wall slope dr/dy at the radius a on its tip (bisection on the height).
double TipSlope(const NeedleSurface& n, double a) {
  double lo = n.y_low(), hi = n.base_y() + kR;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (n.ProfileRadius(mid) < a ? lo : hi) = mid;
  }
  const double y = 0.5 * (lo + hi), h = 1e-7;
  return (n.ProfileRadius(y + h) - n.ProfileRadius(y - h)) / (2.0 * h);
}

// The oracle: the slice in plane strain from a0 to R.
PlaneSlice RunPlaneSlice(const CrushableFoamParameters& foam) {
  PlaneSlice plane;
  Stopwatch ow;
  plane.spec.initial_radius = kA0;
  plane.spec.final_radius = kR;
  plane.spec.outer_radius = kB0;
  plane.spec.elements = 400;
  plane.spec.increments = 200;
  plane.result = oracles::ExpandCavity(foam, plane.spec);
  plane.wall = ow.Seconds();
  plane.p0 = plane.result.pressure.back();
  plane.w0 = plane.result.work.back();
  return plane;
}

// The thesis's cone at n = 4 and 6.
struct ThesisCones {
  ConeResult c4, c6;
};

// Part 2: the thesis's cone, its crushing part against the slice's bracket (plane strain, and
// the tip's axial push carried as shear) and its body pressure reported.
ThesisCones AddThesisConeRows(const CrushableFoamParameters& foam, double sc0,
                              const PlaneSlice& plane, std::vector<CheckRow>* rows) {
  ConeSpec thesis;
  thesis.window_lo = 8e-3;
  thesis.window_hi = 11e-3;
  ConeSpec thesis6 = thesis;
  thesis6.n = 6;
  ThesisCones cones;
  cones.c4 = RunCone(foam, thesis);
  cones.c6 = RunCone(foam, thesis6);
  const ConeResult &c4 = cones.c4, &c6 = cones.c6;
  scenes::needle::NeedleSetup probe;
  probe.profile.tip = NeedleProfile::Tip::kCone;
  probe.profile.radius = kR;
  probe.profile.tip_length = scenes::needle::kTipLength;
  probe.profile.length = 30e-3;
  const NeedleSurface needle("needle", probe.profile, {0.0, 0.0, 0.0}, Amplitude{});
  oracles::CavityExpansionSpec slanted = plane.spec;
  slanted.elements = 200;  // the bracket's width is what counts: 200 x 100 give it to 1e-3 of W
  slanted.increments = 100;
  slanted.wall_shear_ratio = [&needle](double a) { return TipSlope(needle, a); };
  slanted.body_increments = 20;  // c from the tip's last slope (0 at the fillet's end) to 0
  const oracles::CavityExpansionResult pushed = oracles::ExpandCavity(foam, slanted);
  const double w1 = pushed.work.back(), p1 = pushed.pressure.back();
  for (const ConeResult* c : {&c4, &c6})
    std::fprintf(stderr,
                 "  cone n = %d: crushing part (d = %.0f..%.0f mm) %.4f N; body pressure at "
                 "depth %.0f..%.0f mm %.4f sigma_c0; %ld steps, %.2f s, KE/IE late %.1e\n",
                 c == &c4 ? 4 : 6, thesis.window_lo * 1e3, thesis.window_hi * 1e3, c->crushing,
                 kBandLo * 1e3, kBandHi * 1e3, c->body_pressure / sc0, c->steps, c->wall, c->ke_ie);
  std::fprintf(stderr,
               "  slice with the tip's push as shear (c = tan phi): W1 %.5f N, p %.6f sigma_c0; "
               "plane strain W0 %.5f N, p %.6f sigma_c0\n",
               w1, p1 / sc0, plane.w0, plane.p0 / sc0);
  const double tol_cone =
      (w1 - plane.w0) / plane.w0 + std::abs(c6.crushing - c4.crushing) / plane.w0;
  rows->push_back(MakeBoundedErrorRow(kName,
                                      "cone n=6: crushing part, tip inside [N] vs slice W(R)",
                                      plane.w0, c6.crushing, tol_cone, c4.wall + c6.wall));
  rows->push_back(MakeInfoRow(kName, "cone n=6: body pressure [sigma_c0] vs slice p(R)",
                              plane.p0 / sc0, c6.body_pressure / sc0, 0.0));
  return cones;
}

// Part 3: the slender cones, the body pressure's slender limit against the slice's p(R).
void AddSlenderConeRows(const CrushableFoamParameters& foam, double sc0, const PlaneSlice& plane,
                        std::vector<CheckRow>* rows) {
  const double tips[3] = {12e-3, 24e-3, 48e-3};
  double ps[3];
  double slender_wall = 0.0;
  for (int k = 0; k < 3; ++k) {
    ConeSpec sl;
    sl.tip_length = tips[k];
    sl.mass_scaling = kSlenderMassScaling;
    const ConeResult r = RunCone(foam, sl);
    ps[k] = r.body_pressure;
    slender_wall += r.wall;
    std::fprintf(stderr,
                 "  slender cone L = %.0f mm (%.2f deg, density x %.0f): body pressure %.5f "
                 "sigma_c0; %ld steps, %.2f s, KE/IE late %.1e\n",
                 tips[k] * 1e3, std::atan(kR / tips[k]) * 180.0 / M_PI, sl.mass_scaling,
                 r.body_pressure / sc0, r.steps, r.wall, r.ke_ie);
  }
  ConeSpec fine;
  fine.tip_length = tips[0];
  fine.mass_scaling = kSlenderMassScaling;
  fine.n = 6;
  const ConeResult f12 = RunCone(foam, fine);
  ConeSpec light = fine;
  light.n = 4;
  light.mass_scaling = scenes::needle::kMassScaling;
  const ConeResult l12 = RunCone(foam, light);
  slender_wall += f12.wall + l12.wall;
  // The body pressure is a smooth function of the slope t = tan(theta) = R / L: p0 + a1 t +
  // a2 t^2 + O(t^3); the three cones (t halved each time) give p0 with a1 and a2 eliminated,
  // and its error estimate is the change from the order-1-only extrapolation of the two
  // slimmest (the a2 term there), with Roache's safety factor 1.25; plus the mesh error,
  // bounded by the change of the widest cone's pressure from n = 4 to 6, the quasi-static
  // error, bounded by its change from the density x 10 to x 2 (the widest cone moves the foam
  // fastest), and the oracle's.
  const double one_term = 2.0 * ps[2] - ps[1];
  const double two_term = (8.0 * ps[2] - 6.0 * ps[1] + ps[0]) / 3.0;
  const double mesh = std::abs(f12.body_pressure - ps[0]);
  const double inertia = std::abs(l12.body_pressure - ps[0]);
  const double order = std::log2((ps[1] - ps[0]) / (ps[2] - ps[1]));
  std::fprintf(stderr,
               "  slender limit: %.5f sigma_c0 (orders 1 and 2 eliminated), %.5f (order 1 only); "
               "observed order over the three %.3f; L = 12 mm at n = 6: %.5f sigma_c0, at "
               "density x %.0f: %.5f sigma_c0\n",
               two_term / sc0, one_term / sc0, order, f12.body_pressure / sc0,
               scenes::needle::kMassScaling, l12.body_pressure / sc0);
  rows->push_back(MakeBoundedErrorRow(
      kName,
      "slender cones 7.1/3.6/1.8 deg: body pressure at the slender limit [sigma_c0] vs slice p(R)",
      plane.p0 / sc0, two_term / sc0,
      (1.25 * std::abs(two_term - one_term) + mesh + inertia) / plane.p0 + 5e-4, slender_wall));
}

// The thesis cone's body pressure along the depth, n = 4 and 6 (cavity_cone.csv).
void WriteConeProfiles(const ThesisCones& cones) {
  const ConeResult &c4 = cones.c4, &c6 = cones.c6;
  std::string text = "depth_mm,body_pressure_n4_mpa,body_pressure_n6_mpa\n";
  char line[128];
  for (std::size_t k = 0; k < std::min(c4.profile.size(), c6.profile.size()); ++k) {
    std::snprintf(line, sizeof line, "%.1f,%.6g,%.6g\n", k + 0.5, c4.profile[k] * 1e-6,
                  c6.profile[k] * 1e-6);
    text += line;
  }
  WriteCaseFile("cavity_cone.csv", text);
}

}  // namespace

namespace cavity {

ConeResult RunCone(const CrushableFoamParameters& foam, const ConeSpec& cs) {
  scenes::needle::NeedleSetup c;
  c.profile.tip = NeedleProfile::Tip::kCone;
  c.profile.radius = kR;
  c.profile.tip_length = cs.tip_length;
  c.profile.length = cs.tip_length + 20e-3;
  c.d_end = std::max(cs.tip_length + cs.body, cs.window_hi + 0.2e-3);
  const double height = c.d_end + 1.5e-3;
  const double h = (kR - kA0) / cs.n;
  c.mesh = scenes::needle::Disc(height, static_cast<int>(std::lround(height / h)), 1.0,
                                cs.n + static_cast<int>(std::lround(2.5 * cs.n)));
  c.mesh.r_inner = kA0;
  c.mesh.r_core = kR;
  c.mesh.elements_core = cs.n;
  c.mesh.grading_r = 6.0;
  c.mass_scaling = cs.mass_scaling;
  Model m;
  const scenes::needle::SplitContact* split = nullptr;
  const scenes::needle::Scene scene = scenes::needle::Build(
      foam, c, scenes::needle::kSpeed, m,
      [&split, &cs](const Model& model, const std::string& set,
                    std::shared_ptr<const NeedleSurface> needle,
                    const SolidNodeContact::Settings& s0) -> std::unique_ptr<ForceContributor> {
        SolidNodeContact::Settings s = s0;
        s.friction = cs.friction;
        s.penalty_factor = kConePenalty;
        auto contact = std::make_unique<scenes::needle::SplitContact>(model, set, needle, s);
        split = contact.get();
        return contact;
      });
  ExplicitSettings es;
  es.duration = scene.duration;
  es.output_interval = 1e-300;
  // No mass scaling here: Build has scaled the foam's density already.
  PreparedRun run = PrepareRun(std::move(m), {}, es);
  ExplicitSolver solver(run.model, run.settings);
  struct Sample {
    double d, ie, tip;
  };
  std::vector<Sample> s;
  ConeResult out;
  solver.AddObserver([&](const StepInfo& i) {
    s.push_back({scene.Penetration(i.time), i.ledger->internal, split->split().tip_friction_y});
    if (!i.final) return;
    for (double z = 0.0; z + 1e-3 <= height + 1e-12; z += 1e-3)
      out.profile.push_back(scenes::needle::BodyPressure(split->body_nodes(), kR,
                                                         scene.top - z - 1e-3, scene.top - z));
    out.body_pressure = scenes::needle::BodyPressure(split->body_nodes(), kR, scene.top - kBandHi,
                                                     scene.top - kBandLo);
    out.body_friction = scenes::needle::BodyFrictionTraction(
        split->body_nodes(), kR, scene.top - kBandHi, scene.top - kBandLo);
    out.sliding = static_cast<double>(split->split().body_sliding) / split->split().body_nodes;
  });
  Stopwatch w;
  const RunResult r = solver.Run();
  out.wall = w.Seconds();
  out.steps = r.steps;
  out.ke_ie = r.kinetic_over_internal_late;
  if (r.status != RunStatus::kCompleted || s.size() < 2) {
    out.body_pressure = NAN;
    return out;
  }
  {
    double sum = 0.0;
    int count = 0;
    for (const Sample& x : s)
      if (x.d >= c.d_end - 1e-3) {
        sum += x.tip;
        ++count;
      }
    out.tip_friction = sum / count;
  }
  if (cs.window_hi > cs.window_lo) {
    auto ie = [&](double d) {
      return scenes::needle::AtPenetration(s, d, [](const Sample& x) { return x.ie; });
    };
    out.crushing = (ie(cs.window_hi) - ie(cs.window_lo)) / (cs.window_hi - cs.window_lo);
  }
  return out;
}

}  // namespace cavity

std::vector<CheckRow> RunCavity() {
  std::vector<CheckRow> rows;
  const CrushableFoamParameters foam = Foam();
  const double sc0 = foam.hardening.sigma_c.front();
  const PlaneSlice plane = RunPlaneSlice(foam);
  AddStripRows(foam, sc0, plane, &rows);
  if (CaseOutputWanted()) WriteStripFields(plane.result);
  const ThesisCones cones = AddThesisConeRows(foam, sc0, plane, &rows);
  AddSlenderConeRows(foam, sc0, plane, &rows);
  if (CaseOutputWanted()) WriteConeProfiles(cones);
  AddFrictionRows(foam, sc0, &rows);
  return rows;
}

}  // namespace stitchsim::cases
