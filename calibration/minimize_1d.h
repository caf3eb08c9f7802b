#ifndef STITCHSIM_CALIBRATION_MINIMIZE_1D_H_
#define STITCHSIM_CALIBRATION_MINIMIZE_1D_H_

#include <functional>

namespace stitchsim::calibration {

struct IntervalMinimum {
  double x = 0.0;          // the lowest point evaluated
  double value = 0.0;      // f(x)
  int evaluations = 0;     // calls of f
  bool converged = false;  // the interval holding the minimum shrank to within 2 tolerance of x
  double width = 0.0;      // of that interval at the end
};

// Brent's method (R. P. Brent, Algorithms for Minimization without Derivatives, 1973, ch. 5:
// golden-section steps, parabolic ones where the last three points allow) for a local minimum
// of f on [lower, upper], starting at `start` (the first evaluation) and stopping when the
// minimum is located to within about `tolerance` (absolute, in x) or after max_evaluations
// calls. f may return +infinity (a point that cannot be evaluated): such a point is never the
// best, and the steps fall back to golden sections. The result is the lowest point evaluated, so
// never worse than the start. Throws Error for lower >= upper, a start outside [lower, upper],
// tolerance <= 0 or max_evaluations < 1.
IntervalMinimum MinimizeOnInterval(const std::function<double(double)>& f, double lower,
                                   double upper, double start, double tolerance,
                                   int max_evaluations);

}  // namespace stitchsim::calibration

#endif  // STITCHSIM_CALIBRATION_MINIMIZE_1D_H_
