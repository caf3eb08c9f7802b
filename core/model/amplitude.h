#ifndef STITCHSIM_CORE_MODEL_AMPLITUDE_H_
#define STITCHSIM_CORE_MODEL_AMPLITUDE_H_

namespace stitchsim {

// Time history a(t) that scales a prescribed displacement or a load: 0 before t_start, 1 after
// t_end (except kSpeedRamp, which goes on growing), and in between with
// xi = (t - t_start) / (t_end - t_start):
//   kLinear:     a = xi
//   kSmoothStep: a = xi^3 (10 - 15 xi + 6 xi^2)   (ABAQUS SMOOTH STEP: zero velocity and
//                acceleration at both ends)
//   kConstant:   a = 1 at all times (a preload applied from t = 0)
//   kSpeedRamp:  a smooth start to constant speed (a needle driven at speed v): no cap at 1,
//                a = xi^4 (5 - 6 xi + 2 xi^2) for 0 <= xi <= 1, then a = 2 xi - 1 (linear for
//                ever after t_end). So a prescribed displacement D is covered during the start
//                t_s = t_end - t_start and the motion then goes on at the speed v = 2 D / t_s:
//                to drive at v with a start over t_s, set D = v t_s / 2.
//                Derivation: the velocity is v times the quintic smooth step,
//                u' = v g(xi), g = xi^3 (10 - 15 xi + 6 xi^2), g(0) = 0, g(1) = 1,
//                g' = g'' = 0 at both ends; integrated, u = v t_s xi^4 (5/2 - 3 xi + xi^2),
//                u(t_s) = v t_s / 2 (the start loses half its duration against full speed), and
//                after it u = v (t - t_start - t_s / 2). a = u / D with D = v t_s / 2. At xi = 1
//                both pieces have a = 1, a' = 2 / t_s, a'' = 0 (u'' = v g' / t_s) and a''' = 0:
//                the displacement is C3 there (C2 asked), and at xi = 0 it starts with zero
//                velocity, acceleration and jerk. a'' = 60 xi^2 (1 - xi)^2 / t_s^2 >= 0: the
//                acceleration rises and falls once, never reversing.
enum class AmplitudeShape { kConstant, kLinear, kSmoothStep, kSpeedRamp };

struct Amplitude {
  AmplitudeShape shape = AmplitudeShape::kConstant;
  double t_start = 0.0;  // [s]
  double t_end = 0.0;    // [s], > t_start unless kConstant

  double Value(double t) const {
    if (shape == AmplitudeShape::kConstant) return 1.0;
    if (t <= t_start) return 0.0;
    if (shape == AmplitudeShape::kSpeedRamp) {
      const double xi = (t - t_start) / (t_end - t_start);
      if (xi >= 1.0) return 2.0 * xi - 1.0;
      return xi * xi * xi * xi * (5.0 - 6.0 * xi + 2.0 * xi * xi);
    }
    if (t >= t_end) return 1.0;
    const double xi = (t - t_start) / (t_end - t_start);
    if (shape == AmplitudeShape::kLinear) return xi;
    return xi * xi * xi * (10.0 - 15.0 * xi + 6.0 * xi * xi);
  }
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_MODEL_AMPLITUDE_H_
