#include "core/scene.h"

#include <cmath>

#include "core/error.h"

namespace stitchsim {

namespace {

Vec3 Normalised(const Vec3& v, const std::string& where) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(n > 0.0)) throw Error(where + ": direction must be a non-zero vector");
  return {v[0] / n, v[1] / n, v[2] / n};
}

}  // namespace

Model BuildModel(const SceneSpec& scene) {
  Model model;
  const std::string& src = scene.source.empty() ? std::string("scene") : scene.source;
  struct ChainInfo {
    int first_node;
    int elements;
    double length;
  };
  std::vector<ChainInfo> info;
  for (const ChainSpec& c : scene.chains) {
    if (c.elements < 1) throw Error(src + ": chain '" + c.name + "' needs >= 1 element");
    const int first = static_cast<int>(model.nodes.size());
    for (int i = 0; i <= c.elements; ++i) {
      const double s = static_cast<double>(i) / c.elements;
      model.nodes.Add(c.start[0] + s * (c.end[0] - c.start[0]),
                      c.start[1] + s * (c.end[1] - c.start[1]),
                      c.start[2] + s * (c.end[2] - c.start[2]));
    }
    TrussGroup g(c.name, c.material);
    g.AddChain(model.nodes, first, c.elements, c.prestrain);
    model.trusses.push_back(std::move(g));
    std::vector<int> all, interior;
    for (int i = 0; i <= c.elements; ++i) {
      all.push_back(first + i);
      if (i > 0 && i < c.elements) interior.push_back(first + i);
      model.node_sets[c.name + "." + std::to_string(i)] = {first + i};
    }
    model.node_sets[c.name + ".start"] = {first};
    model.node_sets[c.name + ".end"] = {first + c.elements};
    model.node_sets[c.name + ".all"] = all;
    model.node_sets[c.name + ".interior"] = interior;
    const double dx = c.end[0] - c.start[0], dy = c.end[1] - c.start[1], dz = c.end[2] - c.start[2];
    info.push_back({first, c.elements, std::sqrt(dx * dx + dy * dy + dz * dz)});
  }
  auto node_set = [&](const std::string& name, const std::string& where) {
    auto it = model.node_sets.find(name);
    if (it == model.node_sets.end())
      throw Error(src + ": " + where + " names node set '" + name +
                  "', which is not defined (sets are <chain>.start, .end, .all, .interior, .<i>)");
    return it->second;
  };

  static const char* kDof[3] = {"x", "y", "z"};
  for (const BoundarySpec& b : scene.boundaries)
    for (int d = 0; d < 3; ++d) {
      if (!b.fixed[d]) continue;
      const int label = static_cast<int>(model.constraint_labels.size());
      model.constraint_labels.push_back(b.node_set + "." + kDof[d]);
      for (int node : node_set(b.node_set, "[[boundary]]"))
        model.constraints.push_back({node, d, false, 0.0, {}, 0.0, label});
    }
  for (const PrescribedSpec& p : scene.prescribed) {
    const int label = static_cast<int>(model.constraint_labels.size());
    model.constraint_labels.push_back(p.node_set + "." + kDof[p.dof]);
    for (int node : node_set(p.node_set, "[[prescribed]]"))
      model.constraints.push_back({node, p.dof, true, p.displacement, p.amplitude, 0.0, label});
  }
  for (const LoadSpec& l : scene.loads)
    for (int node : node_set(l.node_set, "[[load]]"))
      model.loads.push_back({node, l.force, l.amplitude});
  model.gravity = scene.gravity;
  model.damping_alpha = scene.damping_alpha;

  for (const InitialFieldSpec& f : scene.initial) {
    int k = -1;
    for (std::size_t i = 0; i < scene.chains.size(); ++i)
      if (scene.chains[i].name == f.chain) k = static_cast<int>(i);
    if (k < 0)
      throw Error(src + ": [[initial]] names chain '" + f.chain + "', which is not defined");
    const Vec3 dir = Normalised(f.direction, src + ": [[initial]] on chain '" + f.chain + "'");
    const ChainInfo& c = info[k];
    for (int i = 0; i <= c.elements; ++i) {
      const double s = c.length * i / c.elements;
      double w = f.value;
      if (f.shape == InitialFieldSpec::Shape::kSine)
        w *= std::sin(f.mode * M_PI * static_cast<double>(i) / c.elements);
      else if (f.shape == InitialFieldSpec::Shape::kHalfSinePulse)
        w = s < f.width ? w * std::sin(M_PI * s / f.width) : 0.0;
      auto& target =
          f.quantity == InitialFieldSpec::Quantity::kDisplacement ? model.nodes.u : model.nodes.v;
      for (int d = 0; d < 3; ++d) target[d][c.first_node + i] += w * dir[d];
    }
  }
  // Constrained DOFs start at rest and, if fixed, at zero displacement.
  for (const ConstrainedDof& c : model.constraints) {
    model.nodes.v[c.dof][c.node] = 0.0;
    if (!c.prescribed) model.nodes.u[c.dof][c.node] = 0.0;
  }
  model.AssembleMass();
  return model;
}

}  // namespace stitchsim
