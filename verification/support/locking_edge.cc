#include "verification/support/locking_edge.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/solver/explicit_solver.h"
#include "verification/oracles/polygon_wrap.h"
#include "verification/support/common.h"

namespace stitchsim::cases::locking {

scenes::DieSetup EdgeDie(double a, double edge_radius, ContactSpec::Variant variant, double speed) {
  scenes::DieSetup d;
  d.mu = kMu;
  d.die_radius = edge_radius;
  d.element_length = a;
  d.variant = variant;
  d.feed_tension = kFeedTension;
  d.pull_distance = kPasses * a;
  d.constant_speed = true;
  d.pull_time = d.pull_distance / speed;
  d.lead_out = 2e-3;
  const double wrap = (edge_radius + d.fibre_radius) * d.alpha;
  d.elements = static_cast<int>(std::ceil((2.0 * d.lead_out + d.pull_distance + wrap) / a));
  return d;
}

double FeedDashpotCoefficient(const scenes::DieSetup& d) {
  const double area = M_PI * d.fibre_radius * d.fibre_radius;
  return 0.5 * kRho * std::sqrt(kE / kRho) * area;
}

double FeedDashpot::AddForces(double t, Model& m) {
  const double v = m.nodes.v[0][node_];
  m.nodes.f[0][node_] -= c_ * v;
  if (last_t_ >= 0.0) viscous_ += c_ * v * v * (t - last_t_);
  last_t_ = t;
  return 0.0;
}

EdgeRun RunExplicitEdge(double a, double edge_radius, ContactSpec::Variant variant, double speed,
                        bool dashpot) {
  const scenes::DieSetup d = EdgeDie(a, edge_radius, variant, speed);
  scenes::DieGeometry g;
  SceneSpec s = scenes::DieScene(d, &g);
  s.solver.output_interval = 1e-300;  // every step
  PreparedRun run = PrepareRun(s);
  Model& m = run.model;
  const int feed = m.NodeSet("yarn.start")[0];
  if (dashpot)
    m.contributors.push_back(std::make_unique<FeedDashpot>(feed, FeedDashpotCoefficient(d)));
  ExplicitSolver solver(m, run.settings);
  std::vector<double> time, t_out, v_feed;
  double t_in = 0.0;
  solver.AddObserver([&](const StepInfo& i) {
    if (i.time < 0.25 * d.pull_time) return;
    const std::vector<double> N = m.trusses[0].AxialForces(m.nodes);
    time.push_back(i.time);
    t_out.push_back(N.back());
    v_feed.push_back((*i.velocity)[0][feed]);
    t_in += N.front();
  });
  Stopwatch w;
  const RunResult r = solver.Run();
  EdgeRun out;
  out.wall = w.Seconds();
  out.steps = r.steps;
  out.completed = r.status == RunStatus::kCompleted && time.size() > 1;
  if (!out.completed) return out;
  // Moving average of T_out over a tenth of the passing time; its extremes.
  const double window = 0.1 * a / speed;
  double sum = 0.0, wsum = 0.0, lo = INFINITY, hi = -INFINITY, vsum = 0.0;
  out.slowest_feed = INFINITY;
  std::size_t j = 0;
  for (std::size_t k = 0; k < time.size(); ++k) {
    sum += t_out[k];
    wsum += t_out[k];
    vsum += v_feed[k];
    while (time[k] - time[j] > window) {
      wsum -= t_out[j];
      vsum -= v_feed[j++];
    }
    if (time[k] - time.front() < window) continue;
    const double avg = wsum / static_cast<double>(k - j + 1);
    lo = std::min(lo, avg);
    hi = std::max(hi, avg);
    out.slowest_feed = std::min(out.slowest_feed, vsum / static_cast<double>(k - j + 1) / speed);
  }
  const double mean = sum / static_cast<double>(time.size());
  out.t_in = t_in / static_cast<double>(time.size());
  out.ratio = mean / out.t_in;
  out.oscillation = (hi - lo) / mean;
  return out;
}

NodeOracle NodeChainOracle(double a, double edge_radius, double t_in) {
  const scenes::DieSetup d = EdgeDie(a, edge_radius, ContactSpec::Variant::kNode, kSpeed);
  scenes::DieGeometry g;
  const SceneSpec s = scenes::DieScene(d, &g);
  const Model m = BuildModel(s);
  oracles::PolygonChain c;
  c.mu = d.mu;
  c.alpha = d.alpha;
  c.radius = g.path_radius;
  c.lead_out = g.lead_out;
  c.t_in = t_in;
  const TrussGroup& yarn = m.trusses.at(0);
  for (int e = 0; e < yarn.num_elements(); ++e) c.rest_length.push_back(yarn.rest_length(e));
  NodeOracle out;
  c.ea = s.chains.at(0).material.youngs_modulus * s.chains.at(0).material.area;
  out.ratio = oracles::PolygonChainMeanRatio(c, 0.25 * d.pull_distance, d.pull_distance);
  c.ea = 0.0;
  const double rigid = oracles::PolygonChainMeanRatio(c, 0.25 * d.pull_distance, d.pull_distance);
  out.elastic = std::abs(out.ratio / rigid - 1.0);
  return out;
}

}  // namespace stitchsim::cases::locking
