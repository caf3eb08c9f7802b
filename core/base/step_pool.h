#ifndef STITCHSIM_CORE_BASE_STEP_POOL_H_
#define STITCHSIM_CORE_BASE_STEP_POOL_H_

#include <atomic>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace stitchsim {

// A team of threads for the loops inside one explicit step (element forces, the node update):
// Run(n, f) calls f(i) once for every piece i of [0, n) and returns when all have returned. The
// pieces are fixed by the caller from the model alone (never from the thread count), and each
// writes only what it owns or its own slot of a per-piece result that the caller combines in
// piece order afterwards: so a run gives the same bits on any number of threads.
//
// Thread t of T (the caller is thread 0) takes the contiguous pieces [t n / T, (t + 1) n / T),
// neighbours in memory on one core. The workers live as long as the pool and wait between
// calls: a short spin, then a blocking wait (std::atomic::wait), so that an idle pool and one
// sharing its cores with other runs (a verification suite, a sweep) do not burn CPU. With one
// thread, or a call with a single piece, f runs on the caller and no worker is woken.
// The first exception a piece throws is rethrown by Run after every piece has finished.
class StepPool {
 public:
  // threads >= 1; 0 means every hardware thread (std::thread::hardware_concurrency).
  explicit StepPool(int threads);
  ~StepPool();
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  void Run(int n, const std::function<void(int)>& f);

  // The number of threads `threads` asks for (0: hardware_concurrency, at least 1).
  static int Resolve(int threads);

 private:
  void Work(int t);
  void Pieces(int t);

  std::vector<std::thread> workers_;
  std::atomic<unsigned> generation_{0};  // bumped by Run to start the workers
  std::atomic<int> pending_{0};          // workers still busy with the current call
  bool stop_ = false;                    // written before a generation bump
  int n_ = 0;
  const std::function<void(int)>* f_ = nullptr;
  std::exception_ptr error_;
  std::atomic<bool> failed_{false};
};

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_BASE_STEP_POOL_H_
