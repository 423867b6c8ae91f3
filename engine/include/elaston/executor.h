// The engine owns no threads: parallel work is handed to an Executor that the caller injects.
#pragma once

#include <functional>

namespace elaston {

class Executor {
 public:
  virtual ~Executor() = default;
  /// Runs task(0) ... task(n-1), possibly concurrently, and returns when all have finished.
  virtual void run(int n, const std::function<void(int)>& task) = 0;
  virtual int threads() const = 0;
};

/// Runs the tasks one after another on the calling thread.
class SerialExecutor final : public Executor {
 public:
  void run(int n, const std::function<void(int)>& task) override {
    for (int i = 0; i < n; ++i) task(i);
  }
  int threads() const override { return 1; }
};

}  // namespace elaston
