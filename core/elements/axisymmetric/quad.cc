#include "core/elements/axisymmetric/quad.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/base/error.h"
#include "core/elements/axisymmetric/geometry.h"

namespace stitchsim {

using axisym_geometry::kTwoPi;
using axisym_geometry::TwiceArea;

namespace {

// integral N_a r dA over the quad (r, z) by 2 x 2 Gauss, exact for the bilinear map: the
// integrand N_a r det J is at most cubic in each of xi and eta.
void MomentIntegrals(const double* r, const double* z, double* m) {
  const double g = 1.0 / std::sqrt(3.0);
  const double xi_a[4] = {-1.0, 1.0, 1.0, -1.0}, eta_a[4] = {-1.0, -1.0, 1.0, 1.0};
  for (int a = 0; a < 4; ++a) m[a] = 0.0;
  for (int p = 0; p < 4; ++p) {
    const double xi = g * xi_a[p], eta = g * eta_a[p];
    double N[4], dxi[4], deta[4];
    for (int a = 0; a < 4; ++a) {
      N[a] = 0.25 * (1.0 + xi_a[a] * xi) * (1.0 + eta_a[a] * eta);
      dxi[a] = 0.25 * xi_a[a] * (1.0 + eta_a[a] * eta);
      deta[a] = 0.25 * eta_a[a] * (1.0 + xi_a[a] * xi);
    }
    double rr = 0.0, r_xi = 0.0, r_eta = 0.0, z_xi = 0.0, z_eta = 0.0;
    for (int a = 0; a < 4; ++a) {
      rr += N[a] * r[a];
      r_xi += dxi[a] * r[a];
      r_eta += deta[a] * r[a];
      z_xi += dxi[a] * z[a];
      z_eta += deta[a] * z[a];
    }
    const double J = r_xi * z_eta - r_eta * z_xi;
    for (int a = 0; a < 4; ++a) m[a] += N[a] * rr * J;
  }
}

}  // namespace

AxisymQuadGroup::AxisymQuadGroup(std::string name, std::shared_ptr<const SolidMaterial> material,
                                 AxisymQuadSettings settings)
    : SolidGroup("axisym quad", std::move(name), std::move(material), settings,
                 settings.integration == AxisymIntegration::kFull ? 4 : 1, 2) {
  if (settings_.piece_elements < 128 || settings_.piece_elements % 128 != 0)
    throw Error("axisym quad group '" + name_ +
                "': piece_elements = " + std::to_string(settings_.piece_elements) +
                " must be a positive multiple of 128 (whole tiles)");
}

int AxisymQuadGroup::AddElement(const Nodes& nodes, const std::array<int, 4>& n) {
  const int e = num_elements();
  const std::string where = "axisym quad group '" + name_ + "', element " + std::to_string(e);
  double r[4], z[4];
  for (int a = 0; a < 4; ++a) {
    if (n[a] < 0 || n[a] >= static_cast<int>(nodes.size()))
      throw Error(where + ": node " + std::to_string(n[a]) + " out of range");
    r[a] = nodes.X[0][n[a]];
    z[a] = nodes.X[1][n[a]];
    if (!(r[a] >= 0.0)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, ": node %d has r = %.6g m < 0 (r is the radius)", n[a], r[a]);
      throw Error(where + buf);
    }
  }
  const double area = 0.5 * TwiceArea(r, z);
  if (!(area > 0.0)) {
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  " (nodes %d %d %d %d): area %.6e m^2 is not positive; give the nodes "
                  "counter-clockwise in (r, z) and check that the quad is convex",
                  n[0], n[1], n[2], n[3], area);
    throw Error(where + buf);
  }
  double m[4];
  MomentIntegrals(r, z, m);
  for (double& v : m) v *= kTwoPi;
  AppendElement(n, m, std::sqrt(area));
  uc_r_.resize(global_.size(), 0.0);
  uc_z_.resize(global_.size(), 0.0);
  return e;
}

axisym_kernel::NodeView AxisymQuadGroup::ViewNodes(const Nodes& nodes) const {
  return {nodes.X[0].data(), nodes.X[1].data(), nodes.u[0].data(), nodes.u[1].data(),
          conn_.data(),      global_.data(),    uc_r_.data(),      uc_z_.data()};
}

void AxisymQuadGroup::DetectTileEvents(const Nodes& nodes, double t, bool commit, int e0, int n,
                                       const TileEventInputs& in, const double* state,
                                       unsigned char* flag, std::vector<TileEvent>& events) const {
  SolidGroup::DetectTileEvents(t, commit, e0, n,
                               {in.back, in.hourglass_back, in.viscous_back, in.points}, state,
                               flag, events, [&](int j, InversionEvent& ev) {
                                 const int e = e0 + j;
                                 ev.r = in.r_scale * in.r[j];
                                 double z = 0.0;
                                 for (int a = 0; a < 4; ++a)
                                   z += 0.25 * nodes.Position(global_[conn_[4 * e + a]], 1);
                                 ev.z = z;
                                 ev.area = in.area_scale * in.area[j];
                               });
}

void AxisymQuadGroup::PreparePieces(int tile, std::size_t work_size, int points_per_tile) {
  const int ne = num_elements();
  if (pieces_for_ == ne) return;
  const int size = settings_.piece_elements;
  const int np = std::max(1, (ne + size - 1) / size);
  const int pts = points_per_tile;
  pieces_.assign(np, Piece{});
  std::vector<int> count(np, 0);
  // A node belongs to the first piece that touches it; a later piece defers its forces on it.
  std::vector<int> owner(global_.size(), -1);
  defer_.assign(ne, 0);
  for (int e = 0; e < ne; ++e) {
    const int k = e / size;
    for (int a = 0; a < 4; ++a) {
      int& o = owner[conn_[4 * e + a]];
      if (o < 0) o = k;
      if (o != k) {
        defer_[e] |= static_cast<unsigned char>(1u << a);
        ++count[k];
      }
    }
  }
  num_deferred_ = 0;
  for (int k = 0; k < np; ++k) {
    Piece& p = pieces_[k];
    p.begin = k * size;
    p.end = std::min(ne, (k + 1) * size);
    SizeScratch(p, tile, work_size, pts);
    p.deferred_node.resize(count[k]);
    p.deferred_r.resize(count[k]);
    p.deferred_z.resize(count[k]);
    num_deferred_ += count[k];
  }
  tile_sums_.assign(static_cast<std::size_t>(kTileSums) * ((ne + tile - 1) / tile), 0.0);
  pieces_for_ = ne;
}

void AxisymQuadGroup::RunPieces(StepPool* pool, const std::function<void(int)>& piece) const {
  const int n = num_pieces();
  if (pool && n > 1)
    pool->Run(n, piece);
  else
    for (int k = 0; k < n; ++k) piece(k);
}

void AxisymQuadGroup::FinishPieces(Nodes& nodes, bool commit, int tile, PassEnergies& de) {
  double* F0 = nodes.f[0].data();
  double* F1 = nodes.f[1].data();
  for (const Piece& p : pieces_)
    for (int i = 0; i < p.num_deferred; ++i) {
      F0[p.deferred_node[i]] -= p.deferred_r[i];
      F1[p.deferred_node[i]] -= p.deferred_z[i];
    }
  for (const Piece& p : pieces_) {
    std::size_t ev = 0;
    for (int e0 = p.begin; e0 < p.end; e0 += tile) {
      const double* sums = &tile_sums_[static_cast<std::size_t>(kTileSums) * (e0 / tile)];
      if (!full()) de.artificial += sums[0];
      de.viscous += sums[1];
      de.internal = axisym_kernel::AddLanes(de.internal, sums + 2);
      // The tile's events in element order (SolidGroup::ReplayEvents).
      ReplayEvents(p.events, &ev, std::min(p.end, e0 + tile), commit, de);
    }
  }
}

SolidEnergies AxisymQuadGroup::FinishPass(const Nodes& nodes, double t, bool commit,
                                          const PassEnergies& de, StepPool* pool) {
  if (commit) {
    // The committed displacement, in pieces of nodes (each its own entries) on the threads.
    constexpr int kNodePiece = 8192;
    const int nl = static_cast<int>(global_.size());
    const std::function<void(int)> copy = [&](int k) {
      for (int l = k * kNodePiece; l < std::min(nl, (k + 1) * kNodePiece); ++l) {
        uc_r_[l] = nodes.u[0][global_[l]];
        uc_z_[l] = nodes.u[1][global_[l]];
      }
    };
    const int np = (nl + kNodePiece - 1) / kNodePiece;
    if (pool && np > 1)
      pool->Run(np, copy);
    else
      for (int k = 0; k < np; ++k) copy(k);
  }
  return EndPass(t, commit, de);
}

template class SolidGroup<4, AxisymQuadSettings, InversionEvent>;

}  // namespace stitchsim
