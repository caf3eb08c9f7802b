#include "verification/signal/frequency.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_real.h>
#include <gsl/gsl_min.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/base/error.h"

namespace stitchsim {

namespace {

struct FitData {
  const std::vector<double>* t;
  const std::vector<double>* y;
};

// Residual sum of squares of the best a cos + b sin + c for frequency f.
double Residual(double f, const FitData& d, double* amplitude) {
  const std::vector<double>& t = *d.t;
  const std::vector<double>& y = *d.y;
  const double w = 2.0 * M_PI * f;
  const double t0 = t.front();
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Eigen::Vector3d phi(std::cos(w * (t[i] - t0)), std::sin(w * (t[i] - t0)), 1.0);
    A += phi * phi.transpose();
    b += phi * y[i];
  }
  const Eigen::Vector3d x = A.ldlt().solve(b);
  double r = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double m = x(0) * std::cos(w * (t[i] - t0)) + x(1) * std::sin(w * (t[i] - t0)) + x(2);
    r += (y[i] - m) * (y[i] - m);
  }
  if (amplitude) *amplitude = std::hypot(x(0), x(1));
  return r;
}

double GslResidual(double f, void* p) { return Residual(f, *static_cast<FitData*>(p), nullptr); }

// Gauss-Newton on (a, b, c, omega) of y ~ a cos(omega tau) + b sin(omega tau) + c, tau = t - t0,
// from the frequency f, each step a column-pivoted Householder QR of the scaled Jacobian (no
// normal equations). Returns the refined frequency; unchanged if no step lowers the residual.
// Brent's minimisation of the residual over f alone finds its minimum only to about
// sqrt(machine epsilon) relative (the residual is flat to second order there: measured 5e-9
// on a pure sampled cosine); the Gauss-Newton step solves for the zero of its gradient instead.
double GaussNewtonFrequency(double f, const FitData& d) {
  const std::vector<double>& t = *d.t;
  const std::vector<double>& y = *d.y;
  const Eigen::Index n = static_cast<Eigen::Index>(t.size());
  const double t0 = t.front(), span = t.back() - t0;
  double w = 2.0 * M_PI * f;
  double rss = Residual(f, d, nullptr);
  Eigen::MatrixXd J(n, 4);
  Eigen::VectorXd r(n);
  for (int it = 0; it < 8; ++it) {
    // The linear coefficients at this omega (as Residual), then the joint step.
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const double tau = t[i] - t0;
      const Eigen::Vector3d phi(std::cos(w * tau), std::sin(w * tau), 1.0);
      A += phi * phi.transpose();
      b += phi * y[i];
    }
    const Eigen::Vector3d x = A.ldlt().solve(b);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double tau = t[i] - t0, c = std::cos(w * tau), s = std::sin(w * tau);
      J(i, 0) = c;
      J(i, 1) = s;
      J(i, 2) = 1.0;
      J(i, 3) = (tau / span) * (-x(0) * s + x(1) * c);  // d/d(omega span)
      r(i) = y[i] - (x(0) * c + x(1) * s + x(2));
    }
    const Eigen::VectorXd step = J.colPivHouseholderQr().solve(r);
    const double w_new = w + step(3) / span;
    const double rss_new = Residual(w_new / (2.0 * M_PI), d, nullptr);
    if (!(rss_new < rss) || !std::isfinite(w_new)) break;
    const bool converged = std::abs(w_new - w) <= 1e-15 * std::abs(w);
    w = w_new;
    rss = rss_new;
    if (converged) break;
  }
  return w / (2.0 * M_PI);
}

}  // namespace

FrequencyEstimate DominantFrequency(const std::vector<double>& t, const std::vector<double>& y) {
  const std::size_t n = t.size();
  if (n < 16 || y.size() != n) throw Error("frequency estimate needs >= 16 samples of (t, y)");
  for (std::size_t i = 1; i < n; ++i)
    if (!(t[i] > t[i - 1])) throw Error("frequency estimate: sample times must increase");
  const double h = (t.back() - t.front()) / static_cast<double>(n - 1);

  // Hann-windowed FFT of the mean-free signal.
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(n);
  std::vector<double> data(n);
  for (std::size_t i = 0; i < n; ++i)
    data[i] = (y[i] - mean) * 0.5 * (1.0 - std::cos(2.0 * M_PI * i / static_cast<double>(n - 1)));
  gsl_fft_real_wavetable* table = gsl_fft_real_wavetable_alloc(n);
  gsl_fft_real_workspace* work = gsl_fft_real_workspace_alloc(n);
  const int status = gsl_fft_real_transform(data.data(), 1, n, table, work);
  gsl_fft_real_workspace_free(work);
  gsl_fft_real_wavetable_free(table);
  if (status != GSL_SUCCESS) throw Error("GSL FFT failed");
  // Half-complex layout: data[0] = DC, then (re, im) pairs for k = 1 .. (n-1)/2.
  const std::size_t kmax = (n - 1) / 2;
  std::vector<double> mag(kmax + 1, 0.0);
  for (std::size_t k = 1; k <= kmax; ++k) mag[k] = std::hypot(data[2 * k - 1], data[2 * k]);
  std::size_t kp = 1;
  for (std::size_t k = 2; k <= kmax; ++k)
    if (mag[k] > mag[kp]) kp = k;
  double delta = 0.0;
  if (kp > 1 && kp < kmax) {
    const double a = std::log(mag[kp - 1] + 1e-300), b = std::log(mag[kp] + 1e-300),
                 c = std::log(mag[kp + 1] + 1e-300);
    const double den = a - 2.0 * b + c;
    if (den < 0.0) delta = 0.5 * (a - c) / den;
  }
  const double df = 1.0 / (static_cast<double>(n) * h);
  FrequencyEstimate est;
  est.fft_peak = (static_cast<double>(kp) + delta) * df;

  // Least-squares refinement within one bin of the peak.
  FitData fd{&t, &y};
  gsl_function fn{&GslResidual, &fd};
  double lo = std::max(est.fft_peak - df, 0.5 * est.fft_peak), hi = est.fft_peak + df;
  double mid = est.fft_peak;
  const double r_lo = GslResidual(lo, &fd), r_hi = GslResidual(hi, &fd);
  double r_mid = GslResidual(mid, &fd);
  // Brent needs f(mid) below both ends; step towards the lower end if it is not.
  for (int k = 0; k < 20 && !(r_mid < r_lo && r_mid < r_hi); ++k) {
    mid = r_lo < r_hi ? 0.5 * (lo + mid) : 0.5 * (mid + hi);
    r_mid = GslResidual(mid, &fd);
  }
  est.fit = mid;
  if (r_mid < r_lo && r_mid < r_hi) {
    gsl_set_error_handler_off();
    gsl_min_fminimizer* m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    gsl_min_fminimizer_set_with_values(m, &fn, mid, r_mid, lo, r_lo, hi, r_hi);
    for (int it = 0; it < 200; ++it) {
      if (gsl_min_fminimizer_iterate(m) != GSL_SUCCESS) break;
      const double a = gsl_min_fminimizer_x_lower(m), b = gsl_min_fminimizer_x_upper(m);
      if (gsl_min_test_interval(a, b, 0.0, 1e-13) == GSL_SUCCESS) break;
    }
    est.fit = gsl_min_fminimizer_x_minimum(m);
    gsl_min_fminimizer_free(m);
  }
  est.fit = GaussNewtonFrequency(est.fit, fd);
  const double rss = Residual(est.fit, fd, &est.amplitude);
  est.rms_residual = std::sqrt(rss / static_cast<double>(n));
  est.samples = static_cast<int>(n);
  est.span = t.back() - t.front();
  return est;
}

double FitRelativeError(const FrequencyEstimate& e) {
  if (!(e.amplitude > 0.0) || e.samples < 1 || !(e.span > 0.0) || !(e.fit > 0.0)) return NAN;
  return std::sqrt(6.0) / M_PI * (e.rms_residual / e.amplitude) / (e.fit * e.span);
}

}  // namespace stitchsim
