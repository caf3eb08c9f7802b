#ifndef STITCHSIM_CORE_BASE_PARALLEL_H_
#define STITCHSIM_CORE_BASE_PARALLEL_H_

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace stitchsim {

// Runs f(0) .. f(n - 1) on up to `threads` threads (the caller's among them), each index once,
// in no particular order: for independent runs (a sweep's simulations, a fit's finite
// differences). The first exception thrown is rethrown after all have finished.
inline void ParallelFor(int n, int threads, const std::function<void(int)>& f) {
  std::atomic<int> next{0};
  std::exception_ptr first;
  std::mutex m;
  auto worker = [&] {
    for (int i = next++; i < n; i = next++) {
      try {
        f(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!first) first = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(std::max(1, threads), n); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (first) std::rethrow_exception(first);
}

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_BASE_PARALLEL_H_
