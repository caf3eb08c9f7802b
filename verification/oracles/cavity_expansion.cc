#include "verification/oracles/cavity_expansion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/base/error.h"
#include "verification/oracles/cavity_foam_law.h"

namespace stitchsim::oracles {
namespace {

using cavity_internal::Dot;
using cavity_internal::Fail;
using cavity_internal::FoamLaw;
using cavity_internal::Spin;
using cavity_internal::Vec4;

// One radial element's committed state.
struct Element {
  double r0 = 0.0, r1 = 0.0;      // reference nodes [m]
  double v0 = 0.0;                // pi (r1^2 - r0^2) [m^2]
  double u0 = 0.0, u1 = 0.0;      // committed radial displacements of the nodes [m]
  double lr = 1.0, lt = 1.0;      // committed stretches
  double shear = 0.0;             // committed dw/dR
  Vec4 s = {0.0, 0.0, 0.0, 0.0};  // committed stress [Pa]
  double ev = 0.0;
  bool yielded = false;
};

struct Trial {
  Vec4 s, de;
  double ev, lr, lt, shear;
  bool yielded;
  double f[4];  // forces on u0, w0, u1, w1 [N/m]
  bool valid;
};

// The element at nodal displacements q = (u0, w0, u1, w1) (displacements, not positions, so
// that small strains keep their digits): its increment from the committed state and forces.
Trial Evaluate(const FoamLaw& law, const Element& el, const double q[4], double substep) {
  Trial t;
  const double len = el.r1 - el.r0, sum = el.r0 + el.r1;
  t.lr = 1.0 + (q[2] - q[0]) / len;
  t.lt = 1.0 + (q[0] + q[2]) / sum;
  t.shear = (q[3] - q[1]) / len;
  t.valid = t.lr > 0.0 && t.lt > 0.0;
  if (!t.valid) return t;
  const double d0 = q[0] - el.u0, d1 = q[2] - el.u1;
  const double g = (t.shear - el.shear) / (0.5 * (t.lr + el.lr));  // dv_z/dr dt, mid-increment
  t.de = {std::log1p((d1 - d0) / (len * el.lr)), std::log1p((d0 + d1) / (sum * el.lt)), 0.0,
          0.5 * g};
  t.s = el.s;
  t.ev = el.ev;
  t.yielded = el.yielded;
  law.Update(t.de, -0.5 * g, t.s, t.ev, substep, &t.yielded);
  const double ar = t.lt * t.s[0] / len, at = t.lr * t.s[1] / sum, as = t.lt * t.s[3] / len;
  t.f[0] = el.v0 * (-ar + at);
  t.f[1] = -el.v0 * as;
  t.f[2] = el.v0 * (ar + at);
  t.f[3] = el.v0 * as;
  return t;
}

// Solves the block-tridiagonal system (2 x 2 blocks) lo[i] x[i-1] + di[i] x[i] + up[i] x[i+1]
// = rhs[i] in place (rhs becomes x).
using Block = std::array<double, 4>;  // row-major 2 x 2
void SolveBlockTridiagonal(const std::vector<Block>& lo, const std::vector<Block>& di,
                           const std::vector<Block>& up, std::vector<std::array<double, 2>>& rhs) {
  const std::size_t n = di.size();
  std::vector<Block> c(n);
  auto mul = [](const Block& a, const Block& b) {
    return Block{a[0] * b[0] + a[1] * b[2], a[0] * b[1] + a[1] * b[3], a[2] * b[0] + a[3] * b[2],
                 a[2] * b[1] + a[3] * b[3]};
  };
  auto inv = [](const Block& a) {
    const double det = a[0] * a[3] - a[1] * a[2];
    if (!(std::abs(det) > 0.0)) Fail("singular Jacobian block");
    return Block{a[3] / det, -a[1] / det, -a[2] / det, a[0] / det};
  };
  auto apply = [](const Block& a, const std::array<double, 2>& x) {
    return std::array<double, 2>{a[0] * x[0] + a[1] * x[1], a[2] * x[0] + a[3] * x[1]};
  };
  for (std::size_t i = 0; i < n; ++i) {
    Block d = di[i];
    std::array<double, 2> r = rhs[i];
    if (i > 0) {
      const Block lc = mul(lo[i], c[i - 1]);
      for (int k = 0; k < 4; ++k) d[k] -= lc[k];
      const std::array<double, 2> ly = apply(lo[i], rhs[i - 1]);
      r[0] -= ly[0];
      r[1] -= ly[1];
    }
    const Block di_inv = inv(d);
    c[i] = mul(di_inv, up[i]);
    rhs[i] = apply(di_inv, r);
  }
  for (std::size_t i = n - 1; i-- > 0;) {
    const std::array<double, 2> cx = apply(c[i], rhs[i + 1]);
    rhs[i][0] -= cx[0];
    rhs[i][1] -= cx[1];
  }
}

// Throws for inadmissible radii or counts.
void CheckSpec(const CavityExpansionSpec& spec) {
  const double a0 = spec.initial_radius, aR = spec.final_radius, b0 = spec.outer_radius;
  if (!(a0 > 0.0 && aR > a0 && b0 > aR) || !std::isfinite(b0))
    Fail("radii must satisfy 0 < a0 < R < b0 (got a0 = " + ShowNumber(a0) +
         " m, R = " + ShowNumber(aR) + " m, b0 = " + ShowNumber(b0) + " m)");
  if (spec.elements < 4 || spec.increments < 1 || spec.body_increments < 0 ||
      !(spec.substep_strain > 0.0))
    Fail(
        "need at least 4 elements, 1 increment, no negative body increments and a positive "
        "substep strain");
}

// The slice of ExpandCavity: its mesh, committed state and Newton work space, and the stages of
// the expansion.
class Slice {
 public:
  // The log-uniform mesh over [a0, b0], undeformed, and the result's increment 0.
  Slice(const CrushableFoamParameters& foam, const CavityExpansionSpec& spec)
      : spec_(spec),
        law_(foam),
        a0_(spec.initial_radius),
        aR_(spec.final_radius),
        b0_(spec.outer_radius),
        ne_(spec.elements),
        nn_(ne_ + 1) {
    ref_.resize(nn_);
    for (int i = 0; i < nn_; ++i) ref_[i] = a0_ * std::pow(b0_ / a0_, static_cast<double>(i) / ne_);
    ref_[ne_] = b0_;
    el_.resize(ne_);
    for (int e = 0; e < ne_; ++e) {
      el_[e].r0 = ref_[e];
      el_[e].r1 = ref_[e + 1];
      el_[e].v0 = M_PI * (ref_[e + 1] * ref_[e + 1] - ref_[e] * ref_[e]);
    }
    // Without a wall traction the slice stays in plane strain (w = 0): its columns are skipped.
    shear_ = static_cast<bool>(spec_.wall_shear_ratio) || spec_.body_shear_ratio != 0.0;
    x_.assign(2 * nn_, 0.0);
    dx_prev_.assign(2 * nn_, 0.0);
    tr_.resize(ne_);
    res_.resize(2 * nn_);
    lo_.resize(nn_);
    di_.resize(nn_);
    up_.resize(nn_);
    rhs_.resize(nn_);
    out_.radius.push_back(a0_);
    out_.pressure.push_back(0.0);
    out_.work.push_back(0.0);
  }

  // The load path: (a, c) at each increment's end; an increment whose Newton iteration fails
  // is split in halves (at most 2^12 parts), the predictor extrapolating the last committed
  // increment in proportion.
  void Expand() {
    const int total = spec_.increments + spec_.body_increments;
    const double c_tip = RatioAt(aR_);
    double last_step = 0.0;  // length of the last committed increment in the load parameter
    for (int n = 1; n <= total; ++n) {
      const std::array<double, 2> from = {out_.radius.back(), prev_c_};
      const std::array<double, 2> to = Load(n, c_tip);
      // The load parameter: ln a while the wall moves, c at R.
      const bool body = n > spec_.increments;
      double done = 0.0;  // fraction of this increment committed
      double part = 1.0;  // the fraction tried next
      int splits = 0;
      while (done < 1.0) {
        const double f = std::min(1.0, done + part);
        const double a = body ? aR_ : from[0] * std::pow(to[0] / from[0], f);
        const double ct = body ? from[1] + (to[1] - from[1]) * f : RatioAt(a);
        const double step = body ? std::abs(ct - prev_c_) : std::log(a / out_.radius.back());
        std::vector<double> y = x_;
        if (out_.radius.size() == 1) {  // the elastic shape u ~ (b0^2 - r^2) / r
          for (int i = 0; i < nn_; ++i)
            y[2 * i] = (a - a0_) * (a0_ / ref_[i]) * (b0_ * b0_ - ref_[i] * ref_[i]) /
                       (b0_ * b0_ - a0_ * a0_);
        } else if (last_step > 0.0 && !(body && n == spec_.increments + 1 && done == 0.0)) {
          for (int k = 0; k < 2 * nn_; ++k) y[k] += dx_prev_[k] * (step / last_step);
        }
        int iterations = 0;
        std::string why;
        if (Solve(a, ct, y, &iterations, &why)) {
          out_.max_newton_iterations = std::max(out_.max_newton_iterations, iterations);
          Commit(a, y);
          last_step = step;
          done = f;
          part = std::min(2.0 * part, 1.0 - done);
        } else {
          if (++splits > 12)
            Fail("Newton did not converge in increment " + std::to_string(n) + " of " +
                 std::to_string(total) + " (at a = " + ShowNumber(a) + " m, c = " + ShowNumber(ct) +
                 "): " + why);
          part *= 0.5;
        }
      }
    }
  }

  // The result with the final state's fields per element.
  CavityExpansionResult Result() {
    out_.wall_axial_displacement = x_[1];
    for (int e = 0; e < ne_; ++e) {
      out_.reference_centre.push_back(0.5 * (el_[e].r0 + el_[e].r1));
      out_.centre.push_back(0.5 * (ref_[e] + x_[2 * e] + ref_[e + 1] + x_[2 * e + 2]));
      out_.sigma_r.push_back(el_[e].s[0]);
      out_.sigma_theta.push_back(el_[e].s[1]);
      out_.sigma_z.push_back(el_[e].s[2]);
      out_.tau_rz.push_back(el_[e].s[3]);
      out_.eps_vol_pl.push_back(el_[e].ev);
      out_.stretch_r.push_back(el_[e].lr);
      if (el_[e].yielded) out_.plastic_radius = out_.centre.back();
    }
    return out_;
  }

 private:
  // The wall's traction ratio c(a) while it moves.
  double RatioAt(double a) const {
    return spec_.wall_shear_ratio ? spec_.wall_shear_ratio(a) : 0.0;
  }

  // (a, c) at the end of increment n: uniform in ln a to R, then c from the tip's c_tip to the
  // body's.
  std::array<double, 2> Load(int n, double c_tip) const {
    if (n <= spec_.increments) {
      const double a = a0_ * std::pow(aR_ / a0_, static_cast<double>(n) / spec_.increments);
      return std::array<double, 2>{a, RatioAt(a)};
    }
    const double f = static_cast<double>(n - spec_.increments) / spec_.body_increments;
    return std::array<double, 2>{aR_, c_tip + (spec_.body_shear_ratio - c_tip) * f};
  }

  // Residuals (internal minus external) at y; false if an element inverts. The axial load on
  // the wall node is -c times its radial force (the friction drags the foam down, -z).
  bool Assemble(const std::vector<double>& y, double* norm, double* scale) {
    std::fill(res_.begin(), res_.end(), 0.0);
    *scale = 0.0;
    for (int e = 0; e < ne_; ++e) {
      tr_[e] = Evaluate(law_, el_[e], &y[2 * e], spec_.substep_strain);
      if (!tr_[e].valid) return false;
      for (int k = 0; k < 4; ++k) {
        res_[2 * e + k] += tr_[e].f[k];
        *scale = std::max(*scale, std::abs(tr_[e].f[k]));
      }
    }
    res_[1] += c_ * res_[0];
    *norm = std::abs(res_[1]);  // the free degrees of freedom: w0, then nodes 1 .. ne-1
    for (int i = 2; i < 2 * ne_; ++i) *norm = std::max(*norm, std::abs(res_[i]));
    return true;
  }

  // The residual's 2-norm over the free degrees of freedom.
  double L2() const {
    double sum = res_[1] * res_[1];
    for (int i = 2; i < 2 * ne_; ++i) sum += res_[i] * res_[i];
    return std::sqrt(sum);
  }

  // Whether the degree of freedom k (2 i: node i's u, 2 i + 1: its w) is free.
  bool IsFree(int k) const { return k == 1 || (k >= 2 && k < 2 * ne_); }

  // Newton from the predictor y for the wall at a and traction ratio c (sets c_); false when
  // it does not converge (the committed state is untouched).
  bool Solve(double a, double c_target, std::vector<double>& y, int* iterations, std::string* why) {
    c_ = c_target;
    y[0] = a - a0_;
    y[2 * ne_] = y[2 * ne_ + 1] = 0.0;
    double norm = 0.0, scale = 0.0;
    for (double shrink = 1.0; !Assemble(y, &norm, &scale); shrink *= 0.5) {
      if (shrink < 1e-6) {
        *why = "an element inverts";
        return false;
      }
      for (int k = 0; k < 2 * nn_; ++k)
        if (IsFree(k)) y[k] = x_[k] + 0.5 * (y[k] - x_[k]);
    }
    // Converged at 1e-10 of the largest nodal force or, once Newton stops gaining (a factor
    // of 2 over two iterations: the residual's roughness, ~1e-9 with strongly compacted
    // elements at the cavity, from the switching between substep counts), at 1e-7: the wall
    // pressure then carries an error of that order, far below the discretisation's.
    double before = INFINITY, last = INFINITY;
    for (int it = 0;; ++it) {
      *iterations = it;
      if (norm <= 1e-10 * scale || (norm > 0.5 * before && norm <= 1e-7 * scale)) return true;
      before = last;
      last = norm;
      if (it >= 30) {
        *why = "residual " + ShowNumber(norm / scale) + " of the largest nodal force after " +
               std::to_string(it) + " iterations";
        return false;
      }
      AssembleJacobian(y);
      SolveBlockTridiagonal(lo_, di_, up_, rhs_);
      const LineSearch line = Backtrack(y, &norm, &scale, why);
      if (line != LineSearch::kStepped) return line == LineSearch::kConverged;
    }
  }

  // The Newton system at y: the block-tridiagonal Jacobian by finite differences, element by
  // element, with identity rows for the prescribed degrees of freedom, and -residual in rhs_.
  void AssembleJacobian(const std::vector<double>& y) {
    std::fill(lo_.begin(), lo_.end(), Block{0, 0, 0, 0});
    std::fill(di_.begin(), di_.end(), Block{0, 0, 0, 0});
    std::fill(up_.begin(), up_.end(), Block{0, 0, 0, 0});
    for (int e = 0; e < ne_; ++e) {
      const double h = 1e-7 * (ref_[e + 1] + y[2 * e + 2] - ref_[e] - y[2 * e]);
      // Central differences: at a point on the yield surface a perturbation one way loads
      // the foam (the elastoplastic tangent) and the other unloads it (the elastic one);
      // one-sided differences mix the branches from node to node and can make the assembled
      // matrix indefinite (seen when the wall's shear traction falls), their average cannot.
      double k_e[4][4] = {};  // d f_i / d q_j
      for (int j = 0; j < 4; ++j) {
        if (!shear_ && (j == 1 || j == 3)) continue;  // w stays 0: its block below
        double qp[4] = {y[2 * e], y[2 * e + 1], y[2 * e + 2], y[2 * e + 3]};
        double qm[4] = {qp[0], qp[1], qp[2], qp[3]};
        qp[j] += h;
        qm[j] -= h;
        const Trial tp = Evaluate(law_, el_[e], qp, spec_.substep_strain);
        const Trial tm = Evaluate(law_, el_[e], qm, spec_.substep_strain);
        for (int i = 0; i < 4; ++i) k_e[i][j] = (tp.f[i] - tm.f[i]) / (2.0 * h);
      }
      if (!shear_) k_e[1][1] = k_e[3][3] = std::abs(k_e[0][0]);  // decoupled, w = 0
      if (e == 0)  // the wall's axial load follows its radial force
        for (int j = 0; j < 4; ++j) k_e[1][j] += c_ * k_e[0][j];
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          di_[e][2 * i + j] += k_e[i][j];
          up_[e][2 * i + j] += k_e[i][2 + j];
          lo_[e + 1][2 * i + j] += k_e[2 + i][j];
          di_[e + 1][2 * i + j] += k_e[2 + i][2 + j];
        }
    }
    // Prescribed degrees of freedom (u0, and both at the outer node): identity rows.
    for (Block* b : {&di_[0], &up_[0]}) (*b)[0] = (*b)[1] = 0.0;
    di_[0][0] = 1.0;
    lo_[ne_] = up_[ne_] = Block{0, 0, 0, 0};
    di_[ne_] = Block{1, 0, 0, 1};
    for (int i = 0; i < nn_; ++i)
      for (int k = 0; k < 2; ++k) rhs_[i][k] = IsFree(2 * i + k) ? -res_[2 * i + k] : 0.0;
  }

  // What a line search along the Newton direction found.
  enum class LineSearch { kStepped, kConverged, kFailed };

  // Backtracking along the Newton direction rhs_ from y: keep every element valid and reduce
  // the residual; with no descent, converged if at the residual's roughness (why set if not).
  LineSearch Backtrack(std::vector<double>& y, double* norm, double* scale, std::string* why) {
    const std::vector<double> base = y;
    const double merit0 = L2();
    for (double lam = 1.0;; lam *= 0.5) {
      if (lam < 1e-6) {  // no descent: converged if at the residual's roughness
        y = base;
        Assemble(y, norm, scale);
        if (*norm <= 1e-7 * *scale) return LineSearch::kConverged;
        *why = "no descent along the Newton direction (residual " + ShowNumber(*norm / *scale) +
               " of the largest nodal force)";
        return LineSearch::kFailed;
      }
      for (int i = 0; i < nn_; ++i)
        for (int k = 0; k < 2; ++k)
          if (IsFree(2 * i + k)) y[2 * i + k] = base[2 * i + k] + lam * rhs_[i][k];
      if (Assemble(y, norm, scale) && L2() < merit0) return LineSearch::kStepped;
    }
  }

  // Commits the solved state y at (a, c): element states, work, the history.
  void Commit(double a, const std::vector<double>& y) {
    for (int e = 0; e < ne_; ++e) {
      const Trial& t = tr_[e];
      const double j0 = el_[e].lr * el_[e].lt, j1 = t.lr * t.lt;
      Vec4 tau;
      for (int k = 0; k < 4; ++k) tau[k] = 0.5 * (j0 * el_[e].s[k] + j1 * t.s[k]);
      out_.element_work += el_[e].v0 * Dot(tau, t.de);
      el_[e].s = t.s;
      el_[e].ev = t.ev;
      el_[e].lr = t.lr;
      el_[e].lt = t.lt;
      el_[e].shear = t.shear;
      el_[e].yielded = t.yielded;
      el_[e].u0 = y[2 * e];
      el_[e].u1 = y[2 * e + 2];
    }
    const double p = res_[0] / (2.0 * M_PI * a);
    const double a_prev = out_.radius.back(), p_prev = out_.pressure.back();
    // Radial work, and the axial load's, -c f_u0 on w0 (trapezoidal).
    const double axial = -0.5 * (c_ * res_[0] + prev_c_ * prev_f0_) * (y[1] - x_[1]);
    out_.work.push_back(out_.work.back() + M_PI * (p_prev * a_prev + p * a) * (a - a_prev) + axial);
    prev_c_ = c_;
    prev_f0_ = res_[0];
    for (int k = 0; k < 2 * nn_; ++k) dx_prev_[k] = y[k] - x_[k];
    x_ = y;
    out_.radius.push_back(a);
    out_.pressure.push_back(p);
  }

  const CavityExpansionSpec& spec_;
  const FoamLaw law_;
  const double a0_, aR_, b0_;
  const int ne_, nn_;        // elements, nodes
  std::vector<double> ref_;  // reference node radii [m]
  std::vector<Element> el_;
  bool shear_ = false;  // w is solved for (a wall traction)
  // Nodal displacements, node i's (u, w) at 2 i, 2 i + 1 [m], and the last committed increment.
  std::vector<double> x_, dx_prev_;
  std::vector<Trial> tr_;  // the elements at the last assembly
  std::vector<double> res_;
  std::vector<Block> lo_, di_, up_;
  std::vector<std::array<double, 2>> rhs_;
  CavityExpansionResult out_;
  double c_ = 0.0;                       // the wall's traction ratio of the current increment
  double prev_c_ = 0.0, prev_f0_ = 0.0;  // those of the last increment
};

}  // namespace

void CavityFoamUpdate(const CrushableFoamParameters& foam, const double deps[4], double omega,
                      double sigma[4], double* eps_vol_pl, double substep_strain) {
  const FoamLaw law(foam);
  Vec4 s = {sigma[0], sigma[1], sigma[2], sigma[3]};
  bool yielded = false;
  law.Update({deps[0], deps[1], deps[2], deps[3]}, omega, s, *eps_vol_pl, substep_strain, &yielded);
  for (int k = 0; k < 4; ++k) sigma[k] = s[k];
}

double WallShearRatio(double slope, double mu) {
  if (!(slope >= 0.0) || !(mu >= 0.0) || !(mu * slope < 1.0))
    Fail("wall shear ratio: need slope >= 0, mu >= 0 and mu slope < 1 (got " + ShowNumber(slope) +
         ", " + ShowNumber(mu) + ")");
  return (slope + mu) / (1.0 - mu * slope);
}

CavityExpansionResult ExpandCavity(const CrushableFoamParameters& foam,
                                   const CavityExpansionSpec& spec) {
  CheckSpec(spec);
  Slice slice(foam, spec);
  slice.Expand();
  return slice.Result();
}

}  // namespace stitchsim::oracles
