// HexGroupFaces (core/contact/surface.h): the exterior faces of a hexahedral group, refreshed
// when the group deletes elements.
#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/contact/surface.h"
#include "core/elements/hex/mesh.h"
#include "core/model/model.h"

namespace stitchsim {

HexGroupFaces::HexGroupFaces(const Model& model, int group) : group_(group) {
  if (group < 0 || group >= static_cast<int>(model.hex.size()))
    throw Error("surface contact: hexahedral group " + std::to_string(group) + " out of range");
  const HexGroup& g = model.hex[group];
  name_ = g.name();
  int lo = std::numeric_limits<int>::max(), hi = -1;
  for (int e = 0; e < g.num_elements(); ++e)
    for (int a : g.element_nodes(e)) lo = std::min(lo, a), hi = std::max(hi, a);
  first_node_ = hi >= 0 ? lo : 0;
  adj_start_.assign(hi >= 0 ? hi - lo + 2 : 1, 0);
  for (int e = 0; e < g.num_elements(); ++e)
    for (int a : g.element_nodes(e)) ++adj_start_[a - first_node_ + 1];
  for (std::size_t i = 1; i < adj_start_.size(); ++i) adj_start_[i] += adj_start_[i - 1];
  adj_.resize(adj_start_.back());
  std::vector<int> fill(adj_start_.begin(), adj_start_.end() - 1);
  for (int e = 0; e < g.num_elements(); ++e)
    for (int a : g.element_nodes(e)) adj_[fill[a - first_node_]++] = e;
  Update(model);
}

void HexGroupFaces::Update(const Model& model) {
  const HexGroup& g = model.hex[group_];
  if (g.num_deleted() == deleted_seen_) return;
  deleted_seen_ = g.num_deleted();
  HexMesh mesh;
  std::vector<unsigned char> alive(g.num_elements());
  mesh.elements.resize(g.num_elements());
  for (int e = 0; e < g.num_elements(); ++e) {
    mesh.elements[e] = g.element_nodes(e);
    alive[e] = !g.deleted(e);
  }
  faces_.clear();
  for (const HexFace& f : ExteriorFaces(mesh, &alive))
    faces_.push_back(mesh.FaceNodes(f.element, f.face));
  ++revision_;
}

double HexGroupFaces::NodeOmega(const Model& model, int node) const {
  const HexGroup& g = model.hex[group_];
  const int i = node - first_node_;
  if (i < 0 || i + 1 >= static_cast<int>(adj_start_.size())) return 0.0;
  double w = 0.0;
  for (int k = adj_start_[i]; k < adj_start_[i + 1]; ++k)
    if (!g.deleted(adj_[k])) w = std::max(w, 2.0 / g.ElementIncrement(model.nodes, adj_[k]));
  return w;
}

}  // namespace stitchsim
