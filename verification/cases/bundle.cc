#include "verification/cases/bundle.h"

#include <cmath>
#include <string>
#include <utility>

#include "core/error.h"

namespace stitchsim::cases {

namespace {

int Rings(int fibres) {
  for (int k = 0; k <= 3; ++k)
    if (1 + 3 * k * (k + 1) == fibres) return k;
  throw Error("a hexagonal bundle has 1, 7, 19 or 37 fibres, not " + std::to_string(fibres));
}

}  // namespace

std::vector<std::array<double, 2>> HexBundle(int fibres, double fibre_radius, double spacing) {
  const int rings = Rings(fibres);
  const double d = 2.0 * fibre_radius * spacing;
  std::vector<std::array<double, 2>> out;
  // Axial coordinates (q, r) of a hexagonal grid with hex distance <= rings.
  for (int q = -rings; q <= rings; ++q)
    for (int r = std::max(-rings, -q - rings); r <= std::min(rings, -q + rings); ++r)
      out.push_back({d * (q + 0.5 * r), d * (std::sqrt(3.0) / 2.0) * r});
  return out;
}

SceneSpec DieBundleScene(const DieSetup& setup, int fibres, double spacing, bool stacked) {
  const int rings = Rings(fibres);
  const double rf = setup.fibre_radius / (2 * rings + 1);
  DieSetup one = setup;
  one.fibre_radius = rf;
  DieGeometry g;
  SceneSpec s = DieScene(one, &g);  // the path of a fibre whose centre is at the bundle bottom
  const ChainSpec base = s.chains.at(0);
  const PrescribedSpec pull_x = s.prescribed.at(0), pull_y = s.prescribed.at(1);
  const ContactSpec die = s.contacts.at(0);
  s.name = "die_bundle_";
  s.name += std::to_string(fibres);
  s.chains.clear();
  s.boundaries.clear();
  s.prescribed.clear();
  s.contacts.clear();
  // The bundle rests on the die: its lowest fibre centres lie on the one-fibre path.
  double lowest = 0.0;
  std::vector<std::array<double, 2>> centres = HexBundle(fibres, rf, spacing);
  if (stacked)
    for (auto& c : centres) std::swap(c[0], c[1]);
  for (const auto& c : centres) lowest = std::min(lowest, c[1]);
  FibreContactSpec fc;
  fc.fibre_radius = rf;
  fc.friction = setup.mu;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const double across = centres[k][0], out = centres[k][1] - lowest;
    ChainSpec c = base;
    c.name = "f";
    c.name += std::to_string(k);
    // Offsets: `out` away from the die (y on the lead-in, radial on the wrap, x on the
    // lead-out), `across` along z; the arc's radius follows from its start point.
    c.start = {base.start[0], base.start[1] + out, across};
    c.path[0].to = {0.0, base.path[0].to[1] + out, across};
    c.path[1].center = {0.0, 0.0, across};
    const double ca = std::cos(setup.alpha), sa = std::sin(setup.alpha);
    c.path[2].to = {base.path[2].to[0] + out * sa, base.path[2].to[1] + out * ca, across};
    s.chains.push_back(c);
    s.boundaries.push_back({c.name + ".start", {true, true, true}});
    PrescribedSpec px = pull_x, py = pull_y;
    px.node_set = py.node_set = c.name + ".end";
    s.prescribed.push_back(px);
    s.prescribed.push_back(py);
    ContactSpec k2 = die;
    k2.chain = c.name;
    k2.fibre_radius = rf;
    s.contacts.push_back(k2);
    fc.chains.push_back(c.name);
  }
  if (fibres > 1) s.fibre_contacts.push_back(fc);
  return s;
}

}  // namespace stitchsim::cases
