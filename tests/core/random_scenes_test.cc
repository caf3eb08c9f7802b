// Random valid scenes, seeded, run to their end with the stability guard on: chains in tension
// (shaken, with gravity, damping, stretching, a plane or cylinder in contact), chains in
// compression that buckle, free chains thrown onto a plane. Each family must complete with
// finite energies and a balance error within the guard plus the integrator's and the contact
// onsets' energy uncertainties; where it exceeds the guard alone, the excess must fall with dt.
// (The mutated input files are fuzzed by tests/io/fuzz_test.cc.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"

namespace stitchsim {
namespace {

// Uniform draws from one generator, in the order they are called.
struct Draw {
  std::mt19937& rng;
  std::uniform_real_distribution<double> u{0.0, 1.0};
  double u01() { return u(rng); }
  double uni(double lo, double hi) { return lo + (hi - lo) * u01(); }
  double log_uni(double lo, double hi) {
    return std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * u01());
  }
};

// A random chain "yarn" along x from the origin: 10 .. 200 mm long, 5 .. 60 elements, E 1e8 ..
// 1e11 Pa, rho 500 .. 3000 kg/m^3, A 0.1 .. 2 mm^2, prestrain log-uniform between eps_a and
// eps_b (of one sign).
ChainSpec RandomChain(Draw& d, double eps_a, double eps_b) {
  ChainSpec c;
  c.name = "yarn";
  c.end = {d.uni(10e-3, 200e-3), 0.0, 0.0};
  c.elements = 5 + static_cast<int>(d.u01() * 56);
  c.material = {d.log_uni(1e8, 1e11), d.uni(500.0, 3000.0), d.uni(0.1e-6, 2e-6)};
  const double sign = eps_a < 0.0 ? -1.0 : 1.0;
  c.prestrain = sign * d.log_uni(sign * eps_a, sign * eps_b);
  return c;
}

// A random valid scene: one chain held in tension, both ends fixed or the far end pulled by
// its prestress as a point load, an initial velocity pulse or sine shape small against the
// tension (its transverse strain a tenth of the prestrain at most), optionally gravity,
// mass-proportional damping, a prescribed end motion that stretches, and a rigid plane or
// cylinder in contact (node or segment, with friction). Sizes are small: a few dozen elements.
// Chains in compression are the next generator's (CompressedScene).
SceneSpec RandomScene(std::mt19937& rng, std::string* how) {
  Draw d{rng};
  SceneSpec s;
  s.name = "random";
  const ChainSpec c = RandomChain(d, 1e-4, 5e-3);
  const double length = c.end[0];
  s.chains.push_back(c);
  const int ends = d.u01() < 0.5 ? 0 : 1;           // 0: both fixed, 1: the far end pulled
  const bool stretch = ends == 0 && d.u01() < 0.3;  // the far end's x prescribed instead
  s.boundaries.push_back({"yarn.start", {true, true, true}});
  if (ends == 0) s.boundaries.push_back({"yarn.end", {!stretch, true, true}});
  const double tension = c.material.youngs_modulus * c.material.area * c.prestrain;
  if (ends == 1) s.loads.push_back({"yarn.end", {tension, 0.0, 0.0}, {}});
  const double c0 = std::sqrt(c.material.youngs_modulus / c.material.density);
  const double ct = c0 * std::sqrt(c.prestrain);  // the transverse wave speed
  InitialFieldSpec f;
  f.chain = "yarn";
  f.direction = {d.uni(-0.3, 0.3), 1.0, d.uni(-1.0, 1.0)};
  if (d.u01() < 0.5) {
    f.quantity = InitialFieldSpec::Quantity::kVelocity;
    f.shape = InitialFieldSpec::Shape::kHalfSinePulse;
    f.value = d.log_uni(1e-3, 0.3) * ct;  // transverse strain (v / c_t)^2 <= 0.1 eps0
    f.width = d.uni(0.1, 0.5) * length;
  } else {
    f.quantity = InitialFieldSpec::Quantity::kDisplacement;
    f.shape = InitialFieldSpec::Shape::kSine;
    f.mode = 1 + static_cast<int>(d.u01() * 4);
    // slope pi m A / L at most 0.3 sqrt(eps0): transverse strain <= 0.05 eps0
    f.value = d.log_uni(1e-3, 0.3) * std::sqrt(c.prestrain) * length / (M_PI * f.mode);
  }
  s.initial.push_back(f);
  if (d.u01() < 0.5) s.gravity = {0.0, -9.81, 0.0};
  if (d.u01() < 0.3) s.damping_alpha = d.log_uni(1.0, 1e3);
  const double transit = length / c0;
  const double duration = d.uni(2.0, 20.0) * transit;
  if (stretch) {
    // Stretched further by a smooth step whose peak speed (1.9 u / t_r) launches a strain
    // wave of at most 0.3 eps0, so the chain stays in tension.
    const double ramp = d.uni(0.2, 1.0) * duration;
    const double u = d.uni(0.0, 1.0) * std::min(1e-3 * length, 0.15 * c.prestrain * c0 * ramp);
    s.prescribed.push_back({"yarn.end", 0, u, {AmplitudeShape::kSmoothStep, 0.0, ramp}});
  }
  if (d.u01() < 0.5) {
    const double rf = d.uni(0.05e-3, 0.5e-3);
    // Half of them start touching a plane, pressed by gravity and sliding along it (the initial
    // field along the plane): friction does work.
    const bool sliding = d.u01() < 0.5;
    if (sliding) {
      s.gravity = {0.0, -9.81, 0.0};
      s.initial[0].direction = {d.uni(-1.0, 1.0), 0.0, d.uni(-1.0, 1.0)};
    }
    RigidSpec r;
    r.name = "rigid";
    // Clear of the initial shape too (a scene that starts inside a surface is refused).
    const double shape =
        f.quantity == InitialFieldSpec::Quantity::kDisplacement
            ? f.value * std::sqrt(f.direction[0] * f.direction[0] +
                                  f.direction[1] * f.direction[1] + f.direction[2] * f.direction[2])
            : 0.0;
    const double gap = sliding ? 0.0 : d.uni(0.0, 1.0) * rf + shape;
    if (sliding || d.u01() < 0.5) {
      r.shape = RigidSpec::Shape::kPlane;
      r.point = {0.0, -rf - gap, 0.0};
      r.normal = {0.0, 1.0, 0.0};
    } else {
      r.shape = RigidSpec::Shape::kCylinder;
      r.radius = d.uni(0.5e-3, 5e-3);
      const double y = -rf - gap - r.radius;
      r.axis_start = {0.5 * length, y, -0.1};
      r.axis_end = {0.5 * length, y, 0.1};
    }
    s.rigids.push_back(r);
    ContactSpec k;
    k.chain = "yarn";
    k.rigid = "rigid";
    k.variant = d.u01() < 0.5 ? ContactSpec::Variant::kNode : ContactSpec::Variant::kSegment;
    k.fibre_radius = rf;
    k.friction = d.u01() < 0.3 ? 0.0 : d.uni(0.05, 0.5);
    s.contacts.push_back(k);
  }
  s.solver.duration = duration;
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%d elements, L %.3g m, E %.3g Pa, eps0 %.3g, ends %d, %s %.3g, gravity %d, alpha "
                "%.3g, prescribed %zu, loads %zu, rigid %s%s, mu %.2f",
                c.elements, length, c.material.youngs_modulus, c.prestrain, ends,
                f.quantity == InitialFieldSpec::Quantity::kVelocity ? "pulse" : "sine", f.value,
                s.gravity[1] != 0.0 ? 1 : 0, s.damping_alpha, s.prescribed.size(), s.loads.size(),
                s.rigids.empty()                                ? "none"
                : s.rigids[0].shape == RigidSpec::Shape::kPlane ? "plane"
                                                                : "cylinder",
                s.contacts.empty()                                     ? ""
                : s.contacts[0].variant == ContactSpec::Variant::kNode ? " (node)"
                                                                       : " (segment)",
                s.contacts.empty() ? 0.0 : s.contacts[0].friction);
  *how = buf;
  return s;
}

// A random chain in compression: both ends fixed, prestrain -1e-3 .. -2e-2, a small initial
// sine shape or velocity pulse that seeds the buckling, optionally gravity, damping and a plane
// below it (with friction) that the buckled chain may hit. It buckles, shortest waves first,
// and central differences do not conserve the ledger's energy there (second order in dt): the
// balance error is the integrator's own, of the size of its energy uncertainty
// (RunResult::integrator_energy, which the guard discounts).
SceneSpec CompressedScene(std::mt19937& rng, std::string* how) {
  Draw d{rng};
  SceneSpec s;
  s.name = "compressed";
  const ChainSpec c = RandomChain(d, -1e-3, -2e-2);
  const double length = c.end[0];
  s.chains.push_back(c);
  s.boundaries.push_back({"yarn.start", {true, true, true}});
  s.boundaries.push_back({"yarn.end", {true, true, true}});
  const double c0 = std::sqrt(c.material.youngs_modulus / c.material.density);
  InitialFieldSpec f;
  f.chain = "yarn";
  f.direction = {0.0, 1.0, d.uni(-1.0, 1.0)};
  if (d.u01() < 0.5) {
    f.quantity = InitialFieldSpec::Quantity::kVelocity;
    f.shape = InitialFieldSpec::Shape::kHalfSinePulse;
    f.value = d.log_uni(1e-6, 1e-3) * c0;
    f.width = d.uni(0.1, 0.5) * length;
  } else {
    f.quantity = InitialFieldSpec::Quantity::kDisplacement;
    f.shape = InitialFieldSpec::Shape::kSine;
    f.mode = 1 + static_cast<int>(d.u01() * 4);
    f.value = d.log_uni(1e-6, 1e-3) * length;
  }
  s.initial.push_back(f);
  if (d.u01() < 0.5) s.gravity = {0.0, -9.81, 0.0};
  if (d.u01() < 0.3) s.damping_alpha = d.log_uni(1.0, 1e3);
  const double rf = d.uni(0.05e-3, 0.5e-3);
  const bool plane = d.u01() < 0.5;
  if (plane) {
    RigidSpec r;
    r.name = "floor";
    r.point = {0.0,
               -rf - (f.shape == InitialFieldSpec::Shape::kSine ? f.value : 0.0) -
                   d.uni(0.0, 0.05) * length,
               0.0};
    s.rigids.push_back(r);
    ContactSpec k;
    k.chain = "yarn";
    k.rigid = "floor";
    k.variant = d.u01() < 0.5 ? ContactSpec::Variant::kNode : ContactSpec::Variant::kSegment;
    k.fibre_radius = rf;
    k.friction = d.u01() < 0.3 ? 0.0 : d.uni(0.05, 0.5);
    s.contacts.push_back(k);
  }
  s.solver.duration = d.uni(5.0, 50.0) * length / c0;
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "%d elements, L %.3g m, E %.3g Pa, eps0 %.3g, %s %.3g, gravity %d, alpha %.3g, "
                "plane %d",
                c.elements, length, c.material.youngs_modulus, c.prestrain,
                f.quantity == InitialFieldSpec::Quantity::kVelocity ? "pulse" : "sine", f.value,
                s.gravity[1] != 0.0 ? 1 : 0, s.damping_alpha, plane ? 1 : 0);
  *how = buf;
  return s;
}

// A random free chain (no supports) thrown onto a plane: a sine-shaped velocity towards it, so
// that its nodes touch at different times and bounce, optionally gravity, friction and contact
// damping, node or segment contact. Its balance error is the integrator's and the contact
// onsets' and releases' (RunResult::contact_onset_energy), both of which the guard allows.
SceneSpec DroppedScene(std::mt19937& rng, std::string* how) {
  Draw d{rng};
  SceneSpec s;
  s.name = "dropped";
  ChainSpec c = RandomChain(d, 1e-4, 5e-3);
  c.prestrain = 0.0;
  const double length = c.end[0];
  s.chains.push_back(c);
  const double c0 = std::sqrt(c.material.youngs_modulus / c.material.density);
  // About 15,000 steps (RunToEnd allows 20,000).
  s.solver.duration = 15000.0 * 0.9 * (length / c.elements) / c0;
  const double rf = d.uni(0.05e-3, 0.5e-3);
  const double gap = d.uni(0.0, 1.0) * rf;
  InitialFieldSpec f;
  f.chain = "yarn";
  f.quantity = InitialFieldSpec::Quantity::kVelocity;
  f.shape = InitialFieldSpec::Shape::kSine;
  f.mode = 1 + static_cast<int>(d.u01() * 4);
  f.direction = {0.0, -1.0, 0.0};
  f.value = d.uni(2.0, 8.0) * (gap + 0.2 * rf) / s.solver.duration;
  s.initial.push_back(f);
  if (d.u01() < 0.5) s.gravity = {0.0, -9.81, 0.0};
  RigidSpec r;
  r.name = "floor";
  r.point = {0.0, -rf - gap, 0.0};
  s.rigids.push_back(r);
  ContactSpec k;
  k.chain = "yarn";
  k.rigid = "floor";
  k.variant = d.u01() < 0.5 ? ContactSpec::Variant::kNode : ContactSpec::Variant::kSegment;
  k.fibre_radius = rf;
  k.friction = d.u01() < 0.3 ? 0.0 : d.uni(0.05, 0.5);
  k.damping_ratio = d.uni(0.0, 0.3);
  s.contacts.push_back(k);
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "%d elements, L %.3g m, E %.3g Pa, v0 %.3g m/s mode %d, gap %.3g m, gravity %d, "
                "%s contact, mu %.2g, damping %.2g",
                c.elements, length, c.material.youngs_modulus, f.value, f.mode, gap,
                s.gravity[1] != 0.0 ? 1 : 0,
                k.variant == ContactSpec::Variant::kNode ? "node" : "segment", k.friction,
                k.damping_ratio);
  *how = buf;
  return s;
}

// The largest balance error of the scene run with the given safety factor (the guard off).
double BalanceAt(const SceneSpec& scene, double safety_factor) {
  Model model = BuildModel(scene);
  ExplicitSettings settings = scene.solver;
  settings.safety_factor = safety_factor;
  settings.energy_guard = 1e9;
  settings.max_steps = 200000;
  const RunResult r = ExplicitSolver(model, settings).Run();
  return r.ledger.finite() ? r.max_relative_error : NAN;
}

// The scene run to its end as the fuzz tests run it (at most 20,000 steps, the guard on).
RunResult RunToEnd(const SceneSpec& scene) {
  Model model = BuildModel(scene);
  ExplicitSettings settings = scene.solver;
  settings.max_steps = 20000;
  return ExplicitSolver(model, settings).Run();
}

// Whether the scene's largest balance error falls to a third or less each time the increment
// is halved, `halvings` times: the central-difference ledger's own error does (at least as
// dt^1.6), an energy booked wrongly does not. The errors, for the message, in *errors.
bool FallsWithDt(const SceneSpec& scene, int halvings, std::string* errors) {
  double safety = scene.solver.safety_factor;
  double e = BalanceAt(scene, safety);
  *errors = std::to_string(e);
  bool falls = true;
  for (int h = 0; h < halvings; ++h) {
    safety *= 0.5;
    const double next = BalanceAt(scene, safety);
    falls = falls && next <= e / 3.0;
    *errors += ", " + std::to_string(next);
    e = next;
  }
  return falls;
}

// What a family of random scenes run to their end with the guard on must show: each completes
// (or reaches the step limit) with finite energies and a balance error within the guard plus
// the integrator's and the contact onsets' uncertainties (RunResult::integrator_energy,
// contact_onset_energy, which the guard allows). The family's own checks go in `also`.
struct FamilyRun {
  int over_guard = 0;  // scenes whose balance error is at or above the guard alone
  double worst = 0.0;  // the largest balance error, and its scene
  std::string worst_how;
};

template <class Generate, class Also>
FamilyRun RunFamily(std::uint32_t seed, int count, Generate generate, Also also) {
  std::mt19937 rng(seed);
  FamilyRun out;
  for (int k = 0; k < count; ++k) {
    std::string how;
    const SceneSpec scene = generate(rng, &how);
    const RunResult r = RunToEnd(scene);
    const std::string where = "scene " + std::to_string(k) + " (" + how + ")";
    EXPECT_TRUE(r.ledger.finite()) << where;
    EXPECT_TRUE(r.status == RunStatus::kCompleted || r.status == RunStatus::kStepLimit)
        << where << ": " << ToString(r.status) << ": " << r.message;
    const double allowance = (r.integrator_energy + r.contact_onset_energy) / r.ledger.largest;
    EXPECT_LE(r.max_relative_error, scene.solver.energy_guard + allowance)
        << where << ": allowance " << allowance;
    const bool over = r.max_relative_error >= scene.solver.energy_guard;
    out.over_guard += over ? 1 : 0;
    also(scene, r, over, where);
    if (r.max_relative_error > out.worst) {
      out.worst = r.max_relative_error;
      out.worst_how = how;
    }
  }
  return out;
}

// 200 random valid scenes (RandomScene); where the balance error is above the guard alone, the
// excess must fall with dt (the integrator's own).
TEST(Fuzz, RandomValidScenesKeepTheirBalance) {
  int contact = 0;
  const FamilyRun f =
      RunFamily(20261223, 200, RandomScene,
                [&](const SceneSpec& scene, const RunResult&, bool over, const std::string& where) {
                  contact += scene.contacts.empty() ? 0 : 1;
                  std::string errors;
                  if (over) {
                    EXPECT_TRUE(FallsWithDt(scene, 2, &errors))
                        << where << ": balance error " << errors
                        << " at dt, dt/2, dt/4: does not fall with dt";
                  }
                });
  std::printf(
      "fuzz: 200 random valid scenes (%d with contact): all complete within the guard plus the "
      "integrator's and the contact onsets' uncertainty, %d over the guard alone, each with a "
      "balance error that falls with dt; largest %.3g (%s)\n",
      contact, f.over_guard, f.worst, f.worst_how.c_str());
}

// 100 random chains in compression (CompressedScene): the guard allows the integrator's energy
// uncertainty, so buckling is not mistaken for an instability; where the error exceeds the
// guard alone, the excess must fall with dt.
TEST(Fuzz, RandomCompressedChainsStayWithinTheIntegratorsUncertainty) {
  int contact = 0;
  const FamilyRun f = RunFamily(
      20261224, 100, CompressedScene,
      [&](const SceneSpec& scene, const RunResult&, bool over, const std::string& where) {
        contact += scene.contacts.empty() ? 0 : 1;
        std::string errors;
        if (over) {
          EXPECT_TRUE(FallsWithDt(scene, 1, &errors))
              << where << ": balance error " << errors << " at dt, dt/2: does not fall with dt";
        }
      });
  std::printf(
      "fuzz: 100 random chains in compression (%d with a plane): %d over the guard, each within "
      "the integrator's uncertainty and falling with dt; largest %.3g (%s)\n",
      contact, f.over_guard, f.worst, f.worst_how.c_str());
}

// 100 random chains thrown onto a plane (DroppedScene): the guard allows the contact onsets'
// uncertainty too.
TEST(Fuzz, RandomDroppedChainsStayWithinTheIntegratorsAndTheOnsetsUncertainty) {
  int touched = 0;
  const FamilyRun f =
      RunFamily(20261225, 100, DroppedScene,
                [&](const SceneSpec&, const RunResult& r, bool, const std::string&) {
                  touched += r.contact_onset_energy > 0.0 ? 1 : 0;
                });
  EXPECT_GE(touched, 90) << "most of the chains must reach the plane";
  std::printf(
      "fuzz: 100 random chains thrown onto a plane (%d touched it): %d over the guard, each "
      "within the integrator's and the contact onsets' uncertainty; largest %.3g (%s)\n",
      touched, f.over_guard, f.worst, f.worst_how.c_str());
}

}  // namespace
}  // namespace stitchsim
