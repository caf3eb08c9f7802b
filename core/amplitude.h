#ifndef STITCHSIM_CORE_AMPLITUDE_H_
#define STITCHSIM_CORE_AMPLITUDE_H_

namespace stitchsim {

// Time history a(t) that scales a prescribed displacement or a load: 0 before t_start, 1 after
// t_end, and in between with xi = (t - t_start) / (t_end - t_start):
//   kLinear:     a = xi
//   kSmoothStep: a = xi^3 (10 - 15 xi + 6 xi^2)   (ABAQUS SMOOTH STEP: zero velocity and
//                acceleration at both ends)
//   kConstant:   a = 1 at all times (a preload applied from t = 0)
enum class AmplitudeShape { kConstant, kLinear, kSmoothStep };

struct Amplitude {
  AmplitudeShape shape = AmplitudeShape::kConstant;
  double t_start = 0.0;  // [s]
  double t_end = 0.0;    // [s], > t_start unless kConstant

  double Value(double t) const {
    if (shape == AmplitudeShape::kConstant) return 1.0;
    if (t <= t_start) return 0.0;
    if (t >= t_end) return 1.0;
    const double xi = (t - t_start) / (t_end - t_start);
    if (shape == AmplitudeShape::kLinear) return xi;
    return xi * xi * xi * (10.0 - 15.0 * xi + 6.0 * xi * xi);
  }
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_AMPLITUDE_H_
