#include "core/model/model.h"

#include <algorithm>

#include "core/base/error.h"
#include "core/solver/operator.h"

namespace stitchsim {

Model::Model() = default;
Model::~Model() = default;
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;

void Model::AssembleMass() {
  std::fill(nodes.mass.begin(), nodes.mass.end(), 0.0);
  for (const TrussGroup& g : trusses) g.AddLumpedMass(nodes);
  for (const AxisymQuadGroup& g : axisym) g.AddLumpedMass(nodes);
  for (const HexGroup& g : hex) g.AddLumpedMass(nodes);
  for (std::size_t i = 0; i < nodes.size(); ++i)
    nodes.inv_mass[i] = nodes.mass[i] > 0.0 ? 1.0 / nodes.mass[i] : 0.0;
}

double Model::TotalMass() const {
  double m = 0.0;
  for (double mi : nodes.mass) m += mi;
  return m;
}

const std::vector<int>& Model::NodeSet(const std::string& name) const {
  auto it = node_sets.find(name);
  if (it == node_sets.end()) {
    // "<chain>.<i>": node i of a chain, i = 0 .. its element count.
    const std::size_t dot = name.rfind('.');
    if (dot != std::string::npos && dot + 1 < name.size() && name.size() - dot <= 10 &&
        name.find_first_not_of("0123456789", dot + 1) == std::string::npos) {
      const std::string chain = name.substr(0, dot);
      const auto all = node_sets.find(chain + ".all");
      const bool is_chain = std::any_of(trusses.begin(), trusses.end(),
                                        [&](const TrussGroup& g) { return g.name() == chain; });
      const long i = std::stol(name.substr(dot + 1));
      if (is_chain && all != node_sets.end() && i < static_cast<long>(all->second.size())) {
        auto [made, inserted] = node_sets_per_node.try_emplace(name);
        if (inserted) made->second = {all->second[static_cast<std::size_t>(i)]};
        return made->second;
      }
    }
    // The per-node sets "<chain>.<i>" are summarised, not listed.
    std::string known;
    for (const auto& [k, v] : node_sets) {
      const std::size_t dot = k.rfind('.');
      if (dot != std::string::npos && dot + 1 < k.size() &&
          k.find_first_not_of("0123456789", dot + 1) == std::string::npos)
        continue;
      known += (known.empty() ? "" : ", ") + k;
    }
    throw Error("unknown node set '" + name + "'; known sets: " + known +
                " and <chain>.<i> for node i of a chain");
  }
  return it->second;
}

namespace {

int Constrain(Model& m, const std::string& set, int dof, bool prescribed, double magnitude,
              const Amplitude& a) {
  static const char* kDof[3] = {"x", "y", "z"};
  const std::vector<int>& nodes = m.NodeSet(set);
  // A prescribed DOF must not be constrained otherwise (fixed, or prescribed by another set):
  // the two would fight, and the reaction's work would be booked twice. Fixing a DOF twice is
  // harmless (both hold u = 0) and allowed.
  {
    std::vector<int> owner(m.nodes.size(), -1);  // constraint index of dof at each node
    for (std::size_t k = 0; k < m.constraints.size(); ++k) {
      const ConstrainedDof& c = m.constraints[k];
      if (c.dof == dof && (prescribed || c.prescribed) && c.node < static_cast<int>(owner.size()))
        owner[c.node] = static_cast<int>(k);
    }
    for (int n : nodes) {
      if (n < 0 || n >= static_cast<int>(owner.size()) || owner[n] < 0) continue;
      const ConstrainedDof& c = m.constraints[owner[n]];
      throw Error("node " + std::to_string(n) + " of set '" + set + "': its " + kDof[dof] + " is " +
                  (prescribed ? "prescribed" : "fixed") + " here and already " +
                  (c.prescribed ? "prescribed" : "fixed") + " by '" + m.constraint_labels[c.label] +
                  "'; a prescribed DOF takes no other constraint (leave one out)");
    }
  }
  const int label = static_cast<int>(m.constraint_labels.size());
  m.constraint_labels.push_back(set + "." + kDof[dof]);
  for (int n : nodes) m.constraints.push_back({n, dof, prescribed, magnitude, a, 0.0, label});
  return label;
}

}  // namespace

int Model::Fix(const std::string& set, int dof) {
  return Constrain(*this, set, dof, false, 0.0, {});
}

int Model::Prescribe(const std::string& set, int dof, double magnitude, const Amplitude& a) {
  return Constrain(*this, set, dof, true, magnitude, a);
}

}  // namespace stitchsim
