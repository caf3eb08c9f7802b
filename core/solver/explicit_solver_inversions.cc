// The solver's report of inverted solid elements: a warning for each one its material deleted,
// the run's stop (kInverted) with the step, the time and the element for one that cannot fail.
#include <cstdio>
#include <string>
#include <vector>

#include "core/solver/explicit_solver.h"

namespace stitchsim {

namespace {

// What an inversion message says of the element's signed size and where it was.
std::string InvertedAt(const InversionEvent& ev) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "centroid Jacobian %.3e m^2 (area / 4) at (r, z) = (%.6g, %.6g) mm", 0.25 * ev.area,
                ev.r * 1e3, ev.z * 1e3);
  return buf;
}

std::string InvertedAt(const HexInversionEvent& ev) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "volume %.3e m^3 at (x, y, z) = (%.6g, %.6g, %.6g) mm", ev.volume,
                ev.x[0] * 1e3, ev.x[1] * 1e3, ev.x[2] * 1e3);
  return buf;
}

// The inversions of one kind of solid group (axisymmetric quads or hexahedra) since the last
// call, seen[gi] the number of group gi's already reported (see ReportInversions).
template <class Group>
void ReportGroupInversions(const std::vector<Group>& groups, long step, double t, std::size_t* seen,
                           RunResult* r) {
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const Group& g = groups[gi];
    for (std::size_t k = seen[gi]; k < g.inversions().size(); ++k) {
      const auto& ev = g.inversions()[k];
      char buf[600];
      std::snprintf(buf, sizeof buf, "element %s[%d] inverted at step %ld, t = %.6e s: %s",
                    g.name().c_str(), ev.element, step, t, InvertedAt(ev).c_str());
      if (ev.deleted) {
        r->warnings.push_back(std::string(buf) + "; deleted (its material can fail)");
      } else if (r->status == RunStatus::kCompleted) {
        r->status = RunStatus::kInverted;
        r->message = std::string(buf) +
                     "; its material cannot fail (delete_inverted is off), so the run stops: "
                     "refine the mesh there, slow the loading down, or model damage";
      }
    }
    seen[gi] = g.inversions().size();
  }
}

}  // namespace

// The axisymmetric groups' counts first in *seen, then the hex groups'.
void ExplicitSolver::ReportInversions(long step, double t, std::vector<std::size_t>* seen,
                                      RunResult* r) const {
  ReportGroupInversions(model_.axisym, step, t, seen->data(), r);
  ReportGroupInversions(model_.hex, step, t, seen->data() + model_.axisym.size(), r);
}

}  // namespace stitchsim
