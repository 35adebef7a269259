#include "server/worker_pool.h"

#include <pthread.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

// Long enough never to be reached on a working pool; only a deadlocked one
// ends a wait this way (and the test then fails instead of hanging).
constexpr auto kHangGuard = std::chrono::seconds(50);

// A gate jobs wait at until the test opens it.
class Gate {
 public:
  void Open() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      open_ = true;
    }
    cv_.notify_all();
  }
  bool Wait() {
    std::unique_lock<std::mutex> lock(mu_);
    return cv_.wait_for(lock, kHangGuard, [this] { return open_; });
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  bool open_ = false;
};

TEST(WorkerPoolTest, AtLeastOneThread) {
  EXPECT_EQ(WorkerPool(0).threads(), 1);
  EXPECT_EQ(WorkerPool(-3).threads(), 1);
  EXPECT_EQ(WorkerPool(3).threads(), 3);
}

// One thread runs the queue in order, and the destructor runs what is
// still queued before it joins.
TEST(WorkerPoolTest, RunsQueuedJobsInOrderAndAllBeforeDestruction) {
  Gate gate;
  std::vector<int> order;  // Written by the one worker only.
  {
    WorkerPool pool(1);
    pool.Submit([&] { EXPECT_TRUE(gate.Wait()); });
    for (int i = 0; i < 10; ++i)
      pool.Submit([&order, i] { order.push_back(i); });
    gate.Open();
  }
  EXPECT_THAT(order, ::testing::ElementsAre(0, 1, 2, 3, 4, 5, 6, 7, 8, 9));
}

// Three jobs that each wait for all three can only finish if three threads
// run them at once.
TEST(WorkerPoolTest, ThreadsRunJobsConcurrently) {
  constexpr int kThreads = 3;
  std::mutex mu;
  std::condition_variable cv;
  int arrived = 0;
  std::atomic<int> met{0};
  {
    WorkerPool pool(kThreads);
    for (int i = 0; i < kThreads; ++i) {
      pool.Submit([&] {
        std::unique_lock<std::mutex> lock(mu);
        ++arrived;
        cv.notify_all();
        if (cv.wait_for(lock, kHangGuard,
                        [&] { return arrived == kThreads; })) {
          ++met;
        }
      });
    }
  }
  EXPECT_EQ(met.load(), kThreads);
}

TEST(WorkerPoolTest, JobsMaySubmitJobs) {
  std::atomic<int> ran{0};
  {
    WorkerPool pool(2);
    pool.Submit([&] {
      ++ran;
      pool.Submit([&] { ++ran; });
    });
  }
  EXPECT_EQ(ran.load(), 2);
}

#if defined(__linux__)
TEST(WorkerPoolTest, ThreadsAreNamedForProfilers) {
  std::string name;
  {
    WorkerPool pool(1);
    pool.Submit([&] {
      char buffer[16] = {0};
      pthread_getname_np(pthread_self(), buffer, sizeof(buffer));
      name = buffer;
    });
  }
  EXPECT_EQ(name, "rl-worker");
}
#endif

}  // namespace
}  // namespace ridgeline
