#ifndef STITCHSIM_IO_RUN_OUTPUT_H_
#define STITCHSIM_IO_RUN_OUTPUT_H_

#include <cstdio>
#include <string>
#include <vector>

#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "core/solver/mass_scaling.h"

namespace stitchsim {

// Writes what a run produces into one folder:
//   history.csv   one line per output step, flushed line by line (a run that stops early leaves
//                 every line written so far complete): time, step, increment, the energy ledger
//                 [J], the relative balance error, the reaction force of each constraint label
//                 [N], u [m], v [m/s] of every probe node, each contact's columns, the
//                 displacement of each moving rigid surface [m]; with exactly one, its travel
//                 and the forces from the energy balance over the last output interval
//                 (F_work_N = dE_W/dy, thesis Eq. 6.7; F_frictional_N = dE_FD/dy;
//                 F_internal_N = dE_I/dy, the crushing part); the deleted element count;
//   vtk/chain_NNNNNN.vtp + chain.pvd   ParaView snapshots of every chain (displacement and
//                 velocity per node, axial force [N] and stress [Pa] per element); the .pvd
//                 collection is rewritten atomically after each frame, so it lists only
//                 complete frames;
//   vtk/solid_NNNNNN.vtu + solid.pvd   the same for axisymmetric solids: the r-z mesh as quads
//                 in the x-y plane (deleted elements left out), with pressure, Mises stress,
//                 the stress components and the material's named state (PEEQ, damage, ...)
//                 per element;
//   vtk/hex_NNNNNN.vtu + hex.pvd   the same for 3D hexahedron groups (VTK_HEXAHEDRON cells,
//                 every element with a `deleted` flag 0 / 1, the six stress components);
//   summary.json  the run's status, message, increments, added mass, final ledger, quasi-static
//                 ratios and timings, written atomically at the end (also after an early stop).
// A write error (a full disk, say) stops the run at once with Error (exit 3): history.csv is cut
// back to its last complete line, a frame or collection that failed leaves no partial file (see
// WriteFileAtomic), and summary.json is not written.
// A run into a folder first removes what an earlier run wrote there (the files above, the
// frames of either kind included), so no stale frame or collection outlives it; other files in
// the folder are left alone.
class RunOutput {
 public:
  RunOutput(const std::string& dir, const Model& model, const SceneSpec& scene);
  ~RunOutput();
  RunOutput(const RunOutput&) = delete;
  RunOutput& operator=(const RunOutput&) = delete;

  // Observer for ExplicitSolver::AddObserver.
  void Observe(const StepInfo& s);
  void Finish(const RunResult& result, const MassScalingReport& mass);

  const std::string& dir() const { return dir_; }
  int vtk_frames_written() const { return static_cast<int>(frame_times_.size()); }

 private:
  void RemoveEarlierRun() const;
  // Flushes history.csv; on a write error cuts it back to its last complete line and throws
  // Error naming the file, the step (-1: the header) and the reason.
  void CommitHistory(long step, double t);
  void WriteVtkFrame(const StepInfo& s);
  void WriteChainFrame(const StepInfo& s, int frame);
  void WriteSolidFrame(const StepInfo& s, int frame);
  void WriteHexFrame(const StepInfo& s, int frame);
  // <stem>.pvd listing the frames written so far, atomically.
  void WriteCollection(const char* stem, const char* extension) const;

  std::string dir_;
  const Model& model_;
  const SceneSpec& scene_;
  std::FILE* history_ = nullptr;
  std::vector<int> probe_nodes_;
  std::vector<std::string> probe_names_;
  double vtk_interval_ = 0.0;
  double next_vtk_ = 0.0;
  std::vector<double> frame_times_;
  long history_lines_ = 0;
  long history_bytes_ = 0;                   // the size of history.csv after its last complete line
  std::vector<const RigidSurface*> moving_;  // rigid surfaces with a prescribed motion
  double last_travel_ = 0.0, last_work_ = 0.0, last_frictional_ = 0.0, last_internal_ = 0.0;
};

}  // namespace stitchsim

#endif  // STITCHSIM_IO_RUN_OUTPUT_H_
