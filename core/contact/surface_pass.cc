// The surface contact's surface pass (core/contact/surface.h): the solid's boundary nodes
// against the yarn's capsules.
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

#include "core/contact/grid_key.h"
#include "core/contact/surface.h"
#include "core/model/model.h"

namespace stitchsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using contact_grid::CellKey;

using contact_grid::Dot;

// The squared distance from x to the segment p0 p1, and the parameter t in [0, 1] of its nearest
// point (1 - t) p0 + t p1.
double SegmentDistance2(const double* x, const double* p0, const double* p1, double* t) {
  double e[3], l2 = 0.0, dot = 0.0;
  for (int d = 0; d < 3; ++d) {
    e[d] = p1[d] - p0[d];
    l2 += e[d] * e[d];
    dot += (x[d] - p0[d]) * e[d];
  }
  *t = l2 > 0.0 ? std::clamp(dot / l2, 0.0, 1.0) : 0.0;
  double d2 = 0.0;
  for (int d = 0; d < 3; ++d) d2 += std::pow(x[d] - p0[d] - *t * e[d], 2);
  return d2;
}

}  // namespace

double SurfaceContact::NodePenalty(const Model& model, int a) const {
  const double w = faces_->NodeOmega(model, a);
  const double k_a = model.nodes.mass[a] * w * w;
  const double k_y = *std::min_element(yarn_k_.begin(), yarn_k_.end());
  return settings_.penalty_factor * (k_a > 0.0 ? std::min(k_y, k_a) : k_y);
}

void SurfaceContact::BuildSegmentLists(const Model& model) {
  // The segments within reach of each surface node at the build positions, through a grid of
  // the segments' midpoints (cell: half the longest segment plus the reach; 27 cells searched).
  double longest = 0.0;
  for (const std::array<int, 2>& sg : segments_) {
    double l2 = 0.0;
    for (int d = 0; d < 3; ++d)
      l2 += std::pow(built_yarn_[3 * sg[1] + d] - built_yarn_[3 * sg[0] + d], 2);
    longest = std::max(longest, std::sqrt(l2));
  }
  const double cell = std::max(0.5 * longest + reach_, 1e-12);
  std::unordered_map<long long, std::vector<int>> grid;
  for (int k = 0; k < static_cast<int>(segments_.size()); ++k) {
    long long c[3];
    for (int d = 0; d < 3; ++d)
      c[d] = static_cast<long long>(std::floor(
          0.5 * (built_yarn_[3 * segments_[k][0] + d] + built_yarn_[3 * segments_[k][1] + d]) /
          cell));
    grid[CellKey(c[0], c[1], c[2])].push_back(k);
  }
  // A node touching now that drops out of the lists (it cannot while the skin holds) loses its
  // contact; its spring's energy, if any, is booked as released.
  std::vector<int> old_near;
  old_near.swap(near_nodes_);
  seg_start_.assign(1, 0);
  seg_list_.clear();
  for (std::size_t q = 0; q < face_nodes_.size(); ++q) {
    const double* x = &built_face_[3 * q];
    long long c[3];
    for (int d = 0; d < 3; ++d) c[d] = static_cast<long long>(std::floor(x[d] / cell));
    const std::size_t before = seg_list_.size();
    contact_grid::ForEachNear(grid, c, [&](int k) {
      double t;
      if (SegmentDistance2(x, &built_yarn_[3 * segments_[k][0]], &built_yarn_[3 * segments_[k][1]],
                           &t) <= reach_ * reach_)
        seg_list_.push_back(k);
    });
    if (seg_list_.size() == before) continue;
    near_nodes_.push_back(face_nodes_[q]);
    seg_start_.push_back(static_cast<int>(seg_list_.size()));
  }
  std::vector<unsigned char> mark(model.nodes.size(), 0);
  for (int a : near_nodes_) mark[a] = 1;
  for (int a : old_near)
    if (node_touching_[a] && !mark[a]) {
      released_ += node_stored_last_[a];
      node_stored_last_[a] = 0.0;
      node_state_[a] = ContactPointState{};
      node_touching_[a] = 0;
    }
}

void SurfaceContact::NearestSegment(const Nodes& nd, int a, int l0, int l1, int* seg, double* t,
                                    double* d2) const {
  const double x[3] = {nd.Position(a, 0), nd.Position(a, 1), nd.Position(a, 2)};
  *seg = -1;
  *t = 0.0;
  *d2 = kInf;
  for (int l = l0; l < l1; ++l) {
    const int k = seg_list_[l];
    const int i0 = yarn_[segments_[k][0]], i1 = yarn_[segments_[k][1]];
    const double p0[3] = {nd.Position(i0, 0), nd.Position(i0, 1), nd.Position(i0, 2)};
    const double p1[3] = {nd.Position(i1, 0), nd.Position(i1, 1), nd.Position(i1, 2)};
    double tk;
    const double dk = SegmentDistance2(x, p0, p1, &tk);
    if (dk < *d2) *d2 = dk, *seg = k, *t = tk;
  }
}

double SurfaceContact::SurfacePass(Model& model, double dt_prev, bool faces_changed) {
  Nodes& nd = model.nodes;
  // After a removal: the nodes no longer on the surface lose their contact (their energy held
  // as released), and those it exposed are marked.
  std::vector<unsigned char>& exposed = exposed_;
  if (faces_changed || !started_) {
    exposed.assign(nd.size(), 0);
    for (int a : face_nodes_) exposed[a] = 1;
    for (std::size_t a = 0; a < nd.size(); ++a) {
      const unsigned char now = exposed[a];
      if (node_touching_[a] && !now) {
        released_ += node_stored_last_[a];
        node_stored_last_[a] = 0.0;
        node_state_[a] = ContactPointState{};
        node_touching_[a] = 0;
      }
      exposed[a] = now && !node_on_surface_[a] && started_;
      node_on_surface_[a] = now;
    }
  }
  const double r = settings_.yarn_radius;
  double stored = 0.0;
  node_active_ = 0;
  for (std::size_t p = 0; p < near_nodes_.size(); ++p) {
    const int a = near_nodes_[p];
    int k;
    double t, d2;
    NearestSegment(nd, a, seg_start_[p], seg_start_[p + 1], &k, &t, &d2);
    const double dist = std::sqrt(d2);
    std::array<double, 3>& n = node_normal_[a];
    const bool on_axis = !(dist > 0.0);
    if (k < 0 || !(dist < r) || (on_axis && n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0)) {
      if (node_touching_[a]) {
        node_state_[a] = ContactPointState{};
        node_touching_[a] = 0;
      }
      node_stored_last_[a] = 0.0;
      continue;
    }
    const int i0 = yarn_[segments_[k][0]], i1 = yarn_[segments_[k][1]];
    const double w0 = 1.0 - t, w1 = t;
    double du[3];
    for (int d = 0; d < 3; ++d) {
      const double q = w0 * nd.Position(i0, d) + w1 * nd.Position(i1, d);
      if (!on_axis) n[d] = (nd.Position(a, d) - q) / dist;
      du[d] = dt_prev * (nd.v[d][a] - (w0 * nd.v[d][i0] + w1 * nd.v[d][i1]));
    }
    const double inv_mc = nd.inv_mass[a] + w0 * w0 * nd.inv_mass[i0] + w1 * w1 * nd.inv_mass[i1];
    if (!(node_k_[a] > 0.0)) node_k_[a] = NodePenalty(model, a);  // exposed since Prepare
    const ContactLaw law{node_k_[a], settings_.stick_factor * node_k_[a], settings_.friction,
                         settings_.damping_ratio};
    const ContactForce cf =
        EvaluateContact(law, dist - r, n.data(), du, inv_mc > 0.0 ? 1.0 / inv_mc : 0.0, dt_prev,
                        &node_state_[a], &dissipated_, &viscous_);
    for (int d = 0; d < 3; ++d) {
      nd.f[d][a] += cf.f[d];
      nd.f[d][i0] -= w0 * cf.f[d];
      nd.f[d][i1] -= w1 * cf.f[d];
    }
    // A node that the removal exposed inside a capsule: its spring's energy is what the removal
    // released (negative), as for a sample that takes another face at once.
    if (faces_changed && exposed[a]) released_ -= cf.stored;
    node_touching_[a] = 1;
    node_stored_last_[a] = cf.stored;
    stored += cf.stored;
    onset_ += cf.onset;
    normal_sum_ += cf.fn;
    friction_sum_ += std::sqrt(Dot(node_state_[a].ft, node_state_[a].ft));
    ++node_active_;
  }
  return stored;
}

}  // namespace stitchsim
