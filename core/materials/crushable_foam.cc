#include "core/materials/crushable_foam.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/base/error.h"

namespace stitchsim {
namespace {

// "name[i]" (snprintf: GCC 12 warns falsely (-Wrestrict) on "[" + std::to_string(i) + "]").
std::string Item(const char* name, std::size_t i) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s[%zu]", name, i);
  return buf;
}

[[noreturn]] void Fail(const std::string& what) { throw Error("crushable foam: " + what); }

// |F| / B below which the return mapping stops (the tests ask for 1e-10).
constexpr double kYieldTolerance = 1e-12;
constexpr int kMaxIterations = 60;

}  // namespace

double HardeningCurve::Evaluate(double eps) const {
  const std::vector<double>& x = eps_vol_pl;
  const std::vector<double>& y = sigma_c;
  if (y.empty() || x.size() != y.size())
    throw Error("hardening curve: empty, or strains and stresses of unequal length");
  if (eps < 0.0 || y.size() == 1) return y.front();  // below 0: held at sigma_c0
  // Segment i spans [x[i], x[i+1]]; the last one extends beyond the table.
  const auto it = std::upper_bound(x.begin(), x.end(), eps);
  const std::size_t i =
      std::min<std::size_t>(std::max<std::ptrdiff_t>(it - x.begin() - 1, 0), x.size() - 2);
  const double slope = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
  return y[i] + slope * (eps - x[i]);
}

CrushableFoam::CrushableFoam(const CrushableFoamParameters& p)
    : density_(p.density), damage_(p.damage) {
  const double e = p.youngs_modulus, nu = p.poisson_ratio;
  if (!(e > 0.0)) Fail("Young's modulus E = " + ShowNumber(e) + " Pa must be > 0");
  if (!(nu >= 0.0 && nu < 0.5))
    Fail("Poisson's ratio nu = " + ShowNumber(nu) + " must lie in [0, 0.5)");
  if (!(p.density > 0.0)) Fail("density = " + ShowNumber(p.density) + " kg/m^3 must be > 0");
  if (!(p.k > 0.0 && p.k < 3.0))
    Fail("k = sigma_c0/pc0 = " + ShowNumber(p.k) + " must lie in (0, 3)");
  if (!(p.kt >= 0.0) || !std::isfinite(p.kt))
    Fail("kt = pt/pc0 = " + ShowNumber(p.kt) + " must be >= 0 (and finite)");
  const HardeningCurve& c = p.hardening;
  if (c.eps_vol_pl.size() != c.sigma_c.size())
    Fail("hardening curve: " + std::to_string(c.eps_vol_pl.size()) + " strains but " +
         std::to_string(c.sigma_c.size()) + " stresses; each point needs both");
  const std::size_t np = c.eps_vol_pl.size();
  if (np < 2) Fail("hardening curve: " + std::to_string(np) + " point(s); at least 2 are needed");
  if (c.eps_vol_pl[0] != 0.0)
    Fail("hardening curve: eps_vol_pl[0] = " + ShowNumber(c.eps_vol_pl[0]) +
         " must be 0 (the first point is the initial yield stress sigma_c0)");
  for (std::size_t i = 0; i < np; ++i) {
    if (!std::isfinite(c.eps_vol_pl[i]))
      Fail("hardening curve: " + Item("eps_vol_pl", i) + " = " + ShowNumber(c.eps_vol_pl[i]) +
           " must be finite");
    if (!(c.sigma_c[i] > 0.0) || !std::isfinite(c.sigma_c[i]))
      Fail("hardening curve: " + Item("sigma_c", i) + " = " + ShowNumber(c.sigma_c[i]) +
           " Pa must be > 0 (compression yield stress, positive)");
    if (i == 0) continue;
    if (!(c.eps_vol_pl[i] > c.eps_vol_pl[i - 1]))
      Fail("hardening curve: " + Item("eps_vol_pl", i) + " = " + ShowNumber(c.eps_vol_pl[i]) +
           " must be greater than " + Item("eps_vol_pl", i - 1) + " = " +
           ShowNumber(c.eps_vol_pl[i - 1]) + " (strains strictly increasing)");
    if (c.sigma_c[i] < c.sigma_c[i - 1])
      Fail("hardening curve: " + Item("sigma_c", i) + " = " + ShowNumber(c.sigma_c[i]) +
           " Pa is below " + Item("sigma_c", i - 1) + " = " + ShowNumber(c.sigma_c[i - 1]) +
           " Pa (the yield stress must not decrease: no softening)");
  }
  if (damage_) ValidateDuctileDamage(*damage_);

  shear_ = e / (2.0 * (1.0 + nu));
  bulk_ = e / (3.0 * (1.0 - 2.0 * nu));
  lambda_ = bulk_ - 2.0 * shear_ / 3.0;
  radial_ = nu == 0.0;
  stiffness_ratio_ = 1.5 * bulk_ / shear_;
  alpha_ = 3.0 * p.k / std::sqrt((3.0 * p.kt + p.k) * (3.0 - p.k));
  alpha2_ = alpha_ * alpha_;
  pc_coefficient_ = 1.0 / alpha2_ + 1.0 / 9.0;
  pc0_ = c.sigma_c[0] / p.k;
  pt_ = p.kt * pc0_;
  eps_ = c.eps_vol_pl;
  sig_ = c.sigma_c;
  segments_ = static_cast<int>(np) - 1;
  slope_.resize(segments_);
  eps_hi_.resize(segments_);
  for (int i = 0; i < segments_; ++i) {
    slope_[i] = (sig_[i + 1] - sig_[i]) / (eps_[i + 1] - eps_[i]);
    eps_hi_[i] = i + 1 < segments_ ? eps_[i + 1] : std::numeric_limits<double>::infinity();
  }
}

double CrushableFoam::PcOfSigmaC(double sc) const {
  return sc * (pc_coefficient_ * sc + pt_ / 3.0) / (pt_ + sc / 3.0);
}

double CrushableFoam::NormalizedYield(const double* s, double pc) const {
  const double p = -(s[0] + s[1] + s[2]) / 3.0;
  const double d0 = s[0] + p, d1 = s[1] + p, d2 = s[2] + p;
  const double q = std::sqrt(1.5 * (d0 * d0 + d1 * d1 + d2 * d2) +
                             3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
  const double p0 = 0.5 * (pc - pt_), b = 0.5 * alpha_ * (pc + pt_);
  return (std::hypot(q, alpha_ * (p - p0)) - b) / b;
}

void CrushableFoam::InitState(double* state) const {
  state[kEpsVolPl] = 0.0;
  state[kPeeq] = 0.0;
  state[kPc] = PcOfSigmaC(sig_[0]);
  state[kSegment] = 0.0;
  if (damage_) {
    state[kDamage] = 0.0;
    state[kInitiation] = 0.0;
    state[kPlasticDisplacement] = 0.0;
    state[kYieldAtInitiation] = 0.0;
  }
}

void CrushableFoam::Update(int n, const double* deps, const double* char_length, double* stress,
                           double* state) const {
  auto run = [&](auto block) {
    const int ns = num_state();
    for (int i = 0; i < n; i += kBlock)
      block(std::min(kBlock, n - i), deps + 6 * i, char_length ? char_length + i : nullptr,
            stress + 6 * i, state + ns * i);
  };
  if (radial_) {
    if (damage_)
      run([this](int m, auto... a) { UpdateBlock<true, true>(m, a...); });
    else
      run([this](int m, auto... a) { UpdateBlock<true, false>(m, a...); });
  } else {
    if (damage_)
      run([this](int m, auto... a) { UpdateBlock<false, true>(m, a...); });
    else
      run([this](int m, auto... a) { UpdateBlock<false, false>(m, a...); });
  }
}

// kRadial: nu = 0 (r = 1, p and q scale alike). kDamaged: damage parameters given.
namespace {

// The return path of a trial stress (p*, q*): the stress at scale t in (0, 1] is
// p = p* t / (r + (1 - r) t), q = q* t, with the volumetric plastic strain ev = ev_n + dev,
// dev = c p* (1 - t) / (r + (1 - r) t). Returns it with the yield function
// phi = q^2 + alpha^2 (p - pc) (p + pt) and dphi/dt, pc from the uniaxial yield stress sc
// that hardening(ev, &sc, &slope) gives (pc = sc (a1 sc + pt/3) / (pt + sc/3)).
struct ReturnAt {
  double p, dev, ev, sc, pc, phi, dphi;
};
template <bool kRadial, class Hardening>
inline ReturnAt EvaluateReturn(double tt, double ptr, double qtr, double r, double c, double ev_n,
                               double alpha2, double pt, double a1, Hardening hardening) {
  ReturnAt o;
  double inv_den = 1.0;
  if constexpr (!kRadial) inv_den = 1.0 / (r + (1.0 - r) * tt);
  o.p = ptr * tt * inv_den;
  const double q = qtr * tt;
  o.dev = c * ptr * (1.0 - tt) * inv_den;
  o.ev = ev_n + o.dev;
  double h = 0.0;
  hardening(o.ev, &o.sc, &h);
  const double pt3 = pt / 3.0;
  const double inv_dd = 1.0 / (pt + o.sc / 3.0);
  o.pc = o.sc * (a1 * o.sc + pt3) * inv_dd;
  const double dpc_dsc = (2.0 * a1 * o.sc + pt3 - o.pc / 3.0) * inv_dd;
  const double inv_den2 = inv_den * inv_den;
  const double dp = ptr * r * inv_den2;
  const double dpc = dpc_dsc * h * (-c * ptr * inv_den2);
  o.phi = q * q + alpha2 * (o.p - o.pc) * (o.p + pt);
  o.dphi = 2.0 * q * qtr + alpha2 * ((dp - dpc) * (o.p + pt) + (o.p - o.pc) * dp);
  return o;
}

}  // namespace

template <bool kRadial, bool kDamaged>
void CrushableFoam::UpdateBlock(int nb, const double* deps, const double* char_length,
                                double* stress, double* state) const {
  constexpr int ns = kDamaged ? 8 : 4;
  // Newton steps after the first guess (the frozen-hardening root, exact for r = 1 up to the
  // hardening within the step): one suffices for explicit-sized steps when r = 1, two otherwise.
  constexpr int kNewton = 2;
  const double two_g = 2.0 * shear_, lam = lambda_;
  const double alpha2 = alpha2_, pt = pt_, a1 = pc_coefficient_;
  const double r = kRadial ? 1.0 : stiffness_ratio_;
  const double c = 1.5 / shear_, inv3g = 1.0 / (3.0 * shear_);
  const double d_max = kDamaged ? damage_->max_degradation : 2.0;
  const double eps_d = kDamaged ? damage_->initiation_strain : 0.0;
  const double* eps = eps_.data();
  const double* sig = sig_.data();
  const double* slope = slope_.data();
  const double* eps_hi = eps_hi_.data();

  alignas(64) double out[6][kBlock];  // trial, then returned, undamaged stress
  alignas(64) double w_a[kBlock], ev_a[kBlock], peeq_a[kBlock], pc_a[kBlock];
  alignas(64) int seg_a[kBlock];
  alignas(64) int mode[kBlock];  // 0 elastic, 1 plastic done here, 2 left to UpdatePoint

  // Pass 1: the elastic trial and the yield check.
  int any_plastic = 0;
#pragma omp simd reduction(| : any_plastic)
  for (int j = 0; j < nb; ++j) {
    const double* d = deps + 6 * j;
    const double* s = stress + 6 * j;
    const double* st = state + ns * j;
    double w = 1.0, inv_w = 1.0;
    int failed = 0;
    if constexpr (kDamaged) {
      const double dam = st[kDamage];
      failed = dam >= d_max;
      w = failed ? 1.0 : 1.0 - dam;
      inv_w = 1.0 / w;
    }
    const double lt = lam * (d[0] + d[1] + d[2]);
    double sb[6];
    for (int k = 0; k < 3; ++k) sb[k] = s[k] * inv_w + lt + two_g * d[k];
    for (int k = 3; k < 6; ++k) sb[k] = s[k] * inv_w + two_g * d[k];
    for (int k = 0; k < 6; ++k) out[k][j] = sb[k];
    const double ptr = -(sb[0] + sb[1] + sb[2]) / 3.0;
    const double dv0 = sb[0] + ptr, dv1 = sb[1] + ptr, dv2 = sb[2] + ptr;
    const double q2 = 1.5 * (dv0 * dv0 + dv1 * dv1 + dv2 * dv2) +
                      3.0 * (sb[3] * sb[3] + sb[4] * sb[4] + sb[5] * sb[5]);
    const int plastic = q2 + alpha2 * (ptr - st[kPc]) * (ptr + pt) > 0.0;
    mode[j] = failed ? 2 : plastic;
    w_a[j] = w;
    ev_a[j] = st[kEpsVolPl];
    peeq_a[j] = st[kPeeq];
    pc_a[j] = st[kPc];
    seg_a[j] = static_cast<int>(st[kSegment]);
    any_plastic |= plastic;
  }

  // Pass 2: the return mapping of the plastic points on their current table segment.
  if (any_plastic) {
#pragma omp simd
    for (int j = 0; j < nb; ++j) {
      const double sb0 = out[0][j], sb1 = out[1][j], sb2 = out[2][j];
      const double sb3 = out[3][j], sb4 = out[4][j], sb5 = out[5][j];
      const double ptr = -(sb0 + sb1 + sb2) / 3.0;
      const double dv0 = sb0 + ptr, dv1 = sb1 + ptr, dv2 = sb2 + ptr;
      const double q2 =
          1.5 * (dv0 * dv0 + dv1 * dv1 + dv2 * dv2) + 3.0 * (sb3 * sb3 + sb4 * sb4 + sb5 * sb5);
      const double qtr = std::sqrt(q2);
      const double ev_n = ev_a[j], pc_n = pc_a[j];
      const int seg = seg_a[j];
      const double e_lo = eps[seg], s_lo = sig[seg], h = slope[seg], e_up = eps_hi[seg];

      // First guess: the root of the frozen-hardening quadratic (see UpdatePoint).
      const double qq = q2 + alpha2 * ptr * ptr;
      const double b = alpha2 * ptr * (pt - pc_n), cq = -alpha2 * pc_n * pt;
      const double sq = std::sqrt(b * b - 4.0 * qq * cq);
      const double t0 = b > 0.0 ? -2.0 * cq / (b + sq) : (sq - b) / (2.0 * qq);
      double t = t0 > 0.0 && t0 < 1.0 ? t0 : 1.0;

      double p = 0.0, dev = 0.0, ev = 0.0, sc = 0.0, pc = 0.0, phi = 0.0, dphi = 0.0;
      auto eval = [&](double tt) {
        const ReturnAt a = EvaluateReturn<kRadial>(tt, ptr, qtr, r, c, ev_n, alpha2, pt, a1,
                                                   [&](double e, double* y, double* dy) {
                                                     *y = s_lo + h * (e - e_lo);
                                                     *dy = h;
                                                   });
        p = a.p, dev = a.dev, ev = a.ev, sc = a.sc, pc = a.pc, phi = a.phi, dphi = a.dphi;
      };
      for (int it = 0; it < kNewton; ++it) {
        eval(t);
        t -= phi / dphi;
      }
      eval(t);

      const double tol = 0.5 * kYieldTolerance * alpha2 * (pc + pt) * (pc + pt);
      const double work = t * (1.0 - t) * q2 * inv3g + p * dev;
      const double peeq = peeq_a[j] + work / sc;
      // Done here if converged on this segment (bitwise &: no branches in the vector loop).
      bool ok = (std::fabs(phi) <= tol) & (t > 0.0) & (t <= 1.0) & (ev >= e_lo) & (ev <= e_up) &
                (ev >= 0.0) & !((pt == 0.0) & (ptr <= 0.0));
      if constexpr (kDamaged) ok = ok & (w_a[j] == 1.0) & (peeq < eps_d);
      const int m = mode[j];
      const bool done = (m == 1) & ok;
      out[0][j] = done ? t * dv0 - p : sb0;
      out[1][j] = done ? t * dv1 - p : sb1;
      out[2][j] = done ? t * dv2 - p : sb2;
      out[3][j] = done ? t * sb3 : sb3;
      out[4][j] = done ? t * sb4 : sb4;
      out[5][j] = done ? t * sb5 : sb5;
      ev_a[j] = ev;
      peeq_a[j] = peeq;
      pc_a[j] = pc;
      mode[j] = ((m == 1) & !ok) ? 2 : m;
    }
  }

  // Pass 3: write back; the rest through the general return.
  for (int j = 0; j < nb; ++j) {
    double* s = stress + 6 * j;
    double* st = state + ns * j;
    const int m = mode[j];
    if (m == 2) {
      UpdatePoint<kRadial, kDamaged>(deps + 6 * j, kDamaged ? char_length[j] : 0.0, s, st);
      continue;
    }
    const double w = w_a[j];
    for (int k = 0; k < 6; ++k) s[k] = w * out[k][j];
    if (m == 1) {
      st[kEpsVolPl] = ev_a[j];
      st[kPeeq] = peeq_a[j];
      st[kPc] = pc_a[j];
      if constexpr (kDamaged) st[kInitiation] = peeq_a[j] / eps_d;
    }
  }
}

// The general return of one point: Newton on t kept inside a bracket, the table segment
// followed, damage advanced.
template <bool kRadial, bool kDamaged>
void CrushableFoam::UpdatePoint(const double* d, double length, double* s, double* st) const {
  const double two_g = 2.0 * shear_, lam = lambda_;
  const double alpha2 = alpha2_, pt = pt_, a1 = pc_coefficient_;
  const double r = kRadial ? 1.0 : stiffness_ratio_;
  const double c = 1.5 / shear_;  // d(eps_vol_pl) = c p* (1 - t) / (r + (1 - r) t)
  const double inv3g = 1.0 / (3.0 * shear_);
  const double* eps = eps_.data();
  const double* sig = sig_.data();
  const double* slope = slope_.data();
  const int last = segments_ - 1;

  // sigma_c and its slope at e, moving the segment index seg from where it was.
  auto lookup = [&](double e, int& seg, double& sc, double& h) {
    if (e < 0.0) {  // dilation of the virgin foam: sigma_c0 held
      seg = 0;
      sc = sig[0];
      h = 0.0;
      return;
    }
    while (seg < last && e > eps[seg + 1]) ++seg;
    while (seg > 0 && e < eps[seg]) --seg;
    h = slope[seg];
    sc = sig[seg] + h * (e - eps[seg]);
  };

  double inv_w = 1.0;  // 1 / (1 - D): the stress array holds (1 - D) sigma_bar
  if constexpr (kDamaged) {
    const double dam = st[kDamage];
    if (dam >= damage_->max_degradation) {
      for (int k = 0; k < 6; ++k) s[k] = 0.0;
      return;
    }
    if (dam > 0.0) inv_w = 1.0 / (1.0 - dam);
  }

  // Elastic trial of the undamaged stress.
  double sb[6];
  const double lt = lam * (d[0] + d[1] + d[2]);
  for (int k = 0; k < 3; ++k) sb[k] = s[k] * inv_w + lt + two_g * d[k];
  for (int k = 3; k < 6; ++k) sb[k] = s[k] * inv_w + two_g * d[k];
  const double ptr = -(sb[0] + sb[1] + sb[2]) / 3.0;
  const double dv0 = sb[0] + ptr, dv1 = sb[1] + ptr, dv2 = sb[2] + ptr;
  const double q2 = 1.5 * (dv0 * dv0 + dv1 * dv1 + dv2 * dv2) +
                    3.0 * (sb[3] * sb[3] + sb[4] * sb[4] + sb[5] * sb[5]);
  const double pc_n = st[kPc];
  const double phi_tr = q2 + alpha2 * (ptr - pc_n) * (ptr + pt);

  if (phi_tr <= 0.0) {  // elastic
    if constexpr (kDamaged) {
      const double w = 1.0 - st[kDamage];
      for (int k = 0; k < 6; ++k) s[k] = w * sb[k];
    } else {
      for (int k = 0; k < 6; ++k) s[k] = sb[k];
    }
    return;
  }

  // Plastic: solve phi(t) = 0 for t in (0, 1].
  const double qtr = std::sqrt(q2);
  const double ev_n = st[kEpsVolPl];
  int seg = static_cast<int>(st[kSegment]);
  assert(seg >= 0 && seg <= last);
  double t = 1.0, p = ptr, dev = 0.0, ev = ev_n, sc = 0.0, h = 0.0, pc = pc_n;

  // phi(t) and phi'(t); leaves p, dev, ev, seg, sc, h, pc at t.
  auto eval = [&](double tt, double& phi, double& dphi) {
    const ReturnAt a = EvaluateReturn<kRadial>(tt, ptr, qtr, r, c, ev_n, alpha2, pt, a1,
                                               [&](double e, double* y, double* dy) {
                                                 lookup(e, seg, *y, *dy);
                                                 h = *dy;
                                               });
    p = a.p, dev = a.dev, ev = a.ev, sc = a.sc, pc = a.pc, phi = a.phi, dphi = a.dphi;
  };

  if (pt == 0.0 && ptr <= 0.0) {
    // kt = 0: the tension apex is the origin; any trial with p* <= 0 returns to it.
    double phi, dphi;
    t = 0.0;
    eval(t, phi, dphi);
  } else {
    // First guess: the positive root of the frozen-hardening quadratic Q t^2 + b t + cq = 0
    // (cq <= 0 <= Q), exact for r = 1 without hardening, in the cancellation-free form.
    const double qq = q2 + alpha2 * ptr * ptr;
    const double b = alpha2 * ptr * (pt - pc_n), cq = -alpha2 * pc_n * pt;
    const double sq = std::sqrt(b * b - 4.0 * qq * cq);
    const double t0 = b > 0.0 ? -2.0 * cq / (b + sq) : (sq - b) / (2.0 * qq);
    t = t0 > 0.0 && t0 < 1.0 ? t0 : 1.0;
    double lo = 0.0, hi = 1.0;  // phi(lo) <= 0 < phi(hi)
    for (int it = 0; it < kMaxIterations; ++it) {
      double phi, dphi;
      eval(t, phi, dphi);
      // |F| / B ~ |phi| / (2 B^2), B^2 = alpha^2 (pc + pt)^2 / 4.
      const double tol = 0.5 * kYieldTolerance * alpha2 * (pc + pt) * (pc + pt);
      if (std::fabs(phi) <= tol) break;
      if (phi > 0.0)
        hi = t;
      else
        lo = t;
      if (hi - lo <= 1e-16) break;
      double tn = t - phi / dphi;
      if (!(tn > lo && tn < hi)) tn = 0.5 * (lo + hi);
      t = tn;
    }
  }

  // The converged state at t: s = t s*, p, eps_vol_pl.
  double sn[6] = {t * dv0 - p, t * dv1 - p, t * dv2 - p, t * sb[3], t * sb[4], t * sb[5]};
  // Plastic work sigma : deps_pl = s : de_pl + p d(eps_vol_pl), de_pl = (1 - t) s* / (2G).
  const double work = t * (1.0 - t) * q2 * inv3g + p * dev;
  const double dpeeq = work / sc;
  const double peeq_n = st[kPeeq];
  st[kEpsVolPl] = ev;
  st[kPeeq] = peeq_n + dpeeq;
  st[kPc] = pc;
  st[kSegment] = seg;

  if constexpr (kDamaged) {
    const DuctileDamageParameters& dp = *damage_;
    DamageHistory hist{st[kDamage], st[kInitiation], st[kPlasticDisplacement],
                       st[kYieldAtInitiation]};
    double sy_init = 0.0;
    if (peeq_n < dp.initiation_strain && peeq_n + dpeeq >= dp.initiation_strain) {
      // sigma_c where PEEQ crossed eps_D, eps_vol_pl interpolated within the step.
      const double f = (dp.initiation_strain - peeq_n) / dpeeq;
      int s0 = seg;
      double h0;
      lookup(ev_n + f * dev, s0, sy_init, h0);
    }
    AdvanceDuctileDamage(dp, peeq_n, dpeeq, sy_init, sc, length, hist);
    st[kDamage] = hist.damage;
    st[kInitiation] = hist.initiation;
    st[kPlasticDisplacement] = hist.plastic_displacement;
    st[kYieldAtInitiation] = hist.yield_at_initiation;
    const double w = hist.damage >= dp.max_degradation ? 0.0 : 1.0 - hist.damage;
    for (int k = 0; k < 6; ++k) s[k] = w * sn[k];
  } else {
    for (int k = 0; k < 6; ++k) s[k] = sn[k];
  }
}

std::vector<std::string> CrushableFoam::StateNames() const {
  std::vector<std::string> names = {"eps_vol_pl", "PEEQ", "pc_Pa", "table_segment"};
  if (damage_) {
    for (const char* n : {"damage_D", "damage_initiation", "u_pl_m", "sigma_y0_Pa"})
      names.push_back(n);
  }
  return names;
}

}  // namespace stitchsim
