#include "verification/implicit/static_problem.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/base/error.h"
#include "core/contact/fibre.h"

namespace stitchsim {

namespace {

// Restores model.gravity when it goes out of scope (the residual scales it for a load step).
class GravityScale {
 public:
  GravityScale(Model& m, double factor) : m_(m), saved_(m.gravity) {
    for (double& g : m_.gravity) g *= factor;
  }
  ~GravityScale() { m_.gravity = saved_; }

 private:
  Model& m_;
  std::array<double, 3> saved_;
};

// The largest r_f of the model's fibre contacts, 0 = none.
double LargestFibreRadius(const Model& model) {
  double fibre_radius = 0.0;
  for (const auto& c : model.contributors)
    if (const auto* f = dynamic_cast<const FibreContact*>(c.get()))
      fibre_radius = std::max(fibre_radius, f->fibre_radius());
  return fibre_radius;
}

// What the elements give the unknowns and the scales.
struct ElementSummary {
  // stiff[3 i + d]: DOF d of node i belongs to an element (a truss: x, y, z; an axisymmetric
  // quad: r = x and z = y).
  std::vector<char> stiff;
  double length_sum = 0.0;  // of the element lengths [m]
  double ea_eps0 = 0.0;     // largest E A |eps0| of a truss element [N]
  int elements = 0;
};

// The stiff DOFs, the element lengths and the largest prestress force of the model's elements.
ElementSummary SummariseElements(const Model& model, int num_nodes) {
  ElementSummary s;
  s.stiff.assign(3 * num_nodes, 0);
  std::vector<char>& stiff = s.stiff;
  for (const TrussGroup& g : model.trusses) {
    const double ea = g.material().youngs_modulus * g.material().area;
    for (int e = 0; e < g.num_elements(); ++e) {
      const int a = g.NodeA(e);
      std::fill(&stiff[3 * a], &stiff[3 * a + 6], 1);
      s.length_sum += g.mesh_length(e);
      s.ea_eps0 = std::max(s.ea_eps0, ea * std::abs(g.prestrain(e)));
      ++s.elements;
    }
  }
  for (const AxisymQuadGroup& g : model.axisym) {
    for (int e = 0; e < g.num_elements(); ++e) {
      for (int a : g.element_nodes(e)) stiff[3 * a] = stiff[3 * a + 1] = 1;
      s.length_sum += g.char_length(e);
      ++s.elements;
    }
  }
  return s;
}

// Node order of the unknowns: model order, or with fibre contact by station along the chains
// (fraction j / elements of a chain node, ties in model order; nodes of no chain last), so the
// fibres of a bundle are interleaved and a contact between neighbouring fibres couples
// unknowns a few stations apart instead of a whole fibre apart.
std::vector<int> UnknownOrder(const Model& model, int num_nodes, double fibre_radius) {
  std::vector<int> order(num_nodes);
  for (int i = 0; i < num_nodes; ++i) order[i] = i;
  if (fibre_radius > 0.0) {
    std::vector<double> station(num_nodes, std::numeric_limits<double>::infinity());
    for (const TrussGroup& g : model.trusses)
      for (const TrussGroup::Chain& c : g.chains())
        for (int j = 0; j <= c.num_elements; ++j)
          station[c.first_node + j] = static_cast<double>(j) / c.num_elements;
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return station[a] < station[b]; });
  }
  return order;
}

// The tension a prescribed displacement would give if it stretched its whole chain.
double PrescribedTension(const Model& model) {
  double prescribed = 0.0;
  for (const TrussGroup& g : model.trusses) {
    double length = 0.0;
    for (const TrussGroup::Chain& c : g.chains()) {
      double l = 0.0;
      for (int e = c.first_element; e < c.first_element + c.num_elements; ++e)
        l += g.mesh_length(e);
      length = std::max(length, l);
    }
    const double ea = g.material().youngs_modulus * g.material().area;
    for (const ConstrainedDof& c : model.constraints)
      if (c.prescribed && length > 0.0)
        prescribed = std::max(prescribed, ea * std::abs(c.magnitude) / length);
  }
  return prescribed;
}

}  // namespace

StaticProblem::StaticProblem(Model& model, Solids solids) : model_(model), op_(model) {
  if (!model.axisym.empty() && solids == Solids::kRefuse)
    throw Error("implicit static solve: the model has axisymmetric solid groups ('" +
                model.axisym.front().name() +
                "'); their history is path-dependent, which KINSOL's static solve does not "
                "follow (solve it with IDA)");
  const double fibre_radius = LargestFibreRadius(model);
  const Nodes& n = model.nodes;
  const int num_nodes = static_cast<int>(n.size());
  if (model.nodes.mass.empty() || model.TotalMass() == 0.0) model.AssembleMass();
  const ElementSummary elements = SummariseElements(model, num_nodes);
  NumberUnknowns(UnknownOrder(model, num_nodes, fibre_radius), elements.stiff);
  FindElementBandwidth();
  if (fibre_radius > 0.0) FindContactBandwidth(fibre_radius);
  u_initial_.resize(model.constraints.size());
  for (std::size_t k = 0; k < model.constraints.size(); ++k)
    u_initial_[k] = n.u[model.constraints[k].dof][model.constraints[k].node];
  SetScales(elements.length_sum, elements.elements, elements.ea_eps0);
}

// free_ and index_: the free DOFs of stiff nodes, node by node in the given order.
void StaticProblem::NumberUnknowns(const std::vector<int>& order, const std::vector<char>& stiff) {
  const int num_nodes = static_cast<int>(model_.nodes.size());
  std::vector<char> constrained(3 * num_nodes, 0);
  for (const ConstrainedDof& c : model_.constraints) constrained[3 * c.node + c.dof] = 1;
  index_.assign(3 * num_nodes, -1);
  for (int i : order) {
    for (int d = 0; d < 3; ++d) {
      if (constrained[3 * i + d]) continue;
      if (!stiff[3 * i + d] && !model_.axisym.empty()) continue;  // see the header
      if (!stiff[3 * i + d])
        throw Error("implicit static solve: node " + std::to_string(i) +
                    " has a free DOF but no truss element (no stiffness)");
      index_[3 * i + d] = static_cast<int>(free_.size());
      free_.push_back({i, d});
    }
  }
}

// bandwidth_ over the couplings of the truss and solid elements.
void StaticProblem::FindElementBandwidth() {
  for (const TrussGroup& g : model_.trusses) {
    for (int e = 0; e < g.num_elements(); ++e) {
      const int a = g.NodeA(e);
      for (int p = 3 * a; p < 3 * a + 6; ++p)
        for (int q = 3 * a; q < 3 * a + 6; ++q)
          if (index_[p] >= 0 && index_[q] >= 0)
            bandwidth_ = std::max(bandwidth_, std::abs(index_[p] - index_[q]));
    }
  }
  for (const AxisymQuadGroup& g : model_.axisym) {
    for (int e = 0; e < g.num_elements(); ++e) {
      const std::array<int, 4> nodes = g.element_nodes(e);
      for (int p : nodes)
        for (int q : nodes)
          for (int dp = 0; dp < 2; ++dp)
            for (int dq = 0; dq < 2; ++dq)
              if (index_[3 * p + dp] >= 0 && index_[3 * q + dq] >= 0)
                bandwidth_ =
                    std::max(bandwidth_, std::abs(index_[3 * p + dp] - index_[3 * q + dq]));
    }
  }
}

// contact_bandwidth_ over the fibre contact pairs, and bandwidth_ to cover it: node i of one
// chain and the segment (a, a + 1) of another within kContactReach fibre radii at construction
// couple all three nodes (the force on i depends on x_a, x_(a+1) and acts on them); see the
// header.
void StaticProblem::FindContactBandwidth(double fibre_radius) {
  const Nodes& n = model_.nodes;
  const int num_nodes = static_cast<int>(n.size());
  struct Segment {
    int a, chain;
  };
  std::vector<Segment> segments;
  std::vector<int> chain_of(num_nodes, -1);
  int chain_id = 0;
  for (const TrussGroup& g : model_.trusses)
    for (const TrussGroup::Chain& c : g.chains()) {
      for (int j = 0; j < c.num_elements; ++j) segments.push_back({c.first_node + j, chain_id});
      for (int j = 0; j <= c.num_elements; ++j) chain_of[c.first_node + j] = chain_id;
      ++chain_id;
    }
  const double reach = kContactReach * fibre_radius;
  auto couple = [&](int p_node, int q_node) {
    for (int dp = 0; dp < 3; ++dp)
      for (int dq = 0; dq < 3; ++dq)
        if (index_[3 * p_node + dp] >= 0 && index_[3 * q_node + dq] >= 0)
          contact_bandwidth_ = std::max(
              contact_bandwidth_, std::abs(index_[3 * p_node + dp] - index_[3 * q_node + dq]));
  };
  for (int i = 0; i < num_nodes; ++i) {
    if (chain_of[i] < 0) continue;
    for (const Segment& s : segments) {
      if (s.chain == chain_of[i]) continue;  // self contact: not in the band (header)
      double e[3], r[3], l2 = 0.0, dot = 0.0;
      for (int d = 0; d < 3; ++d) {
        e[d] = n.Position(s.a + 1, d) - n.Position(s.a, d);
        r[d] = n.Position(i, d) - n.Position(s.a, d);
        l2 += e[d] * e[d];
        dot += r[d] * e[d];
      }
      const double t = l2 > 0.0 ? std::clamp(dot / l2, 0.0, 1.0) : 0.0;
      double d2 = 0.0;
      for (int d = 0; d < 3; ++d) d2 += (r[d] - t * e[d]) * (r[d] - t * e[d]);
      if (d2 >= reach * reach) continue;
      couple(i, s.a);
      couple(i, s.a + 1);
      couple(s.a, s.a + 1);
    }
  }
  bandwidth_ = std::max(bandwidth_, contact_bandwidth_);
}

// force_scale_ and length_scale_ (see force_scale() in the header).
void StaticProblem::SetScales(double length_sum, int elements, double ea_eps0) {
  const Model& model = model_;
  const double prescribed = PrescribedTension(model);
  double load = 0.0;
  for (const PointLoad& p : model.loads)
    load = std::max(load, std::hypot(p.force[0], p.force[1], p.force[2]));
  const double weight =
      model.TotalMass() * std::hypot(model.gravity[0], model.gravity[1], model.gravity[2]);
  force_scale_ = std::max({load, weight, ea_eps0, prescribed});
  if (!(force_scale_ > 0.0) && !model.trusses.empty())
    force_scale_ = 1e-3 * model.trusses.front().material().youngs_modulus *
                   model.trusses.front().material().area;  // a strain of 1e-3
  if (!(force_scale_ > 0.0)) force_scale_ = 1.0;
  length_scale_ = elements > 0 ? length_sum / elements : 1.0;
}

void StaticProblem::SetState(double t, const double* x) {
  Nodes& n = model_.nodes;
  if (x != nullptr)
    for (std::size_t k = 0; k < free_.size(); ++k) n.u[free_[k].dof][free_[k].node] = x[k];
  for (std::size_t k = 0; k < model_.constraints.size(); ++k) {
    const ConstrainedDof& c = model_.constraints[k];
    n.u[c.dof][c.node] = u_initial_[k] + (c.prescribed ? c.magnitude * c.amplitude.Value(t) : 0.0);
  }
  for (int d = 0; d < 3; ++d) std::fill(n.v[d].begin(), n.v[d].end(), 0.0);
}

void StaticProblem::GetState(double* x) const {
  for (std::size_t k = 0; k < free_.size(); ++k) x[k] = model_.nodes.u[free_[k].dof][free_[k].node];
}

bool StaticProblem::Residual(double t, double gravity_factor, const double* x, double* r) {
  SetState(t, x);
  {
    GravityScale scaled(model_, gravity_factor);
    op_.Evaluate(t, /*commit=*/false);
  }
  bool finite = true;
  for (std::size_t k = 0; k < free_.size(); ++k) {
    r[k] = model_.nodes.f[free_[k].dof][free_[k].node];
    finite = finite && std::isfinite(r[k]);
  }
  return finite;
}

void StaticProblem::TrussJacobian(double t, const double* x,
                                  const std::function<void(int, int, double)>& add) {
  SetState(t, x);
  for (const TrussGroup& g : model_.trusses) {
    for (int e = 0; e < g.num_elements(); ++e) {
      double nv[3], ka, kg;
      g.ElementTangent(model_.nodes, e, nv, &ka, &kg);
      double k[3][3];
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) k[p][q] = (ka - kg) * nv[p] * nv[q] + (p == q ? kg : 0.0);
      const int a = g.NodeA(e);
      // K_e = [k -k; -k k] on (a, a + 1); dr/dx = -K.
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
          for (int p = 0; p < 3; ++p)
            for (int q = 0; q < 3; ++q) {
              const int row = index_[3 * (a + i) + p], col = index_[3 * (a + j) + q];
              if (row < 0 || col < 0) continue;
              add(row, col, (i == j ? -1.0 : 1.0) * k[p][q]);
            }
    }
  }
}

std::vector<double> StaticProblem::Reactions() const {
  std::vector<double> out(model_.constraints.size());
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k] = -model_.nodes.f[model_.constraints[k].dof][model_.constraints[k].node];
  return out;
}

std::string StaticProblem::DofName(int k) const {
  static const char* kName[3] = {"x", "y", "z"};
  return "node " + std::to_string(free_.at(k).node) + " " + kName[free_.at(k).dof];
}

}  // namespace stitchsim
