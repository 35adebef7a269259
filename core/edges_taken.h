#ifndef RIDGELINE_CORE_EDGES_TAKEN_H_
#define RIDGELINE_CORE_EDGES_TAKEN_H_

#include <cstddef>
#include <vector>

#include "absl/status/statusor.h"
#include "core/stop_token.h"

namespace ridgeline {

// The edges e for which take(e), ascending: among `among` (ascending) when
// it is given, which must then hold every edge take() would take, else
// among all `n_edges`, polling `stop` as the scan goes. A stage that looks
// only at edges above some angle reads a list an earlier stage made (a few
// thousand edges on a clean 1M-triangle mesh) instead of scanning 1.5M
// again. Errors: Cancelled / DeadlineExceeded from `stop`.
template <typename Take>
absl::StatusOr<std::vector<int>> EdgesTaken(size_t n_edges,
                                            const std::vector<int>* among,
                                            const StopToken* stop,
                                            const Take& take) {
  std::vector<int> out;
  if (among != nullptr) {
    for (int e : *among) {
      if (take(e)) out.push_back(e);
    }
    return out;
  }
  for (size_t e = 0; e < n_edges; ++e) {
    if (absl::Status s = PollStop(stop, e); !s.ok()) return s;
    if (take(static_cast<int>(e))) out.push_back(static_cast<int>(e));
  }
  return out;
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_EDGES_TAKEN_H_
