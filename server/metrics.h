#ifndef RIDGELINE_SERVER_METRICS_H_
#define RIDGELINE_SERVER_METRICS_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "prometheus/collectable.h"
#include "prometheus/counter.h"
#include "prometheus/family.h"
#include "prometheus/histogram.h"
#include "prometheus/registry.h"
#include "server/request_log.h"

namespace ridgeline {

// The service's state as the gauges report it, read at each scrape.
struct ServiceState {
  int in_flight = 0;  // Admitted calls not yet finished.
  int capacity = 0;   // workers + queue_length.
  int queued = 0;     // Jobs waiting for a worker.
  int workers = 0;
  int workers_busy = 0;
  bool draining = false;
  int64_t memory_reserved_bytes = 0;
  int64_t memory_budget_bytes = 0;
};

// Why a finished call counts as refused rather than served or failed, for
// ridgeline_rejections_total: "draining", "unauthenticated", "capacity",
// "out_of_memory", or the limit flag a RESOURCE_EXHAUSTED message names
// (every size refusal names its flag, e.g. "(--max_faces)" ->
// "max_faces"); empty for anything else.
std::string RejectionReason(absl::StatusCode code, absl::string_view message);

// The server's Prometheus metrics (names and labels: server/CONFIGURATION.md).
// Counters and histograms are fed by RecordCall as each call finishes; the
// gauges call the state probe at scrape time, so the hot path never updates
// them. Thread-safe.
class ServerMetrics {
 public:
  ServerMetrics();

  // Reads the service's state at each scrape; set once, before serving.
  void SetStateProbe(std::function<ServiceState()> probe);

  // Counts one finished call: requests by rpc and status code, call and
  // per-stage latency, bytes received, triangles processed and rejections.
  void RecordCall(const RequestLogEntry& entry);

  // What an HTTP exposer serves: counters, histograms and the gauges.
  std::shared_ptr<prometheus::Collectable> registry() const {
    return registry_;
  }
  std::shared_ptr<prometheus::Collectable> gauges() const;

 private:
  class StateGauges;

  std::shared_ptr<prometheus::Registry> registry_;
  std::shared_ptr<StateGauges> gauges_;
  prometheus::Family<prometheus::Counter>& requests_;
  prometheus::Family<prometheus::Counter>& rejections_;
  prometheus::Family<prometheus::Counter>& received_bytes_;
  prometheus::Family<prometheus::Counter>& triangles_;
  prometheus::Family<prometheus::Histogram>& call_seconds_;
  prometheus::Family<prometheus::Histogram>& stage_seconds_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_METRICS_H_
