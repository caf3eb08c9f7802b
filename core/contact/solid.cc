#include "core/contact/solid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/base/error.h"
#include "core/base/step_pool.h"
#include "core/contact/needle_surface.h"
#include "core/model/model.h"

namespace stitchsim {

namespace {

using Vec = RigidSurface::Vec;

// omega_e = 2 c_e / L_e of element e of group g at the current configuration [1/s].
template <class Group>
double ElementOmega(const Group& g, const Nodes& nodes, int e) {
  const double c = g.material().WaveSpeed(g.material().density()) / std::sqrt(g.density_scale(e));
  return 2.0 * c / g.CharacteristicLengthOf(nodes, e);
}

// The model's solid groups as one index: the axisymmetric groups, then the hexahedral ones.
int NumSolidGroups(const Model& m) { return static_cast<int>(m.axisym.size() + m.hex.size()); }
template <class F>
auto WithSolidGroup(const Model& m, int gi, F&& f) {
  const int a = static_cast<int>(m.axisym.size());
  return gi < a ? f(m.axisym[gi]) : f(m.hex[gi - a]);
}

}  // namespace

SolidNodeContact::SolidNodeContact(const Model& model, const std::string& node_set,
                                   std::shared_ptr<const RigidSurface> surface,
                                   const Settings& settings)
    : surface_(std::move(surface)), settings_(settings) {
  if (!surface_) throw Error("solid contact '" + node_set + "': no rigid surface");
  needle_ = dynamic_cast<const NeedleSurface*>(surface_.get());
  name_ = "contact " + node_set + "-" + surface_->name();
  prefix_ = "contact_" + node_set + "_" + surface_->name();
  auto bad = [&](const char* key, double value, const char* allowed) {
    return Error(name_ + ": " + key + " = " + ShowNumber(value) + ", must be " + allowed);
  };
  if (!(settings.friction >= 0.0) || !std::isfinite(settings.friction))
    throw bad("friction", settings.friction, ">= 0");
  if (!(settings.penalty_factor > 0.0) || !std::isfinite(settings.penalty_factor))
    throw bad("penalty_factor", settings.penalty_factor, "> 0");
  if (!(settings.stick_factor > 0.0) || !std::isfinite(settings.stick_factor))
    throw bad("stick_factor", settings.stick_factor, "> 0");
  if (!(settings.damping_ratio >= 0.0) || !(settings.damping_ratio < 1.0))
    throw bad("damping_ratio", settings.damping_ratio, "in [0, 1)");
  if (!(settings.overlap_tolerance >= 0.0) || !std::isfinite(settings.overlap_tolerance))
    throw bad("overlap_tolerance", settings.overlap_tolerance, ">= 0");
  nodes_ = model.NodeSet(node_set);
  const int n = static_cast<int>(nodes_.size());
  if (n == 0) throw Error(name_ + ": the node set is empty");
  contiguous_ = true;
  for (int j = 0; j < n; ++j) contiguous_ = contiguous_ && nodes_[j] == nodes_[0] + j;

  // Adjacent elements over every solid group, CSR.
  std::vector<int> slot(model.nodes.size(), -1);
  for (int j = 0; j < n; ++j) {
    if (slot[nodes_[j]] >= 0)
      throw Error(name_ + ": node " + std::to_string(nodes_[j]) + " is in the set twice");
    slot[nodes_[j]] = j;
  }
  std::vector<int> count(n, 0);
  for (int gi = 0; gi < NumSolidGroups(model); ++gi)
    WithSolidGroup(model, gi, [&](const auto& g) {
      for (int e = 0; e < g.num_elements(); ++e)
        for (int i : g.element_nodes(e))
          if (slot[i] >= 0) ++count[slot[i]];
    });
  adj_start_.assign(n + 1, 0);
  for (int j = 0; j < n; ++j) {
    if (count[j] == 0)
      throw Error(name_ + ": node " + std::to_string(nodes_[j]) +
                  " belongs to no solid element (a solid contact takes the nodes of an "
                  "[[axisym_solid]] or a hexahedral solid)");
    adj_start_[j + 1] = adj_start_[j] + count[j];
  }
  adj_.resize(adj_start_[n]);
  std::fill(count.begin(), count.end(), 0);
  for (int gi = 0; gi < NumSolidGroups(model); ++gi)
    WithSolidGroup(model, gi, [&](const auto& g) {
      for (int e = 0; e < g.num_elements(); ++e) {
        bool any = false;
        for (int i : g.element_nodes(e)) {
          if (slot[i] < 0) continue;
          adj_[adj_start_[slot[i]] + count[slot[i]]++] = {gi, e};
          any = true;
        }
        if (any) unique_.push_back({gi, e});
      }
    });

  state_.resize(n);
  touching_.assign(n, 0);
  for (auto* v : {&px_, &py_, &pz_, &d_, &ax_, &ay_, &az_, &ad_, &anx_, &any_, &anz_}) v->resize(n);
  cand_.resize(n);
  leaving_.resize(n);

  // A node starting inside the surface (as placed at t = 0) by more than the tolerance.
  const Vec off = surface_->Offset(0.0);
  const Nodes& nd = model.nodes;
  for (int j = 0; j < n; ++j) {
    const int i = nodes_[j];
    px_[j] = nd.Position(i, 0) - off[0];
    py_[j] = nd.Position(i, 1) - off[1];
    pz_[j] = nd.Position(i, 2) - off[2];
  }
  surface_->Distances(px_.data(), py_.data(), pz_.data(), n, d_.data());
  for (int j = 0; j < n; ++j) {
    if (!(d_[j] < 0.0)) continue;
    double size = std::numeric_limits<double>::infinity();
    for (int k = adj_start_[j]; k < adj_start_[j + 1]; ++k)
      size = std::min(size, WithSolidGroup(model, adj_[k].first, [&](const auto& g) {
                        return g.char_length(adj_[k].second);
                      }));
    if (-d_[j] <= settings.overlap_tolerance * size) continue;
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  ": node %d at (%.6g, %.6g, %.6g) mm starts %.4g mm inside the surface (more "
                  "than %g %% of its element size %.4g mm); move the surface or the solid apart",
                  nodes_[j], nd.Position(nodes_[j], 0) * 1e3, nd.Position(nodes_[j], 1) * 1e3,
                  nd.Position(nodes_[j], 2) * 1e3, -d_[j] * 1e3, 100.0 * settings.overlap_tolerance,
                  size * 1e3);
    throw Error(name_ + buf);
  }
}

void SolidNodeContact::Prepare(const Model& model) {
  const int n = static_cast<int>(nodes_.size());
  kn_.resize(n);
  omega2_.resize(n);
  for (int j = 0; j < n; ++j) {
    const int i = nodes_[j];
    const double m = model.nodes.mass[i];
    if (!(m > 0.0))
      throw Error(name_ + ": node " + std::to_string(i) +
                  " has no mass: assemble the mass before the run");
    double w = 0.0;
    for (int k = adj_start_[j]; k < adj_start_[j + 1]; ++k)
      w = std::max(w, WithSolidGroup(model, adj_[k].first, [&](const auto& g) {
                     return ElementOmega(g, model.nodes, adj_[k].second);
                   }));
    omega2_[j] = w * w;
    kn_[j] = settings_.penalty_factor * m * w * w;
  }
  prepared_ = true;
}

double SolidNodeContact::reference_omega(int j) const {
  return omega2_.empty() ? 0.0 : std::sqrt(omega2_[j]);
}

void SolidNodeContact::RelativeStep(const Nodes& nd, int i, double dt_prev, const Vec& dr,
                                    double du[3]) const {
  // u_n - u_(n-1) = dt v_(n-1/2), less the surface's own step.
  for (int d = 0; d < 3; ++d) du[d] = dt_prev * nd.v[d][i] - dr[d];
}

namespace {

// Positions relative to the surface (offset o) of the nodes idx[j] (or first + j when
// kContiguous) that lie in the needle's bounding cylinder, compacted into (cx, cy, cz) with
// their j in cj; returns their count. The nodes left out that still hold a contact state are
// listed in leaving (count in *num_leaving).
template <bool kContiguous>
int BoundingCandidates(const NeedleSurface& s, const Nodes& nd, const int* idx, int n, const Vec& o,
                       const unsigned char* touching, double* cx, double* cy, double* cz, int* cj,
                       int* leaving, int* num_leaving) {
  const int first = idx[0];
  const double* X = nd.X[0].data();
  const double* Y = nd.X[1].data();
  const double* Z = nd.X[2].data();
  const double* ux = nd.u[0].data();
  const double* uy = nd.u[1].data();
  const double* uz = nd.u[2].data();
  int count = 0, left = 0;
  for (int j = 0; j < n; ++j) {
    const int i = kContiguous ? first + j : idx[j];
    const double x = X[i] + ux[i] - o[0], y = Y[i] + uy[i] - o[1], z = Z[i] + uz[i] - o[2];
    if (s.InBoundingCylinder(x, y, z)) {
      cx[count] = x;
      cy[count] = y;
      cz[count] = z;
      cj[count++] = j;
    } else if (touching[j]) {
      leaving[left++] = j;
    }
  }
  *num_leaving = left;
  return count;
}

}  // namespace

void SolidNodeContact::Leave(const Nodes& nd, int j, double dt_prev, const Vec& dr) {
  // The second half of the last damping work, with the displacement that followed it.
  ContactPointState& st = state_[j];
  double du[3];
  RelativeStep(nd, nodes_[j], dt_prev, dr, du);
  viscous_ -= 0.5 * st.fd * (st.nd[0] * du[0] + st.nd[1] * du[1] + st.nd[2] * du[2]);
  // The release's uncertainty (RigidContact::Release).
  if (st.fe > 0.0)
    onset_ +=
        0.5 * st.fe *
        std::max(0.0, std::sqrt(du[0] * du[0] + du[1] * du[1] + du[2] * du[2]) - st.fe / kn_[j]);
  st = {};
  touching_[j] = 0;
}

double SolidNodeContact::AddForces(double t, Model& model) {
  if (!prepared_) Prepare(model);
  Nodes& nd = model.nodes;
  const Vec offset = surface_->Offset(t);
  const double dt_prev = started_ ? t - t_prev_ : 0.0;
  const Vec dr{offset[0] - offset_prev_[0], offset[1] - offset_prev_[1],
               offset[2] - offset_prev_[2]};
  force_prev_ = force_;
  double stored = 0.0;
  const int n = static_cast<int>(nodes_.size());

  // Broad phase: the candidates (cand_, positions in ax_, ay_, az_), then their exact
  // distances and normals. A needle: the nodes in its bounding cylinder (no square root), one
  // batched call for their distances and normals. Any other surface: one batched distance call
  // for all, then Distance with the normal for those that touch.
  int nc = 0, num_leaving = 0;
  if (needle_) {
    // Nodes [lo, lo + m) of the set: their candidates and leaving nodes from slot lo on, with j
    // counted from lo.
    auto broad = [&](int lo, int m, int* left) {
      return contiguous_ ? BoundingCandidates<true>(*needle_, nd, nodes_.data() + lo, m, offset,
                                                    touching_.data() + lo, ax_.data() + lo,
                                                    ay_.data() + lo, az_.data() + lo,
                                                    cand_.data() + lo, leaving_.data() + lo, left)
                         : BoundingCandidates<false>(*needle_, nd, nodes_.data() + lo, m, offset,
                                                     touching_.data() + lo, ax_.data() + lo,
                                                     ay_.data() + lo, az_.data() + lo,
                                                     cand_.data() + lo, leaving_.data() + lo, left);
    };
    const int np = (n + kBroadPiece - 1) / kBroadPiece;
    if (pool_ && np > 1) {
      piece_counts_.resize(2 * np);
      pool_->Run(np, [&](int k) {
        const int lo = k * kBroadPiece;
        piece_counts_[2 * k] =
            broad(lo, std::min(n, lo + kBroadPiece) - lo, &piece_counts_[2 * k + 1]);
      });
      // The pieces' lists joined in order (moved towards the front: nc <= lo).
      for (int k = 0; k < np; ++k) {
        const int lo = k * kBroadPiece;
        for (int c = 0; c < piece_counts_[2 * k]; ++c, ++nc) {
          ax_[nc] = ax_[lo + c];
          ay_[nc] = ay_[lo + c];
          az_[nc] = az_[lo + c];
          cand_[nc] = cand_[lo + c] + lo;
        }
        for (int c = 0; c < piece_counts_[2 * k + 1]; ++c)
          leaving_[num_leaving++] = leaving_[lo + c] + lo;
      }
    } else {
      nc = broad(0, n, &num_leaving);
    }
    needle_->DistancesAndNormals(ax_.data(), ay_.data(), az_.data(), nc, ad_.data(), anx_.data(),
                                 any_.data(), anz_.data());
  } else {
    for (int j = 0; j < n; ++j) {
      const int i = nodes_[j];
      px_[j] = nd.X[0][i] + nd.u[0][i] - offset[0];
      py_[j] = nd.X[1][i] + nd.u[1][i] - offset[1];
      pz_[j] = nd.X[2][i] + nd.u[2][i] - offset[2];
    }
    surface_->Distances(px_.data(), py_.data(), pz_.data(), n, d_.data());
    for (int j = 0; j < n; ++j) {
      if (d_[j] < 0.0) {
        Vec nrm;
        ad_[nc] = surface_->Distance({px_[j], py_[j], pz_[j]}, &nrm);
        anx_[nc] = nrm[0];
        any_[nc] = nrm[1];
        anz_[nc] = nrm[2];
        cand_[nc++] = j;
      } else if (touching_[j]) {
        leaving_[num_leaving++] = j;
      }
    }
  }
  for (int k = 0; k < num_leaving; ++k) Leave(nd, leaving_[k], dt_prev, dr);

  // Narrow phase: the contact law at every candidate inside the surface. Sums in locals (the
  // law is an opaque call: members would be reloaded and stored around it).
  const double mu = settings_.friction, zeta = settings_.damping_ratio;
  const double stick = settings_.stick_factor;
  double fx = 0.0, fy = 0.0, fz = 0.0, normal = 0.0, friction_y = 0.0, friction = 0.0;
  double dissipated = 0.0, viscous = 0.0;
  int active = 0;
  for (int k = 0; k < nc; ++k) {
    const int j = cand_[k];
    const double gap = ad_[k];
    if (!(gap < 0.0)) {
      if (touching_[j]) Leave(nd, j, dt_prev, dr);
      continue;
    }
    const int i = nodes_[j];
    double du[3];
    RelativeStep(nd, i, dt_prev, dr, du);
    const double nrm[3] = {anx_[k], any_[k], anz_[k]};
    const ContactLaw law{kn_[j], stick * kn_[j], mu, zeta};
    const ContactForce c =
        EvaluateContact(law, gap, nrm, du, nd.mass[i], dt_prev, &state_[j], &dissipated, &viscous);
    nd.f[0][i] += c.f[0];
    nd.f[1][i] += c.f[1];
    nd.f[2][i] += c.f[2];
    fx += c.f[0];
    fy += c.f[1];
    fz += c.f[2];
    const double tx = c.f[0] - c.fn * nrm[0], ty = c.f[1] - c.fn * nrm[1],
                 tz = c.f[2] - c.fn * nrm[2];
    touching_[j] = 1;
    stored += c.stored;
    onset_ += c.onset;
    normal += c.fn;
    friction_y += ty;
    friction += std::sqrt(tx * tx + ty * ty + tz * tz);
    ++active;
  }
  force_ = {fx, fy, fz};
  normal_sum_ = normal;
  friction_y_ = friction_y;
  friction_sum_ = friction;
  active_ = active;
  dissipated_ += dissipated;
  viscous_ += viscous;
  // Work of the moving surface on the solid: trapezoidal F . dr over the last step.
  if (started_)
    for (int d = 0; d < 3; ++d) work_ += 0.5 * (force_prev_[d] + force_[d]) * dr[d];
  offset_prev_ = offset;
  t_prev_ = t;
  started_ = true;
  return stored;
}

double SolidNodeContact::StableIncrement(const Model& model) const {
  double dt = std::numeric_limits<double>::infinity();
  for (const auto& [gi, e] : unique_)
    WithSolidGroup(model, gi, [&](const auto& g) {
      if (!g.deleted(e)) dt = std::min(dt, g.ElementIncrement(model.nodes, e));
    });
  if (prepared_)
    for (double w2 : omega2_) dt = std::min(dt, 2.0 / std::sqrt(w2));
  const double f = settings_.penalty_factor * std::max(1.0, settings_.stick_factor);
  const double ze = settings_.damping_ratio * std::sqrt(f / (1.0 + f));
  return dt * (std::sqrt(1.0 + ze * ze) - ze) / std::sqrt(1.0 + f);
}

std::vector<std::string> SolidNodeContact::HistoryNames() const {
  const std::string& p = prefix_;
  return {p + "_normal_force_N",      p + "_rigid_fx_N", p + "_rigid_fy_N",
          p + "_rigid_fz_N",          p + "_points",     p + "_rigid_fy_friction_N",
          p + "_friction_force_sum_N"};
}

std::vector<double> SolidNodeContact::HistoryValues() const {
  return {normal_sum_,  -force_[0],   -force_[1], -force_[2], static_cast<double>(active_),
          -friction_y_, friction_sum_};
}

}  // namespace stitchsim
