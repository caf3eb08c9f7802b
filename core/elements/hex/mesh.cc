#include "core/elements/hex/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/base/error.h"
#include "core/elements/axisymmetric/mesh.h"  // GradedLine
#include "core/model/model.h"

namespace stitchsim {

namespace {

Error BadKey(const std::string& where, const char* key, double value, const char* allowed) {
  char buf[240];
  std::snprintf(buf, sizeof buf, ": %s = %.6g, must be %s", key, value, allowed);
  return Error(where + buf);
}

// The checks the meshes about the z axis share.
void CheckZRange(const std::string& where, double z_bottom, double height) {
  if (!std::isfinite(z_bottom)) throw BadKey(where, "z_bottom", z_bottom, "finite");
  if (!(height > 0.0) || !std::isfinite(height))
    throw BadKey(where, "height", height, "finite and > 0");
}
void CheckCounts(const std::string& where, int elements_radial, int elements_z) {
  if (elements_radial < 1) throw BadKey(where, "elements_radial", elements_radial, ">= 1");
  if (elements_z < 1) throw BadKey(where, "elements_z", elements_z, ">= 1");
}

std::vector<double> AxisLine(const std::string& where, const char* name, const HexAxis& a) {
  const std::string key = std::string(name);
  if (!std::isfinite(a.lo)) throw BadKey(where, (key + ".lo").c_str(), a.lo, "finite");
  if (!(a.hi > a.lo) || !std::isfinite(a.hi))
    throw BadKey(where, (key + ".hi").c_str(), a.hi, "finite and > lo");
  if (a.elements < 1) throw BadKey(where, (key + ".elements").c_str(), a.elements, ">= 1");
  if (!(a.grading >= 1.0) || !std::isfinite(a.grading))
    throw BadKey(where, (key + ".grading").c_str(), a.grading, ">= 1");
  if (a.small_at != SmallAt::kCentre)
    return GradedLine(a.lo, a.hi, a.elements, a.grading, a.small_at == SmallAt::kMin);
  if (a.elements % 2 != 0)
    throw BadKey(where, (key + ".elements").c_str(), a.elements,
                 "even when the smallest elements are at the centre");
  const double mid = 0.5 * (a.lo + a.hi);
  std::vector<double> line = GradedLine(a.lo, mid, a.elements / 2, a.grading, false);
  const std::vector<double> upper = GradedLine(mid, a.hi, a.elements / 2, a.grading, true);
  line.insert(line.end(), upper.begin() + 1, upper.end());
  return line;
}

// Adds the faces and their nodes to the named sets.
void AddToSet(HexMesh& m, const std::string& set, int e, int f) {
  m.face_sets[set].push_back({e, f});
  std::vector<int>& nodes = m.node_sets[set];
  for (int a : m.FaceNodes(e, f)) nodes.push_back(a);
}

// Sorts and makes unique every node set, and adds "all".
void FinishSets(HexMesh& m) {
  for (auto& [name, nodes] : m.node_sets) {
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  }
  std::vector<int>& all = m.node_sets["all"];
  all.resize(m.x.size());
  for (int a = 0; a < m.num_nodes(); ++a) all[a] = a;
}

using Vec3 = std::array<double, 3>;

double Det(const Vec3& a, const Vec3& b, const Vec3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// Natural coordinates of the eight nodes.
constexpr std::array<std::array<int, 3>, 8> kCorner{{
    {-1, -1, -1},
    {1, -1, -1},
    {1, 1, -1},
    {-1, 1, -1},
    {-1, -1, 1},
    {1, -1, 1},
    {1, 1, 1},
    {-1, 1, 1},
}};

// det of dx/d(xi, eta, zeta) at a natural point.
double JacobianDet(const HexMesh& m, int e, double xi, double eta, double zeta) {
  Vec3 d[3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (int a = 0; a < 8; ++a) {
    const double s = kCorner[a][0], t = kCorner[a][1], u = kCorner[a][2];
    const double dn[3] = {0.125 * s * (1 + t * eta) * (1 + u * zeta),
                          0.125 * t * (1 + s * xi) * (1 + u * zeta),
                          0.125 * u * (1 + s * xi) * (1 + t * eta)};
    const Vec3& x = m.x[m.elements[e][a]];
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) d[i][c] += dn[i] * x[c];
  }
  return Det(d[0], d[1], d[2]);
}

}  // namespace

std::array<int, 4> HexMesh::FaceNodes(int e, int f) const {
  const std::array<int, 8>& n = elements[e];
  const std::array<int, 4>& l = kHexFaceNodes[f];
  return {n[l[0]], n[l[1]], n[l[2]], n[l[3]]};
}

HexMesh BuildHexBlock(const HexBlockSpec& s) {
  const std::string where = "hex block '" + s.name + "'";
  const std::vector<double> x = AxisLine(where, "x", s.x);
  const std::vector<double> y = AxisLine(where, "y", s.y);
  const std::vector<double> z = AxisLine(where, "z", s.z);
  const int nx = s.x.elements, ny = s.y.elements, nz = s.z.elements;
  HexMesh m;
  m.x.reserve(static_cast<size_t>(nx + 1) * (ny + 1) * (nz + 1));
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) m.x.push_back({x[i], y[j], z[k]});
  auto node = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  m.elements.reserve(static_cast<size_t>(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        m.elements.push_back({node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k),
                              node(i, j + 1, k), node(i, j, k + 1), node(i + 1, j, k + 1),
                              node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)});
  auto element = [&](int i, int j, int k) { return (k * ny + j) * nx + i; };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      AddToSet(m, "xmin", element(0, j, k), 5);
      AddToSet(m, "xmax", element(nx - 1, j, k), 3);
    }
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      AddToSet(m, "ymin", element(i, 0, k), 2);
      AddToSet(m, "ymax", element(i, ny - 1, k), 4);
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      AddToSet(m, "zmin", element(i, j, 0), 0);
      AddToSet(m, "zmax", element(i, j, nz - 1), 1);
    }
  FinishSets(m);
  return m;
}

HexMesh BuildHexHoleBlock(const HexHoleBlockSpec& s) {
  const std::string where = "hex hole block '" + s.name + "'";
  const double a = s.half_width, r0 = s.hole_radius;
  if (!(a > 0.0) || !std::isfinite(a)) throw BadKey(where, "half_width", a, "finite and > 0");
  if (!(r0 > 0.0 && r0 < a)) throw BadKey(where, "hole_radius", r0, "> 0 and < half_width");
  CheckZRange(where, s.z_bottom, s.height);
  const int n = s.elements_around;
  if (n < 2 || n % 2 != 0) throw BadKey(where, "elements_around", n, "even and >= 2");
  CheckCounts(where, s.elements_radial, s.elements_z);
  if (!(s.grading_radial >= 1.0) || !std::isfinite(s.grading_radial))
    throw BadKey(where, "grading_radial", s.grading_radial, ">= 1");
  if (!(s.grading_z >= 1.0) || !std::isfinite(s.grading_z))
    throw BadKey(where, "grading_z", s.grading_z, ">= 1");

  const int quarters = s.quarter ? 1 : 4;
  const int around = quarters * n;                      // elements around
  const int nodes_around = s.quarter ? n + 1 : around;  // periodic when whole
  const int nr = s.elements_radial, nz = s.elements_z;
  const std::vector<double> t = GradedLine(0.0, 1.0, nr, s.grading_radial, true);
  const std::vector<double> z =
      GradedLine(s.z_bottom, s.z_bottom + s.height, nz, s.grading_z, false);

  // The inner (hole) and outer (side) point of radial line k, in the quarter q = k / n rotated
  // by q 90 degrees: inner at angle (k / n) 90 degrees, outer equally spaced along the sides
  // x = a (k <= n / 2) and y = a, so both reach the diagonal at k = n / 2.
  auto line_ends = [&](int k, double* inner, double* outer) {
    const int q = k / n, kk = k % n;
    const double theta = (static_cast<double>(kk) / n) * (0.5 * std::numbers::pi);
    double ix = r0 * std::cos(theta), iy = r0 * std::sin(theta), ox, oy;
    const int half = n / 2;
    if (kk <= half) {
      ox = a;
      oy = a * static_cast<double>(kk) / half;
    } else {
      ox = a * static_cast<double>(n - kk) / half;
      oy = a;
    }
    for (int r = 0; r < q; ++r) {  // rotate by 90 degrees q times: (x, y) -> (-y, x)
      double tmp = ix;
      ix = -iy;
      iy = tmp;
      tmp = ox;
      ox = -oy;
      oy = tmp;
    }
    inner[0] = ix, inner[1] = iy, outer[0] = ox, outer[1] = oy;
  };

  HexMesh m;
  const int per_layer = nodes_around * (nr + 1);
  m.x.resize(static_cast<size_t>(per_layer) * (nz + 1));
  auto node = [&](int k, int i, int j) {
    return j * per_layer + (k % nodes_around) * (nr + 1) + i;
  };
  for (int k = 0; k < nodes_around; ++k) {
    double in[2], out[2];
    line_ends(k, in, out);
    for (int i = 0; i <= nr; ++i) {
      // The line's ends exactly (t = 0 and 1), so the hole and side points are as stated.
      const double px = i == 0 ? in[0] : i == nr ? out[0] : in[0] + t[i] * (out[0] - in[0]);
      const double py = i == 0 ? in[1] : i == nr ? out[1] : in[1] + t[i] * (out[1] - in[1]);
      for (int j = 0; j <= nz; ++j) m.x[node(k, i, j)] = {px, py, z[j]};
    }
  }
  // Element (k, i, j) = (j around + k) nr + i: xi outward, eta around, zeta up.
  m.elements.reserve(static_cast<size_t>(around) * nr * nz);
  for (int j = 0; j < nz; ++j)
    for (int k = 0; k < around; ++k)
      for (int i = 0; i < nr; ++i)
        m.elements.push_back({node(k, i, j), node(k, i + 1, j), node(k + 1, i + 1, j),
                              node(k + 1, i, j), node(k, i, j + 1), node(k, i + 1, j + 1),
                              node(k + 1, i + 1, j + 1), node(k + 1, i, j + 1)});
  auto element = [&](int k, int i, int j) { return (j * around + k) * nr + i; };
  // The side an outer face of line segment k..k+1 lies on: quarter q, first or second half.
  static const char* const kSide[4][2] = {
      {"xmax", "ymax"}, {"ymax", "xmin"}, {"xmin", "ymin"}, {"ymin", "xmax"}};
  for (int j = 0; j < nz; ++j)
    for (int k = 0; k < around; ++k) {
      AddToSet(m, "hole", element(k, 0, j), 5);
      AddToSet(m, kSide[k / n][(k % n) < n / 2 ? 0 : 1], element(k, nr - 1, j), 3);
    }
  if (s.quarter)
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nr; ++i) {
        AddToSet(m, "ymin", element(0, i, j), 2);           // theta = 0: the plane y = 0
        AddToSet(m, "xmin", element(around - 1, i, j), 4);  // theta = 90 degrees: x = 0
      }
  for (int k = 0; k < around; ++k)
    for (int i = 0; i < nr; ++i) {
      AddToSet(m, "zmin", element(k, i, 0), 0);
      AddToSet(m, "zmax", element(k, i, nz - 1), 1);
    }
  FinishSets(m);
  return m;
}

HexMesh BuildHexTube(const HexTubeSpec& s) {
  const std::string where = "hex tube '" + s.name + "'";
  if (!(s.r_inner > 0.0) || !std::isfinite(s.r_inner))
    throw BadKey(where, "r_inner", s.r_inner, "finite and > 0");
  if (!(s.r_outer > s.r_inner) || !std::isfinite(s.r_outer))
    throw BadKey(where, "r_outer", s.r_outer, "finite and > r_inner");
  CheckZRange(where, s.z_bottom, s.height);
  if (s.around < 3) throw BadKey(where, "around", s.around, ">= 3");
  CheckCounts(where, s.elements_radial, s.elements_z);
  if (!(s.grading_radial >= 1.0) || !std::isfinite(s.grading_radial))
    throw BadKey(where, "grading_radial", s.grading_radial, ">= 1");
  const int na = s.around, nr = s.elements_radial, nz = s.elements_z;
  const std::vector<double> r =
      GradedLine(s.r_inner, s.r_outer, nr, s.grading_radial, !s.small_outside);
  const std::vector<double> z = GradedLine(s.z_bottom, s.z_bottom + s.height, nz, 1.0, true);
  HexMesh m;
  m.x.resize(static_cast<size_t>(na) * (nr + 1) * (nz + 1));
  auto node = [&](int k, int i, int j) { return (j * na + k % na) * (nr + 1) + i; };
  for (int j = 0; j <= nz; ++j)
    for (int k = 0; k < na; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / na;
      for (int i = 0; i <= nr; ++i)
        m.x[node(k, i, j)] = {r[i] * std::cos(phi), r[i] * std::sin(phi), z[j]};
    }
  for (int j = 0; j < nz; ++j)
    for (int k = 0; k < na; ++k)
      for (int i = 0; i < nr; ++i)
        m.elements.push_back({node(k, i, j), node(k, i + 1, j), node(k + 1, i + 1, j),
                              node(k + 1, i, j), node(k, i, j + 1), node(k, i + 1, j + 1),
                              node(k + 1, i + 1, j + 1), node(k + 1, i, j + 1)});
  auto element = [&](int k, int i, int j) { return (j * na + k) * nr + i; };
  for (int j = 0; j < nz; ++j)
    for (int k = 0; k < na; ++k) {
      AddToSet(m, "inner", element(k, 0, j), 5);
      AddToSet(m, "outer", element(k, nr - 1, j), 3);
    }
  for (int k = 0; k < na; ++k)
    for (int i = 0; i < nr; ++i) {
      AddToSet(m, "zmin", element(k, i, 0), 0);
      AddToSet(m, "zmax", element(k, i, nz - 1), 1);
    }
  FinishSets(m);
  return m;
}

HexMesh BuildHexQuarterCylinder(const HexCylinderSpec& s) {
  const std::string where = "hex quarter cylinder '" + s.name + "'";
  if (!(s.radius > 0.0) || !std::isfinite(s.radius))
    throw BadKey(where, "radius", s.radius, "finite and > 0");
  CheckZRange(where, s.z_bottom, s.height);
  if (!(s.core_fraction > 0.0 && s.core_fraction < std::sqrt(0.5)))
    throw BadKey(where, "core_fraction", s.core_fraction, "in (0, 1/sqrt(2))");
  const int n = s.elements_around;
  if (n < 2 || n % 2 != 0) throw BadKey(where, "elements_around", n, "even and >= 2");
  CheckCounts(where, s.elements_radial, s.elements_z);
  if (!(s.grading_z >= 1.0) || !std::isfinite(s.grading_z))
    throw BadKey(where, "grading_z", s.grading_z, ">= 1");
  const bool with_ring = s.ring_radius != 0.0;
  if (with_ring) {
    if (!(s.ring_radius > 0.0 && s.ring_radius < s.radius))
      throw BadKey(where, "ring_radius", s.ring_radius, "0 (none) or in (0, radius)");
    if (s.elements_ring < 1) throw BadKey(where, "elements_ring", s.elements_ring, ">= 1");
    if (!(s.grading_radial >= 1.0) || !std::isfinite(s.grading_radial))
      throw BadKey(where, "grading_radial", s.grading_radial, ">= 1");
  }
  // n1 straight elements from the core's sides to the circle r_m, then n2 radial ones to R;
  // without a ring the straight ones reach the surface (r_m = R, n2 = 0).
  const int n1 = with_ring ? s.elements_ring : s.elements_radial;
  const int n2 = with_ring ? s.elements_radial : 0;
  const int m = n / 2, nr = n1 + n2, nz = s.elements_z;
  const double R = s.radius, rm = with_ring ? s.ring_radius : R;
  const double c = s.core_fraction * rm;
  const std::vector<double> outside =
      with_ring ? GradedLine(rm, R, n2, s.grading_radial, true) : std::vector<double>{};
  const std::vector<double> z =
      GradedLine(s.z_bottom, s.z_bottom + s.height, nz, s.grading_z, false);
  // A layer: the core's (m + 1)^2 nodes (i along x, j along y), then the ring's nodes (k along
  // the quarter, i = 1 .. nr outward; i = 0 are the core's sides).
  const int core_nodes = (m + 1) * (m + 1);
  const int per_layer = core_nodes + (n + 1) * nr;
  auto core = [&](int i, int j, int l) { return l * per_layer + j * (m + 1) + i; };
  auto ring = [&](int k, int i, int l) {
    if (i > 0) return l * per_layer + core_nodes + k * nr + (i - 1);
    return k <= m ? core(m, k, l) : core(n - k, m, l);  // on the core's sides x = c, y = c
  };
  HexMesh mesh;
  mesh.x.resize(static_cast<size_t>(per_layer) * (nz + 1));
  for (int l = 0; l <= nz; ++l) {
    for (int j = 0; j <= m; ++j)
      for (int i = 0; i <= m; ++i) mesh.x[core(i, j, l)] = {c * i / m, c * j / m, z[l]};
    for (int k = 0; k <= n; ++k) {
      const double theta = 0.5 * std::numbers::pi * k / n;
      const double ix = k <= m ? c : c * (n - k) / m, iy = k <= m ? c * k / m : c;
      // On the ray at theta: the circle r (exact zeros on the symmetry planes).
      auto at = [&](double r) {
        return std::array<double, 3>{k == n ? 0.0 : r * std::cos(theta),
                                     k == 0 ? 0.0 : r * std::sin(theta), z[l]};
      };
      const std::array<double, 3> on_ring = at(rm);
      for (int i = 1; i <= n1; ++i) {
        const double t = static_cast<double>(i) / n1;
        mesh.x[ring(k, i, l)] = i == n1 ? on_ring
                                        : std::array<double, 3>{ix + t * (on_ring[0] - ix),
                                                                iy + t * (on_ring[1] - iy), z[l]};
      }
      for (int i = 1; i <= n2; ++i) mesh.x[ring(k, n1 + i, l)] = at(i == n2 ? R : outside[i]);
    }
  }
  for (int l = 0; l < nz; ++l) {
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        mesh.elements.push_back({core(i, j, l), core(i + 1, j, l), core(i + 1, j + 1, l),
                                 core(i, j + 1, l), core(i, j, l + 1), core(i + 1, j, l + 1),
                                 core(i + 1, j + 1, l + 1), core(i, j + 1, l + 1)});
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < nr; ++i)
        mesh.elements.push_back({ring(k, i, l), ring(k, i + 1, l), ring(k + 1, i + 1, l),
                                 ring(k + 1, i, l), ring(k, i, l + 1), ring(k, i + 1, l + 1),
                                 ring(k + 1, i + 1, l + 1), ring(k + 1, i, l + 1)});
  }
  const int per_element_layer = m * m + n * nr;
  auto core_element = [&](int i, int j, int l) { return l * per_element_layer + j * m + i; };
  auto ring_element = [&](int k, int i, int l) {
    return l * per_element_layer + m * m + k * nr + i;
  };
  for (int l = 0; l < nz; ++l) {
    for (int j = 0; j < m; ++j) AddToSet(mesh, "xmin", core_element(0, j, l), 5);
    for (int i = 0; i < m; ++i) AddToSet(mesh, "ymin", core_element(i, 0, l), 2);
    for (int i = 0; i < nr; ++i) {
      AddToSet(mesh, "ymin", ring_element(0, i, l), 2);      // theta = 0: y = 0
      AddToSet(mesh, "xmin", ring_element(n - 1, i, l), 4);  // theta = 90 degrees: x = 0
    }
    for (int k = 0; k < n; ++k) AddToSet(mesh, "outer", ring_element(k, nr - 1, l), 3);
  }
  for (int e = 0; e < per_element_layer; ++e) {
    AddToSet(mesh, "zmin", e, 0);
    AddToSet(mesh, "zmax", (nz - 1) * per_element_layer + e, 1);
  }
  FinishSets(mesh);
  return mesh;
}

std::vector<HexFace> ExteriorFaces(const HexMesh& m, const std::vector<unsigned char>* alive) {
  // A face is interior when another alive element has the same four nodes; count by the
  // sorted node quadruple.
  std::map<std::array<int, 4>, int> count;
  auto key = [&](int e, int f) {
    std::array<int, 4> k = m.FaceNodes(e, f);
    std::sort(k.begin(), k.end());
    return k;
  };
  auto is_alive = [&](int e) { return alive == nullptr || (*alive)[e] != 0; };
  for (int e = 0; e < m.num_elements(); ++e)
    if (is_alive(e))
      for (int f = 0; f < 6; ++f) ++count[key(e, f)];
  std::vector<HexFace> faces;
  for (int e = 0; e < m.num_elements(); ++e)
    if (is_alive(e))
      for (int f = 0; f < 6; ++f)
        if (count[key(e, f)] == 1) faces.push_back({e, f});
  return faces;
}

int AddHexMesh(Model& model, const std::string& name, const HexMesh& mesh,
               std::shared_ptr<const SolidMaterial> material, const HexSettings& settings,
               int* first_node) {
  for (const HexGroup& g : model.hex)
    if (g.name() == name) throw Error("hex solid '" + name + "': a group of that name exists");
  const int first = static_cast<int>(model.nodes.size());
  for (const std::array<double, 3>& x : mesh.x) model.nodes.Add(x[0], x[1], x[2]);
  HexGroup group(name, std::move(material), settings);
  for (const std::array<int, 8>& e : mesh.elements) {
    std::array<int, 8> n;
    for (int a = 0; a < 8; ++a) n[a] = first + e[a];
    group.AddElement(model.nodes, n);
  }
  const int index = static_cast<int>(model.hex.size());
  model.hex.push_back(std::move(group));
  for (const auto& [set, nodes] : mesh.node_sets) {
    std::vector<int>& global = model.node_sets[name + "." + set];
    global.clear();
    for (int a : nodes) global.push_back(first + a);
  }
  if (first_node) *first_node = first;
  return index;
}

double HexVolume(const HexMesh& m, int e) {
  const double g = 1.0 / std::sqrt(3.0);
  double v = 0.0;
  for (int c = 0; c < 8; ++c)
    v += JacobianDet(m, e, kCorner[c][0] * g, kCorner[c][1] * g, kCorner[c][2] * g);
  return v;
}

double HexMinCornerJacobian(const HexMesh& m, int e) {
  double lo = INFINITY;
  for (int c = 0; c < 8; ++c)
    lo = std::min(lo, 8.0 * JacobianDet(m, e, kCorner[c][0], kCorner[c][1], kCorner[c][2]));
  return lo;
}

}  // namespace stitchsim
