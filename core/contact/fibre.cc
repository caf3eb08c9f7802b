#include "core/contact/fibre.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/error.h"
#include "core/contact/grid_key.h"
#include "core/model/model.h"

namespace stitchsim {

namespace {

using contact_grid::CellKey;

}  // namespace

FibreContact::FibreContact(const Model& model, const std::vector<int>& groups, const Settings& s)
    : settings_(s) {
  if (!(s.fibre_radius > 0.0)) throw Error("fibre contact: fibre radius must be > 0");
  if (!(s.friction >= 0.0) || !std::isfinite(s.friction))
    throw Error("fibre contact: friction must be >= 0");
  if (!(s.penalty_factor > 0.0) || !(s.stick_factor > 0.0) || !(s.damping_ratio >= 0.0))
    throw Error("fibre contact: penalty and stick factors must be > 0, damping >= 0");
  node_fibre_.assign(model.nodes.size(), -1);
  node_index_.assign(model.nodes.size(), -1);
  for (int gi : groups) {
    if (gi < 0 || gi >= static_cast<int>(model.trusses.size()))
      throw Error("fibre contact: truss group out of range");
    const TrussGroup& g = model.trusses[gi];
    const double ea = g.material().youngs_modulus * g.material().area;
    for (int e = 0; e < g.num_elements(); ++e)
      ea_over_l0_ = std::max(ea_over_l0_, ea / g.rest_length(e));
    for (const TrussGroup::Chain& c : g.chains()) {
      const int f = static_cast<int>(fibres_.size());
      fibres_.push_back({c.first_node, c.num_elements, static_cast<int>(segments_.size())});
      for (int j = 0; j < c.num_elements; ++j) segments_.push_back({c.first_node + j, f, j});
      for (int j = 0; j <= c.num_elements; ++j) {
        node_fibre_[c.first_node + j] = f;
        node_index_[c.first_node + j] = j;
      }
    }
  }
  // Along its own fibre a node ignores its two segments and those within 2.5 fibre diameters of
  // arc length beyond them (with elements shorter than the diameter, the next segments of a
  // straight fibre are within reach but are no contact).
  double shortest = std::numeric_limits<double>::infinity();
  for (int gi : groups)
    for (int e = 0; e < model.trusses[gi].num_elements(); ++e)
      shortest = std::min(shortest, model.trusses[gi].rest_length(e));
  exclude_ = 1 + static_cast<int>(std::ceil(5.0 * s.fibre_radius / shortest));
  skin_ = 0.5 * s.fibre_radius;
  kn_ = s.penalty_factor * ea_over_l0_;
  kt_ = s.stick_factor * kn_;
  slots_.resize(model.nodes.size());
}

void FibreContact::BuildGrid(const Model& model) {
  const Nodes& n = model.nodes;
  double longest = 0.0;
  for (const Segment& s : segments_) {
    double l2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double dx = n.Position(s.a + 1, d) - n.Position(s.a, d);
      l2 += dx * dx;
    }
    longest = std::max(longest, std::sqrt(l2));
  }
  cell_ = 0.5 * longest + 2.0 * settings_.fibre_radius;
  for (auto& [key, list] : grid_) list.clear();
  for (int k = 0; k < static_cast<int>(segments_.size()); ++k) {
    const int a = segments_[k].a;
    long long c[3];
    for (int d = 0; d < 3; ++d)
      c[d] = static_cast<long long>(
          std::floor(0.5 * (n.Position(a, d) + n.Position(a + 1, d)) / cell_));
    grid_[CellKey(c[0], c[1], c[2])].push_back(k);
  }
}

void FibreContact::UpdateLists(const Model& model) {
  const Nodes& n = model.nodes;
  const int count = static_cast<int>(node_fibre_.size());
  bool rebuild = list_start_.empty();
  const double limit2 = (0.25 * skin_) * (0.25 * skin_);
  for (int i = 0; i < count && !rebuild; ++i) {
    if (node_fibre_[i] < 0) continue;
    double d2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double dx = n.Position(i, d) - built_at_[3 * i + d];
      d2 += dx * dx;
    }
    rebuild = d2 > limit2;
  }
  if (!rebuild) return;
  ++builds_;
  BuildGrid(model);
  built_at_.resize(3 * count);
  list_start_.assign(count + 1, 0);
  list_.clear();
  const double reach = 2.0 * settings_.fibre_radius + skin_;
  for (int i = 0; i < count; ++i) {
    list_start_[i] = static_cast<int>(list_.size());
    for (int d = 0; d < 3; ++d) built_at_[3 * i + d] = n.Position(i, d);
    const int f = node_fibre_[i];
    if (f < 0) continue;
    const int k = node_index_[i];
    const double x[3] = {n.Position(i, 0), n.Position(i, 1), n.Position(i, 2)};
    long long c[3];
    for (int d = 0; d < 3; ++d) c[d] = static_cast<long long>(std::floor(x[d] / cell_));
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto it = grid_.find(CellKey(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == grid_.end()) continue;
          for (int sk : it->second) {
            const Segment& s = segments_[sk];
            if (s.fibre == f && s.index >= k - 1 - exclude_ && s.index <= k + exclude_)
              continue;  // its own segments and the next ones along the fibre
            double d2 = 0.0, t, p[3], e[3], l2 = 0.0, dot = 0.0;
            for (int d = 0; d < 3; ++d) {
              p[d] = n.Position(s.a, d);
              e[d] = n.Position(s.a + 1, d) - p[d];
              l2 += e[d] * e[d];
              dot += (x[d] - p[d]) * e[d];
            }
            t = l2 > 0.0 ? std::min(1.0, std::max(0.0, dot / l2)) : 0.0;
            for (int d = 0; d < 3; ++d) {
              const double r = x[d] - p[d] - t * e[d];
              d2 += r * r;
            }
            if (d2 < reach * reach) list_.push_back(sk);
          }
        }
  }
  list_start_[count] = static_cast<int>(list_.size());
}

void FibreContact::SegmentGeometry(const Model& model) {
  const Nodes& n = model.nodes;
  const std::size_t count = segments_.size();
  seg_geo_.resize(7 * count);
  for (std::size_t k = 0; k < count; ++k) {
    const int a = segments_[k].a;
    double* g = &seg_geo_[7 * k];
    double l2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      g[d] = n.Position(a, d);
      g[3 + d] = n.Position(a + 1, d) - g[d];
      l2 += g[3 + d] * g[3 + d];
    }
    g[6] = l2 > 0.0 ? 1.0 / l2 : 0.0;
  }
}

void FibreContact::Candidates(const Model& model, int i, std::vector<Best>* best) const {
  const Nodes& n = model.nodes;
  const double x0 = n.Position(i, 0), x1 = n.Position(i, 1), x2 = n.Position(i, 2);
  const double reach = 2.0 * settings_.fibre_radius;
  best->clear();
  const int begin = list_start_[i], count = list_start_[i + 1] - begin;
  scratch_d2_.resize(std::max<std::size_t>(scratch_d2_.size(), count));
  scratch_t_.resize(scratch_d2_.size());
  // Pass 1 (vectorised, gathers): squared distance to every listed segment and the parameter.
  const int* list = list_.data() + begin;
  const double* geo = seg_geo_.data();
  double* __restrict d2s = scratch_d2_.data();
  double* __restrict ts = scratch_t_.data();
#pragma omp simd
  for (int c = 0; c < count; ++c) {
    const double* g = geo + 7 * list[c];  // start point, edge, 1 / |edge|^2
    const double dot = (x0 - g[0]) * g[3] + (x1 - g[1]) * g[4] + (x2 - g[2]) * g[5];
    const double t = std::min(1.0, std::max(0.0, dot * g[6]));
    const double rx = x0 - g[0] - t * g[3], ry = x1 - g[1] - t * g[4], rz = x2 - g[2] - t * g[5];
    d2s[c] = rx * rx + ry * ry + rz * rz;
    ts[c] = t;
  }
  // Pass 2 (the few within reach): the nearest segment of each polyline.
  for (int c = 0; c < count; ++c) {
    if (d2s[c] >= reach * reach) continue;
    const int sk = list[c];
    const int fibre = segments_[sk].fibre;
    const double dist = std::sqrt(d2s[c]);
    auto b =
        std::find_if(best->begin(), best->end(), [&](const Best& q) { return q.fibre == fibre; });
    if (b == best->end())
      best->push_back({fibre, sk, dist, ts[c]});
    else if (dist < b->dist)
      *b = {fibre, sk, dist, ts[c]};
  }
}

double FibreContact::AddForces(double t, Model& model) {
  Nodes& nd = model.nodes;
  const double dt_prev = started_ ? t - t_prev_ : 0.0;
  UpdateLists(model);
  SegmentGeometry(model);
  normal_sum_ = 0.0;
  active_ = 0;
  double stored = 0.0;
  std::vector<Best> best;
  for (int i = 0; i < static_cast<int>(node_fibre_.size()); ++i) {
    const int f = node_fibre_[i];
    if (f < 0) continue;
    Candidates(model, i, &best);
    std::array<Slot, kSlots>& slots = slots_[i];
    for (Slot& sl : slots)  // forget polylines no longer touched
      if (sl.fibre >= 0 && std::none_of(best.begin(), best.end(),
                                        [&](const Best& b) { return b.fibre == sl.fibre; }))
        sl = Slot{};
    for (const Best& b : best) {
      if (!(b.dist > 0.0)) continue;  // coincident centre lines: no normal
      Slot* sl = nullptr;
      for (Slot& q : slots)
        if (q.fibre == b.fibre) sl = &q;
      for (Slot& q : slots)
        if (!sl && q.fibre < 0) sl = &q;
      if (!sl) continue;  // more than kSlots polylines at one node
      sl->fibre = b.fibre;
      const int a = segments_[b.segment].a;
      const double wa = 1.0 - b.t, wb = b.t;
      double n[3], du[3];
      for (int d = 0; d < 3; ++d) {
        n[d] = (nd.Position(i, d) - (wa * nd.Position(a, d) + wb * nd.Position(a + 1, d))) / b.dist;
        du[d] = dt_prev * (nd.v[d][i] - (wa * nd.v[d][a] + wb * nd.v[d][a + 1]));
      }
      const double gap = b.dist - 2.0 * settings_.fibre_radius;
      const double m1 = nd.mass[i], m2 = wa * nd.mass[a] + wb * nd.mass[a + 1];
      const ContactLaw law{kn_, kt_, settings_.friction, settings_.damping_ratio};
      const ContactForce cf = EvaluateContact(law, gap, n, du, m1 * m2 / (m1 + m2), dt_prev,
                                              &sl->point, &dissipated_, &viscous_);
      for (int d = 0; d < 3; ++d) {
        nd.f[d][i] += cf.f[d];
        nd.f[d][a] -= wa * cf.f[d];
        nd.f[d][a + 1] -= wb * cf.f[d];
      }
      stored += cf.stored;
      onset_ += cf.onset;
      const double fn = cf.fn;
      normal_sum_ += fn;
      ++active_;
    }
  }
  t_prev_ = t;
  started_ = true;
  return stored;
}

double FibreContact::StableIncrement(const Model& model) const {
  double m = std::numeric_limits<double>::infinity();
  for (const auto& f : fibres_)
    for (int j = 1; j < f[1]; ++j) m = std::min(m, model.nodes.mass[f[0] + j]);
  if (!std::isfinite(m))
    for (const auto& f : fibres_) m = std::min(m, 2.0 * model.nodes.mass[f[0]]);
  return 2.0 * std::sqrt(m / (4.0 * ea_over_l0_ + 24.0 * std::max(kn_, kt_)));
}

double FibreContact::SmallestGap(const Model& model) {
  list_start_.clear();  // a fresh build for this state
  UpdateLists(model);
  SegmentGeometry(model);
  double smallest = std::numeric_limits<double>::infinity();
  std::vector<Best> best;
  for (int i = 0; i < static_cast<int>(node_fibre_.size()); ++i) {
    if (node_fibre_[i] < 0) continue;
    Candidates(model, i, &best);
    for (const Best& b : best) smallest = std::min(smallest, b.dist - 2.0 * settings_.fibre_radius);
  }
  return smallest;
}

std::vector<std::string> FibreContact::HistoryNames() const {
  return {"fibre_contact_normal_force_N", "fibre_contact_points"};
}

std::vector<double> FibreContact::HistoryValues() const {
  return {normal_sum_, static_cast<double>(active_)};
}

}  // namespace stitchsim
