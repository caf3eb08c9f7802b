#ifndef STITCHSIM_IO_RUN_CHECKS_H_
#define STITCHSIM_IO_RUN_CHECKS_H_

// The checks `stitchsim run` makes before it starts, so that a scene too big for the machine or
// a run too long for its limits is refused with a clear error (Error naming the scene file)
// instead of running out of memory or disk.
#include <string>

#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"

namespace stitchsim {

// The memory a model of this scene takes, estimated from its counts before it is built, against
// the memory the machine has available (MemAvailable of /proc/meminfo): refused above 80 % of
// it. Per node 300 bytes, per truss element 150, per axisymmetric element 450 (measured peak
// memory of a run: a chain of 2e6 elements 0.92 GB, 460 bytes a node and element; a disc of
// 500 x 500 elements 0.16 GB, 650 bytes).
void CheckModelFits(const SceneSpec& scene, const std::string& path);

// The run's length, estimated from the first stable increment, refused above 1e8 steps unless
// settings.max_steps is set, and its history rows (settings.output_interval) above 1e7 (about
// 3 GB).
void CheckRunLength(Model& model, const ExplicitSettings& settings, const std::string& path);

}  // namespace stitchsim

#endif  // STITCHSIM_IO_RUN_CHECKS_H_
