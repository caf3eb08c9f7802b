#include "core/contact/surface.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/base/error.h"
#include "core/contact/grid_key.h"
#include "core/model/model.h"

namespace stitchsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using contact_grid::CellKey;

using contact_grid::Dot;

// The point of triangle (a, b, c) nearest to p, as barycentric weights (Ericson, Real-Time
// Collision Detection, 5.1.5: the Voronoi regions of the vertices, edges and face in turn).
void NearestOnTriangle(const double* p, const double* a, const double* b, const double* c,
                       double* wa, double* wb, double* wc) {
  double ab[3], ac[3], ap[3], bp[3], cp[3];
  for (int d = 0; d < 3; ++d) {
    ab[d] = b[d] - a[d];
    ac[d] = c[d] - a[d];
    ap[d] = p[d] - a[d];
    bp[d] = p[d] - b[d];
    cp[d] = p[d] - c[d];
  }
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    *wa = 1.0, *wb = 0.0, *wc = 0.0;
    return;
  }
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) {
    *wa = 0.0, *wb = 1.0, *wc = 0.0;
    return;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    *wa = 1.0 - v, *wb = v, *wc = 0.0;
    return;
  }
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) {
    *wa = 0.0, *wb = 0.0, *wc = 1.0;
    return;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    *wa = 1.0 - w, *wb = 0.0, *wc = w;
    return;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    *wa = 0.0, *wb = 1.0 - w, *wc = w;
    return;
  }
  const double denom = 1.0 / (va + vb + vc);
  *wb = vb * denom;
  *wc = vc * denom;
  *wa = 1.0 - *wb - *wc;
}

}  // namespace

SurfaceContact::SurfaceContact(const Model& model, const std::vector<int>& groups,
                               std::shared_ptr<ContactFaces> faces, const Settings& s)
    : faces_(std::move(faces)), settings_(s) {
  if (!faces_) throw Error("surface contact: no faces");
  name_ = "surface contact " + faces_->name();
  auto bad = [&](const char* key, double value, const char* allowed) {
    char b[200];
    std::snprintf(b, sizeof b, ": %s = %.6g, must be %s", key, value, allowed);
    return Error(name_ + b);
  };
  if (!(s.yarn_radius >= 0.0) || !std::isfinite(s.yarn_radius))
    throw bad("yarn_radius", s.yarn_radius, ">= 0 [m]");
  if (!(s.friction >= 0.0) || !std::isfinite(s.friction)) throw bad("friction", s.friction, ">= 0");
  if (!(s.penalty_factor > 0.0) || !std::isfinite(s.penalty_factor))
    throw bad("penalty_factor", s.penalty_factor, "> 0");
  if (!(s.stick_factor > 0.0) || !std::isfinite(s.stick_factor))
    throw bad("stick_factor", s.stick_factor, "> 0");
  if (!(s.damping_ratio >= 0.0 && s.damping_ratio < 1.0))
    throw bad("damping_ratio", s.damping_ratio, "in [0, 1)");
  if (!(s.samples_per_segment >= 1 && s.samples_per_segment <= 64))
    throw bad("samples_per_segment", s.samples_per_segment, "an integer in 1 .. 64");
  const int q_count = s.samples_per_segment;
  for (int gi : groups) {
    if (gi < 0 || gi >= static_cast<int>(model.trusses.size()))
      throw bad("truss group", gi, "an existing truss group");
    const TrussGroup& g = model.trusses[gi];
    const double ea = g.material().youngs_modulus * g.material().area;
    for (const TrussGroup::Chain& c : g.chains())
      for (int i = 0; i <= c.num_elements; ++i) {
        double k = 0.0;
        std::array<int, 3> nb{gi, -1, -1};
        if (i > 0) {
          k = std::max(k, ea / g.rest_length(c.first_element + i - 1));
          nb[1] = c.first_element + i - 1;
        }
        if (i < c.num_elements) {
          k = std::max(k, ea / g.rest_length(c.first_element + i));
          nb[2] = c.first_element + i;
        }
        const int j = static_cast<int>(yarn_.size());
        if (i < c.num_elements) segments_.push_back({j, j + 1});
        yarn_.push_back(c.first_node + i);
        yarn_k_.push_back(k);
        yarn_elements_.push_back(nb);
        // The segment's samples from its first node (the chain's last node on its own).
        const int samples = i < c.num_elements ? q_count : 1;
        for (int q = 0; q < samples; ++q)
          points_.push_back(
              {j, i < c.num_elements ? j + 1 : j, static_cast<double>(q) / q_count, 1.0 / q_count});
      }
  }
  if (yarn_.empty()) throw Error(name_ + ": no yarn nodes (the truss groups have no chains)");
  state_.resize(points_.size());
  touching_.assign(points_.size(), 0);
  touched_face_.assign(points_.size(), {-1, -1, -1, -1});
  stored_last_.assign(points_.size(), 0.0);
  if (surface_pass()) {
    node_state_.resize(model.nodes.size());
    node_stored_last_.assign(model.nodes.size(), 0.0);
    node_normal_.assign(model.nodes.size(), {0.0, 0.0, 0.0});
    node_touching_.assign(model.nodes.size(), 0);
    node_on_surface_.assign(model.nodes.size(), 0);
  }
}

void SurfaceContact::BuildGrid(const Model& model) {
  const Nodes& n = model.nodes;
  const std::vector<std::array<int, 4>>& faces = faces_->faces();
  double longest = 0.0;
  for (const std::array<int, 4>& f : faces)
    for (int k = 0; k < 4; ++k) {
      double l2 = 0.0;
      for (int d = 0; d < 3; ++d) {
        const double dx = n.Position(f[(k + 1) % 4], d) - n.Position(f[k], d);
        l2 += dx * dx;
      }
      longest = std::max(longest, std::sqrt(l2));
    }
  skin_ = std::max(0.5 * settings_.yarn_radius, 0.25 * longest);
  reach_ = settings_.yarn_radius + skin_;
  // A face's points are within `longest` of its centre; the cell holds the centre.
  cell_ = std::max(longest + reach_, 1e-12);
  for (auto& [key, list] : grid_) list.clear();
  for (int fi = 0; fi < static_cast<int>(faces.size()); ++fi) {
    long long c[3];
    for (int d = 0; d < 3; ++d) {
      double s = 0.0;
      for (int a : faces[fi]) s += n.Position(a, d);
      c[d] = static_cast<long long>(std::floor(0.25 * s / cell_));
    }
    grid_[CellKey(c[0], c[1], c[2])].push_back(fi);
  }
}

void SurfaceContact::UpdateLists(const Model& model) {
  const Nodes& n = model.nodes;
  const std::vector<std::array<int, 4>>& faces = faces_->faces();
  bool rebuild = list_start_.empty() || revision_ != faces_->revision();
  const double limit2 = (0.25 * skin_) * (0.25 * skin_);
  auto moved = [&](int a, const double* at) {
    double d2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double dx = n.Position(a, d) - at[d];
      d2 += dx * dx;
    }
    return d2 > limit2;
  };
  for (std::size_t j = 0; j < yarn_.size() && !rebuild; ++j)
    rebuild = moved(yarn_[j], &built_yarn_[3 * j]);
  // (A sample moves at most as far as the farther of its two nodes.)
  for (std::size_t q = 0; q < face_nodes_.size() && !rebuild; ++q)
    rebuild = moved(face_nodes_[q], &built_face_[3 * q]);
  if (!rebuild) return;
  revision_ = faces_->revision();
  BuildGrid(model);
  built_yarn_.resize(3 * yarn_.size());
  for (std::size_t j = 0; j < yarn_.size(); ++j)
    for (int d = 0; d < 3; ++d) built_yarn_[3 * j + d] = n.Position(yarn_[j], d);
  face_nodes_.clear();
  for (const std::array<int, 4>& f : faces)
    face_nodes_.insert(face_nodes_.end(), f.begin(), f.end());
  std::sort(face_nodes_.begin(), face_nodes_.end());
  face_nodes_.erase(std::unique(face_nodes_.begin(), face_nodes_.end()), face_nodes_.end());
  built_face_.resize(3 * face_nodes_.size());
  for (std::size_t q = 0; q < face_nodes_.size(); ++q)
    for (int d = 0; d < 3; ++d) built_face_[3 * q + d] = n.Position(face_nodes_[q], d);
  // Each yarn node's faces: those with a point within `longest` of the centre (the cell size
  // minus the reach) and the centre within reach of the node plus that.
  list_start_.assign(points_.size() + 1, 0);
  list_.clear();
  if (surface_pass()) BuildSegmentLists(model);
  for (std::size_t j = 0; j < points_.size() && yarn_pass(); ++j) {
    list_start_[j] = static_cast<int>(list_.size());
    double x[3];
    const SamplePoint& sp = points_[j];
    for (int d = 0; d < 3; ++d)
      x[d] = sp.xi > 0.0
                 ? (1.0 - sp.xi) * built_yarn_[3 * sp.a + d] + sp.xi * built_yarn_[3 * sp.b + d]
                 : built_yarn_[3 * sp.a + d];
    long long c[3];
    for (int d = 0; d < 3; ++d) c[d] = static_cast<long long>(std::floor(x[d] / cell_));
    contact_grid::ForEachNear(grid_, c, [&](int fi) {
      // The face's bounding sphere about its centre against the reach.
      double centre[3] = {0, 0, 0}, radius2 = 0.0;
      for (int a : faces[fi])
        for (int d = 0; d < 3; ++d) centre[d] += 0.25 * n.Position(a, d);
      for (int a : faces[fi]) {
        double r2 = 0.0;
        for (int d = 0; d < 3; ++d) r2 += std::pow(n.Position(a, d) - centre[d], 2);
        radius2 = std::max(radius2, r2);
      }
      double d2 = 0.0;
      for (int d = 0; d < 3; ++d) d2 += std::pow(x[d] - centre[d], 2);
      const double lim = std::sqrt(radius2) + reach_;
      if (d2 <= lim * lim) list_.push_back(fi);
    });
  }
  list_start_[points_.size()] = static_cast<int>(list_.size());
}

SurfaceContact::Nearest SurfaceContact::Find(const Model& model, int j) const {
  const Nodes& n = model.nodes;
  const std::vector<std::array<int, 4>>& faces = faces_->faces();
  double x[3];
  PointPosition(n, j, x);
  Nearest best;
  double best2 = kInf, best_align = -kInf;
  for (int l = list_start_[j]; l < list_start_[j + 1]; ++l) {
    const int fi = list_[l];
    const std::array<int, 4>& f = faces[fi];
    double p[4][3], c[3] = {0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) {
        p[k][d] = n.Position(f[k], d);
        c[d] += 0.25 * p[k][d];
      }
    for (int k = 0; k < 4; ++k) {
      const double* a = p[k];
      const double* b = p[(k + 1) % 4];
      double wa, wb, wc;
      NearestOnTriangle(x, a, b, c, &wa, &wb, &wc);
      double q[3], d2 = 0.0;
      for (int d = 0; d < 3; ++d) {
        q[d] = wa * a[d] + wb * b[d] + wc * c[d];
        d2 += (x[d] - q[d]) * (x[d] - q[d]);
      }
      // The triangle's outward unit normal (b - a) x (c - a).
      const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      double nn[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                      e1[0] * e2[1] - e1[1] * e2[0]};
      const double len = std::sqrt(Dot(nn, nn));
      for (int d = 0; d < 3; ++d) nn[d] = len > 0.0 ? nn[d] / len : 0.0;
      // Where triangles meet (an edge or a corner of the surface) several are nearest alike;
      // of those, the one whose normal is closest to x - q decides inside or outside (above
      // a convex edge the face it stands over, not the side face, whose normal is at right
      // angles to x - q and whose sign would be round-off).
      double dq[3] = {x[0] - q[0], x[1] - q[1], x[2] - q[2]};
      const double align = Dot(dq, nn) / std::max(std::sqrt(d2), 1e-300);
      const double tie = 1e-9 * std::max(best2, d2);
      if (d2 < best2 - tie) {
        // nearer
      } else if (d2 <= best2 + tie && align > best_align) {
        // as near, better aligned
      } else {
        continue;
      }
      best2 = d2;
      best_align = align;
      best.face = fi;
      for (int m = 0; m < 4; ++m) best.w[m] = 0.25 * wc;
      best.w[k] += wa;
      best.w[(k + 1) % 4] += wb;
      for (int d = 0; d < 3; ++d) best.p[d] = q[d];
      for (int d = 0; d < 3; ++d) best.normal[d] = nn[d];
    }
  }
  best.dist = std::sqrt(best2);
  return best;
}

void SurfaceContact::PointPosition(const Nodes& n, int j, double* x) const {
  const SamplePoint& sp = points_[j];
  const int i0 = yarn_[sp.a], i1 = yarn_[sp.b];
  for (int d = 0; d < 3; ++d)
    x[d] = sp.xi > 0.0 ? (1.0 - sp.xi) * n.Position(i0, d) + sp.xi * n.Position(i1, d)
                       : n.Position(i0, d);
}

double SurfaceContact::PointPenalty(std::size_t j, double k_s) const {
  const SamplePoint& sp = points_[j];
  const double k_y = sp.xi > 0.0 ? std::max(yarn_k_[sp.a], yarn_k_[sp.b]) : yarn_k_[sp.a];
  return sp.weight * settings_.penalty_factor * std::min(k_y, k_s);
}

void SurfaceContact::Prepare(const Model& model) {
  // k_s: the mean m omega^2 of the surface's nodes with mass, at the first evaluation (the
  // assembled, scaled mass and the elements as meshed); fixed from then on, so that every
  // contact's 0.5 k_n g^2 is the energy its force stores.
  std::vector<unsigned char> seen(model.nodes.size(), 0);
  double sum = 0.0;
  int count = 0;
  for (const std::array<int, 4>& f : faces_->faces())
    for (int a : f) {
      if (seen[a]) continue;
      seen[a] = 1;
      const double w = faces_->NodeOmega(model, a);
      if (model.nodes.mass[a] > 0.0 && w > 0.0) sum += model.nodes.mass[a] * w * w, ++count;
    }
  k_s_ = count > 0 ? sum / count : kInf;
  k_.resize(points_.size());
  for (std::size_t j = 0; j < points_.size(); ++j) k_[j] = PointPenalty(j, k_s_);
  if (surface_pass()) {
    node_k_.assign(model.nodes.size(), 0.0);
    for (const std::array<int, 4>& f : faces_->faces())
      for (int a : f)
        if (!(node_k_[a] > 0.0)) node_k_[a] = NodePenalty(model, a);
  }
  prepared_ = true;
}

void SurfaceContact::ReleaseRemovedFaces(const std::vector<std::array<int, 4>>& faces) {
  auto key = [](std::array<int, 4> f) {
    std::sort(f.begin(), f.end());
    return f;
  };
  std::vector<std::array<int, 4>> now;
  now.reserve(faces.size());
  for (const std::array<int, 4>& f : faces) now.push_back(key(f));
  std::sort(now.begin(), now.end());
  for (std::size_t j = 0; j < points_.size(); ++j) {
    if (!touching_[j] || std::binary_search(now.begin(), now.end(), key(touched_face_[j])))
      continue;
    released_ += stored_last_[j];
    stored_last_[j] = 0.0;
    state_[j] = ContactPointState{};
    touching_[j] = 0;
    rehomed_[j] = 1;
  }
}

double SurfaceContact::AddForces(double t, Model& model) {
  faces_->Update(model);
  if (!prepared_) Prepare(model);
  const bool faces_changed = started_ && faces_->revision() != faces_seen_;
  if (faces_changed) {
    rehomed_.assign(points_.size(), 0);
    ReleaseRemovedFaces(faces_->faces());
  }
  faces_seen_ = faces_->revision();
  Nodes& nd = model.nodes;
  const double dt_prev = started_ ? t - t_prev_ : 0.0;
  UpdateLists(model);
  const std::vector<std::array<int, 4>>& faces = faces_->faces();
  const double r = settings_.yarn_radius;
  normal_sum_ = friction_sum_ = 0.0;
  active_ = 0;
  double stored = 0.0;
  for (int j = 0; j < static_cast<int>(points_.size()) && yarn_pass(); ++j) {
    const SamplePoint& sp = points_[j];
    const int i = yarn_[sp.a], i1 = yarn_[sp.b];
    const double w0 = 1.0 - sp.xi, w1 = sp.xi;
    const Nearest b = Find(model, j);
    double n[3], gap = kInf;
    if (b.face >= 0) {
      double x[3], dv[3];
      PointPosition(nd, j, x);
      for (int d = 0; d < 3; ++d) dv[d] = x[d] - b.p[d];
      const bool outside = Dot(dv, b.normal) >= 0.0;
      if (b.dist > 0.0) {
        // n = the gradient of the gap in x: d / |d| outside, -d / |d| inside (towards the
        // surface; the triangle's normal only where q is inside the triangle, not at an edge).
        gap = (outside ? b.dist : -b.dist) - r;
        for (int d = 0; d < 3; ++d) n[d] = (outside ? dv[d] : -dv[d]) / b.dist;
      } else {
        gap = -r;
        for (int d = 0; d < 3; ++d) n[d] = b.normal[d];
      }
    }
    if (!(gap < 0.0)) {
      if (touching_[j]) {
        state_[j] = ContactPointState{};
        touching_[j] = 0;
      }
      stored_last_[j] = 0.0;
      continue;
    }
    const std::array<int, 4>& f = faces[b.face];
    double du[3];
    double inv_mc =
        w1 > 0.0 ? w0 * w0 * nd.inv_mass[i] + w1 * w1 * nd.inv_mass[i1] : nd.inv_mass[i];
    for (int a = 0; a < 4; ++a) inv_mc += b.w[a] * b.w[a] * nd.inv_mass[f[a]];
    for (int d = 0; d < 3; ++d) {
      double vf = 0.0;
      for (int a = 0; a < 4; ++a) vf += b.w[a] * nd.v[d][f[a]];
      const double vy = w1 > 0.0 ? w0 * nd.v[d][i] + w1 * nd.v[d][i1] : nd.v[d][i];
      du[d] = dt_prev * (vy - vf);
    }
    const double k = k_[j];
    const ContactLaw law{k, settings_.stick_factor * k, settings_.friction,
                         settings_.damping_ratio};
    const ContactForce cf = EvaluateContact(law, gap, n, du, inv_mc > 0.0 ? 1.0 / inv_mc : 0.0,
                                            dt_prev, &state_[j], &dissipated_, &viscous_);
    for (int d = 0; d < 3; ++d) {
      if (w1 > 0.0) {
        nd.f[d][i] += w0 * cf.f[d];
        nd.f[d][i1] += w1 * cf.f[d];
      } else {
        nd.f[d][i] += cf.f[d];
      }
      for (int a = 0; a < 4; ++a) nd.f[d][f[a]] -= b.w[a] * cf.f[d];
    }
    // A sample whose face was removed and that touches another one at once: its new spring takes
    // over the energy (the jump between the two is what the removal released).
    if (faces_changed && rehomed_[j]) released_ -= cf.stored;
    touching_[j] = 1;
    touched_face_[j] = f;
    stored_last_[j] = cf.stored;
    stored += cf.stored;
    onset_ += cf.onset;
    normal_sum_ += cf.fn;
    friction_sum_ += std::sqrt(Dot(state_[j].ft, state_[j].ft));
    ++active_;
  }
  if (surface_pass()) stored += SurfacePass(model, dt_prev, faces_changed);
  t_prev_ = t;
  started_ = true;
  return stored + released_;
}

double SurfaceContact::StableIncrement(const Model& model) const {
  // Computed from the model alone (it is asked before the first evaluation too), with the
  // Verlet lists when they are current.
  const Nodes& nd = model.nodes;
  const std::vector<std::array<int, 4>>& faces = faces_->faces();
  const bool lists = !list_start_.empty() && revision_ == faces_->revision();
  const double kfac = settings_.penalty_factor * std::max(1.0, settings_.stick_factor);
  // A node whose three DOFs are all fixed or prescribed has no row and no share in the others'
  // (its column is not in the eigenproblem): g = 0 for it, g = 1 / sqrt(m) otherwise.
  std::vector<unsigned char> held(nd.size(), 0);
  for (const ConstrainedDof& c : model.constraints) held[c.node] |= 1 << c.dof;
  auto g_of = [&](int a) { return held[a] == 7 ? 0.0 : std::sqrt(nd.inv_mass[a]); };
  // g_max: the largest 1 / sqrt(m) of the face nodes; omega_A^2 over every node that can touch;
  // k_s as Prepare takes it (before the first evaluation, from the current state).
  double g_max = 0.0, omega2 = 0.0, k_sum = 0.0;
  int k_count = 0;
  std::vector<unsigned char> is_face(nd.size(), 0);
  for (const std::array<int, 4>& f : faces)
    for (int a : f) {
      if (is_face[a]) continue;
      is_face[a] = 1;
      const double w = faces_->NodeOmega(model, a);
      if (nd.mass[a] > 0.0 && w > 0.0) k_sum += nd.mass[a] * w * w, ++k_count;
      g_max = std::max(g_max, g_of(a));
      if (held[a] != 7) omega2 = std::max(omega2, w * w);
    }
  const double k_s = prepared_ ? k_s_ : k_count > 0 ? k_sum / k_count : kInf;
  // The yarn nodes' elements (of the nodes that can move).
  for (std::size_t j = 0; j < yarn_.size(); ++j) {
    const std::array<int, 3>& el = yarn_elements_[j];
    if (held[yarn_[j]] == 7) continue;
    for (int q = 1; q < 3; ++q)
      if (el[q] >= 0)
        omega2 =
            std::max(omega2, std::pow(2.0 / model.trusses[el[0]].ElementIncrement(nd, el[q]), 2));
  }
  // Yarn rows (each point one contact, on any face, carried to its two nodes by (1 - xi, xi))
  // and the face nodes' rows (each listed point once, at a weight of at most 1; at least one
  // contact at every face node).
  double lambda = 0.0, row_kmax = 0.0;
  std::vector<double> yarn_row(yarn_.size(), 0.0);
  std::vector<double> face_row(lists ? nd.size() : 0, 0.0);
  std::vector<int> seen(lists ? nd.size() : 0, -1);
  for (std::size_t j = 0; j < points_.size() && yarn_pass(); ++j) {
    const SamplePoint& sp = points_[j];
    const double k = kfac / settings_.penalty_factor * (prepared_ ? k_[j] : PointPenalty(j, k_s));
    const double ga = g_of(yarn_[sp.a]);
    const double gb = g_of(yarn_[sp.b]);
    const double gy = sp.xi > 0.0 ? (1.0 - sp.xi) * ga + sp.xi * gb : ga;
    yarn_row[sp.a] += k * (1.0 - sp.xi) * ga * (gy + g_max);
    if (sp.xi > 0.0) yarn_row[sp.b] += k * sp.xi * gb * (gy + g_max);
    row_kmax = std::max(row_kmax, k * (gy + g_max));
    if (!lists) continue;
    for (int l = list_start_[j]; l < list_start_[j + 1]; ++l)
      for (int a : faces[list_[l]])
        if (seen[a] != static_cast<int>(j)) {
          seen[a] = static_cast<int>(j);
          face_row[a] += k * (gy + g_max);
        }
  }
  // The surface pass: each surface node's k_2 (as Prepare takes it, or would now) on its own row
  // (one contact), and on each yarn node the sum of those of the surface nodes listed near its
  // segments (each once; at least the largest of them).
  double g_yarn = 0.0, k2_max = 0.0;
  auto k2_of = [&](int a) {
    const double k = !node_k_.empty() && node_k_[a] > 0.0 ? node_k_[a] : NodePenalty(model, a);
    return kfac / settings_.penalty_factor * k;
  };
  if (surface_pass()) {
    for (int i : yarn_) g_yarn = std::max(g_yarn, g_of(i));
    for (std::size_t a = 0; a < nd.size(); ++a)
      if (is_face[a]) k2_max = std::max(k2_max, k2_of(static_cast<int>(a)));
    std::vector<double> k_sum(yarn_.size(), 0.0);
    if (lists) {
      std::vector<int> last(yarn_.size(), -1);
      for (std::size_t p = 0; p < near_nodes_.size(); ++p) {
        const double k = k2_of(near_nodes_[p]);
        for (int l = seg_start_[p]; l < seg_start_[p + 1]; ++l)
          for (int j : segments_[seg_list_[l]])
            if (last[j] != static_cast<int>(p)) {
              last[j] = static_cast<int>(p);
              k_sum[j] += k;
            }
      }
    }
    for (std::size_t j = 0; j < yarn_.size(); ++j)
      yarn_row[j] += g_of(yarn_[j]) * (g_max + g_yarn) * std::max(k2_max, k_sum[j]);
  }
  for (double row : yarn_row) lambda = std::max(lambda, row);
  for (std::size_t a = 0; a < nd.size(); ++a)
    if (is_face[a]) {
      const double ga = g_of(static_cast<int>(a));
      const double k2 = surface_pass() ? k2_of(static_cast<int>(a)) : 0.0;
      lambda = std::max(
          lambda, ga * std::max(lists ? face_row[a] : 0.0, row_kmax) + k2 * ga * (ga + g_yarn));
    }
  const double z = settings_.damping_ratio;
  return (std::sqrt(1.0 + z * z) - z) * 2.0 / std::sqrt(omega2 + lambda);
}

double SurfaceContact::SmallestGap(const Model& model) {
  faces_->Update(model);
  list_start_.clear();
  UpdateLists(model);
  double smallest = kInf;
  if (surface_pass())
    for (std::size_t p = 0; p < near_nodes_.size(); ++p) {
      int k;
      double t, d2;
      NearestSegment(model.nodes, near_nodes_[p], seg_start_[p], seg_start_[p + 1], &k, &t, &d2);
      if (k >= 0) smallest = std::min(smallest, std::sqrt(d2) - settings_.yarn_radius);
    }
  for (int j = 0; j < static_cast<int>(points_.size()) && yarn_pass(); ++j) {
    const Nearest b = Find(model, j);
    if (b.face < 0) continue;
    double x[3], dv[3];
    PointPosition(model.nodes, j, x);
    for (int d = 0; d < 3; ++d) dv[d] = x[d] - b.p[d];
    const double s = Dot(dv, b.normal) >= 0.0 ? b.dist : -b.dist;
    smallest = std::min(smallest, s - settings_.yarn_radius);
  }
  return smallest;
}

std::vector<std::string> SurfaceContact::HistoryNames() const {
  const std::string p = "surface_contact_" + faces_->name() + "_";
  std::vector<std::string> names = {p + "normal_force_N", p + "friction_force_N", p + "points",
                                    p + "released_by_deletion_J"};
  if (surface_pass()) names.push_back(p + "surface_nodes");
  return names;
}

std::vector<double> SurfaceContact::HistoryValues() const {
  std::vector<double> values = {normal_sum_, friction_sum_, static_cast<double>(active_),
                                released_};
  if (surface_pass()) values.push_back(node_active_);
  return values;
}

}  // namespace stitchsim
