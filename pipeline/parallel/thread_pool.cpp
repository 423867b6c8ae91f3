#include "pipeline/parallel/thread_pool.h"

#include <sched.h>

#include <algorithm>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define ELASTON_PAUSE() _mm_pause()
#else
#define ELASTON_PAUSE() std::this_thread::yield()
#endif

namespace elaston {

int availableCores() {
#if defined(__linux__)
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
#endif
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

namespace {
// Spin with pause for a few microseconds, then yield (so an oversubscribed machine, e.g. ctest -j2 with
// two-thread tests, still makes progress), then sleep on the condition variable.
constexpr int kPauseSpins = 1 << 11;
constexpr int kYieldSpins = 1 << 9;
inline void backoff(int spins) {
  if (spins < kPauseSpins)
    ELASTON_PAUSE();
  else
    std::this_thread::yield();
}
}  // namespace

ThreadPool::ThreadPool(int threads) {
  const int extra = threads > 1 ? threads - 1 : 0;
  workers_.reserve(extra);
  for (int i = 0; i < extra; ++i) workers_.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_.store(true, std::memory_order_release);
    generation_.fetch_add(1, std::memory_order_acq_rel);
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::drain() {
  for (;;) {
    const int i = next_.fetch_add(1, std::memory_order_acq_rel);
    if (i >= n_) break;
    (*task_)(i);
  }
}

void ThreadPool::run(int n, const std::function<void(int)>& task) {
  if (n <= 0) return;
  if (workers_.empty() || n == 1) {
    for (int i = 0; i < n; ++i) task(i);
    return;
  }
  task_ = &task;
  n_ = n;
  next_.store(0, std::memory_order_relaxed);
  acked_.store(0, std::memory_order_relaxed);
  {
    // Publishing under the mutex makes the hand-over safe for a worker about to sleep.
    std::lock_guard<std::mutex> lock(m_);
    generation_.fetch_add(1, std::memory_order_acq_rel);
  }
  if (sleepers_.load(std::memory_order_acquire) > 0) wake_.notify_all();
  drain();
  // Every worker acknowledges every generation, so none can still be reading task_ after return.
  const int want = static_cast<int>(workers_.size());
  for (int spins = 0; acked_.load(std::memory_order_acquire) < want; ++spins) backoff(spins);
}

void ThreadPool::workerLoop() {
  std::uint64_t seen = 0;
  for (;;) {
    int spins = 0;
    std::uint64_t g;
    while ((g = generation_.load(std::memory_order_acquire)) == seen && spins < kPauseSpins + kYieldSpins) {
      backoff(spins);
      ++spins;
    }
    if (g == seen) {
      std::unique_lock<std::mutex> lock(m_);
      sleepers_.fetch_add(1, std::memory_order_acq_rel);
      wake_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != seen; });
      sleepers_.fetch_sub(1, std::memory_order_acq_rel);
      g = generation_.load(std::memory_order_acquire);
    }
    if (stop_.load(std::memory_order_acquire)) return;
    seen = g;
    drain();
    acked_.fetch_add(1, std::memory_order_acq_rel);
  }
}

}  // namespace elaston
