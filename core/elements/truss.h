#ifndef STITCHSIM_CORE_ELEMENTS_TRUSS_H_
#define STITCHSIM_CORE_ELEMENTS_TRUSS_H_

#include <string>
#include <vector>

#include "core/base/step_pool.h"
#include "core/model/nodes.h"

namespace stitchsim {

// Linear elastic truss section and material (T3D2 in ABAQUS terms).
struct TrussMaterial {
  double youngs_modulus = 0.0;  // E [Pa]
  double density = 0.0;         // rho [kg/m^3], of the material as meshed
  double area = 0.0;            // A [m^2]
};

// Smallest element stable increment of a group, and which element sets it.
struct StableIncrement {
  double dt = 0.0;   // [s]
  int element = -1;  // index within the group
};

// A group of two-node truss elements (axial force only) laid out as chains: chain k has
// elements j = 0..n_k-1 joining nodes first_k + j and first_k + j + 1, so nodes are numbered
// along each fibre and a kernel needs no connectivity array.
//
// Kinematics, per element with mesh vector dX = X_b - X_a (length l_m) and du = u_b - u_a:
//   l = |dX + du|, engineering strain eps = (l - L0) / L0 with the stress-free length
//   L0 = l_m / (1 + eps0); eps0 is the prestrain the element has in the meshed state.
//   eps is evaluated as eps0 + (1 + eps0) * delta, delta = (2 dX.du + du.du) / (l_m (l + l_m)),
//   which equals (l - l_m)/l_m exactly but keeps full precision for eps ~ 1e-7.
// Force: N = E A eps (tension positive); node a receives +N (dX + du)/l, node b the opposite.
// Stored energy: 0.5 E A L0 eps^2 (exact, so the ledger needs no incremental integration).
// Mass: each element lumps rho * scale_e * A * l_m / 2 on each of its nodes (the prestrain does
// not change the mass: density refers to the meshed configuration, as with ABAQUS initial stress).
class TrussGroup {
 public:
  struct Chain {
    int first_node = 0;
    int num_elements = 0;
    int first_element = 0;
  };

  TrussGroup(std::string name, const TrussMaterial& material);

  // Adds a chain over the existing nodes first_node .. first_node + num_elements, every element
  // with prestrain eps0 (> -1). Returns the chain index.
  int AddChain(const Nodes& nodes, int first_node, int num_elements, double prestrain);

  // Adds the internal forces to nodes.f (f -= f_int) and returns the stored energy [J]. With a
  // pool the group's pieces (below) run on its threads; the result is the same bit for bit.
  double AddInternalForces(Nodes& nodes, StepPool* pool = nullptr) const;

  // The elements in pieces for threads: each chain cut every kPieceElements elements (whole
  // tiles of the kernel), fixed by the mesh alone. A piece adds every force of the nodes it
  // owns; the one node it shares with the piece before it in its chain is completed after all
  // pieces have run, with the same operands and operation as in one pass, and the energy is
  // summed tile by tile in order: the same bits as one pass, on any number of threads.
  static constexpr int kPieceElements = 8192;
  int num_pieces() const { return static_cast<int>(pieces_.size()); }

  // Axial force N [N] of every element at the current state (for output; not in the hot loop).
  std::vector<double> AxialForces(const Nodes& nodes) const;

  // Element-by-element estimate dt_e = min(l, L0) / sqrt(E / (rho scale_e)), the exact limit
  // 2 / omega_max of a free element with lumped mass; the smallest over the group.
  StableIncrement ComputeStableIncrement(const Nodes& nodes) const;
  double ElementIncrement(const Nodes& nodes, int e) const;

  // Adds this group's lumped mass to nodes.mass.
  void AddLumpedMass(Nodes& nodes) const;

  // Tangent stiffness of element e: material E A / L0 along the element and geometric N / l
  // across it; n is the unit vector a -> b. Output k_axial [N/m], k_geometric [N/m].
  void ElementTangent(const Nodes& nodes, int e, double n[3], double* k_axial,
                      double* k_geometric) const;

  const std::string& name() const { return name_; }
  const TrussMaterial& material() const { return material_; }
  const std::vector<Chain>& chains() const { return chains_; }
  int num_elements() const { return static_cast<int>(mesh_length_.size()); }
  int NodeA(int e) const;  // first node of element e
  double mesh_length(int e) const { return mesh_length_[e]; }
  double rest_length(int e) const { return rest_length_[e]; }
  double prestrain(int e) const { return prestrain_[e]; }
  double element_mass(int e) const {
    return material_.density * density_scale_[e] * material_.area * mesh_length_[e];
  }
  double density_scale(int e) const { return density_scale_[e]; }
  void set_density_scale(int e, double s) { density_scale_[e] = s; }

 private:
  // Engineering strain of element e (first node a); p = current element vector, l = |p|.
  double ElementStrain(const Nodes& nodes, int a, int e, double p[3], double* l) const;
  // Stable increment of element e (first node a).
  double Increment(const Nodes& nodes, int a, int e) const;

  struct Piece {
    int chain = 0;
    int begin = 0, end = 0;  // elements [begin, end) of the chain
    int first_tile = 0;      // index of its first tile in tile_energy_
  };
  double ForceStiffness() const;   // E A of the internal forces and their energy [N]
  void AddPieces(const Chain& c);  // before c is appended to chains_
  void PieceForces(int k, Nodes& nodes) const;
  double FinishPieces(Nodes& nodes) const;  // the shared nodes, the energy

  std::string name_;
  TrussMaterial material_;
  std::vector<Chain> chains_;
  std::vector<double> mesh_length_;    // l_m [m]
  std::vector<double> prestrain_;      // eps0 [-]
  std::vector<double> rest_length_;    // L0 [m]
  std::vector<double> density_scale_;  // fixed mass scaling factor, >= 1
  std::vector<Piece> pieces_;
  int num_tiles_ = 0;
  // Scratch of AddInternalForces: each tile's energy sum, each piece's first and last element
  // force vector (6 per piece). Written by the pieces, each only its own slots.
  mutable std::vector<double> tile_energy_, piece_force_;
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_ELEMENTS_TRUSS_H_
