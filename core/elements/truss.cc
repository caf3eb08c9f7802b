#include "core/elements/truss.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "core/base/error.h"
#include "core/base/memory.h"

namespace stitchsim {

TrussGroup::TrussGroup(std::string name, const TrussMaterial& material)
    : name_(std::move(name)), material_(material) {}

int TrussGroup::AddChain(const Nodes& nodes, int first_node, int num_elements, double prestrain) {
  if (num_elements < 1) throw Error("truss group '" + name_ + "': a chain needs >= 1 element");
  if (first_node < 0 || first_node + num_elements >= static_cast<int>(nodes.size()))
    throw Error("truss group '" + name_ + "': chain nodes out of range");
  if (!(prestrain > -1.0)) throw Error("truss group '" + name_ + "': prestrain must be > -1");
  Chain c{first_node, num_elements, this->num_elements()};
  // One allocation per array (a chain of 1e7 elements would otherwise grow each by doubling,
  // copying and first-touching twice its final size).
  const std::size_t total = mesh_length_.size() + static_cast<std::size_t>(num_elements);
  for (std::vector<double>* v : {&mesh_length_, &prestrain_, &rest_length_, &density_scale_})
    ReserveLarge(*v, total);
  for (int j = 0; j < num_elements; ++j) {
    const int a = first_node + j;
    double l2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double dx = nodes.X[d][a + 1] - nodes.X[d][a];
      l2 += dx * dx;
    }
    const double lm = std::sqrt(l2);
    if (!(lm > 0.0)) throw Error("truss group '" + name_ + "': zero-length element");
    mesh_length_.push_back(lm);
    prestrain_.push_back(prestrain);
    rest_length_.push_back(lm / (1.0 + prestrain));
    density_scale_.push_back(1.0);
  }
  AddPieces(c);
  chains_.push_back(c);
  return static_cast<int>(chains_.size()) - 1;
}

int TrussGroup::NodeA(int e) const {
  for (const Chain& c : chains_)
    if (e >= c.first_element && e < c.first_element + c.num_elements)
      return c.first_node + (e - c.first_element);
  assert(false && "element index out of range");
  return -1;
}

namespace {

// Elements are processed in tiles: phase 1 computes element force vectors into small buffers
// (a loop without scatter, so it vectorises), phase 2 adds T_j - T_(j-1) to each node.
constexpr int kTile = 512;

}  // namespace

void TrussGroup::AddPieces(const Chain& c) {
  for (int j = 0; j < c.num_elements; j += kPieceElements) {
    Piece p;
    p.chain = static_cast<int>(chains_.size());
    p.begin = j;
    p.end = std::min(c.num_elements, j + kPieceElements);
    p.first_tile = num_tiles_;
    num_tiles_ += (p.end - p.begin + kTile - 1) / kTile;
    pieces_.push_back(p);
  }
  tile_energy_.resize(num_tiles_);
  piece_force_.resize(6 * pieces_.size());
}

double TrussGroup::ForceStiffness() const { return material_.youngs_modulus * material_.area; }

// The tiles of piece k: every node of its elements but its first gets its whole force here
// (the piece's own elements on both sides; the chain's last node from its last element). The
// first node of a piece that does not start its chain also needs the previous piece's last
// element, so its update waits (FinishPieces); the piece keeps its first and last element's
// force vector for that.
void TrussGroup::PieceForces(int k, Nodes& nodes) const {
  const Piece& pc = pieces_[k];
  const Chain& c = chains_[pc.chain];
  const double ea = ForceStiffness();
  const double* __restrict X = nodes.X[0].data();
  const double* __restrict Y = nodes.X[1].data();
  const double* __restrict Z = nodes.X[2].data();
  const double* __restrict ux = nodes.u[0].data();
  const double* __restrict uy = nodes.u[1].data();
  const double* __restrict uz = nodes.u[2].data();
  double* __restrict fx = nodes.f[0].data();
  double* __restrict fy = nodes.f[1].data();
  double* __restrict fz = nodes.f[2].data();
  const double* __restrict lm = mesh_length_.data();
  const double* __restrict e0 = prestrain_.data();
  const double* __restrict L0 = rest_length_.data();

  alignas(64) double tx[kTile + 1], ty[kTile + 1], tz[kTile + 1];
  double cx = 0.0, cy = 0.0, cz = 0.0;  // force of the previous element on its node b
  double* const mine = &piece_force_[6 * k];
  int tile = pc.first_tile;
  for (int j0 = pc.begin; j0 < pc.end; j0 += kTile, ++tile) {
    const int n = std::min(kTile, pc.end - j0);
    const int a0 = c.first_node + j0;
    const int e0i = c.first_element + j0;
    double tile_energy = 0.0;
#pragma omp simd reduction(+ : tile_energy)
    for (int j = 0; j < n; ++j) {
      const int a = a0 + j;
      const int e = e0i + j;
      const double dX = X[a + 1] - X[a], dY = Y[a + 1] - Y[a], dZ = Z[a + 1] - Z[a];
      const double du = ux[a + 1] - ux[a], dv = uy[a + 1] - uy[a], dw = uz[a + 1] - uz[a];
      const double px = dX + du, py = dY + dv, pz = dZ + dw;
      const double l = std::sqrt(px * px + py * py + pz * pz);
      const double delta = (2.0 * (dX * du + dY * dv + dZ * dw) + (du * du + dv * dv + dw * dw)) /
                           (lm[e] * (l + lm[e]));
      const double eps = e0[e] + (1.0 + e0[e]) * delta;
      const double s = ea * eps / l;
      tx[j + 1] = s * px;
      ty[j + 1] = s * py;
      tz[j + 1] = s * pz;
      tile_energy += L0[e] * eps * eps;
    }
    tile_energy_[tile] = tile_energy;
    tx[0] = cx;
    ty[0] = cy;
    tz[0] = cz;
    // The piece's first node waits when an earlier piece of the chain holds its other element.
    const int first = j0 == pc.begin && pc.begin > 0 ? 1 : 0;
    if (first) {
      mine[0] = tx[1];
      mine[1] = ty[1];
      mine[2] = tz[1];
    }
#pragma omp simd
    for (int j = first; j < n; ++j) {
      fx[a0 + j] += tx[j + 1] - tx[j];
      fy[a0 + j] += ty[j + 1] - ty[j];
      fz[a0 + j] += tz[j + 1] - tz[j];
    }
    cx = tx[n];
    cy = ty[n];
    cz = tz[n];
  }
  mine[3] = cx;
  mine[4] = cy;
  mine[5] = cz;
  if (pc.end == c.num_elements) {
    const int last = c.first_node + c.num_elements;
    fx[last] -= cx;
    fy[last] -= cy;
    fz[last] -= cz;
  }
}

double TrussGroup::FinishPieces(Nodes& nodes) const {
  for (std::size_t k = 1; k < pieces_.size(); ++k) {
    const Piece& pc = pieces_[k];
    if (pc.begin == 0) continue;
    const int a = chains_[pc.chain].first_node + pc.begin;
    const double* first = &piece_force_[6 * k];
    const double* before = &piece_force_[6 * (k - 1) + 3];
    for (int d = 0; d < 3; ++d) nodes.f[d][a] += first[d] - before[d];
  }
  double energy = 0.0;
  for (int t = 0; t < num_tiles_; ++t) energy += tile_energy_[t];
  return 0.5 * ForceStiffness() * energy;
}

double TrussGroup::AddInternalForces(Nodes& nodes, StepPool* pool) const {
  const int n = num_pieces();
  if (pool)
    pool->Run(n, [&](int k) { PieceForces(k, nodes); });
  else
    for (int k = 0; k < n; ++k) PieceForces(k, nodes);
  return FinishPieces(nodes);
}

double TrussGroup::ElementStrain(const Nodes& nodes, int a, int e, double p[3], double* l) const {
  double dXu = 0.0, duu = 0.0, l2 = 0.0;
  for (int d = 0; d < 3; ++d) {
    const double dX = nodes.X[d][a + 1] - nodes.X[d][a];
    const double du = nodes.u[d][a + 1] - nodes.u[d][a];
    p[d] = dX + du;
    dXu += dX * du;
    duu += du * du;
    l2 += p[d] * p[d];
  }
  *l = std::sqrt(l2);
  const double delta = (2.0 * dXu + duu) / (mesh_length_[e] * (*l + mesh_length_[e]));
  return prestrain_[e] + (1.0 + prestrain_[e]) * delta;
}

std::vector<double> TrussGroup::AxialForces(const Nodes& nodes) const {
  const double ea = material_.youngs_modulus * material_.area;
  std::vector<double> out(mesh_length_.size());
  for (const Chain& c : chains_) {
    for (int j = 0; j < c.num_elements; ++j) {
      double p[3], l;
      out[c.first_element + j] =
          ea * ElementStrain(nodes, c.first_node + j, c.first_element + j, p, &l);
    }
  }
  return out;
}

void TrussGroup::ElementTangent(const Nodes& nodes, int e, double n[3], double* k_axial,
                                double* k_geometric) const {
  double p[3], l;
  const double eps = ElementStrain(nodes, NodeA(e), e, p, &l);
  for (int d = 0; d < 3; ++d) n[d] = p[d] / l;
  const double ea = material_.youngs_modulus * material_.area;
  *k_axial = ea / rest_length_[e];
  *k_geometric = ea * eps / l;
}

double TrussGroup::Increment(const Nodes& nodes, int a, int e) const {
  double p[3], l;
  ElementStrain(nodes, a, e, p, &l);
  const double wave_speed =
      std::sqrt(material_.youngs_modulus / (material_.density * density_scale_[e]));
  return std::min(l, rest_length_[e]) / wave_speed;
}

double TrussGroup::ElementIncrement(const Nodes& nodes, int e) const {
  return Increment(nodes, NodeA(e), e);
}

StableIncrement TrussGroup::ComputeStableIncrement(const Nodes& nodes) const {
  StableIncrement best{std::numeric_limits<double>::infinity(), -1};
  for (const Chain& c : chains_) {
    for (int j = 0; j < c.num_elements; ++j) {
      const double dt = Increment(nodes, c.first_node + j, c.first_element + j);
      if (dt < best.dt) best = {dt, c.first_element + j};
    }
  }
  return best;
}

void TrussGroup::AddLumpedMass(Nodes& nodes) const {
  for (const Chain& c : chains_) {
    for (int j = 0; j < c.num_elements; ++j) {
      const double half = 0.5 * element_mass(c.first_element + j);
      nodes.mass[c.first_node + j] += half;
      nodes.mass[c.first_node + j + 1] += half;
    }
  }
}

}  // namespace stitchsim
