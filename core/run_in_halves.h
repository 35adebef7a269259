#ifndef RIDGELINE_CORE_RUN_IN_HALVES_H_
#define RIDGELINE_CORE_RUN_IN_HALVES_H_

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>

#include "absl/status/status.h"
#include "core/stop_token.h"

namespace ridgeline {

// Below this many elements a second thread costs more than it saves.
inline constexpr size_t kParallelMin = 1 << 15;

// Runs body(begin, end, half) over the two fixed halves of [0, n), in
// chunks of kStopPollCheapSteps elements (each element's work should be
// small; the stop token is checked between chunks): the second half
// (half = 1) on a helper thread when n is large, else both on this thread.
// Within a half, chunks run in index order. The split is by index, not by
// timing, so a body that writes only its own elements' slots (or per-half
// totals) gives the same result either way: deterministic. Stops early (both
// halves) once `stop` fires and returns its status.
template <typename Body>
absl::Status RunInHalves(size_t n, const StopToken* stop, const Body& body) {
  std::atomic<bool> stopped{false};
  auto run = [&](size_t begin, size_t end, int half) {
    for (size_t chunk = begin; chunk < end; chunk += kStopPollCheapSteps) {
      if (stopped.load(std::memory_order_relaxed)) return;
      if (stop != nullptr && !stop->Check().ok()) {
        stopped.store(true, std::memory_order_relaxed);
        return;
      }
      body(chunk, std::min(end, chunk + kStopPollCheapSteps), half);
    }
  };
  const size_t mid = n / 2;
  if (n >= kParallelMin) {
    std::thread helper(run, mid, n, 1);
    run(0, mid, 0);
    helper.join();
  } else {
    run(0, mid, 0);
    run(mid, n, 1);
  }
  if (stopped.load(std::memory_order_relaxed)) return stop->Check();
  return absl::OkStatus();
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_RUN_IN_HALVES_H_
