#include "calibration/damage_fit.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <random>

#include "calibration/least_squares.h"
#include "calibration/minimize_1d.h"
#include "core/base/error.h"
#include "core/base/parallel.h"

namespace stitchsim::calibration {

namespace {

constexpr double kSteps[3] = {0.05, 0.1, 0.02};  // eps_D, log10 G_f, mu (see the header)
constexpr double kChiSquare1Dof95 = 3.841;       // 95 % quantile, one degree of freedom
// The profile refits of one parameter (see DamageProfile in the header): a fifth of the steps.
constexpr double kProfileTolerance[3] = {0.01, 0.02, 0.004};
constexpr int kProfileEvaluations = 20;
constexpr int kContinuationPasses = 3;
constexpr int kLocalFitRestarts = 5;  // of LocalFit from its lowest evaluated point

// The j-th of the coarse scan's n values of a parameter: cell centres between its bounds, so
// that none sits on a bound.
double ScanValue(const FitParameter& p, int j, int n) {
  return p.lower + (j + 0.5) * (p.upper - p.lower) / n;
}

// 0.5 sum (f - data)^2 [N^2]; infinite for a failed run (no forces).
double CostAgainst(const std::vector<double>& f, const std::vector<double>& data) {
  if (f.empty()) return std::numeric_limits<double>::infinity();
  double c = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) c += 0.5 * (f[i] - data[i]) * (f[i] - data[i]);
  return c;
}

// The scan point with the lowest cost against `data` (the first when all failed).
std::size_t BestScanPoint(const std::vector<std::vector<double>>& scan_force,
                          const std::vector<double>& data) {
  std::size_t best = 0;
  for (std::size_t c = 1; c < scan_force.size(); ++c)
    if (CostAgainst(scan_force[c], data) < CostAgainst(scan_force[best], data)) best = c;
  return best;
}

// The simulation's forces by full parameter vector, each parameter set run once (a simulation is
// deterministic), safe to call from several threads; counts the runs.
class ForceMemo {
 public:
  ForceMemo(const ForceModel& model, std::size_t points) : model_(model), points_(points) {}

  std::vector<double> operator()(const std::vector<double>& p) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& [key, value] : cache_)
        if (key == p) return value;
    }
    std::vector<double> f = model_(ToSimParameters(p));
    if (f.size() != points_)
      throw Error("damage fit: the model returned " + std::to_string(f.size()) + " forces for " +
                  std::to_string(points_) + " data points");
    std::lock_guard<std::mutex> lock(mutex_);
    cache_.emplace_back(p, f);
    ++runs_;
    return f;
  }
  int runs() const { return runs_; }

 private:
  const ForceModel& model_;
  std::size_t points_;
  std::mutex mutex_;
  std::vector<std::pair<std::vector<double>, std::vector<double>>> cache_;
  std::atomic<int> runs_{0};
};

// The cost against `data` of `point` with its parameter k set to v (one simulation, memoised);
// infinite for a run that fails, whose message is kept in `error`.
std::function<double(double)> ProfileCost(ForceMemo& forces, const std::vector<double>& data,
                                          const std::vector<double>& point, int k,
                                          std::string& error) {
  return [&forces, &data, point, k, &error](double v) {
    std::vector<double> p = point;
    p[k] = v;
    try {
      return CostAgainst(forces(p), data);
    } catch (const Error& e) {
      error = e.what();
      return std::numeric_limits<double>::infinity();
    }
  };
}

// A profile refit of one parameter: the cost at each candidate value (inside the bounds), then
// Brent's method from the best between its neighbouring candidates (the bounds beyond the
// outermost), so the search stays in the best candidate's basin and ends at a point no worse
// than every candidate. `evaluations` counts the candidates and Brent's calls (its first, the
// best candidate, memoised, once).
IntervalMinimum SearchFromCandidates(const std::function<double(double)>& cost,
                                     const FitParameter& p, std::vector<double> candidates, int k) {
  for (double& v : candidates) v = std::min(std::max(v, p.lower), p.upper);
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::size_t b = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (const double c = cost(candidates[i]); c < best) b = i, best = c;
  const double lo = b > 0 ? candidates[b - 1] : p.lower;
  const double hi = b + 1 < candidates.size() ? candidates[b + 1] : p.upper;
  IntervalMinimum m =
      MinimizeOnInterval(cost, lo, hi, candidates[b], kProfileTolerance[k], kProfileEvaluations);
  m.evaluations += static_cast<int>(candidates.size()) - 1;
  return m;
}

// The note of a profile refit (`held` at v, `refitted` searched) whose search ran out of runs.
std::string UnconvergedNote(const FitParameter& held, double v, const FitParameter& refitted,
                            int simulations, const IntervalMinimum& m) {
  return held.name + " = " + ShowNumber(v) + ": the refit of " + refitted.name + " stopped after " +
         std::to_string(simulations) + " simulations with its minimum located to " +
         ShowNumber(m.width) + " only: the cost is an upper bound";
}

// Levenberg-Marquardt from params' start values against the curve `data` (the Ceres settings of
// the damage fit: central differences with kSteps, loose tolerances for the noisy residual).
FitResult LocalFit(ForceMemo& forces, const std::vector<double>& data,
                   const std::vector<FitParameter>& params, int threads, bool covariance,
                   const std::string& what, std::function<void(int, double)> progress) {
  LeastSquaresProblem lp;
  lp.what = what;
  lp.num_residuals = static_cast<int>(data.size());
  lp.residual = [&](const std::vector<double>& p, std::vector<double>& r) {
    const std::vector<double> f = forces(p);
    r.resize(data.size());
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = f[i] - data[i];
  };
  lp.fd_step.assign(kSteps, kSteps + 3);
  lp.threads = threads;
  lp.max_iterations = 25;
  // Stop when a trial point's cost differs from the current one's by less than
  // kDamageFitFunctionTolerance of it (Ceres tests every trial point, accepted or not) or the
  // step is below 1e-3 of the parameters. See the header for why 5 %.
  lp.function_tolerance = kDamageFitFunctionTolerance;
  lp.parameter_tolerance = 1e-3;
  lp.covariance = covariance;
  lp.progress = std::move(progress);
  // Every point the fit evaluates (the Jacobian's difference points and the line search's
  // trials included), for the restart below.
  std::mutex mutex;
  CostPoint best{{}, std::numeric_limits<double>::infinity()};
  const auto residual = lp.residual;
  lp.residual = [&](const std::vector<double>& p, std::vector<double>& r) {
    residual(p, r);
    double c = 0.0;
    for (double v : r) c += 0.5 * v * v;
    std::lock_guard<std::mutex> lock(mutex);
    if (c < best.cost) best = {p, c};
  };
  // Restart from the lowest point evaluated while it costs less than the fit's end by more than
  // the function tolerance (at most kLocalFitRestarts times). Why: with bounds Ceres searches
  // along each step (projected line search), and from a trial far up a wall the quadratic
  // interpolation cuts the step by up to 1e-3 at once; the tiny step then meets the parameter or
  // the function tolerance and Ceres reports convergence where it started (the gf316 curve at
  // noise seed 6: start 71.8 N^2, one of its difference points 27.7, the full step 10,533, the
  // cut step 71.4: "converged" after 0 iterations).
  std::vector<FitParameter> q = params;
  FitResult r = SolveLeastSquares(lp, q);
  for (int restart = 0; restart < kLocalFitRestarts; ++restart) {
    if (!(best.cost < r.cost * (1.0 - kDamageFitFunctionTolerance))) break;
    for (int k : r.free) q[k].start = best.p[k];
    FitResult again = SolveLeastSquares(lp, q);
    again.restarts = r.restarts + 1;
    again.iterations += r.iterations;
    again.evaluations += r.evaluations;
    again.jacobians += r.jacobians;
    again.successful_steps += r.successful_steps;
    again.unsuccessful_steps += r.unsuccessful_steps;
    again.line_search_steps += r.line_search_steps;
    again.wall_s += r.wall_s;
    r = std::move(again);
  }
  for (int k : r.free) r.parameters[k].start = params[k].start;  // the caller's start
  return r;
}

}  // namespace

std::vector<FitParameter> DefaultDamageParameters(const NeedleSimParameters& scene) {
  auto p = [](const char* name, double start, double lo, double hi, bool held) {
    FitParameter q;
    q.name = name;
    q.start = start;
    q.lower = lo;
    q.upper = hi;
    q.held = held;
    return q;
  };
  return {p("eps_D", scene.initiation_strain, 0.3, 2.5, false),
          p("log10_G_f_J_m2", std::log10(scene.fracture_energy), -1.0, 3.0, false),
          p("mu", scene.friction, 0.0, 1.0, true)};
}

NeedleSimParameters ToSimParameters(const std::vector<double>& p) {
  NeedleSimParameters s;
  s.initiation_strain = p[0];
  s.fracture_energy = std::pow(10.0, p[1]);
  s.friction = p[2];
  return s;
}

DamageFitResult FitDamage(const NeedleSimulation& sim, const ForceCurve& data,
                          const DamageFitOptions& options) {
  if (sim.sample_d() != data.displacement)
    throw Error("damage fit: the simulation must sample the data's displacements");
  return FitDamage([&sim](const NeedleSimParameters& p) { return sim.Run(p).force; }, data,
                   options);
}

namespace {

// What the stages of FitDamage share: the inputs, the memoised simulations, the parameters (the
// start moved to the best scan point), the scan's forces, the fitted vector and the result.
struct FitState {
  FitState(const ForceModel& model, const ForceCurve& data, const DamageFitOptions& options,
           std::vector<FitParameter> params, std::vector<int> free)
      : data(data),
        options(options),
        forces(model, data.force.size()),
        params(std::move(params)),
        free(std::move(free)) {}

  // A progress line, one at a time from several threads.
  void Say(const std::string& s) {
    if (!options.progress) return;
    std::lock_guard<std::mutex> lock(log_mutex);
    options.progress(s);
  }

  const ForceCurve& data;
  const DamageFitOptions& options;
  std::mutex log_mutex;
  ForceMemo forces;
  std::vector<FitParameter> params;
  std::vector<int> free;
  std::vector<double> start;                    // the caller's start values
  std::array<int, 3> ns{};                      // scan values per parameter
  std::vector<std::vector<double>> scan_force;  // per scan point; empty: the run failed
  std::vector<double> x;                        // the fitted parameters
  int nsl = 0;                                  // slice points
  DamageFitResult out;
};

// The options' parameters, checked with the bootstrap's replicate count.
std::vector<FitParameter> CheckedParameters(const DamageFitOptions& options) {
  std::vector<FitParameter> params = options.parameters;
  if (params.size() != 3)
    throw Error("damage fit: 3 parameters (eps_D, log10_G_f_J_m2, mu) expected");
  CheckParameters(params);
  if (options.bootstrap < 0 || options.bootstrap == 1)
    throw Error("damage fit: bootstrap replicates " + std::to_string(options.bootstrap) +
                "; allowed: 0 (none) or >= 2 (a standard deviation needs two)");
  return params;
}

// The indices of the parameters not held (at least one).
std::vector<int> FreeParameters(const std::vector<FitParameter>& params) {
  std::vector<int> free;
  for (int k = 0; k < 3; ++k)
    if (!params[k].held) free.push_back(k);
  if (free.empty()) throw Error("damage fit: every parameter is held; nothing to fit");
  return free;
}

// (1) Coarse scan: scan_points values per free parameter, inside the bounds (cell centres,
// so that no scan point sits on a bound), plus the start. The forces are kept: the bootstrap
// recomputes the scan's costs against its curves. The fit starts from the best.
void Scan(FitState& st) {
  DamageFitResult& out = st.out;
  const std::vector<int>& free = st.free;
  std::array<int, 3>& ns = st.ns;
  for (int k = 0; k < 3; ++k) ns[k] = std::max(1, st.options.scan_points[k]);
  int combos = 1;
  for (int k : free) combos *= ns[k];
  out.scan.resize(combos + 1);
  for (int c = 0; c < combos; ++c) {
    std::vector<double> p = st.start;
    int rest = c;
    for (int k : free) {
      const int j = rest % ns[k];
      rest /= ns[k];
      p[k] = ScanValue(st.params[k], j, ns[k]);
    }
    out.scan[c].p = p;
  }
  out.scan[combos].p = st.start;
  std::vector<std::vector<double>>& scan_force = st.scan_force;
  scan_force.resize(out.scan.size());  // empty: the run failed
  st.Say("scan: " + std::to_string(combos + 1) + " simulations");
  ParallelFor(combos + 1, st.options.threads, [&](int c) {
    try {
      scan_force[c] = st.forces(out.scan[c].p);
    } catch (const Error& e) {
      st.Say(std::string("scan point failed: ") + e.what());
    }
    out.scan[c].cost = CostAgainst(scan_force[c], st.data.force);
    char b[160];
    std::snprintf(b, sizeof b, "  scan %d/%d: eps_D %.3f, G_f %.3g J/m^2, mu %.3f: cost %.4g N^2",
                  c + 1, combos + 1, out.scan[c].p[0], std::pow(10.0, out.scan[c].p[1]),
                  out.scan[c].p[2], out.scan[c].cost);
    st.Say(b);
  });
  const std::size_t best = BestScanPoint(scan_force, st.data.force);
  if (!std::isfinite(out.scan[best].cost))
    throw Error("damage fit: every scan simulation failed (see the messages above)");
  for (int k : free) st.params[k].start = out.scan[best].p[k];
}

// (2) The local fit from the best scan point.
void Fit(FitState& st) {
  st.out.fit =
      LocalFit(st.forces, st.data.force, st.params, st.options.threads,
               /*covariance=*/true, "damage fit to " + st.data.source, [&st](int n, double cost) {
                 char b[96];
                 std::snprintf(b, sizeof b, "  fit: simulation %d, cost %.5g N^2", n, cost);
                 st.Say(b);
               });
  st.x.resize(3);
  for (int k = 0; k < 3; ++k) st.x[k] = st.out.fit.parameters[k].value;
}

// (3) Slices, (4) the noise probe, and the fitted curve: all independent runs.
void SlicesAndNoiseProbe(FitState& st) {
  DamageFitResult& out = st.out;
  const std::vector<double>& x = st.x;
  const std::vector<FitParameter>& params = st.params;
  const int nsl = st.nsl = std::max(3, st.options.slice_points);
  std::vector<std::vector<double>> runs;
  for (int k : st.free)
    for (int j = 0; j < nsl; ++j) {
      std::vector<double> p = x;
      p[k] = params[k].lower + j * (params[k].upper - params[k].lower) / (nsl - 1);
      runs.push_back(p);
    }
  const int k0 = st.free.front();
  for (double s : {1e-3, -1e-3, 1.0, -1.0}) {
    std::vector<double> p = x;
    p[k0] += s * kSteps[k0];
    runs.push_back(p);
  }
  runs.push_back(x);
  std::vector<std::vector<double>> f(runs.size());
  st.Say("slices and noise probe: " + std::to_string(runs.size()) + " simulations");
  ParallelFor(static_cast<int>(runs.size()), st.options.threads, [&](int j) {
    try {
      f[j] = st.forces(runs[j]);
    } catch (const Error& e) {
      st.Say(std::string("slice point failed: ") + e.what());
    }
  });
  std::size_t j = 0;
  for (std::size_t q = 0; q < st.free.size(); ++q) {
    std::vector<CostPoint> slice;
    for (int i = 0; i < nsl; ++i, ++j) slice.push_back({runs[j], CostAgainst(f[j], st.data.force)});
    out.slices.push_back(slice);
  }
  auto rms_diff = [&](std::size_t a, std::size_t b) {
    if (f[a].empty() || f[b].empty()) return std::nan("");
    double s = 0.0;
    for (std::size_t i = 0; i < f[a].size(); ++i) s += std::pow(f[a][i] - f[b][i], 2);
    return std::sqrt(s / f[a].size());
  };
  out.noise_rms = rms_diff(j, j + 1);
  out.step_change_rms = rms_diff(j + 2, j + 3);
  if (f[j + 4].empty()) throw Error("damage fit: the run at the fitted parameters failed");
  out.fitted_force = f[j + 4];
}

// The simulations and the wall time of (1)-(4), in the result and in its fit.
void CountFitRuns(FitState& st, std::chrono::steady_clock::time_point t0) {
  DamageFitResult& out = st.out;
  out.simulations = st.forces.runs();
  out.fit.evaluations = out.simulations;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.fit.wall_s = out.wall_s;
}

// The bootstrap's refits, one per curve F_sim(fit) + noise: their parameter vectors (those
// converged) and failure messages, in replicate order.
void BootstrapRefits(FitState& st, DamageBootstrap& b) {
  const DamageFitResult& out = st.out;
  std::mt19937_64 rng(st.options.bootstrap_seed);
  std::normal_distribution<double> noise(0.0, b.noise_sd);
  std::vector<std::vector<double>> curves(b.requested, out.fitted_force);
  for (std::vector<double>& c : curves)
    for (double& v : c) v += noise(rng);
  std::vector<std::vector<double>> values(b.requested);
  std::vector<std::string> failed(b.requested);
  st.Say("bootstrap: " + std::to_string(b.requested) + " refits to curves F_sim(fit) + noise of " +
         ShowNumber(b.noise_sd) + " N (seed " + std::to_string(b.seed) + ")");
  ParallelFor(b.requested, st.options.threads, [&](int i) {
    try {
      std::vector<FitParameter> q = st.options.parameters;
      const std::size_t s = BestScanPoint(st.scan_force, curves[i]);
      for (int k : st.free) q[k].start = out.scan[s].p[k];
      const FitResult r = LocalFit(st.forces, curves[i], q, 1, /*covariance=*/false,
                                   "bootstrap refit " + std::to_string(i + 1), {});
      for (const FitParameter& p : r.parameters) values[i].push_back(p.value);
      char m[160];
      std::snprintf(m, sizeof m,
                    "  bootstrap %d/%d: eps_D %.4f, log10 G_f %.3f, mu %.3f, cost %.4g N^2", i + 1,
                    b.requested, values[i][0], values[i][1], values[i][2], r.cost);
      st.Say(m);
    } catch (const Error& e) {
      failed[i] = "refit " + std::to_string(i + 1) + ": " + e.what();
      st.Say("  bootstrap " + failed[i]);
    }
  });
  for (int i = 0; i < b.requested; ++i) {
    if (!values[i].empty()) b.values.push_back(values[i]);
    if (!failed[i].empty()) b.failures.push_back(failed[i]);
  }
}

// The bootstrap's mean, range, standard and rms errors and correlation per free parameter, from
// its refits' values and the fitted vector x.
void BootstrapStatistics(DamageBootstrap& b, const std::vector<int>& free,
                         const std::vector<double>& x) {
  const int nb = static_cast<int>(b.values.size());
  const int p = static_cast<int>(free.size());
  b.mean.assign(p, 0.0);
  b.std_error.assign(p, std::nan(""));
  b.rms_error.assign(p, std::nan(""));
  b.min.assign(p, std::numeric_limits<double>::infinity());
  b.max.assign(p, -std::numeric_limits<double>::infinity());
  b.correlation.assign(p, std::vector<double>(p, std::nan("")));
  for (int a = 0; a < p; ++a)
    for (const std::vector<double>& v : b.values) {
      b.mean[a] += v[free[a]] / nb;
      b.min[a] = std::min(b.min[a], v[free[a]]);
      b.max[a] = std::max(b.max[a], v[free[a]]);
    }
  if (nb >= 2) {
    std::vector<std::vector<double>> cov(p, std::vector<double>(p, 0.0));
    for (int a = 0; a < p; ++a)
      for (int c = 0; c < p; ++c)
        for (const std::vector<double>& v : b.values)
          cov[a][c] += (v[free[a]] - b.mean[a]) * (v[free[c]] - b.mean[c]) / (nb - 1);
    for (int a = 0; a < p; ++a) b.std_error[a] = std::sqrt(cov[a][a]);
    for (int a = 0; a < p; ++a) {
      double s = 0.0;
      for (const std::vector<double>& v : b.values) s += std::pow(v[free[a]] - x[free[a]], 2) / nb;
      b.rms_error[a] = std::sqrt(s);
    }
    for (int a = 0; a < p; ++a)
      for (int c = 0; c < p; ++c)
        b.correlation[a][c] = cov[a][c] / std::sqrt(cov[a][a] * cov[c][c]);
  }
}

// (5) The parametric bootstrap (see the header).
void Bootstrap(FitState& st) {
  const auto tb = std::chrono::steady_clock::now();
  DamageBootstrap& b = st.out.bootstrap;
  b.requested = st.options.bootstrap;
  b.seed = st.options.bootstrap_seed;
  b.noise_sd = st.out.fit.sigma;
  BootstrapRefits(st, b);
  BootstrapStatistics(b, st.free, st.x);
  b.simulations = st.forces.runs() - st.out.simulations;
  b.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tb).count();
}

// The profile refits: (free index, grid index) of each, and per refit its failure message, its
// note (stopped unconverged) and its simulations.
struct ProfileJobs {
  std::vector<std::pair<int, int>> jobs;
  std::vector<std::string> failed, notes;
  std::vector<int> refits;
};

// The profiles' threshold and grids (the slices), and the refits they need (none with one free
// parameter: then the slice is the profile).
ProfileJobs ProfileGrid(FitState& st) {
  DamageFitResult& out = st.out;
  const double n = static_cast<double>(st.data.force.size());
  out.profile_threshold = 0.5 * n * out.noise_rms * out.noise_rms +
                          0.5 * kChiSquare1Dof95 * out.fit.sigma * out.fit.sigma;
  out.profiles.resize(st.free.size());
  ProfileJobs w;
  std::vector<std::pair<int, int>>& jobs = w.jobs;  // (free index, grid index)
  for (std::size_t q = 0; q < st.free.size(); ++q) {
    DamageProfile& pr = out.profiles[q];
    pr.parameter = st.free[q];
    pr.points = out.slices[q];  // the grid; with one free parameter the slice is the profile
    if (st.free.size() > 1)
      for (int i = 0; i < st.nsl; ++i) jobs.emplace_back(static_cast<int>(q), i);
  }
  w.failed.resize(jobs.size());
  w.notes.resize(jobs.size());
  w.refits.assign(jobs.size(), 0);
  return w;
}

// The profile refit j: its grid point with the held parameter at the grid value and the others
// refitted.
void RefitProfilePoint(FitState& st, ProfileJobs& w, int j) {
  const std::vector<int>& free = st.free;
  const std::vector<FitParameter>& params = st.params;
  const std::vector<double>& x = st.x;
  const auto [q, i] = w.jobs[j];
  CostPoint& c = st.out.profiles[q].points[i];
  std::vector<FitParameter> held = params;
  for (int k = 0; k < 3; ++k) held[k].start = x[k];
  held[free[q]].held = true;
  held[free[q]].start = c.p[free[q]];
  const std::string at = held[free[q]].name + " = " + ShowNumber(c.p[free[q]]) + ": ";
  std::vector<int> others;
  for (int k : free)
    if (k != free[q]) others.push_back(k);
  if (others.size() == 1) {
    // The best of the other parameter's fitted value and its scan values, then Brent's
    // method between that candidate's neighbours (see DamageProfile in the header).
    const int k = others.front();
    std::string run_error;
    auto cost = ProfileCost(st.forces, st.data.force, c.p, k, run_error);
    std::vector<double> candidates = {x[k]};
    for (int s = 0; s < st.ns[k]; ++s) candidates.push_back(ScanValue(params[k], s, st.ns[k]));
    const IntervalMinimum m = SearchFromCandidates(cost, params[k], candidates, k);
    c.p[k] = m.x;
    c.cost = m.value;
    w.refits[j] = m.evaluations;
    if (!std::isfinite(m.value))
      w.failed[j] = at + "every run of the refit failed (last: " + run_error + ")";
    else if (!m.converged)
      w.notes[j] = UnconvergedNote(params[free[q]], c.p[free[q]], params[k], m.evaluations, m);
  } else {
    try {
      const FitResult r =
          LocalFit(st.forces, st.data.force, held, 1, /*covariance=*/false, "profile refit", {});
      for (int k = 0; k < 3; ++k) c.p[k] = r.parameters[k].value;
      c.cost = r.cost;
      w.refits[j] = r.evaluations;
    } catch (const Error& e) {
      c.cost = std::numeric_limits<double>::infinity();
      w.failed[j] = at + e.what();
    }
  }
  char m[160];
  std::snprintf(m, sizeof m, "  profile %s = %.4g: cost %.4g N^2 (%d evaluations)",
                held[free[q]].name.c_str(), c.p[free[q]], c.cost, w.refits[j]);
  st.Say(m);
}

// One continuation step of the profile refit j against the known points: whether it lowered
// the point.
bool ContinueProfilePoint(FitState& st, ProfileJobs& w,
                          const std::vector<std::vector<double>>& known, int j, int pass) {
  const std::vector<FitParameter>& params = st.params;
  const auto [q, i] = w.jobs[j];
  CostPoint& c = st.out.profiles[q].points[i];
  const int h = st.free[q], k = st.free[1 - q];
  const double v = c.p[h];
  const std::vector<double>*below = nullptr, *above = nullptr;
  for (const std::vector<double>& p : known) {
    if (p == c.p) continue;  // the point itself
    if (p[h] <= v && (!below || p[h] > (*below)[h])) below = &p;
    if (p[h] >= v && (!above || p[h] < (*above)[h])) above = &p;
  }
  std::string run_error;
  auto cost = ProfileCost(st.forces, st.data.force, c.p, k, run_error);
  // A candidate counts when it costs less by more than the fit's function tolerance: the
  // deletion jitter scatters costs by several per cent (kDamageFitFunctionTolerance), and a
  // smaller gain is not worth another search.
  double best = c.p[k], best_cost = c.cost * (1.0 - kDamageFitFunctionTolerance);
  for (const std::vector<double>* p : {below, above}) {
    if (!p || (*p)[k] == c.p[k]) continue;
    ++w.refits[j];
    if (const double cv = cost((*p)[k]); cv < best_cost) best = (*p)[k], best_cost = cv;
  }
  if (best == c.p[k]) return false;
  const double step = (params[k].upper - params[k].lower) / st.ns[k];  // the scan's spacing
  const IntervalMinimum m = MinimizeOnInterval(cost, std::max(params[k].lower, best - step),
                                               std::min(params[k].upper, best + step), best,
                                               kProfileTolerance[k], kProfileEvaluations);
  w.refits[j] += m.evaluations - 1;
  c.p[k] = m.x;
  c.cost = m.value;
  w.failed[j].clear();
  w.notes[j].clear();
  if (!m.converged) w.notes[j] = UnconvergedNote(params[h], v, params[k], w.refits[j], m);
  char b[160];
  std::snprintf(b, sizeof b, "  profile %s = %.4g: cost %.4g N^2 (continuation pass %d)",
                params[h].name.c_str(), v, c.cost, pass + 1);
  st.Say(b);
  return true;
}

// A continuation pass (see DamageProfile in the header): each refit also tries the other
// parameter's values at the known points (the fit, the bootstrap's refits, every profile point)
// nearest to it along the held parameter, one on each side, and searches again from one that
// costs less. The number of points it lowered.
int ContinuationPass(FitState& st, ProfileJobs& w, int pass) {
  std::vector<std::vector<double>> known = {st.x};
  for (const std::vector<double>& v : st.out.bootstrap.values) known.push_back(v);
  for (const DamageProfile& pr : st.out.profiles)
    for (const CostPoint& c : pr.points)
      if (std::isfinite(c.cost)) known.push_back(c.p);
  std::vector<int> improved(w.jobs.size(), 0);
  ParallelFor(static_cast<int>(w.jobs.size()), st.options.threads, [&](int j) {
    if (ContinueProfilePoint(st, w, known, j, pass)) improved[j] = 1;
  });
  return static_cast<int>(std::count(improved.begin(), improved.end(), 1));
}

// The lowest profile point, whether it shows the fit a local minimum, and per profile the range
// of grid values within the threshold and its bracket.
void ProfileRanges(FitState& st) {
  DamageFitResult& out = st.out;
  const std::vector<double>& x = st.x;
  out.profile_best = {x, out.fit.cost};
  for (const DamageProfile& pr : out.profiles)
    for (const CostPoint& c : pr.points)
      if (c.cost < out.profile_best.cost) out.profile_best = c;
  const double lowest = out.profile_best.cost;
  out.profile_lowest = lowest;
  out.fit_is_local = lowest < out.fit.cost - out.profile_threshold;
  for (DamageProfile& pr : out.profiles) {
    // The values the data cannot tell apart: the grid values within the threshold, and the
    // fitted value when the fit is; the bracket reaches to the grid values beyond them.
    const int k = pr.parameter;
    const double limit = lowest + out.profile_threshold;
    pr.lo = std::numeric_limits<double>::infinity();
    pr.hi = -pr.lo;
    if (out.fit.cost <= limit) pr.lo = pr.hi = x[k];
    for (const CostPoint& c : pr.points)
      if (c.cost <= limit) {
        pr.lo = std::min(pr.lo, c.p[k]);
        pr.hi = std::max(pr.hi, c.p[k]);
      }
    pr.bracket_lo = st.params[k].lower;
    pr.bracket_hi = st.params[k].upper;
    for (const CostPoint& c : pr.points) {
      if (c.p[k] < pr.lo) pr.bracket_lo = std::max(pr.bracket_lo, c.p[k]);
      if (c.p[k] > pr.hi) pr.bracket_hi = std::min(pr.bracket_hi, c.p[k]);
    }
    pr.at_lower = pr.lo <= st.params[k].lower;
    pr.at_upper = pr.hi >= st.params[k].upper;
  }
}

// (6) Profiles (see DamageProfile in the header): the refits at the grid values, continuation
// (repeated while a pass improves a point; two free parameters only), the ranges.
void Profiles(FitState& st) {
  DamageFitResult& out = st.out;
  const auto tp = std::chrono::steady_clock::now();
  const int runs_before = st.forces.runs();
  if (!std::isfinite(out.noise_rms))
    throw Error("damage fit: the profiles need the noise probe, whose runs failed");
  ProfileJobs w = ProfileGrid(st);
  st.Say("profiles: " + std::to_string(w.jobs.size()) + " refits with one parameter held");
  ParallelFor(static_cast<int>(w.jobs.size()), st.options.threads,
              [&](int j) { RefitProfilePoint(st, w, j); });
  for (int pass = 0; pass < kContinuationPasses && st.free.size() == 2; ++pass) {
    ++out.profile_passes;
    const int n_improved = ContinuationPass(st, w, pass);
    out.profile_continued += n_improved;
    if (n_improved == 0) break;
  }
  for (std::size_t j = 0; j < w.jobs.size(); ++j) {
    if (!w.failed[j].empty()) out.profiles[w.jobs[j].first].failures.push_back(w.failed[j]);
    if (!w.notes[j].empty()) out.profiles[w.jobs[j].first].notes.push_back(w.notes[j]);
  }
  ProfileRanges(st);
  out.profile_simulations = st.forces.runs() - runs_before;
  out.profile_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tp).count();
}

}  // namespace

DamageFitResult FitDamage(const ForceModel& model, const ForceCurve& data,
                          const DamageFitOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<FitParameter> params = CheckedParameters(options);
  std::vector<int> free = FreeParameters(params);
  FitState st(model, data, options, std::move(params), std::move(free));
  st.start.resize(3);
  for (int k = 0; k < 3; ++k) st.start[k] = st.params[k].start;
  Scan(st);
  Fit(st);
  SlicesAndNoiseProbe(st);
  CountFitRuns(st, t0);
  if (options.bootstrap >= 2) Bootstrap(st);
  if (options.profile) Profiles(st);
  return std::move(st.out);
}

}  // namespace stitchsim::calibration
