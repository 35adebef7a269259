#ifndef RIDGELINE_SERVER_WORKER_POOL_H_
#define RIDGELINE_SERVER_WORKER_POOL_H_

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ridgeline {

// A fixed set of threads running queued jobs in FIFO order: where detection
// runs, so that no gRPC thread ever computes. The queue is not bounded here;
// the service's admission gate bounds how many jobs can exist at once.
// Thread-safe. The destructor runs every queued job, then joins. On Linux
// the threads are named "rl-worker", so that perf (--sort comm) and top -H
// tell detection from gRPC's threads and from in-process clients.
class WorkerPool {
 public:
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  void Submit(std::function<void()> job);
  int threads() const { return static_cast<int>(threads_.size()); }
  // Jobs submitted and not yet started; threads running a job. For the
  // metrics' gauges, so a snapshot, not a promise.
  int queued() const;
  int busy() const { return busy_.load(); }

 private:
  void Run();

  mutable std::mutex mu_;
  std::atomic<int> busy_{0};
  std::condition_variable wake_;
  std::deque<std::function<void()>> jobs_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_WORKER_POOL_H_
