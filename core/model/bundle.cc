#include "core/model/bundle.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <utility>

#include "core/base/error.h"
#include "core/model/chain_path.h"
#include "core/model/scene.h"

namespace stitchsim {

namespace {

double Dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 Axpy(const Vec3& x, double a, const Vec3& y) {  // x + a y
  return {x[0] + a * y[0], x[1] + a * y[1], x[2] + a * y[2]};
}
Vec3 Unit(const Vec3& v) {
  const double l = std::sqrt(Dot(v, v));
  return {v[0] / l, v[1] / l, v[2] / l};
}

int Rings(int fibres) {
  for (int k = 0; k <= 3; ++k)
    if (1 + 3 * k * (k + 1) == fibres) return k;
  throw Error("a hexagonal bundle has 1, 7, 19 or 37 fibres, not " + std::to_string(fibres));
}

// The path plane's normal b and the sign s of the outward in-plane normal n = s (b x t).
struct Frame {
  Vec3 b{0.0, 0.0, 1.0};
  double sign = 1.0;
  Vec3 Offset(const Vec3& t, double across, double out) const {
    return Axpy(Axpy({0.0, 0.0, 0.0}, out * sign, Cross(b, t)), across, b);
  }
};

Frame PathFrame(const ChainSpec& chain, const std::vector<PathPiece>& pieces,
                const std::string& where) {
  constexpr double kTol = 1e-9;
  Frame f;
  int first_arc = -1;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (pieces[k].kind != PathSegment::Kind::kArc) continue;
    if (pieces[k].advance != 0.0)
      throw Error(where + ": path piece " + std::to_string(k + 1) +
                  " is a helix; a bundle needs a planar path");
    if (first_arc < 0) {
      first_arc = static_cast<int>(k);
      f.b = pieces[k].axis;
    } else if (std::sqrt(Dot(Cross(f.b, pieces[k].axis), Cross(f.b, pieces[k].axis))) > kTol) {
      throw Error(where +
                  ": the arcs of the path turn about axes that are not parallel; a "
                  "bundle needs a planar path");
    }
  }
  if (first_arc < 0) {
    const Vec3& t0 = pieces[0].tangent_start;
    bool found = false;
    for (const PathPiece& p : pieces) {
      const Vec3 c = Cross(t0, p.tangent_start);
      if (std::sqrt(Dot(c, c)) > 1e-6) {
        f.b = Unit(c);
        found = true;
        break;
      }
    }
    if (!found) {  // straight: b along the coordinate axis least aligned with the chain
      int e = 0;
      for (int d = 1; d < 3; ++d)
        if (std::abs(t0[d]) < std::abs(t0[e])) e = d;
      Vec3 axis{0.0, 0.0, 0.0};
      axis[e] = 1.0;
      f.b = Unit(Cross(t0, axis));
    }
  } else {
    const PathSegment& seg = chain.path[first_arc];
    Vec3 r = Axpy(pieces[first_arc].start, -1.0, seg.center);
    r = Axpy(r, -Dot(r, f.b), f.b);
    f.sign = Dot(Cross(f.b, pieces[first_arc].tangent_start), r) >= 0.0 ? 1.0 : -1.0;
  }
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (std::abs(Dot(pieces[k].tangent_start, f.b)) > kTol ||
        std::abs(Dot(pieces[k].tangent_end, f.b)) > kTol)
      throw Error(where + ": path piece " + std::to_string(k + 1) +
                  " leaves the plane of the path; a bundle needs a planar path");
    if (k > 0 && Dot(pieces[k - 1].tangent_end, pieces[k].tangent_start) < std::cos(M_PI / 180.0))
      throw Error(where + ": path piece " + std::to_string(k + 1) +
                  " does not continue the previous one tangentially (kink > 1 deg); a bundle's "
                  "fibres are offset along the path's normal, which a kink leaves undefined");
  }
  return f;
}

// "<chain>.<rest>" with rest not naming one fibre ("f<k>..."): the rest, else "".
bool FansOut(const std::string& name, const std::string& chain, std::string* rest) {
  if (name.size() <= chain.size() + 1 || name.compare(0, chain.size(), chain) != 0 ||
      name[chain.size()] != '.')
    return false;
  *rest = name.substr(chain.size());  // ".start"
  if (rest->size() > 2 && (*rest)[1] == 'f' && std::isdigit(static_cast<unsigned char>((*rest)[2])))
    return false;
  return true;
}

template <class T, class Name>
void FanOut(std::vector<T>* items, const std::string& chain, const std::vector<std::string>& fibres,
            Name name_of) {
  std::vector<T> out;
  for (const T& item : *items) {
    std::string rest;
    if (!FansOut(name_of(const_cast<T&>(item)), chain, &rest)) {
      out.push_back(item);
      continue;
    }
    for (const std::string& f : fibres) {
      T copy = item;
      name_of(copy) = f + rest;
      out.push_back(copy);
    }
  }
  *items = std::move(out);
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

SceneSpec ExpandBundles(const SceneSpec& scene) {
  SceneSpec s = scene;
  s.bundles.clear();
  const std::string src = scene.source.empty() ? std::string("scene") : scene.source;
  for (std::size_t bi = 0; bi < scene.bundles.size(); ++bi) {
    const BundleSpec& b = scene.bundles[bi];
    const std::string where =
        src + ": [[bundle]] " + std::to_string(bi + 1) + " (chain '" + b.chain + "')";
    auto it = std::find_if(s.chains.begin(), s.chains.end(),
                           [&](const ChainSpec& c) { return c.name == b.chain; });
    if (it == s.chains.end()) throw Error(where + ": no [[chain]] has that name");
    if (!(b.fibre_radius > 0.0))
      throw Error(where + ": fibre_radius = " + std::to_string(b.fibre_radius) + " m: must be > 0");
    if (!(b.spacing >= 1.0))
      throw Error(where + ": spacing = " + std::to_string(b.spacing) +
                  ": must be >= 1 (centre distance over fibre diameter; 1 = touching)");
    std::vector<std::array<double, 2>> centres;
    try {
      centres = HexBundle(b.fibres, b.fibre_radius, b.spacing);
    } catch (const Error& e) {
      throw Error(where + ": fibres = " + std::to_string(b.fibres) + ": " + e.what());
    }
    const ChainSpec base = *it;
    const std::vector<PathPiece> pieces = PathPieces(base, src);
    const Frame frame = PathFrame(base, pieces, where);
    if (b.columns)
      for (auto& c : centres) std::swap(c[0], c[1]);
    double shift = 0.0;
    if (b.reference == BundleSpec::Reference::kInner)
      for (const auto& c : centres) shift = std::min(shift, c[1]);
    std::vector<ChainSpec> fibres;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < centres.size(); ++k) {
      const double across = centres[k][0], out = centres[k][1] - shift;
      ChainSpec f = base;
      f.name = base.name;
      f.name += ".f";
      f.name += std::to_string(k);
      f.material.area = M_PI * b.fibre_radius * b.fibre_radius;
      f.start = Axpy(base.start, 1.0, frame.Offset(pieces.front().tangent_start, across, out));
      if (base.path.empty())
        f.end = Axpy(base.end, 1.0, frame.Offset(pieces.front().tangent_end, across, out));
      for (std::size_t p = 0; p < base.path.size(); ++p) {
        if (base.path[p].kind == PathSegment::Kind::kLine)
          f.path[p].to =
              Axpy(base.path[p].to, 1.0, frame.Offset(pieces[p].tangent_end, across, out));
        else
          f.path[p].center = Axpy(base.path[p].center, across, frame.b);
      }
      names.push_back(f.name);
      fibres.push_back(std::move(f));
    }
    it = s.chains.erase(it);
    s.chains.insert(it, fibres.begin(), fibres.end());

    FanOut(&s.boundaries, b.chain, names,
           [](BoundarySpec& x) -> std::string& { return x.node_set; });
    FanOut(&s.prescribed, b.chain, names,
           [](PrescribedSpec& x) -> std::string& { return x.node_set; });
    FanOut(&s.loads, b.chain, names, [](LoadSpec& x) -> std::string& { return x.node_set; });
    FanOut(&s.output.probes, b.chain, names, [](std::string& x) -> std::string& { return x; });
    std::vector<InitialFieldSpec> initial;
    for (const InitialFieldSpec& f : s.initial) {
      if (f.chain != b.chain) {
        initial.push_back(f);
        continue;
      }
      for (const std::string& n : names) {
        InitialFieldSpec g = f;
        g.chain = n;
        initial.push_back(g);
      }
    }
    s.initial = std::move(initial);
    std::vector<ContactSpec> contacts;
    for (const ContactSpec& c : s.contacts) {
      if (c.chain != b.chain) {
        contacts.push_back(c);
        continue;
      }
      for (const std::string& n : names) {
        ContactSpec g = c;
        g.chain = n;
        g.fibre_radius = b.fibre_radius;
        contacts.push_back(g);
      }
    }
    s.contacts = std::move(contacts);
    for (FibreContactSpec& fc : s.fibre_contacts) {
      std::vector<std::string> chains;
      for (const std::string& c : fc.chains) {
        if (c == b.chain)
          chains.insert(chains.end(), names.begin(), names.end());
        else
          chains.push_back(c);
      }
      fc.chains = std::move(chains);
    }
  }
  return s;
}

}  // namespace stitchsim
