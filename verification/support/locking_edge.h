#ifndef STITCHSIM_VERIFICATION_SUPPORT_LOCKING_EDGE_H_
#define STITCHSIM_VERIFICATION_SUPPORT_LOCKING_EDGE_H_

#include <string>

#include "core/model/model.h"
#include "core/model/scene.h"
#include "core/solver/operator.h"
#include "scenes/die.h"

// The scene of the locking case (cases/locking.cc, whose header describes it and its rows): a
// yarn fed over a sharp rigid edge, shared by the explicit case and its IDA twin
// (cases/implicit_locking.cc), so that both solve the same discrete model.
namespace stitchsim::cases::locking {

constexpr double kMu = 0.3;
constexpr double kFeedTension = 1.0;  // [N]
constexpr double kSpeed = 0.1;        // the locking case's pull speed [m/s]
constexpr double kPasses = 8.0;       // elements pulled over the edge
constexpr double kE = 3e9, kRho = 1153.0;

// The die set-up: element length a [m], fillet radius edge_radius [m], pulled at speed [m/s]
// by kPasses elements at constant speed, the feed held back by kFeedTension.
scenes::DieSetup EdgeDie(double a, double edge_radius, ContactSpec::Variant variant, double speed);

// The feed dashpot's coefficient c [N s/m]: half the yarn's axial impedance rho c A.
double FeedDashpotCoefficient(const scenes::DieSetup& d);

// A dashpot from the feed end to the ground along the lead-in (x): force -c v_x, c = half the
// yarn's axial impedance rho c A (reflection coefficient 1/3; the full impedance would put the
// end node's explicit damping term c dt / m at 2 x the Courant number, past its limit of 2).
// Its dissipation goes to E_VD with the velocity v_(n-1/2) the forces see (first order in dt,
// well inside the stability guard's 5 %).
class FeedDashpot : public ForceContributor {
 public:
  FeedDashpot(int node, double c) : node_(node), c_(c) {}
  double AddForces(double t, Model& m) override;
  double ViscousEnergy() const override { return viscous_; }
  std::string name() const override { return "feed dashpot"; }

 private:
  int node_;
  double c_;
  double viscous_ = 0.0;
  double last_t_ = -1.0;
};

struct EdgeRun {
  double ratio = 0.0;         // mean T_out / mean T_in
  double t_in = 0.0;          // mean T_in [N]
  double oscillation = 0.0;   // (max - min) / mean of T_out, smoothed
  double slowest_feed = 0.0;  // smallest smoothed feed speed / pull speed
  bool completed = false;
  long steps = 0;
  double wall = 0.0;
};

// The locking case's explicit run: statistics over the last three quarters of the pull (every
// step's T_out, T_in and feed speed; moving averages over a tenth of the element-passing time
// a / speed). dashpot = false leaves the FeedDashpot out (the IDA twin's model).
EdgeRun RunExplicitEdge(double a, double edge_radius, ContactSpec::Variant variant,
                        double speed = kSpeed, bool dashpot = true);

// The node variant's quasi-static oracle (oracles::PolygonChain on this scene's own chain:
// its elements' stress-free lengths, its leads, E A, fed at t_in [N]): the time mean of
// T_out / T_in over the last three quarters of the pull, and the size of the elastic
// correction it includes, |elastic / inextensible - 1| (the estimate of what it approximates:
// see cases/locking.cc).
struct NodeOracle {
  double ratio = 0.0;
  double elastic = 0.0;
};
NodeOracle NodeChainOracle(double a, double edge_radius, double t_in);

}  // namespace stitchsim::cases::locking

#endif  // STITCHSIM_VERIFICATION_SUPPORT_LOCKING_EDGE_H_
