// A fixed pool of worker threads implementing the engine's Executor. The calling thread takes part
// in the work, so a pool of n threads starts n - 1 workers.
//
// The engine calls run() three or four times per time step, a few microseconds apart, so a wake-up
// through a condition variable (5-50 us) would cost more than the work at 1e3 spheres. Workers
// therefore spin on an atomic generation counter for a few microseconds, then yield for a while, and
// only then sleep.
// Do not share one pool between several simulations stepping at the same time.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "elaston/executor.h"

namespace elaston {

/// The cores this process may run on: the CPUs of its affinity mask (taskset, a cluster job's
/// allocation), which std::thread::hardware_concurrency() ignores (it counts the machine's). At least 1.
int availableCores();

class ThreadPool final : public Executor {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool() override;
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  void run(int n, const std::function<void(int)>& task) override;
  int threads() const override { return static_cast<int>(workers_.size()) + 1; }

 private:
  void workerLoop();
  void drain();

  std::vector<std::thread> workers_;
  std::mutex m_;
  std::condition_variable wake_;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> acked_{0};
  std::atomic<int> next_{0};
  std::atomic<int> sleepers_{0};
  std::atomic<bool> stop_{false};
  const std::function<void(int)>* task_ = nullptr;  // published by generation_ (release/acquire)
  int n_ = 0;
};

}  // namespace elaston
