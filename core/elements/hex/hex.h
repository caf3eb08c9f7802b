#ifndef STITCHSIM_CORE_ELEMENTS_HEX_HEX_H_
#define STITCHSIM_CORE_ELEMENTS_HEX_HEX_H_

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/elements/solid_group.h"
#include "core/elements/truss.h"  // StableIncrement
#include "core/materials/solid_material.h"
#include "core/model/nodes.h"

namespace stitchsim {

// Integration of the hexahedron (see HexGroup).
enum class HexIntegration {
  kReduced,  // one point with hourglass control (C3D8R-like), the default
  kFull,     // 2 x 2 x 2 Gauss points, no hourglass control (C3D8-like)
};

// Element-group settings, ABAQUS/Explicit-like defaults (the shared ones: SolidSettings, in
// core/elements/solid_group.h). The hourglass coefficients for this element:
//   Stiffness form: k = hourglass_stiffness * G * V * (b_ia b_ia) [N/m], the quad's
//   normalisation. For a cube of side h (b.b = 3 / (2 h^2), gamma.gamma = 8) at nu = 0 the mode
//   energy is then 24 x 0.005 = 12 % of that of the fully integrated trilinear element for the
//   three modes like xi eta, and 54 x 0.005 = 27 % for xi eta zeta (their exact energies
//   2 G d^2 h and 8/9 G d^2 h for nodal amplitude d): stiffer than the quad's 4 %, still well
//   below the physical mode.
//   Viscous form: c = hourglass_viscosity / 16 * rho * c_d * V * sqrt(2 b.b / 3) [kg/s]: for a
//   cube of side h with its lumped masses rho h^3 / 8 each mode then has the damping fraction
//   hourglass_viscosity at the frequency 2 c_d / h (the quad's normalisation carried to 8
//   nodes; it is added to xi of the stable increment).
//   element_deletion: kFull, any of the 8 points failed.
struct HexSettings : SolidSettings {
  HexIntegration integration = HexIntegration::kReduced;
};

// An inverted hexahedron found at a committed update (element, time, deleted: SolidInversion).
struct HexInversionEvent : SolidInversion {
  std::array<double, 3> x{0.0, 0.0, 0.0};  // node-average position at that time [m]
  // kReduced: the volume (the integral of det J) at mid-step or now, whichever is smaller;
  // kFull: 8 x the smallest Gauss-point det J, mid-step or now [m^3].
  double volume = 0.0;
};

// A group of 8-node trilinear hexahedra (C3D8R-like with one point, C3D8-like with kFull) in
// 3D: node dofs 0, 1, 2 = x, y, z. Node order as ABAQUS C3D8 and VTK_HEXAHEDRON: nodes 0-1-2-3
// the face zeta = -1, counter-clockwise seen from +zeta, nodes 4-5-6-7 above them (isoparametric
// signs xi = (-,+,+,-,-,+,+,-), eta = (-,-,+,+,-,-,+,+), zeta = (-,-,-,-,+,+,+,+)).
//
// Kinematics at one point (Flanagan and Belytschko 1981):
//   b_ia = (1/V) integral dN_a/dx_i dV = (1/V) dV/dx_ia, the uniform-strain vectors, computed
//   exactly as the integral of N_a n_i dA over the six (bilinear, possibly warped) faces, in
//   closed form (core/elements/hex/geometry.h), and V = (1/3) sum_a x_a . (V b_a). They
//   reproduce linear fields exactly, sum_a b_ia x_ja = delta_ij, and sum_a b_ia = 0, so a
//   linear velocity field gives its exact constant d (patch test); and V b_ia summed over the
//   elements round an interior node is the integral of N_a n_i over their outer faces, zero for
//   a node of the interior: a constant stress is in equilibrium there exactly, on any mesh of
//   (even warped) hexahedra.
// Internal force, from the power P = V sigma : d exactly: f_ia = V sigma_ij b_ja + hourglass.
// Finite deformation: as the quad. Each committed update takes du = u - u_committed, the
//   gradient L = du_i b_ja with b at the mid-step configuration x_(n-1/2) = X + (u + uc) / 2,
//   deps = sym(L), W = skew(L), the Hughes-Winget increment R = (I - W/2)^-1 (I + W/2) (the
//   Cayley transform: R = I + 2 / (1 + |w|^2) (Om + Om^2), Om = W / 2, w its axial vector)
//   rotates the stress and the hourglass forces, then the material is called. A rigid rotation
//   of any size gives deps = 0 and R exactly that rotation (the mid-step gradient of a rotation
//   Q is 2 (Q - I)(Q + I)^-1, whose Cayley transform is Q): a stressed element rotated rigidly
//   keeps p and q to round-off. Stress in the fixed (x, y, z) basis; material state scalar.
// Hourglass: four base vectors h_alpha, the nodal values of eta zeta, zeta xi, xi eta and
//   xi eta zeta; gamma_alpha,a = h_alpha,a - (h_alpha . x_i) b_ia, orthogonal to the 12 modes
//   of the rigid motions and uniform strains; q_i,alpha = gamma_alpha,a u_ia, computed for an
//   increment as (h_alpha . du_i) - (h_alpha . x_j) L_ij at mid-step, exactly zero for a linear
//   field. Forces f_ia = Q_i,alpha gamma_alpha,a (current gamma); stiffness form dQ = k dq (Q
//   rotated by R), viscous form Q = c dq / dt; work booked as artificial energy (ALLAE).
// Bulk viscosity: as the quad, q_bv I added for the force only, eps_v = tr(d), with L_b = V /
//   largest face area at mid-step (the length LS-DYNA takes for hexahedra; h for a cube), face
//   area 0.5 |d_1 x d_2| of its diagonals: q_bv = rho L_b (b1 c_d eps_v + b2^2 L_b |eps_v|
//   min(0, eps_v)), its work booked in E_VD.
// Rates: d = deps / (t - t_committed) (zero at the first update).
// Energies: E_I += V_mid 0.5 (sigma_n + sigma_(n+1)) : deps (sigma_n rotated), the same
//   trapezoid for the hourglass and bulk-viscosity work, as the quad.
// Stable increment: dt_e = (L_e / c_d) (sqrt(1 + xi^2) - xi) as the quad, L_e = 2 c_d /
//   omega_e, omega_e an upper bound of the highest frequency of the element alone with its own
//   lumped masses: omega^2 = lambda_max(V D G), G = B M^-1 B^T over the 6 strain rows (xx, yy,
//   zz and the engineering shears xy, yz, zx), <= V (lambda e^T G e + 2 G rho(S G S)), S =
//   diag(1, 1, 1, 1/sqrt 2 x 3), rho by Gershgorin, plus the hourglass stiffness's k rho(Gamma)
//   (Gamma_alpha,beta = gamma_alpha^T M^-1 gamma_beta, Gershgorin too). For a cube this is the
//   exact limit but for the hourglass term: omega^2 = 4 (3 lambda + 2 G) / (rho h^2), L_e = h at
//   nu = 0 (h sqrt((1 - nu) / (1 + nu)) in general); the hourglass term adds 0.48 G / (rho h^2),
//   6 % of omega^2 at nu = 0, although the hourglass modes are not the top mode (tested against
//   the eigenvalues of M^-1 K of single elements: cubes, bricks to 4:1, sheared and distorted,
//   nu 0 .. 0.499, the increment 0.91-0.99 of the limit). kFull: Weyl's sum over the 8 points
//   of the same bound with each point's gradients and det J (the same elements: 0.57-0.73 of
//   the limit, never above). Recomputed by the solver every
//   dt_update_interval steps only.
// Mass: m_a = rho scale_e integral N_a dV (the row sums of the consistent mass, by the 2 x 2 x 2
//   rule, exact: N_a det J is of degree <= 3 in each coordinate), for both integrations. For a
//   parallelepiped this is V / 8 per node; for a distorted element it puts the mass where the
//   volume is (the centre of mass and the lumped first moments are those of the element), as
//   the quad's row sums do, at no cost at run time.
// Deletion: an element whose material point is Failed() after its update (kFull: any point), or
//   (with delete_inverted) one that inverts, is deleted, with the bookkeeping of the quad (zero
//   stress, no force, skipped by the stable increment, mass kept, energy kept as `eroded`, the
//   second half of the step's trapezoids taken back).
// Inversion: kReduced: the volume V <= 0 at mid-step or now (the one point divides by it);
//   kFull: any Gauss point's det J <= 0 at mid-step or now. Deleted with delete_inverted, else a
//   HexInversionEvent and the run stops.
// Damage regularisation: char_length = V_0^(1/3) (the reference volume's cube root).
//
// Full integration (kFull, core/elements/hex/hex_full.cc): 2 x 2 x 2 Gauss points at
//   (+-1, +-1, +-1) / sqrt 3, point g next to node g, weight 1; each point has its own gradient
//   dN_a/dx_i, volume V_g = det J_g, strain, Hughes-Winget rotation, stress and material state
//   (one material call for the 8 x tile points). f_ia = sum_g V_g sigma_g,ij dN_a/dx_j(g). No
//   hourglass force. Bulk viscosity per element with the volume-weighted mean eps_v, added at
//   every point. Volumetric locking: as the quad, not a concern for these compressible foams
//   (no selective or B-bar integration here). Outputs: stress(e), state(e) the plain means of
//   the 8 points; point_stress, point_state per point.
//
// Loops run in tiles of elements: a gather pass into structure-of-arrays scratch, the geometry
// and kinematics passes over the tile, the material once per tile, the rare events, a scatter
// (the per-element arithmetic is not yet vectorised across the tile).
class HexGroup : public SolidGroup<8, HexSettings, HexInversionEvent> {
 public:
  HexGroup(std::string name, std::shared_ptr<const SolidMaterial> material,
           HexSettings settings = {});

  // Adds an element over nodes n[0..7] (ABAQUS C3D8 order); throws Error naming the group, the
  // element, its nodes and the volume if the volume or any Gauss-point det J is not positive.
  // Returns the element index.
  int AddElement(const Nodes& nodes, const std::array<int, 8>& n);

  // The committed update at time t (commit = true) or a trial evaluation (commit = false).
  // Adds -f_int to nodes.f; returns the cumulative energies (with the trial increment).
  SolidEnergies AddInternalForces(Nodes& nodes, double t, bool commit = true);

  // Smallest element increment (deleted elements skipped) and one element's increment [s].
  StableIncrement ComputeStableIncrement(const Nodes& nodes) const;
  double ElementIncrement(const Nodes& nodes, int e) const;
  // L_e = 2 c_d / omega_e of element e at the current configuration [m].
  double CharacteristicLengthOf(const Nodes& nodes, int e) const;

  // Volume integral det J of element e at the current configuration [m^3].
  double ElementVolume(const Nodes& nodes, int e) const;

  // SolidGroup has the rest: the lumped mass and element_mass (rho scale_e V_0), the outputs
  // (stress at the last committed update, Voigt [xx, yy, zz, xy, yz, zx] [Pa]; kFull:
  // point_stress and point_state of Gauss point g (0..7, next to node g); the element's
  // char_length is V_0^(1/3) [m]), deletion, the inversions and the energies.

 private:
  bool full() const { return settings_.integration == HexIntegration::kFull; }
  SolidEnergies AddInternalForcesReduced(Nodes& nodes, double t, bool commit);
  SolidEnergies AddInternalForcesFull(Nodes& nodes, double t, bool commit);
  // Inverted elements (flag 1: recorded at a commit, deleted with delete_inverted) and failed
  // material points (flag set to 3, the element deleted at a commit, the second halves of its
  // trapezoids back[j], hg_back[j] (may be null) and bv_back[j] taken back), found and replayed
  // in element order (SolidGroup::DetectTileEvents, ReplayEvents).
  void HandleTileEvents(const Nodes& nodes, double t, bool commit, int e0, int n,
                        const double* volume, const double* back, const double* hg_back,
                        const double* bv_back, const double* state, unsigned char* flag,
                        PassEnergies& de);
  SolidEnergies FinishPass(const Nodes& nodes, double t, bool commit, const PassEnergies& de);
  // Upper bound of omega_max^2 of element e alone [1/s^2]; *bulk_length = V / largest face
  // area [m] if not null.
  double ElementOmega2(const Nodes& nodes, int e, double* bulk_length) const;
  void ElementPositions(const Nodes& nodes, int e, double* x, double* y, double* z) const;

  // The displacement of the last committed update, 3 per local node (SolidGroup::global_) [m].
  std::vector<double> uc_;

  // Scratch of one tile (no allocation in AddInternalForces after the first call).
  TileScratch scratch_;
};

extern template class SolidGroup<8, HexSettings, HexInversionEvent>;

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_ELEMENTS_HEX_HEX_H_
