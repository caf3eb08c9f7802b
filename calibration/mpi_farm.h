#ifndef STITCHSIM_CALIBRATION_MPI_FARM_H_
#define STITCHSIM_CALIBRATION_MPI_FARM_H_

#include <condition_variable>
#include <mutex>
#include <vector>

#include "calibration/damage_fit.h"

namespace stitchsim::calibration {

// True when this process was started by an MPI launcher (mpirun, mpiexec, srun with PMI): one
// of the environment variables Open MPI, MPICH or a PMI/PMIx server set is present.
bool LaunchedByMpi();

// The simulations of a fit on the ranks of an MPI job (Open MPI from Debian, or any MPI): rank 0
// runs the fit and sends each simulation (its parameters, three doubles) to a free rank, the
// others run them and send the forces back. Every rank has read the same command line, data and
// scene, so a worker's simulation is the one rank 0 would have run: a simulation is
// deterministic, the fit asks for the same parameter sets in the same order whoever runs them,
// so the results equal the in-process run's bit for bit (only the simulation count can differ:
// two threads that ask for one parameter set at once both run it, in either mode).
// Rank 0 calls the remote model from up to size() - 1 threads at once (the fit's parallel
// loops); its MPI calls are serialised by a lock (MPI_THREAD_SERIALIZED).
class MpiFarm {
 public:
  // MPI_Init_thread; throws Error when this build has no MPI or the library refuses.
  MpiFarm();
  // Rank 0 stops the workers (if Stop was not called), then MPI_Finalize.
  ~MpiFarm();
  MpiFarm(const MpiFarm&) = delete;
  MpiFarm& operator=(const MpiFarm&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  int workers() const { return size_ - 1; }

  // Rank 0: a model whose every evaluation runs on a free worker rank (blocking the calling
  // thread until that rank answers); a simulation that fails there throws its Error here.
  ForceModel Remote();
  // Ranks > 0: runs `model` for each request until rank 0 stops them.
  void Serve(const ForceModel& model);
  // Rank 0: tells every worker to return from Serve.
  void Stop();

 private:
  std::vector<double> Evaluate(const NeedleSimParameters& p);

  int rank_ = 0, size_ = 1;
  bool stopped_ = false;
  std::mutex mpi_;  // one MPI call at a time
  std::mutex pool_;
  std::condition_variable free_cv_;
  std::vector<int> free_;  // idle worker ranks
};

}  // namespace stitchsim::calibration

#endif  // STITCHSIM_CALIBRATION_MPI_FARM_H_
