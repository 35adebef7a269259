#include "server/metrics.h"

#include <mutex>
#include <utility>
#include <vector>

#include "absl/strings/match.h"
#include "prometheus/metric_family.h"

namespace ridgeline {
namespace {

// From a millisecond upload to a ten-minute detection, seconds.
const prometheus::Histogram::BucketBoundaries& LatencyBuckets() {
  static const auto* buckets = new prometheus::Histogram::BucketBoundaries{
      0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5,
      1,     2.5,    5,     10,   25,    60,   150, 300,  600};
  return *buckets;
}

prometheus::MetricFamily Gauge(std::string name, std::string help,
                               double value) {
  prometheus::MetricFamily family;
  family.name = std::move(name);
  family.help = std::move(help);
  family.type = prometheus::MetricType::Gauge;
  prometheus::ClientMetric metric;
  metric.gauge.value = value;
  family.metric.push_back(std::move(metric));
  return family;
}

// The code absl::StatusCodeToString named (the log entry's status).
absl::StatusCode CodeNamed(const std::string& name) {
  for (int c = 0; c <= static_cast<int>(absl::StatusCode::kUnauthenticated);
       ++c) {
    if (absl::StatusCodeToString(static_cast<absl::StatusCode>(c)) == name) {
      return static_cast<absl::StatusCode>(c);
    }
  }
  return absl::StatusCode::kUnknown;
}

}  // namespace

// Gauges computed from the probe when scraped.
class ServerMetrics::StateGauges final : public prometheus::Collectable {
 public:
  void SetProbe(std::function<ServiceState()> probe) {
    std::lock_guard<std::mutex> lock(mu_);
    probe_ = std::move(probe);
  }

  std::vector<prometheus::MetricFamily> Collect() const override {
    ServiceState s;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (probe_) s = probe_();
    }
    return {
        Gauge("ridgeline_in_flight_calls",
              "Admitted Detect and Match calls not yet finished", s.in_flight),
        Gauge("ridgeline_admission_capacity",
              "Calls admitted at once (workers + queue_length)", s.capacity),
        Gauge("ridgeline_queue_depth", "Jobs waiting for a worker", s.queued),
        Gauge("ridgeline_workers", "Detection worker threads", s.workers),
        Gauge("ridgeline_workers_busy", "Workers running a job",
              s.workers_busy),
        Gauge("ridgeline_draining", "1 once SIGTERM started the drain",
              s.draining ? 1 : 0),
        Gauge("ridgeline_memory_reserved_bytes",
              "Memory admitted requests hold against the budget",
              static_cast<double>(s.memory_reserved_bytes)),
        Gauge("ridgeline_memory_budget_bytes", "The memory budget",
              static_cast<double>(s.memory_budget_bytes)),
    };
  }

 private:
  mutable std::mutex mu_;
  std::function<ServiceState()> probe_;
};

std::string RejectionReason(absl::StatusCode code, absl::string_view message) {
  switch (code) {
    case absl::StatusCode::kUnauthenticated:
      return "unauthenticated";
    case absl::StatusCode::kUnavailable:
      return absl::StrContains(message, "draining") ? "draining" : "";
    case absl::StatusCode::kResourceExhausted:
      break;
    default:
      return "";
  }
  if (absl::StrContains(message, "at capacity")) return "capacity";
  const size_t flag = message.find("(--");
  if (flag != absl::string_view::npos) {
    const size_t end = message.find(')', flag);
    if (end != absl::string_view::npos) {
      return std::string(message.substr(flag + 3, end - flag - 3));
    }
  }
  return "out_of_memory";
}

ServerMetrics::ServerMetrics()
    : registry_(std::make_shared<prometheus::Registry>()),
      gauges_(std::make_shared<StateGauges>()),
      requests_(prometheus::BuildCounter()
                    .Name("ridgeline_requests_total")
                    .Help("Finished calls by rpc and gRPC status code")
                    .Register(*registry_)),
      rejections_(prometheus::BuildCounter()
                      .Name("ridgeline_rejections_total")
                      .Help("Calls refused, by rpc and reason")
                      .Register(*registry_)),
      received_bytes_(prometheus::BuildCounter()
                          .Name("ridgeline_received_bytes_total")
                          .Help("Encoded mesh bytes received, by rpc")
                          .Register(*registry_)),
      triangles_(prometheus::BuildCounter()
                     .Name("ridgeline_triangles_processed_total")
                     .Help("Triangles of meshes processed successfully")
                     .Register(*registry_)),
      call_seconds_(prometheus::BuildHistogram()
                        .Name("ridgeline_request_duration_seconds")
                        .Help("Whole call, start to finish, by rpc")
                        .Register(*registry_)),
      stage_seconds_(prometheus::BuildHistogram()
                         .Name("ridgeline_stage_duration_seconds")
                         .Help("Time in each stage: queue (waiting for a "
                               "worker), decode, then detection's stages")
                         .Register(*registry_)) {}

std::shared_ptr<prometheus::Collectable> ServerMetrics::gauges() const {
  return gauges_;
}

void ServerMetrics::SetStateProbe(std::function<ServiceState()> probe) {
  gauges_->SetProbe(std::move(probe));
}

void ServerMetrics::RecordCall(const RequestLogEntry& e) {
  requests_.Add({{"rpc", e.event}, {"code", e.status}}).Increment();
  call_seconds_.Add({{"rpc", e.event}}, LatencyBuckets())
      .Observe(e.total_seconds);
  received_bytes_.Add({{"rpc", e.event}})
      .Increment(static_cast<double>(e.received_bytes));
  const std::string reason = RejectionReason(CodeNamed(e.status), e.message);
  if (!reason.empty()) {
    rejections_.Add({{"rpc", e.event}, {"reason", reason}}).Increment();
  }
  if (e.status == "OK") {
    if (e.faces > 0) triangles_.Add({}).Increment(static_cast<double>(e.faces));
    stage_seconds_.Add({{"rpc", e.event}, {"stage", "queue"}}, LatencyBuckets())
        .Observe(e.queue_seconds);
    for (const StageTiming& t : e.stages) {
      stage_seconds_
          .Add({{"rpc", e.event}, {"stage", t.stage}}, LatencyBuckets())
          .Observe(t.seconds);
    }
  }
}

}  // namespace ridgeline
