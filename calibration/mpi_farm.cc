#include "calibration/mpi_farm.h"

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "core/base/error.h"

#ifdef STITCHSIM_HAVE_MPI
#include <mpi.h>
#endif

namespace stitchsim::calibration {

bool LaunchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK",
                        "MPI_LOCALNRANKS", "MV2_COMM_WORLD_SIZE"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

#ifdef STITCHSIM_HAVE_MPI

namespace {

enum Tag : int { kRequest = 1, kResult = 2, kFailed = 3, kStop = 4 };

}  // namespace

MpiFarm::MpiFarm() {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
    throw Error("MPI: MPI_Init_thread failed");
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Finalize();
    throw Error(
        "MPI: the library gives no MPI_THREAD_SERIALIZED (rank 0 calls MPI from the "
        "fit's threads, one at a time)");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  for (int w = size_ - 1; w >= 1; --w) free_.push_back(w);
}

MpiFarm::~MpiFarm() {
  if (rank_ == 0 && !stopped_) Stop();
  MPI_Finalize();
}

void MpiFarm::Stop() {
  std::lock_guard<std::mutex> lock(mpi_);
  for (int w = 1; w < size_; ++w) MPI_Send(nullptr, 0, MPI_DOUBLE, w, kStop, MPI_COMM_WORLD);
  stopped_ = true;
}

std::vector<double> MpiFarm::Evaluate(const NeedleSimParameters& p) {
  int worker = -1;
  {
    std::unique_lock<std::mutex> lock(pool_);
    free_cv_.wait(lock, [&] { return !free_.empty(); });
    worker = free_.back();
    free_.pop_back();
  }
  const double request[3] = {p.initiation_strain, p.fracture_energy, p.friction};
  {
    std::lock_guard<std::mutex> lock(mpi_);
    MPI_Send(request, 3, MPI_DOUBLE, worker, kRequest, MPI_COMM_WORLD);
  }
  // Wait for its answer without holding the lock (the other threads' workers answer too): a
  // probe every millisecond, against simulations of a second or more.
  MPI_Status status;
  for (;;) {
    int flag = 0;
    {
      std::lock_guard<std::mutex> lock(mpi_);
      MPI_Iprobe(worker, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (flag) {
        if (status.MPI_TAG == kResult) {
          int n = 0;
          MPI_Get_count(&status, MPI_DOUBLE, &n);
          std::vector<double> f(n);
          MPI_Recv(f.data(), n, MPI_DOUBLE, worker, kResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
          std::lock_guard<std::mutex> pl(pool_);
          free_.push_back(worker);
          free_cv_.notify_one();
          return f;
        }
        int n = 0;
        MPI_Get_count(&status, MPI_CHAR, &n);
        std::string message(n, '\0');
        MPI_Recv(message.data(), n, MPI_CHAR, worker, kFailed, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        {
          std::lock_guard<std::mutex> pl(pool_);
          free_.push_back(worker);
          free_cv_.notify_one();
        }
        throw Error(message);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

ForceModel MpiFarm::Remote() {
  if (rank_ != 0) throw Error("MPI: only rank 0 runs the fit");
  if (size_ < 2)
    throw Error("MPI: one rank only; start at least two (rank 0 fits, the others simulate)");
  return [this](const NeedleSimParameters& p) { return Evaluate(p); };
}

void MpiFarm::Serve(const ForceModel& model) {
  for (;;) {
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kStop) {
      MPI_Recv(nullptr, 0, MPI_DOUBLE, 0, kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      return;
    }
    double request[3];
    MPI_Recv(request, 3, MPI_DOUBLE, 0, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    NeedleSimParameters p;
    p.initiation_strain = request[0];
    p.fracture_energy = request[1];
    p.friction = request[2];
    try {
      const std::vector<double> f = model(p);
      MPI_Send(f.data(), static_cast<int>(f.size()), MPI_DOUBLE, 0, kResult, MPI_COMM_WORLD);
    } catch (const std::exception& e) {
      const std::string m = e.what();  // as the in-process run would report it
      MPI_Send(m.data(), static_cast<int>(m.size()), MPI_CHAR, 0, kFailed, MPI_COMM_WORLD);
    }
  }
}

#else  // no MPI in this build

MpiFarm::MpiFarm() {
  throw Error(
      "started by an MPI launcher, but this build has no MPI (install libopenmpi-dev "
      "and reconfigure)");
}
MpiFarm::~MpiFarm() = default;
void MpiFarm::Stop() {}
std::vector<double> MpiFarm::Evaluate(const NeedleSimParameters&) { return {}; }
ForceModel MpiFarm::Remote() { return {}; }
void MpiFarm::Serve(const ForceModel&) {}

#endif

}  // namespace stitchsim::calibration
