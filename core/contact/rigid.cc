#include "core/contact/rigid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/error.h"
#include "core/model/model.h"

namespace stitchsim {

namespace {

using Vec = RigidSurface::Vec;

Vec Position(const Nodes& n, int i, const Vec& offset) {
  return {n.X[0][i] + n.u[0][i] - offset[0], n.X[1][i] + n.u[1][i] - offset[1],
          n.X[2][i] + n.u[2][i] - offset[2]};
}

}  // namespace

RigidContact::RigidContact(const Model& model, int truss_group,
                           std::shared_ptr<const RigidSurface> surface, const Settings& settings)
    : group_(truss_group), surface_(std::move(surface)), settings_(settings) {
  if (truss_group < 0 || truss_group >= static_cast<int>(model.trusses.size()))
    throw Error("contact: truss group out of range");
  const TrussGroup& g = model.trusses[truss_group];
  name_ = "contact " + g.name() + "-" + surface_->name();
  prefix_ = "contact_" + g.name() + "_" + surface_->name();
  if (!(settings.fibre_radius > 0.0)) throw Error(name_ + ": fibre radius must be > 0");
  if (!(settings.friction >= 0.0) || !std::isfinite(settings.friction))
    throw Error(name_ + ": friction must be >= 0");
  if (!(settings.penalty_factor > 0.0) || !(settings.stick_factor > 0.0))
    throw Error(name_ + ": penalty and stick factors must be > 0");
  const double ea = g.material().youngs_modulus * g.material().area;
  for (int e = 0; e < g.num_elements(); ++e)
    ea_over_l0_ = std::max(ea_over_l0_, ea / g.rest_length(e));
  kn_ = settings.penalty_factor * ea_over_l0_;
  kt_ = settings.stick_factor * kn_;
  if (settings.samples_per_segment < 1 || settings.samples_per_segment > 64)
    throw Error(name_ + ": samples_per_segment must be 1 .. 64");
  node_state_.resize(model.nodes.size());
  sample_state_.resize(static_cast<std::size_t>(g.num_elements()) *
                       (settings.samples_per_segment + 1));
  node_touching_.resize(node_state_.size());
  sample_touching_.resize(sample_state_.size());
}

void RigidContact::Apply(Model& model, int a, int b, double s, double gap, const Vec& n,
                         double weight, PointState* st, unsigned char* touching, double dt_prev,
                         const Vec& dr, double* stored) {
  *touching = 1;
  Nodes& nd = model.nodes;
  const double wa = 1.0 - s, wb = s;
  // Displacement of the contact point relative to the surface over the last step
  // (u_n - u_(n-1) = dt v_(n-1/2)).
  double du[3];
  for (int d = 0; d < 3; ++d) du[d] = dt_prev * (wa * nd.v[d][a] + wb * nd.v[d][b]) - dr[d];
  const ContactLaw law{weight * kn_, weight * kt_, settings_.friction, settings_.damping_ratio};
  const double mass = weight * (wa * nd.mass[a] + wb * nd.mass[b]);
  const ContactForce c =
      EvaluateContact(law, gap, n.data(), du, mass, dt_prev, st, &dissipated_, &viscous_);
  for (int d = 0; d < 3; ++d) {
    nd.f[d][a] += wa * c.f[d];
    if (wb != 0.0) nd.f[d][b] += wb * c.f[d];
    force_[d] += c.f[d];
  }
  *stored += c.stored;
  onset_ += c.onset;
  normal_sum_ += c.fn;
  ++active_;
}

void RigidContact::ReleaseTouching(const Model& model, int a, int b, double s, double weight,
                                   const PointState* state, double dt_prev,
                                   const RigidSurface::Vec& dr) {
  const Nodes& nd = model.nodes;
  double du2 = 0.0;
  for (int d = 0; d < 3; ++d) {
    const double du = dt_prev * ((1.0 - s) * nd.v[d][a] + s * nd.v[d][b]) - dr[d];
    du2 += du * du;
  }
  onset_ += 0.5 * state->fe * std::max(0.0, std::sqrt(du2) - state->fe / (weight * kn_));
}

double RigidContact::AddForces(double t, Model& model) {
  const TrussGroup& g = model.trusses[group_];
  const Nodes& nd = model.nodes;
  const Vec offset = surface_->Offset(t);
  const double dt_prev = started_ ? t - t_prev_ : 0.0;
  const Vec dr{offset[0] - offset_prev_[0], offset[1] - offset_prev_[1],
               offset[2] - offset_prev_[2]};
  force_prev_ = force_;
  force_ = {0.0, 0.0, 0.0};
  normal_sum_ = 0.0;
  active_ = 0;
  double stored = 0.0;
  const double rf = settings_.fibre_radius;
  for (const TrussGroup::Chain& c : g.chains()) {
    const int count = c.num_elements + 1;
    // Broad phase: the positions of the chain's nodes relative to the surface, then one
    // batched distance call, for the nodes or for the segment midpoints.
    px_.resize(count);
    py_.resize(count);
    pz_.resize(count);
    bound_.resize(count);
    {
      const int f = c.first_node;
      const double *X = nd.X[0].data() + f, *Y = nd.X[1].data() + f, *Z = nd.X[2].data() + f;
      const double *ux = nd.u[0].data() + f, *uy = nd.u[1].data() + f, *uz = nd.u[2].data() + f;
      double *px = px_.data(), *py = py_.data(), *pz = pz_.data();
#pragma omp simd
      for (int i = 0; i < count; ++i) {
        px[i] = X[i] + ux[i] - offset[0];
        py[i] = Y[i] + uy[i] - offset[1];
        pz[i] = Z[i] + uz[i] - offset[2];
      }
    }
    if (settings_.variant == Variant::kNode) {
      surface_->Distances(px_.data(), py_.data(), pz_.data(), count, bound_.data());
      for (int j = 0; j < count; ++j) {
        const int i = c.first_node + j;
        if (bound_[j] - rf >= 0.0) {
          Release(model, i, i, 0.0, 1.0, &node_state_[i], &node_touching_[i], dt_prev, dr);
          continue;
        }
        Vec n;
        const double gap = surface_->Distance({px_[j], py_[j], pz_[j]}, &n) - rf;
        Apply(model, i, i, 0.0, gap, n, 1.0, &node_state_[i], &node_touching_[i], dt_prev, dr,
              &stored);
      }
      continue;
    }
    // Segments: sample points p = (1 - xi) x_a + xi x_b, xi = q / Q, q = 0 .. Q - 1 (the last
    // segment also q = Q, the chain's end node), each a sphere of the fibre radius with the
    // penalty k_n / Q. A segment's points are no nearer than its midpoint's distance less half
    // its length, so only segments whose bound is below the fibre radius are sampled.
    const int Q = settings_.samples_per_segment;
    mx_.resize(c.num_elements);
    my_.resize(c.num_elements);
    mz_.resize(c.num_elements);
    half_.resize(c.num_elements);
    for (int j = 0; j < c.num_elements; ++j) {
      const double dx = px_[j + 1] - px_[j], dy = py_[j + 1] - py_[j], dz = pz_[j + 1] - pz_[j];
      mx_[j] = 0.5 * (px_[j] + px_[j + 1]);
      my_[j] = 0.5 * (py_[j] + py_[j + 1]);
      mz_[j] = 0.5 * (pz_[j] + pz_[j + 1]);
      half_[j] = 0.5 * std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    surface_->Distances(mx_.data(), my_.data(), mz_.data(), c.num_elements, bound_.data());
    // The samples of the segments within reach, distances in one batched call; the exact query
    // with its normal only for the samples that touch.
    sx_.clear();
    sy_.clear();
    sz_.clear();
    sample_of_.clear();
    for (int j = 0; j < c.num_elements; ++j) {
      const int e = c.first_element + j;
      const int last_q = j + 1 == c.num_elements ? Q : Q - 1;
      const std::size_t first = static_cast<std::size_t>(e) * (Q + 1);
      if (bound_[j] - half_[j] - rf >= 0.0) {
        for (int q = 0; q <= last_q; ++q)
          Release(model, c.first_node + j, c.first_node + j + 1, static_cast<double>(q) / Q,
                  1.0 / Q, &sample_state_[first + q], &sample_touching_[first + q], dt_prev, dr);
        continue;
      }
      for (int q = 0; q <= last_q; ++q) {
        const double xi = static_cast<double>(q) / Q;
        sx_.push_back(px_[j] + xi * (px_[j + 1] - px_[j]));
        sy_.push_back(py_[j] + xi * (py_[j + 1] - py_[j]));
        sz_.push_back(pz_[j] + xi * (pz_[j + 1] - pz_[j]));
        sample_of_.push_back(j * (Q + 1) + q);
      }
    }
    const int samples = static_cast<int>(sx_.size());
    sample_gap_.resize(samples);
    surface_->Distances(sx_.data(), sy_.data(), sz_.data(), samples, sample_gap_.data());
    for (int k = 0; k < samples; ++k) {
      const int j = sample_of_[k] / (Q + 1), q = sample_of_[k] % (Q + 1);
      const int e = c.first_element + j, a = c.first_node + j;
      const std::size_t index = static_cast<std::size_t>(e) * (Q + 1) + q;
      PointState* state = &sample_state_[index];
      unsigned char* touching = &sample_touching_[index];
      if (sample_gap_[k] - rf >= 0.0) {
        Release(model, a, a + 1, static_cast<double>(q) / Q, 1.0 / Q, state, touching, dt_prev, dr);
        continue;
      }
      Vec n;
      const double gap = surface_->Distance({sx_[k], sy_[k], sz_[k]}, &n) - rf;
      Apply(model, a, a + 1, static_cast<double>(q) / Q, gap, n, 1.0 / Q, state, touching, dt_prev,
            dr, &stored);
    }
  }
  // Work of the moving surface on the yarn: trapezoidal F . dr over the last step.
  if (started_)
    for (int d = 0; d < 3; ++d) work_ += 0.5 * (force_prev_[d] + force_[d]) * dr[d];
  offset_prev_ = offset;
  t_prev_ = t;
  started_ = true;
  return stored;
}

double RigidContact::StableIncrement(const Model& model) const {
  const TrussGroup& g = model.trusses[group_];
  double m = std::numeric_limits<double>::infinity();
  for (const TrussGroup::Chain& c : g.chains())
    for (int j = 1; j < c.num_elements; ++j) m = std::min(m, model.nodes.mass[c.first_node + j]);
  if (!std::isfinite(m))  // one-element chains: the end nodes only
    for (const TrussGroup::Chain& c : g.chains())
      m = std::min(m, 2.0 * model.nodes.mass[c.first_node]);
  return 2.0 * std::sqrt(m / (4.0 * ea_over_l0_ + 2.0 * std::max(kn_, kt_)));
}

double RigidContact::SmallestGap(const Model& model) const {
  const TrussGroup& g = model.trusses[group_];
  const Vec offset = surface_->Offset(0.0);
  double smallest = std::numeric_limits<double>::infinity();
  for (const TrussGroup::Chain& c : g.chains()) {
    for (int j = 0; j <= c.num_elements; ++j) {
      Vec n;
      const int i = c.first_node + j;
      smallest = std::min(smallest, surface_->Distance(Position(model.nodes, i, offset), &n));
      if (settings_.variant == Variant::kSegment && j < c.num_elements) {
        double s;
        smallest = std::min(
            smallest, surface_->SegmentDistance(Position(model.nodes, i, offset),
                                                Position(model.nodes, i + 1, offset), &s, &n));
      }
    }
  }
  return smallest - settings_.fibre_radius;
}

std::vector<std::string> RigidContact::HistoryNames() const {
  const std::string& p = prefix_;
  return {p + "_normal_force_N", p + "_rigid_fx_N", p + "_rigid_fy_N", p + "_rigid_fz_N",
          p + "_points"};
}

std::vector<double> RigidContact::HistoryValues() const {
  return {normal_sum_, -force_[0], -force_[1], -force_[2], static_cast<double>(active_)};
}

}  // namespace stitchsim
