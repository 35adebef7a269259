#ifndef RIDGELINE_CORE_STOP_TOKEN_H_
#define RIDGELINE_CORE_STOP_TOKEN_H_

#include <atomic>
#include <cstddef>

#include "absl/status/status.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"

namespace ridgeline {

// Lets another thread (the server, on client cancel or deadline) stop a
// running detection. The core calls Check() between stages and every few
// thousand iterations of its long loops; Check() is a relaxed atomic load plus
// a clock read only when a deadline is set, so it is cheap to call often.
// Thread-safe.
class StopToken {
 public:
  StopToken() = default;
  explicit StopToken(absl::Time deadline) : deadline_(deadline) {}

  // Asks the detection to stop at its next check; Check() then returns
  // Cancelled.
  void RequestStop() { stop_requested_.store(true, std::memory_order_relaxed); }
  bool stop_requested() const {
    return stop_requested_.load(std::memory_order_relaxed);
  }

  absl::Time deadline() const { return deadline_; }

  // OK while the work may go on; Cancelled once RequestStop() was called;
  // DeadlineExceeded once the deadline has passed.
  absl::Status Check() const {
    if (stop_requested()) return absl::CancelledError("detection cancelled");
    if (deadline_ != absl::InfiniteFuture() && absl::Now() >= deadline_) {
      return absl::DeadlineExceededError("detection passed its deadline");
    }
    return absl::OkStatus();
  }

 private:
  std::atomic<bool> stop_requested_{false};
  absl::Time deadline_ = absl::InfiniteFuture();
};

// `stop->Check()`, or OK when there is no token.
inline absl::Status CheckStop(const StopToken* stop) {
  return stop != nullptr ? stop->Check() : absl::OkStatus();
}

// How many cheap (O(1)) loop steps run between two stop checks. A check is
// a relaxed load, plus a clock read with a deadline: once in 16k steps it
// costs nothing, and 16k such steps take far under a millisecond. A loop
// whose steps are heavy counts its own unit instead (seeds, curve pairs).
inline constexpr size_t kStopPollCheapSteps = size_t{1} << 14;

// For a loop of O(1) steps: `stop`'s verdict at every kStopPollCheapSteps-th
// step i (i = 0 included); OK at the others and without a token.
inline absl::Status PollStop(const StopToken* stop, size_t i) {
  return i % kStopPollCheapSteps == 0 ? CheckStop(stop) : absl::OkStatus();
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_STOP_TOKEN_H_
