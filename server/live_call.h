#ifndef RIDGELINE_SERVER_LIVE_CALL_H_
#define RIDGELINE_SERVER_LIVE_CALL_H_

#include <atomic>
#include <functional>
#include <string>

#include "absl/time/time.h"
#include "server/admission_gate.h"
#include "server/memory_budget.h"
#include "server/metrics.h"
#include "server/server_options.h"
#include "server/worker_pool.h"

namespace ridgeline {

// A running call (Detect or Match) as the service's registry sees it: the
// deadline watchdog and the drain reach every call through this.
class LiveCall {
 public:
  virtual ~LiveCall() = default;
  // Keep the call alive while the registry's snapshot uses it.
  virtual void Ref() = 0;
  virtual void Unref() = 0;
  // Ends an upload that outlived its deadline.
  virtual void CheckDeadline(absl::Time now) = 0;
  // Draining past its grace period: stop the work, end the call.
  virtual void Stop() = 0;
};

// What the service shares with each call's reactor. All pointers outlive
// every call.
struct CallServices {
  const ServerOptions* options = nullptr;
  WorkerPool* pool = nullptr;
  AdmissionGate* gate = nullptr;
  const std::atomic<bool>* draining = nullptr;
  MemoryBudget* memory = nullptr;
  ServerMetrics* metrics = nullptr;
  std::function<std::string()> new_request_id;
  std::function<void(LiveCall*)> register_call;
  std::function<void(LiveCall*)> unregister_call;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_LIVE_CALL_H_
