#include "core/solver/modal.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/base/error.h"

namespace stitchsim {

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int Find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void Join(int a, int b) { parent[Find(a)] = Find(b); }
};

// One element's 3x3 stiffness block k (node a with node a: +k, a with b: -k).
struct ElementBlock {
  int a, b;
  double k[3][3];
};

}  // namespace

ModalResult ComputeModes(const Model& model, double transverse_threshold, double degenerate_tol) {
  const Nodes& nodes = model.nodes;
  const int num_nodes = static_cast<int>(nodes.size());
  const int ndof = 3 * num_nodes;
  std::vector<char> constrained(ndof, 0);
  for (const ConstrainedDof& c : model.constraints) constrained[3 * c.node + c.dof] = 1;

  // Element blocks and the unit tangent of the chain at each node.
  std::vector<ElementBlock> blocks;
  std::vector<double> tangent(3 * num_nodes, 0.0);
  for (const TrussGroup& g : model.trusses) {
    for (int e = 0; e < g.num_elements(); ++e) {
      double n[3], ka, kg;
      g.ElementTangent(nodes, e, n, &ka, &kg);
      ElementBlock b{g.NodeA(e), g.NodeA(e) + 1, {}};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) b.k[i][j] = (ka - kg) * n[i] * n[j] + (i == j ? kg : 0.0);
      blocks.push_back(b);
      for (int d = 0; d < 3; ++d) {
        tangent[3 * b.a + d] += n[d];
        tangent[3 * b.b + d] += n[d];
      }
    }
  }
  if (blocks.empty()) throw Error("modal analysis: the model has no elements");
  for (int i = 0; i < num_nodes; ++i) {
    const double len =
        std::sqrt(tangent[3 * i] * tangent[3 * i] + tangent[3 * i + 1] * tangent[3 * i + 1] +
                  tangent[3 * i + 2] * tangent[3 * i + 2]);
    if (len > 0.0)
      for (int d = 0; d < 3; ++d) tangent[3 * i + d] /= len;
  }

  // Blocks of DOFs that the stiffness couples.
  UnionFind uf(ndof);
  for (const ElementBlock& b : blocks)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (b.k[i][j] != 0.0) {
          const int p = 3 * b.a + i, q = 3 * b.b + j, r = 3 * b.a + j, s = 3 * b.b + i;
          if (!constrained[p] && !constrained[q]) uf.Join(p, q);
          if (!constrained[p] && !constrained[r]) uf.Join(p, r);
          if (!constrained[s] && !constrained[q]) uf.Join(s, q);
        }
  std::vector<std::vector<int>> groups;
  std::vector<int> group_of_root(ndof, -1);
  for (int p = 0; p < ndof; ++p) {
    if (constrained[p] || !(nodes.mass[p / 3] > 0.0)) continue;
    const int root = uf.Find(p);
    if (group_of_root[root] < 0) {
      group_of_root[root] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[group_of_root[root]].push_back(p);
  }

  ModalResult result;
  std::vector<int> local(ndof, -1);
  for (const std::vector<int>& dofs : groups) {
    const int nb = static_cast<int>(dofs.size());
    result.num_dofs += nb;
    for (int i = 0; i < nb; ++i) local[dofs[i]] = i;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nb, nb);
    auto add = [&](int p, int q, double v) {
      if (local[p] >= 0 && local[q] >= 0 && !constrained[p] && !constrained[q])
        K(local[p], local[q]) += v;
    };
    for (const ElementBlock& b : blocks)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const double k = b.k[i][j];
          if (k == 0.0) continue;
          add(3 * b.a + i, 3 * b.a + j, k);
          add(3 * b.b + i, 3 * b.b + j, k);
          add(3 * b.a + i, 3 * b.b + j, -k);
          add(3 * b.b + i, 3 * b.a + j, -k);
        }
    Eigen::VectorXd s(nb);  // M^-1/2
    for (int i = 0; i < nb; ++i) s(i) = 1.0 / std::sqrt(nodes.mass[dofs[i] / 3]);
    const Eigen::MatrixXd A = s.asDiagonal() * K * s.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
    if (es.info() != Eigen::Success) throw Error("modal analysis: eigensolver did not converge");
    for (int m = 0; m < nb; ++m) {
      const Eigen::VectorXd phi = s.asDiagonal() * es.eigenvectors().col(m);
      double total = 0.0, axial = 0.0;
      // Per node, the axial part of phi is (phi . t) t; sum over the block's DOFs of a node.
      std::vector<std::pair<int, double>> node_dot;
      for (int i = 0; i < nb; ++i) {
        const int node = dofs[i] / 3, d = dofs[i] % 3;
        const double mass = nodes.mass[node];
        total += mass * phi(i) * phi(i);
        if (!node_dot.empty() && node_dot.back().first == node)
          node_dot.back().second += phi(i) * tangent[3 * node + d];
        else
          node_dot.emplace_back(node, phi(i) * tangent[3 * node + d]);
      }
      for (const auto& [node, dot] : node_dot) axial += nodes.mass[node] * dot * dot;
      const double lambda = std::max(es.eigenvalues()(m), 0.0);
      result.modes.push_back(
          {std::sqrt(lambda) / (2.0 * M_PI), total > 0.0 ? 1.0 - axial / total : 0.0});
    }
    for (int i = 0; i < nb; ++i) local[dofs[i]] = -1;
  }
  result.num_blocks = static_cast<int>(groups.size());
  std::sort(result.modes.begin(), result.modes.end(),
            [](const Mode& a, const Mode& b) { return a.frequency < b.frequency; });
  for (const Mode& m : result.modes) {
    if (m.transverse_fraction < transverse_threshold || !(m.frequency > 0.0)) continue;
    if (!result.transverse_frequencies.empty() &&
        std::abs(m.frequency - result.transverse_frequencies.back()) <=
            degenerate_tol * m.frequency)
      continue;
    result.transverse_frequencies.push_back(m.frequency);
  }
  return result;
}

}  // namespace stitchsim
