// The rigid needle (a revolved C1 profile): distances and normals against hand-computed values
// for each tip, the normal against the numerical gradient, C1 continuity across the pieces, the
// batched query, the segment query against brute-force sampling, bad input; and the kSpeedRamp
// amplitude that drives it.
#include "core/contact/needle_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/model/amplitude.h"

namespace stitchsim {
namespace {

using Vec = RigidSurface::Vec;
constexpr double kMm = 1e-3;

// The thesis's needle: radius 1.5 mm, tip about 6 mm; body up to 20 mm above the tip.
NeedleProfile Profile(NeedleProfile::Tip tip) {
  NeedleProfile p;
  p.tip = tip;
  p.radius = 1.5 * kMm;
  p.tip_length = 6.0 * kMm;
  p.length = 20.0 * kMm;
  if (tip == NeedleProfile::Tip::kBlunt) p.fillet = 0.3 * kMm;
  return p;
}

NeedleSurface Needle(NeedleProfile::Tip tip) { return NeedleSurface("n", Profile(tip), {}, {}); }

// The 3D point at radius r, height y and azimuth phi (about the y axis), in mm.
Vec At(double r_mm, double y_mm, double phi = 0.0) {
  return {r_mm * kMm * std::cos(phi), y_mm * kMm, r_mm * kMm * std::sin(phi)};
}

// Distances are computed from coordinates of ~1e-2 m in a few operations: round-off is a few
// 1e-18 m; 1e-15 m leaves room and is still 1e-12 of the profile's size.
constexpr double kTol = 1e-15;

// Checks d and the normal (in-plane (nr, ny) turned to the azimuth phi).
void ExpectPoint(const NeedleSurface& s, double r_mm, double y_mm, double d_mm, double nr,
                 double ny, const char* what) {
  for (double phi : {0.0, 0.7, -2.5}) {
    Vec n;
    const double d = s.Distance(At(r_mm, y_mm, phi), &n);
    EXPECT_NEAR(d, d_mm * kMm, kTol) << what << " phi " << phi;
    // On the axis the in-plane normal is turned to azimuth +x whatever phi (r = 0 has none).
    const double cx = r_mm > 0.0 ? std::cos(phi) : 1.0, cz = r_mm > 0.0 ? std::sin(phi) : 0.0;
    // Normals are unit vectors from one division: 1e-12 covers their round-off.
    EXPECT_NEAR(n[0], nr * cx, 1e-12) << what << " phi " << phi;
    EXPECT_NEAR(n[1], ny, 1e-12) << what << " phi " << phi;
    EXPECT_NEAR(n[2], nr * cz, 1e-12) << what << " phi " << phi;
  }
}

TEST(NeedleSurface, BluntDistancesAndNormalsByHand) {
  const NeedleSurface s = Needle(NeedleProfile::Tip::kBlunt);  // R 1.5, fillet 0.3, tip at 0
  ASSERT_EQ(s.pieces().size(), 4u);                            // face, fillet, body, cap
  ExpectPoint(s, 0.0, -0.4, 0.4, 0.0, -1.0, "below the face, on the axis");
  ExpectPoint(s, 0.8, -0.25, 0.25, 0.0, -1.0, "below the face");
  ExpectPoint(s, 1.7, 10.0, 0.2, 1.0, 0.0, "beside the body");
  ExpectPoint(s, 1.4, 10.0, -0.1, 1.0, 0.0, "inside the body wall");
  // The fillet: centre (1.2, 0.3) mm, a point 0.1 mm out along -45 degrees.
  const double c = std::cos(-M_PI / 4), sn = std::sin(-M_PI / 4);
  ExpectPoint(s, 1.2 + 0.4 * c, 0.3 + 0.4 * sn, 0.1, c, sn, "off the fillet");
  ExpectPoint(s, 1.2 + 0.2 * c, 0.3 + 0.2 * sn, -0.1, c, sn, "inside the fillet");
  // Inside near the face: the face (0.1 mm) is nearer than the fillet's end (0.707 mm).
  ExpectPoint(s, 0.5, 0.1, -0.1, 0.0, -1.0, "inside above the face");
  // On the axis, deep inside, nearest to the body (1.5 mm): the body's normal (1, 0) at +x, the
  // gradient of the distance in the plane the axisymmetric nodes live in (conservative there).
  ExpectPoint(s, 0.0, 5.0, -1.5, 1.0, 0.0, "on the axis inside");
  ExpectPoint(s, 0.0, 22.0, 0.5, 0.0, 1.0, "above the cap (top 21.5 mm)");
  EXPECT_DOUBLE_EQ(s.y_low(), 0.0);
  EXPECT_DOUBLE_EQ(s.y_high(), 21.5 * kMm);
  EXPECT_DOUBLE_EQ(s.ProfileRadius(10 * kMm), 1.5 * kMm);
  EXPECT_DOUBLE_EQ(s.ProfileRadius(-1 * kMm), 0.0);
  EXPECT_NEAR(s.ProfileRadius(0.3 * kMm - 0.3 * kMm * std::sqrt(0.5)),
              (1.2 + 0.3 * std::sqrt(0.5)) * kMm, kTol);
}

TEST(NeedleSurface, ConeDistancesAndNormalsByHand) {
  const NeedleSurface s = Needle(NeedleProfile::Tip::kCone);  // tip radius 0.05, fillet 1.5
  ASSERT_EQ(s.pieces().size(), 5u);  // apex sphere, cone, fillet, body, cap
  const double S = std::hypot(1.5, 6.0), sa = 1.5 / S, ca = 6.0 / S;
  const double a = 0.05, y_apex = -a * (1 / sa - 1);  // sharp apex below the rounded tip
  EXPECT_NEAR(s.apex_y(), y_apex * kMm, kTol);
  EXPECT_NEAR(s.base_y(), (y_apex + 6.0) * kMm, kTol);
  EXPECT_DOUBLE_EQ(s.profile().tip_radius, 0.05 * kMm);  // the default R / 30
  EXPECT_DOUBLE_EQ(s.profile().fillet, 1.5 * kMm);       // the default R
  ExpectPoint(s, 0.0, -1.0, 1.0, 0.0, -1.0, "below the tip on the axis");
  // Off the apex sphere (centre (0, 0.05)) at -60 degrees, inside its arc (-90 .. -alpha).
  const double t = -M_PI / 3;
  ExpectPoint(s, (a + 0.02) * std::cos(t), a + (a + 0.02) * std::sin(t), 0.02, std::cos(t),
              std::sin(t), "off the apex sphere");
  // Off the cone, 3 mm up its slant from the sharp apex, 0.1 mm out and 0.05 mm in.
  const double qr = 3.0 * sa, qy = y_apex + 3.0 * ca;
  ExpectPoint(s, qr + 0.1 * ca, qy - 0.1 * sa, 0.1, ca, -sa, "off the cone");
  ExpectPoint(s, qr - 0.05 * ca, qy + 0.05 * sa, -0.05, ca, -sa, "inside the cone");
  // The fillet: radius R, so its centre is on the axis, at y_A + L + R tan(alpha / 2).
  const double cy = y_apex + 6.0 + 1.5 * sa / (1 + ca), th = -0.5 * std::atan(sa / ca);
  ExpectPoint(s, 1.6 * std::cos(th), cy + 1.6 * std::sin(th), 0.1, std::cos(th), std::sin(th),
              "off the fillet");
  ExpectPoint(s, 1.45 * std::cos(th), cy + 1.45 * std::sin(th), -0.05, std::cos(th), std::sin(th),
              "inside the fillet");
  ExpectPoint(s, 1.8, 12.0, 0.3, 1.0, 0.0, "beside the body");
  ExpectPoint(s, 0.0, 0.03, -0.03, 0.0, -1.0, "on the axis just inside the tip");
}

TEST(NeedleSurface, OgiveDistancesAndNormalsByHand) {
  const NeedleSurface s = Needle(NeedleProfile::Tip::kOgive);
  ASSERT_EQ(s.pieces().size(), 4u);             // apex sphere, ogive arc, body, cap
  const double rho = (1.5 * 1.5 + 36.0) / 3.0;  // 12.75 mm
  const double h = std::sqrt((rho - 0.05) * (rho - 0.05) - (rho - 1.5) * (rho - 1.5));
  const double y_apex = 0.05 + h - 6.0, cr = 1.5 - rho, cy = y_apex + 6.0;
  EXPECT_NEAR(s.apex_y(), y_apex * kMm, kTol);
  EXPECT_NEAR(s.pieces()[1].radius, rho * kMm, kTol);
  // The ogive arc (-27.6 .. 0 degrees about its centre), 0.1 mm out and 0.05 mm in at -15.
  const double t = -15.0 * M_PI / 180;
  ExpectPoint(s, cr + (rho + 0.1) * std::cos(t), cy + (rho + 0.1) * std::sin(t), 0.1, std::cos(t),
              std::sin(t), "off the ogive");
  ExpectPoint(s, cr + (rho - 0.05) * std::cos(t), cy + (rho - 0.05) * std::sin(t), -0.05,
              std::cos(t), std::sin(t), "inside the ogive");
  ExpectPoint(s, 0.0, -0.3, 0.3, 0.0, -1.0, "below the tip on the axis");
  const double u = -80.0 * M_PI / 180;
  ExpectPoint(s, 0.07 * std::cos(u), 0.05 + 0.07 * std::sin(u), 0.02, std::cos(u), std::sin(u),
              "off the apex sphere");
  ExpectPoint(s, 1.5 + 0.25, y_apex + 6.0 + 1.0, 0.25, 1.0, 0.0, "beside the body");
}

std::vector<NeedleSurface> AllNeedles() {
  std::vector<NeedleSurface> v;
  for (auto tip :
       {NeedleProfile::Tip::kBlunt, NeedleProfile::Tip::kCone, NeedleProfile::Tip::kOgive})
    v.push_back(Needle(tip));
  NeedleProfile hemi = Profile(NeedleProfile::Tip::kBlunt);
  hemi.fillet = hemi.radius;  // a hemispherical end: the face has zero length
  v.emplace_back("hemi", hemi, Vec{}, Amplitude{});
  return v;
}

// Random points around the needle (r up to 3 mm, from 1 mm below the tip to above the cap).
std::vector<Vec> RandomPoints(int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> r(0.0, 3.0), y(-1.0, 23.0), phi(-M_PI, M_PI);
  std::vector<Vec> pts;
  for (int i = 0; i < count; ++i) pts.push_back(At(r(rng), y(rng), phi(rng)));
  // And points crowding the tip, where the pieces are small.
  std::uniform_real_distribution<double> rt(0.0, 0.4), yt(-0.2, 0.6);
  for (int i = 0; i < count; ++i) pts.push_back(At(rt(rng), yt(rng), phi(rng)));
  return pts;
}

TEST(NeedleSurface, TheNormalIsTheGradientOfTheDistance) {
  // Central differences with step h = 1e-8 m: truncation (h / rho_min)^2 with rho_min the
  // smallest curvature radius of the level sets (the 0.05 mm apex sphere) is 4e-8; round-off
  // eps |x| / h ~ 2e-10. Points inside deeper than 0.4 rho_min are left out: the gradient jumps
  // across the medial axis, which lies at least rho_min deep.
  const double h = 1e-8;
  for (const NeedleSurface& s : AllNeedles()) {
    double rho_min = 1.0;
    for (const ProfilePiece& p : s.pieces())
      if (p.kind == ProfilePiece::Kind::kArc) rho_min = std::min(rho_min, p.radius);
    int checked = 0;
    for (const Vec& x : RandomPoints(400, 7)) {
      Vec n;
      const double d = s.Distance(x, &n);
      if (d < -0.4 * rho_min || std::hypot(x[0], x[2]) < 10 * h) continue;
      for (int c = 0; c < 3; ++c) {
        Vec xp = x, xm = x, dummy;
        xp[c] += h;
        xm[c] -= h;
        const double g = (s.Distance(xp, &dummy) - s.Distance(xm, &dummy)) / (2 * h);
        EXPECT_NEAR(g, n[c], 1e-6)
            << s.name() << " at (" << x[0] << ", " << x[1] << ", " << x[2] << ") component " << c;
      }
      EXPECT_NEAR(std::hypot(n[0], n[1], n[2]), 1.0, 1e-14);
      ++checked;
    }
    EXPECT_GT(checked, 300) << s.name();
  }
}

TEST(NeedleSurface, TheProfileIsTangentContinuousAcrossEveryJunction) {
  for (const NeedleSurface& s : AllNeedles()) {
    const std::vector<ProfilePiece>& pc = s.pieces();
    auto tangent = [](const ProfilePiece& p, bool at_end) {
      if (p.kind == ProfilePiece::Kind::kLine) return std::array<double, 2>{p.tr, p.ty};
      const double r = at_end ? p.r1 : p.r0, y = at_end ? p.y1 : p.y0;
      return std::array<double, 2>{-(y - p.cy) / p.radius, (r - p.cr) / p.radius};  // CCW
    };
    EXPECT_EQ(pc.front().r0, 0.0) << s.name();         // from the axis ...
    EXPECT_NEAR(pc.back().r1, 0.0, kTol) << s.name();  // ... to the axis
    for (std::size_t k = 0; k + 1 < pc.size(); ++k) {
      const ProfilePiece &a = pc[k], &b = pc[k + 1];
      // The pieces meet (the points are computed by different formulas: round-off only) ...
      EXPECT_NEAR(a.r1, b.r0, kTol) << s.name() << " junction " << k;
      EXPECT_NEAR(a.y1, b.y0, kTol) << s.name() << " junction " << k;
      // ... with the same tangent (C1); the arcs' ends lie on their circles.
      const auto ta = tangent(a, true), tb = tangent(b, false);
      EXPECT_NEAR(ta[0], tb[0], 1e-12) << s.name() << " junction " << k;
      EXPECT_NEAR(ta[1], tb[1], 1e-12) << s.name() << " junction " << k;
      for (const ProfilePiece* p : {&a, &b})
        if (p->kind == ProfilePiece::Kind::kArc) {
          EXPECT_NEAR(std::hypot(p->r0 - p->cr, p->y0 - p->cy), p->radius, kTol);
          EXPECT_NEAR(std::hypot(p->r1 - p->cr, p->y1 - p->cy), p->radius, kTol);
        }
      // Distance and normal either side of the junction, 0.05 mm out and in: the distance is
      // 1-Lipschitz (|d+ - d-| <= 2 eps) and the normal turns by at most 2 eps / rho_min.
      const double eps = 1e-9;
      for (double off : {0.05 * kMm, -0.02 * kMm}) {
        const double nr = tb[1], ny = -tb[0];  // outward normal at the junction
        Vec np, nm;
        auto pt = [&](double e) {
          return Vec{b.r0 + off * nr + e * tb[0], b.y0 + off * ny + e * tb[1], 0.0};
        };
        const double dp = s.Distance(pt(eps), &np), dm = s.Distance(pt(-eps), &nm);
        EXPECT_NEAR(dp, off, 2 * eps) << s.name() << " junction " << k;
        EXPECT_NEAR(dm, off, 2 * eps) << s.name() << " junction " << k;
        const double turn = std::hypot(np[0] - nm[0], np[1] - nm[1]);
        EXPECT_LT(turn, 2 * eps / (0.05 * kMm - 0.02 * kMm) + 1e-12) << s.name() << " " << k;
      }
    }
  }
}

TEST(NeedleSurface, BatchedDistancesEqualDistanceToTheLastBit) {
  for (const NeedleSurface& s : AllNeedles()) {
    const std::vector<Vec> pts = RandomPoints(500, 11);  // 1000 points: 15 chunks and a rest
    std::vector<double> x, y, z, d(pts.size()), dn(pts.size()), nx(pts.size()), ny(pts.size()),
        nz(pts.size());
    for (const Vec& p : pts) {
      x.push_back(p[0]);
      y.push_back(p[1]);
      z.push_back(p[2]);
    }
    const int n = static_cast<int>(pts.size());
    s.Distances(x.data(), y.data(), z.data(), n, d.data());
    s.DistancesAndNormals(x.data(), y.data(), z.data(), n, dn.data(), nx.data(), ny.data(),
                          nz.data());
    for (int i = 0; i < n; ++i) {
      Vec nrm;
      const double di = s.Distance(pts[i], &nrm);
      EXPECT_EQ(d[i], di) << s.name() << " point " << i;
      EXPECT_EQ(dn[i], di) << s.name() << " point " << i;
      EXPECT_EQ(nx[i], nrm[0]);
      EXPECT_EQ(ny[i], nrm[1]);
      EXPECT_EQ(nz[i], nrm[2]);
    }
  }
}

TEST(NeedleSurface, SegmentDistanceFindsTheDeepestPointOfBruteForceSampling) {
  // Brute force: N = 20001 samples. Its minimum is never below the true one, and at most
  // |q - p| / (2 (N - 1)) above it (d is 1-Lipschitz); ours is the true minimum to
  // 3e-13 |q - p| (golden section on a convex function).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const NeedleSurface& s : AllNeedles()) {
    for (int k = 0; k < 60; ++k) {
      const Vec c = At(1.2 + 1.0 * u(rng), k % 3 == 0 ? 0.3 * u(rng) : 10 + 12 * u(rng));
      const double len = (0.2 + 2.5 * (u(rng) + 1)) * kMm;
      Vec dir{u(rng), u(rng), u(rng)};
      if (k % 5 == 0) dir = {0.0, 1.0, 0.0};  // along the body: a flat minimum
      const double dl = std::hypot(dir[0], dir[1], dir[2]);
      const Vec p{c[0] - 0.5 * len * dir[0] / dl, c[1] - 0.5 * len * dir[1] / dl,
                  c[2] - 0.5 * len * dir[2] / dl};
      const Vec q{c[0] + 0.5 * len * dir[0] / dl, c[1] + 0.5 * len * dir[1] / dl,
                  c[2] + 0.5 * len * dir[2] / dl};
      const int N = 20001;
      double brute = 1e9;
      Vec nb;
      for (int i = 0; i < N; ++i) {
        const double t = static_cast<double>(i) / (N - 1);
        brute = std::min(brute, s.Distance({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]),
                                            p[2] + t * (q[2] - p[2])},
                                           &nb));
      }
      double sc;
      Vec n;
      const double d = s.SegmentDistance(p, q, &sc, &n);
      EXPECT_LE(d, brute + 1e-12 * len) << s.name() << " segment " << k;
      EXPECT_GE(d, brute - len / (2.0 * (N - 1))) << s.name() << " segment " << k;
      ASSERT_GE(sc, 0.0);
      ASSERT_LE(sc, 1.0);
      Vec n2;
      EXPECT_EQ(d, s.Distance({p[0] + sc * (q[0] - p[0]), p[1] + sc * (q[1] - p[1]),
                               p[2] + sc * (q[2] - p[2])},
                              &n2));
    }
    // A point-like segment.
    double sc;
    Vec n, n2;
    const Vec p = At(2.0, 5.0);
    EXPECT_EQ(s.SegmentDistance(p, p, &sc, &n), s.Distance(p, &n2));
  }
}

void ExpectError(const NeedleProfile& p, const std::string& part) {
  try {
    NeedleSurface("bad", p, {}, {});
    FAIL() << "no error for " << part;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("needle 'bad'"), std::string::npos) << e.what();
  }
}

// A needle along z is the needle along y with y and z swapped, to the last bit: distances,
// normals (ny and nz swapped), the batched queries, segments and the bounding cylinder.
TEST(NeedleSurface, AlongZItIsTheNeedleAlongYWithYAndZSwapped) {
  for (NeedleProfile::Tip tip :
       {NeedleProfile::Tip::kBlunt, NeedleProfile::Tip::kCone, NeedleProfile::Tip::kOgive}) {
    const NeedleSurface y = Needle(tip);
    NeedleProfile pz = Profile(tip);
    pz.axis = NeedleProfile::Axis::kZ;
    const NeedleSurface z("n", pz, {}, {});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-3.0 * kMm, 25.0 * kMm);
    std::vector<double> xs, ys, zs;
    for (int i = 0; i < 200; ++i) {
      const Vec p{0.1 * u(rng), u(rng), 0.1 * u(rng)};  // mostly near the axis
      const Vec q{p[0], p[2], p[1]};
      Vec ny, nz;
      const double dy = y.Distance(p, &ny), dz = z.Distance(q, &nz);
      EXPECT_EQ(dy, dz);
      EXPECT_EQ(ny[0], nz[0]);
      EXPECT_EQ(ny[1], nz[2]);
      EXPECT_EQ(ny[2], nz[1]);
      EXPECT_EQ(y.InBoundingCylinder(p[0], p[1], p[2]), z.InBoundingCylinder(q[0], q[1], q[2]));
      const Vec p2{p[0] + 0.5 * kMm, p[1] - 2.0 * kMm, p[2]}, q2{p2[0], p2[2], p2[1]};
      double sy, sz;
      EXPECT_EQ(y.SegmentDistance(p, p2, &sy, &ny), z.SegmentDistance(q, q2, &sz, &nz));
      EXPECT_EQ(sy, sz);
      xs.push_back(p[0]);
      ys.push_back(p[1]);
      zs.push_back(p[2]);
    }
    const int n = static_cast<int>(xs.size());
    std::vector<double> d1(n), d2(n), a(n), b(n), c(n), e(n), f(n), g(n);
    y.DistancesAndNormals(xs.data(), ys.data(), zs.data(), n, d1.data(), a.data(), b.data(),
                          c.data());
    z.DistancesAndNormals(xs.data(), zs.data(), ys.data(), n, d2.data(), e.data(), f.data(),
                          g.data());
    EXPECT_EQ(d1, d2);
    EXPECT_EQ(a, e);
    EXPECT_EQ(b, g);
    EXPECT_EQ(c, f);
    z.Distances(xs.data(), zs.data(), ys.data(), n, d2.data());
    EXPECT_EQ(d1, d2);
  }
}

TEST(NeedleSurface, BadInputIsRefusedNamingTheValueAndWhatIsAllowed) {
  using Tip = NeedleProfile::Tip;
  NeedleProfile p = Profile(Tip::kCone);
  p.radius = 0.0;
  ExpectError(p, "radius = 0 mm, must be > 0");
  p.radius = -1.5 * kMm;
  ExpectError(p, "radius = -1.5 mm, must be > 0");
  p = Profile(Tip::kCone);
  p.tip_length = 0.0;
  ExpectError(p, "tip_length = 0 mm, must be > 0 for a cone tip");
  p = Profile(Tip::kOgive);
  p.tip_length = -2 * kMm;
  ExpectError(p, "tip_length = -2 mm, must be > 0 for an ogive tip");
  p.tip_length = 1.0 * kMm;
  ExpectError(p, "ogive tip_length = 1 mm, must be > R = 1.5 mm");
  p = Profile(Tip::kBlunt);
  p.fillet = 1.6 * kMm;
  ExpectError(p, "blunt fillet = 1.6 mm, must be in (0, R] = (0, 1.5 mm]");
  p.fillet = -0.1 * kMm;
  ExpectError(p, "blunt fillet = -0.1 mm");
  p = Profile(Tip::kCone);
  p.fillet = 100 * kMm;
  ExpectError(p, "cone fillet = 100 mm, must be in (0, ");
  p = Profile(Tip::kCone);
  p.tip_radius = -0.01 * kMm;
  ExpectError(p, "tip_radius = -0.01 mm, must be in (0, ");
  p.tip_radius = 30 * kMm;
  ExpectError(p, "tip_radius = 30 mm, must be in (0, ");
  p = Profile(Tip::kOgive);
  p.tip_radius = 1.5 * kMm;
  ExpectError(p, "tip_radius = 1.5 mm, must be in (0, R) = (0, 1.5 mm) for an ogive");
  p = Profile(Tip::kCone);
  p.length = 3 * kMm;
  ExpectError(p, "length = 3 mm, must be at least the height of the tip");
  p.length = 0.0;
  ExpectError(p, "length = 0 mm, must be > 0");
}

TEST(NeedleSurface, TheReferencePointMovesByDisplacementTimesAmplitude) {
  const NeedleSurface s("moving", Profile(NeedleProfile::Tip::kCone), {0.0, -2e-3, 0.0},
                        {AmplitudeShape::kSpeedRamp, 0.0, 1e-3});
  EXPECT_EQ(s.Offset(0.0)[1], 0.0);
  EXPECT_DOUBLE_EQ(s.Offset(1e-3)[1], -2e-3);
  EXPECT_DOUBLE_EQ(s.Offset(3e-3)[1], -10e-3);  // 4 m/s = 2 D / t_s after the start
}

TEST(Amplitude, SpeedRampStartsSmoothlyAndGoesOnAtConstantSpeed) {
  const double t0 = 1.0, ts = 2.0;
  const Amplitude a{AmplitudeShape::kSpeedRamp, t0, t0 + ts};
  EXPECT_EQ(a.Value(0.5), 0.0);
  EXPECT_EQ(a.Value(t0), 0.0);
  EXPECT_DOUBLE_EQ(a.Value(t0 + ts), 1.0);
  EXPECT_DOUBLE_EQ(a.Value(t0 + ts + 5.0), 1.0 + 2.0 * 5.0 / ts);  // slope 2 / t_s for ever
  EXPECT_DOUBLE_EQ(a.Value(t0 + 0.5 * ts), 0.0625 * (5.0 - 3.0 + 0.5));
  // Derivatives by finite differences (step h, errors O(h^2) of smooth functions; across the
  // junction the one-sided differences see only one piece each).
  const double h = 1e-4;
  auto d1 = [&](double t) { return (a.Value(t + h) - a.Value(t - h)) / (2 * h); };
  auto d2 = [&](double t) { return (a.Value(t + h) - 2 * a.Value(t) + a.Value(t - h)) / (h * h); };
  EXPECT_NEAR(d1(t0 + h), 0.0, 1e-10);          // zero speed at the start
  EXPECT_NEAR(d2(t0 + 2 * h), 0.0, 1e-5);       // and zero acceleration (60 xi^2 ...)
  EXPECT_NEAR(d1(t0 + ts), 2.0 / ts, 1e-8);     // the speed reached, continuous
  EXPECT_NEAR(d2(t0 + ts - 2 * h), 0.0, 1e-5);  // acceleration 0 from below ...
  EXPECT_NEAR(d2(t0 + ts + 2 * h), 0.0, 1e-6);  // ... and above: C2 at t_s
  EXPECT_NEAR(d2(t0 + 0.5 * ts), 60.0 / 16.0 / (ts * ts), 1e-6);  // a'' = 60 xi^2 (1-xi)^2 / ts^2
  // Monotone: the acceleration never reverses.
  for (double t = t0; t < t0 + ts; t += 0.01) EXPECT_LE(a.Value(t), a.Value(t + 0.01));
  // The other shapes are unchanged (their formulas, bit for bit).
  const Amplitude s{AmplitudeShape::kSmoothStep, 1.0, 3.0}, l{AmplitudeShape::kLinear, 1.0, 3.0};
  for (double t : {0.5, 1.3, 2.0, 2.9, 3.5}) {
    const double xi = std::clamp((t - 1.0) / 2.0, 0.0, 1.0);
    EXPECT_EQ(s.Value(t), t >= 3.0 ? 1.0 : xi * xi * xi * (10.0 - 15.0 * xi + 6.0 * xi * xi));
    EXPECT_EQ(l.Value(t), t >= 3.0 ? 1.0 : xi);
  }
}

}  // namespace
}  // namespace stitchsim
