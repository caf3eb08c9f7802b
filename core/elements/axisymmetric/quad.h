#ifndef STITCHSIM_CORE_ELEMENTS_AXISYMMETRIC_QUAD_H_
#define STITCHSIM_CORE_ELEMENTS_AXISYMMETRIC_QUAD_H_

#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/base/step_pool.h"
#include "core/elements/axisymmetric/kernel.h"
#include "core/elements/solid_group.h"
#include "core/elements/truss.h"  // StableIncrement
#include "core/materials/solid_material.h"
#include "core/model/nodes.h"

namespace stitchsim {

// Integration of the quad (see AxisymQuadGroup).
enum class AxisymIntegration {
  kReduced,  // one point with hourglass control (CAX4R-like), the default
  kFull,     // 2 x 2 Gauss points, no hourglass control (CAX4-like)
};

// Element-group settings, ABAQUS/Explicit-like defaults (the shared ones: SolidSettings, in
// core/elements/solid_group.h). The hourglass coefficients for this element:
//   Stiffness form: k = hourglass_stiffness * G * V * (b_ia b_ia) [N/m]. 0.005 is the factor
//   ABAQUS scales the shear modulus by for the displacement hourglass stiffness of solids; with
//   this normalisation a square element's hourglass stiffness is 8 * 0.005 = 4 % of that of the
//   fully integrated bilinear element (nu = 0, plane), enough to suppress the mode, too small
//   to stiffen bending noticeably.
//   Viscous form: c = hourglass_viscosity / 4 * rho * c_d * V * sqrt(b_ia b_ia / 2) [kg/s]:
//   for a square of side h the mode then decays at 4 * hourglass_viscosity * c_d / h, i.e.
//   hourglass_viscosity is its damping fraction at the element frequency 2 c_d / h (0.1 as the
//   usual Flanagan-Belytschko/LS-DYNA default; it is added to xi of the stable increment).
//   delete_inverted: an element inverts when its centroid Jacobian is <= 0 (kFull: any Gauss
//   point's).
struct AxisymQuadSettings : SolidSettings {
  AxisymIntegration integration = AxisymIntegration::kReduced;
  // Elements per piece of the threaded loops (a multiple of 128, whole tiles of both kernels):
  // fixed by the mesh, never by the thread count. Smaller pieces only for tests.
  int piece_elements = 4096;
};

// An element found inverted (centroid Jacobian <= 0; kFull: any Gauss point's) at a committed
// update (element, time, deleted: SolidInversion).
struct InversionEvent : SolidInversion {
  double r = 0.0, z = 0.0;  // node-average position at that time [m]
  // Signed area (4 x centroid Jacobian) [m^2]; kFull: 4 x the smallest Gauss-point Jacobian at
  // the current configuration (or the mid-step one if that is smaller).
  double area = 0.0;
};

// A group of 4-node axisymmetric quads with one-point integration (CAX4R-like), or with 2 x 2
// Gauss points (kFull, CAX4-like; see "Full integration" below).
//
// Geometry: node dof 0 is the radius r, dof 1 the axial z (dof 2 is unused: the group puts no
// force on it, so keep gravity[2] = 0). Nodes are given counter-clockwise in (r, z); r >= 0.
// Every quantity is for the full 360 degrees (as ABAQUS reports axisymmetric reactions).
//
// Kinematics at one point, x_c the node average (the isoparametric centre xi = eta = 0):
//   b_ia = dN_a/dx_i at the centre, the Flanagan-Belytschko uniform-strain vectors (for a
//   bilinear quad the mean gradient over the element equals the centre gradient):
//   b_r = [z1 - z3, z2 - z0, z3 - z1, z0 - z2] / (2A), b_z = [r3 - r1, r0 - r2, r1 - r3, r2 - r0]
//   / (2A), A the area; d_rr = b_r.v_r, d_zz = b_z.v_z, d_rz = (b_z.v_r + b_r.v_z) / 2 and the
//   hoop rate d_tt = mean(v_r) / r_c with r_c = mean(r_a): both are the fields' values at the
//   centre, so a linear field u_r = a r gives d_tt = a exactly (patch test). Volume
//   V = 2 pi r_c A (the one-point rule of 2 pi integral r dA).
// Internal force, from the power P = V sigma : d exactly:
//   f_ra = V (s_rr b_ra + s_rz b_za) + s_tt 2 pi A / 4,  f_za = V (s_rz b_ra + s_zz b_za).
// Finite deformation: each committed update takes du = u - u_committed (the group keeps the
//   displacement of its last update per node, so nothing depends on how a solver stores v),
//   deps = sym(grad du) and W = skew(grad du) with grad at the mid-step configuration
//   x_(n-1/2) = X + (u + u_committed) / 2, rotates the stress (and the hourglass force) by the
//   Hughes-Winget increment R = (I - W/2)^-1 (I + W/2) (an in-plane rotation) and then calls
//   the material. This is an incrementally objective integration of the Jaumann rate, the one
//   ABAQUS/Explicit uses for solid elements with its built-in materials: with the mid-step
//   gradient a rigid rotation of any size gives deps = 0 and R exactly that rotation, so a
//   stressed element rotated rigidly keeps p and q to round-off. Stress is stored in the fixed
//   (r, z, theta) basis; material state is taken as scalar (not rotated).
// Hourglass: gamma_a = h_a - (h . x_i) b_ia, h = (1, -1, 1, -1), orthogonal to every linear
//   field; q_i = gamma_a u_ia. Force f_ia = Q_i gamma_a; stiffness form dQ_i = k dq_i (Q rotated
//   by R too), work booked as artificial energy (ALLAE).
// Bulk viscosity: a pressure-like stress q_bv I added for the force only (not to the material
//   stress), eps_v = tr(d) [1/s], L_b = area / longest diagonal at mid-step:
//   q_bv = rho L_b (b1 c_d eps_v + b2^2 L_b |eps_v| min(0, eps_v)) (tension positive, so it
//   resists compression; q_bv eps_v >= 0), its work booked in E_VD.
// Rates: d = deps / (t - t_committed) (zero at the first update, or when t <= t_committed).
// Energies: E_I += V_mid 0.5 (sigma_n + sigma_(n+1)) : deps (sigma_n after the rotation), and
//   the same trapezoid for hourglass and bulk viscosity work, which matches the central
//   difference (each force at t_n does work over (u_(n+1) - u_(n-1)) / 2).
// Stable increment: dt_e = (L_e / c_d) (sqrt(1 + xi^2) - xi), c_d = material WaveSpeed(rho
//   scale_e), xi = b1 - b2^2 (L_b / c_d) min(0, eps_v) (times L_b / L_e when that exceeds 1).
//   L_e = 2 c_d / omega_e, omega_e an upper bound of the element's highest frequency with its
//   own lumped masses: omega^2 = lambda_max(V D B M^-1 B^T) over the 4 strain rows (rr, zz,
//   tt, rz) <= V (lambda e^T G e + 2 G rho(G')), G = B M^-1 B^T, rho by Gershgorin, plus the
//   hourglass stiffness's k gamma^T M^-1 gamma. For a square far from the axis this is the
//   exact limit 2 / omega_max at every nu (L_e = h at nu = 0, h / sqrt 2 as nu -> 1/2), where
//   area / longest diagonal is exact only as nu -> 1/2 (0.71 of the limit at nu = 0) and
//   2 area / longest diagonal is unsafe; near the axis (mass ~ r, the hoop term) area / longest
//   diagonal exceeds the limit by up to 21 %, this bound never does (tested against the
//   eigenvalues of M^-1 K). Recomputed by the solver every dt_update_interval steps only.
//   L_b = area / longest diagonal is the length of the bulk viscosity.
// Mass: m_a = rho scale_e 2 pi integral N_a r dA (the row sums of the consistent mass, 2 x 2
//   Gauss, exact), so nodes on the axis get mass.
// Deletion: an element whose material point is Failed() after its update, or (with
//   delete_inverted) one that inverts, is deleted: zero stress, no hourglass or bulk-viscosity
//   force, skipped by the stable increment. Its mass stays on its nodes (simplest, conserves
//   momentum; ABAQUS keeps it too) and its internal energy stays in E_I, reported as `eroded`.
//   Deleted at t_n, its forces f_n are never applied, so the second half of each trapezoid of
//   that step is taken back. What the ledger cannot hold exactly is the sudden removal of a
//   stressed element's force (E_KE(v_n)'s (f dt)^2 / 8m term jumps): deletion at zero stress,
//   as with damage evolved to D = 1, closes it to ~0.3 % of the eroded energy (tested). An
//   inverted element's last increment is not booked (its strain is meaningless).
// Damage regularisation: the material gets char_length = sqrt(A_0) (reference area).
//
// Full integration (settings.integration = kFull, CAX4-like;
// core/elements/axisymmetric/quad_full.cc): four
//   Gauss points (xi, eta) = (+-1, +-1) / sqrt 3, point g next to node g, weight 1. Each point
//   has its own B: dN_a/dr, dN_a/dz from the isoparametric Jacobian J_g at the point and the
//   hoop row N_a(g) / r_g, r_g = sum_a N_a(g) r_a; volume V_g = 2 pi r_g det J_g (the 2 x 2 rule
//   of 2 pi integral r dA, exact for the volume). Forces f_ra = sum_g V_g (s_rr dN_a/dr + s_rz
//   dN_a/dz) + 2 pi det J_g s_tt N_a(g), f_za = sum_g V_g (s_rz dN_a/dr + s_zz dN_a/dz), so the
//   internal power is sum_g V_g sigma_g : d_g exactly. Every point has its own stress and
//   material state, updated as the one point above (mid-step gradient at the point, its own
//   Hughes-Winget rotation, then one batched material call for the 4 x tile points, char_length
//   sqrt(A_0) at every point). No hourglass force and no artificial energy. Bulk viscosity per
//   element as above, with eps_v the volume-weighted mean sum_g V_g tr(d_g) / sum_g V_g and
//   V = sum_g V_g; its stress q_bv is added at every point. E_I: the trapezoid per point, summed.
//   Volumetric locking: not a concern for the foams this targets (plastic Poisson's ratio 0,
//   elastic nu ~ 0.3 at most: the element is compressible); a nearly incompressible material
//   would lock (no selective or B-bar integration here).
//   Outputs: stress(e) and state(e) are the plain averages of the four points (also damage D
//   and PEEQ: the mean, not the largest; point values via point_stress and point_state), and
//   element_energy(e) the sum over the points. Deletion: as soon as ANY point is Failed()
//   (ABAQUS: D_max reached at any integration location), with the bookkeeping above (half
//   trapezoid taken back for every point). Inversion: any Gauss point's det J <= 0 at mid-step
//   or at the current configuration is handled as the one-point element's inverted centroid
//   (deleted with delete_inverted, else InversionEvent and the run stops). The hoop strain of
//   a point is du_r(g) / r_g: an r-z rigid rotation moves the Gauss points radially, so unlike
//   at the centre it strains the hoop (physically: it is not a rigid motion in 3D).
//   Stable increment: omega_max^2 = lambda_max(M^-1 sum_g K_g) <= sum_g lambda_max(M^-1 K_g)
//   (Weyl), each term by the same Gershgorin bound as the one point, with that point's B and
//   V_g (tested against the eigenvalues of M^-1 K of 27 single elements, on and off the axis:
//   never below, at most 1.65x above, i.e. the increment 0.61-0.87 of the limit); the hourglass
//   settings are ignored. Mass: the same lumped mass. For a constant stress on a rectangle the
//   forces differ from the one-point ones by the exact 2 pi hr^2 / 12 (s_rz, s_zz) h_a (the
//   one-point rule misses integral (r - r_c) dN_a/dz dA): a self-equilibrated pattern (tested).
//
// Loops run in tiles of elements: a gather pass, vectorised arithmetic passes over
// structure-of-arrays scratch, the material once per tile, and a scatter pass (no virtual call
// per element, except Failed() when the material has state and deletion is on).
//
// Threads: the elements are cut into pieces of settings.piece_elements in element order (whole
// tiles), on one thread as on many. A piece has its own tile scratch and event list and writes
// only its own elements' history. A node belongs to the first piece that touches it: that
// piece subtracts its elements' forces directly; a later piece's forces on it are kept in that
// piece's deferred list and subtracted after all pieces, piece by piece in element order, so
// every node receives the same operands in the same order as in one pass over the elements.
// The energy increments are kept per tile (the kinematics' sums, the internal energy's eight
// vector lanes) and added in tile order after the pieces, with each tile's rare events
// (deletions, inversions) replayed in element order: the same sums, events and ledger as one
// pass, on any number of threads.
class AxisymQuadGroup : public SolidGroup<4, AxisymQuadSettings, InversionEvent> {
 public:
  AxisymQuadGroup(std::string name, std::shared_ptr<const SolidMaterial> material,
                  AxisymQuadSettings settings = {});

  // Adds an element over nodes n[0..3] (counter-clockwise in (r, z)); throws Error naming the
  // group, the element and the area if the area is not positive, or a node has r < 0.
  // Returns the element index.
  int AddElement(const Nodes& nodes, const std::array<int, 4>& n);

  // The committed update of the explicit step at time t (commit = true) or a trial evaluation
  // (commit = false: forces and energies at the state in nodes.u, history unchanged).
  // Adds -f_int to nodes.f; returns the cumulative energies (with the trial increment). With a
  // pool the pieces (below) run on its threads; the result is the same bit for bit.
  SolidEnergies AddInternalForces(Nodes& nodes, double t, bool commit = true,
                                  StepPool* pool = nullptr);

  // Smallest element increment (deleted elements skipped; the lowest index among equals) and
  // one element's increment [s]. With a pool the pieces run on its threads (same result).
  StableIncrement ComputeStableIncrement(const Nodes& nodes, StepPool* pool = nullptr) const;
  double ElementIncrement(const Nodes& nodes, int e) const;
  // L_e = 2 c_d / omega_e of element e at the current configuration [m] (see above).
  double CharacteristicLengthOf(const Nodes& nodes, int e) const;

  // SolidGroup has the rest: the lumped mass and element_mass (rho scale_e 2 pi integral r dA),
  // the outputs (stress at the last committed update, Voigt [rr, zz, tt, rz, 0, 0] [Pa]; kFull:
  // point_stress and point_state of Gauss point g (0..3, next to node g); the element's
  // char_length is sqrt(A_0) [m]), deletion, the inversions and the energies.

  // The pieces of the threaded loops (see "Threads" above), as of the last AddInternalForces,
  // and the number of node contributions a pass defers (nodes first touched by an earlier
  // piece): 0 for a single piece.
  int num_pieces() const { return static_cast<int>(pieces_.size()); }
  int num_deferred() const { return num_deferred_; }

 private:
  bool full() const { return settings_.integration == AxisymIntegration::kFull; }
  // The kFull versions (core/elements/axisymmetric/quad_full.cc,
  // core/elements/axisymmetric/increment.cc).
  SolidEnergies AddInternalForcesFull(Nodes& nodes, double t, bool commit, StepPool* pool);

  // Stages the two force kernels share (core/elements/axisymmetric/kernel.h has the inline ones).
  // What the rare events of a tile need per element j: the inverted element's r and area (scaled
  // arrays), the internal energy taken back if it fails now, the hourglass (may be null) and
  // bulk-viscosity work taken back likewise, and its number of material points.
  struct TileEventInputs {
    const double* r;
    double r_scale;
    const double* area;
    double area_scale;
    const double* back;
    const double* hourglass_back;
    const double* viscous_back;
    int points;
  };
  // One piece: its elements, its tile scratch and events (SolidGroup::TileScratch) and its
  // deferred node forces.
  struct Piece : TileScratch {
    int begin = 0, end = 0;          // elements [begin, end)
    std::vector<int> deferred_node;  // global node indices, in element order
    std::vector<double> deferred_r, deferred_z;
    int num_deferred = 0;  // filled by the current pass
  };
  // Energy sums per tile: [0] artificial, [1] viscous (the kinematics' sums from 0), then the
  // vector lanes of the internal energy's sum (axisym_kernel::EnergyLanes).
  static constexpr int kTileSums = 2 + axisym_kernel::kLanes;
  axisym_kernel::NodeView ViewNodes(const Nodes& nodes) const;
  // Inverted elements (recorded at a commit, deleted with delete_inverted) and failed material
  // points (the element deleted at a commit, its energy taken back): flag[j] 1 / 3.
  void DetectTileEvents(const Nodes& nodes, double t, bool commit, int e0, int n,
                        const TileEventInputs& in, const double* state, unsigned char* flag,
                        std::vector<TileEvent>& events) const;
  // (Re)builds the pieces and the node ownership when the mesh changed; sizes the scratch.
  void PreparePieces(int tile, std::size_t work_size, int points_per_tile);
  // Subtracts the deferred node forces (piece order, element order), then adds the tile sums
  // in tile order with each tile's events (elements [e0, e0 + tile)) replayed in order.
  void FinishPieces(Nodes& nodes, bool commit, int tile, PassEnergies& de);
  // Runs piece(k) for every piece: on the pool's threads, or in order on the caller.
  void RunPieces(StepPool* pool, const std::function<void(int)>& piece) const;
  // Commits (the displacement, the time, the energies) or returns the trial energies.
  SolidEnergies FinishPass(const Nodes& nodes, double t, bool commit, const PassEnergies& de,
                           StepPool* pool);
  double ElementOmega2Full(const Nodes& nodes, int e, double* bulk_length) const;
  // Upper bound of omega_max^2 of element e alone [1/s^2]; *bulk_length = area / longest
  // diagonal [m] if not null.
  double ElementOmega2(const Nodes& nodes, int e, double* bulk_length) const;

  // The displacement of the last committed update per local node (SolidGroup::global_) [m].
  std::vector<double> uc_r_, uc_z_;

  // The pieces and their scratch (no allocation in AddInternalForces after the first call),
  // each element's deferred nodes (bit a: node a belongs to an earlier piece) and the tile sums.
  std::vector<Piece> pieces_;
  std::vector<unsigned char> defer_;
  std::vector<double> tile_sums_;
  int pieces_for_ = -1;  // number of elements the pieces were built for
  int num_deferred_ = 0;
};

extern template class SolidGroup<4, AxisymQuadSettings, InversionEvent>;

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_ELEMENTS_AXISYMMETRIC_QUAD_H_
