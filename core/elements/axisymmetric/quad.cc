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
    : name_(std::move(name)), material_(std::move(material)), settings_(settings) {
  const std::string where = "axisym quad group '" + name_ + "'";
  if (!material_) throw Error(where + ": no material");
  if (!(settings_.hourglass_stiffness >= 0.0) || !(settings_.hourglass_viscosity >= 0.0))
    throw Error(where + ": hourglass coefficients must be >= 0");
  if (!(settings_.bulk_linear >= 0.0) || !(settings_.bulk_quadratic >= 0.0))
    throw Error(where + ": bulk viscosity coefficients must be >= 0");
  if (settings_.piece_elements < 128 || settings_.piece_elements % 128 != 0)
    throw Error(where + ": piece_elements = " + std::to_string(settings_.piece_elements) +
                " must be a positive multiple of 128 (whole tiles)");
  num_state_ = material_->num_state();
  rho_ = material_->density();
  shear_ = material_->shear_modulus();
  lambda_ = material_->bulk_modulus() - 2.0 * shear_ / 3.0;
  wave_speed_ = material_->WaveSpeed(rho_);
  if (!(rho_ > 0.0) || !(wave_speed_ > 0.0) || !std::isfinite(wave_speed_))
    throw Error(where + ": the material '" + material_->name() +
                "' needs a density > 0 and a finite wave speed");
}

int AxisymQuadGroup::LocalNode(int global) {
  if (global >= static_cast<int>(local_of_.size())) local_of_.resize(global + 1, -1);
  if (local_of_[global] < 0) {
    local_of_[global] = static_cast<int>(global_.size());
    global_.push_back(global);
    uc_r_.push_back(0.0);
    uc_z_.push_back(0.0);
  }
  return local_of_[global];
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
  for (int a = 0; a < 4; ++a) {
    conn_.push_back(LocalNode(n[a]));
    moment_.push_back(kTwoPi * m[a]);
  }
  stress_.insert(stress_.end(), 6, 0.0);
  const std::size_t s0 = state_.size();
  state_.resize(s0 + num_state_, 0.0);
  if (num_state_) material_->InitState(&state_[s0]);
  if (full()) {
    point_stress_.insert(point_stress_.end(), 24, 0.0);
    const std::size_t p0 = point_state_.size();
    point_state_.resize(p0 + 4 * num_state_, 0.0);
    for (int g = 0; g < 4 && num_state_; ++g)
      material_->InitState(&point_state_[p0 + g * num_state_]);
  }
  hourglass_.insert(hourglass_.end(), 2, 0.0);
  bulk_stress_.push_back(0.0);
  vol_rate_.push_back(0.0);
  energy_.push_back(0.0);
  density_scale_.push_back(1.0);
  sqrt_scale_.push_back(1.0);
  char_length_.push_back(std::sqrt(area));
  deleted_.push_back(0);
  return e;
}

std::array<int, 4> AxisymQuadGroup::element_nodes(int e) const {
  return {global_[conn_[4 * e]], global_[conn_[4 * e + 1]], global_[conn_[4 * e + 2]],
          global_[conn_[4 * e + 3]]};
}

void AxisymQuadGroup::Delete(int e) {
  deleted_[e] = 1;
  ++num_deleted_;
  std::fill(&stress_[6 * e], &stress_[6 * e] + 6, 0.0);
  if (full()) std::fill(&point_stress_[24 * e], &point_stress_[24 * e] + 24, 0.0);
  hourglass_[2 * e] = hourglass_[2 * e + 1] = 0.0;
  bulk_stress_[e] = vol_rate_[e] = 0.0;
  energies_.eroded += energy_[e];
}

axisym_kernel::NodeView AxisymQuadGroup::ViewNodes(const Nodes& nodes) const {
  return {nodes.X[0].data(), nodes.X[1].data(), nodes.u[0].data(), nodes.u[1].data(),
          conn_.data(),      global_.data(),    uc_r_.data(),      uc_z_.data()};
}

void AxisymQuadGroup::DetectTileEvents(const Nodes& nodes, double t, bool commit, int e0, int n,
                                       const TileEventInputs& in, const double* state,
                                       unsigned char* flag, std::vector<TileEvent>& events) const {
  const int ns = num_state_;
  const bool check_failure = settings_.element_deletion && ns > 0;
  for (int j = 0; j < n; ++j) {
    const int e = e0 + j;
    if (flag[j] == 1 && commit) {
      TileEvent te;
      te.element = e;
      te.inverted = true;
      InversionEvent& ev = te.inversion;
      ev.element = e;
      ev.time = t;
      ev.r = in.r_scale * in.r[j];
      double z = 0.0;
      for (int a = 0; a < 4; ++a) z += 0.25 * nodes.Position(global_[conn_[4 * e + a]], 1);
      ev.z = z;
      ev.area = in.area_scale * in.area[j];
      ev.deleted = settings_.delete_inverted;
      events.push_back(te);
    } else if (flag[j] == 0 && check_failure) {
      bool failed = false;
      for (int g = 0; g < in.points; ++g)
        failed = failed || material_->Failed(state + ns * (in.points * j + g));
      if (!failed) continue;
      flag[j] = 3;
      TileEvent te;
      te.element = e;
      te.back = in.back[j];
      if (in.hourglass_back) te.hourglass_back = in.hourglass_back[j];
      te.viscous_back = in.viscous_back[j];
      events.push_back(te);
    }
  }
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
    p.deps.resize(6 * pts);
    p.work.resize(work_size);
    p.stress.resize(6 * pts);
    p.state.resize(std::max(1, num_state_) * pts);
    p.hg.resize(2 * tile);
    p.length.resize(pts);
    p.flag.resize(tile);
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
      // The tile's events in element order. A failed element: deleted at t_n, its forces f_n
      // are never applied: of each trapezoid only the half of the forces at t_(n-1) did work
      // (the central difference pairs f_n with the next half step), so the other half is taken
      // back.
      const int e1 = std::min(p.end, e0 + tile);
      for (; ev < p.events.size() && p.events[ev].element < e1; ++ev) {
        const TileEvent& te = p.events[ev];
        if (te.inverted) {
          inversions_.push_back(te.inversion);
          if (te.inversion.deleted) Delete(te.element);
          continue;
        }
        de.internal -= te.back;
        if (!full()) de.artificial -= te.hourglass_back;
        de.viscous -= te.viscous_back;
        if (commit) {
          energy_[te.element] -= te.back;
          Delete(te.element);
        }
      }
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
    t_committed_ = t;
    has_committed_ = true;
  }
  SolidEnergies out = energies_;
  out.internal += de.internal;
  out.artificial += de.artificial;
  out.viscous += de.viscous;
  if (commit) energies_ = out;
  return out;
}

void AxisymQuadGroup::AddLumpedMass(Nodes& nodes) const {
  for (int e = 0; e < num_elements(); ++e) {
    const double f = rho_ * density_scale_[e];
    for (int a = 0; a < 4; ++a) nodes.mass[global_[conn_[4 * e + a]]] += f * moment_[4 * e + a];
  }
}

double AxisymQuadGroup::element_mass(int e) const {
  const double* m = &moment_[4 * e];
  return rho_ * density_scale_[e] * (m[0] + m[1] + m[2] + m[3]);
}

double AxisymQuadGroup::pressure(int e) const {
  const double* s = stress(e);
  return -(s[0] + s[1] + s[2]) / 3.0;
}

double AxisymQuadGroup::mises(int e) const {
  const double* s = stress(e);
  const double p = (s[0] + s[1] + s[2]) / 3.0;
  const double a = s[0] - p, b = s[1] - p, c = s[2] - p;
  const double ss = a * a + b * b + c * c + 2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
  return std::sqrt(1.5 * ss);
}

std::vector<int> AxisymQuadGroup::DeletedElements() const {
  std::vector<int> out;
  for (int e = 0; e < num_elements(); ++e)
    if (deleted_[e]) out.push_back(e);
  return out;
}

}  // namespace stitchsim
