#include "core/base/step_pool.h"

#include <algorithm>
#include <mutex>

namespace stitchsim {

namespace {

// Spins (about a quarter of a millisecond) before a blocking wait: within a step the next call
// comes within microseconds, and a wake-up from the blocking wait costs tens of microseconds:
// with 20000 spins 2 threads ran a 1e5-element chain 1.08 times as fast as one, with 2^18 1.76
// times (bench_truss, alternating, same minutes).
constexpr int kSpins = 1 << 18;

}  // namespace

int StepPool::Resolve(int threads) {
  if (threads > 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

StepPool::StepPool(int threads) {
  const int t = Resolve(threads);
  for (int k = 1; k < t; ++k) workers_.emplace_back([this, k] { Work(k); });
}

StepPool::~StepPool() {
  stop_ = true;
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void StepPool::Pieces(int t) {
  const int T = threads();
  const int lo = static_cast<int>(static_cast<long>(n_) * t / T);
  const int hi = static_cast<int>(static_cast<long>(n_) * (t + 1) / T);
  for (int i = lo; i < hi; ++i) {
    try {
      (*f_)(i);
    } catch (...) {
      static std::mutex m;
      std::lock_guard<std::mutex> lock(m);
      if (!failed_.exchange(true)) error_ = std::current_exception();
    }
  }
}

void StepPool::Work(int t) {
  unsigned seen = 0;
  for (;;) {
    unsigned g = generation_.load(std::memory_order_acquire);
    for (int k = 0; g == seen && k < kSpins; ++k) g = generation_.load(std::memory_order_acquire);
    while (g == seen) {
      generation_.wait(seen, std::memory_order_acquire);
      g = generation_.load(std::memory_order_acquire);
    }
    seen = g;
    if (stop_) return;
    Pieces(t);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

void StepPool::Run(int n, const std::function<void(int)>& f) {
  if (n <= 0) return;
  if (workers_.empty() || n == 1) {
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
  n_ = n;
  f_ = &f;
  failed_.store(false, std::memory_order_relaxed);
  error_ = nullptr;
  pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  Pieces(0);
  int p = pending_.load(std::memory_order_acquire);
  for (int k = 0; p != 0 && k < kSpins; ++k) p = pending_.load(std::memory_order_acquire);
  while (p != 0) {
    pending_.wait(p, std::memory_order_acquire);
    p = pending_.load(std::memory_order_acquire);
  }
  f_ = nullptr;
  if (failed_.load(std::memory_order_acquire)) std::rethrow_exception(error_);
}

}  // namespace stitchsim
