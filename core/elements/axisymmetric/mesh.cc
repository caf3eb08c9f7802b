#include "core/elements/axisymmetric/mesh.h"

#include <cmath>
#include <cstdio>

#include "core/base/error.h"

namespace stitchsim {

std::vector<double> GradedLine(double a, double b, int n, double grading, bool small_at_start) {
  std::vector<double> x(n + 1);
  // Sizes h_i = h_0 q^i (i = 0 at the small end), sum = |b - a|.
  const double q = n > 1 ? std::pow(grading, 1.0 / (n - 1)) : 1.0;
  std::vector<double> h(n);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += (h[i] = std::pow(q, i));
  x[0] = a;
  for (int i = 0; i < n; ++i) {
    const double size = h[small_at_start ? i : n - 1 - i] / sum;
    x[i + 1] = x[i] + size * (b - a);
  }
  x[n] = b;  // exactly
  return x;
}

AxisymMesh AddAxisymMesh(Model& model, const AxisymMeshSpec& s,
                         std::shared_ptr<const SolidMaterial> material,
                         const AxisymQuadSettings& settings) {
  const std::string where = "axisym mesh '" + s.name + "'";
  auto bad = [&](const char* key, double value, const char* allowed) {
    char buf[200];
    std::snprintf(buf, sizeof buf, ": %s = %.6g, must be %s", key, value, allowed);
    return Error(where + buf);
  };
  if (!(s.r_inner >= 0.0) || !std::isfinite(s.r_inner)) throw bad("r_inner", s.r_inner, ">= 0");
  if (!(s.r_outer > s.r_inner) || !std::isfinite(s.r_outer))
    throw bad("r_outer", s.r_outer, "> r_inner");
  if (!(s.height > 0.0) || !std::isfinite(s.height)) throw bad("height", s.height, "> 0");
  if (!std::isfinite(s.z_bottom)) throw bad("z_bottom", s.z_bottom, "finite");
  if (s.elements_r < 1) throw bad("elements_r", s.elements_r, ">= 1");
  if (s.elements_z < 1) throw bad("elements_z", s.elements_z, ">= 1");
  if (!(s.grading_r >= 1.0) || !std::isfinite(s.grading_r))
    throw bad("grading_r", s.grading_r, ">= 1");
  if (!(s.grading_z >= 1.0) || !std::isfinite(s.grading_z))
    throw bad("grading_z", s.grading_z, ">= 1");
  if (s.r_core != 0.0) {
    if (!(s.r_core > s.r_inner && s.r_core < s.r_outer))
      throw bad("r_core", s.r_core, "between r_inner and r_outer (or 0: no core)");
    if (s.elements_core < 1 || s.elements_core >= s.elements_r)
      throw bad("elements_core", s.elements_core, ">= 1 and < elements_r with a core");
  }
  for (const AxisymQuadGroup& g : model.axisym)
    if (g.name() == s.name) throw Error(where + ": a group of that name exists already");

  AxisymMesh m;
  if (s.r_core > 0.0) {
    m.r = GradedLine(s.r_inner, s.r_core, s.elements_core, 1.0, true);
    const std::vector<double> outer =
        GradedLine(s.r_core, s.r_outer, s.elements_r - s.elements_core, s.grading_r, true);
    m.r.insert(m.r.end(), outer.begin() + 1, outer.end());
  } else {
    m.r = GradedLine(s.r_inner, s.r_outer, s.elements_r, s.grading_r, true);
  }
  m.z = GradedLine(s.z_bottom, s.z_bottom + s.height, s.elements_z, s.grading_z, false);
  m.nodes_r = s.elements_r + 1;
  m.nodes_z = s.elements_z + 1;
  m.first_node = static_cast<int>(model.nodes.size());
  for (int j = 0; j < m.nodes_z; ++j)
    for (int i = 0; i < m.nodes_r; ++i) model.nodes.Add(m.r[i], m.z[j], 0.0);
  auto node = [&](int i, int j) { return m.first_node + j * m.nodes_r + i; };

  AxisymQuadGroup group(s.name, std::move(material), settings);
  for (int j = 0; j < s.elements_z; ++j)
    for (int i = 0; i < s.elements_r; ++i)
      group.AddElement(model.nodes,
                       {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)});
  m.group = static_cast<int>(model.axisym.size());
  model.axisym.push_back(std::move(group));

  std::vector<int> inner, outer, bottom, top, all;
  for (int j = 0; j < m.nodes_z; ++j) {
    inner.push_back(node(0, j));
    outer.push_back(node(m.nodes_r - 1, j));
  }
  for (int i = 0; i < m.nodes_r; ++i) {
    bottom.push_back(node(i, 0));
    top.push_back(node(i, m.nodes_z - 1));
  }
  for (int k = 0; k < m.nodes_r * m.nodes_z; ++k) all.push_back(m.first_node + k);
  const bool on_axis = s.r_inner == 0.0;
  const std::string inner_name = s.name + (on_axis ? ".axis" : ".inner");
  model.node_sets[inner_name] = inner;
  model.node_sets[s.name + ".outer"] = outer;
  model.node_sets[s.name + ".bottom"] = bottom;
  model.node_sets[s.name + ".top"] = top;
  model.node_sets[s.name + ".all"] = all;
  if (on_axis) model.Fix(inner_name, 0);
  return m;
}

}  // namespace stitchsim
