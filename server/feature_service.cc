#include "server/feature_service.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "server/admission_gate.h"
#include "server/detect_reactor.h"
#include "server/live_call.h"
#include "server/malloc_policy.h"
#include "server/match_reactor.h"
#include "server/memory_budget.h"
#include "server/metrics.h"
#include "server/resources.h"
#include "server/worker_pool.h"

namespace ridgeline {

// State shared by all calls; outlives every reactor.
class ServiceCore {
 public:
  explicit ServiceCore(const ServerOptions& options)
      : options(options),
        pool(options.workers > 0
                 ? options.workers
                 : DefaultWorkerCount(ReadOwnCgroupLimits(), UsableCpuCount())),
        gate(pool.threads() + std::max(0, options.queue_length)),
        memory(options.memory_budget_bytes > 0
                   ? options.memory_budget_bytes
                   : DefaultMemoryBudget(ReadOwnCgroupLimits(),
                                         PhysicalMemoryBytes())) {
    metrics.SetStateProbe([this] { return State(); });
    watchdog_ = std::thread([this] { WatchDeadlines(); });
  }
  ~ServiceCore() {
    {
      std::lock_guard<std::mutex> lock(watch_mu_);
      stop_watch_ = true;
    }
    watch_cv_.notify_all();
    watchdog_.join();
  }

  void Register(LiveCall* r) {
    std::lock_guard<std::mutex> lock(live_mu_);
    live_.insert(r);
  }
  void Unregister(LiveCall* r) {
    std::lock_guard<std::mutex> lock(live_mu_);
    live_.erase(r);
  }
  // Runs `f` on a referenced snapshot of the live calls, outside the
  // registry lock (f may call into gRPC, which may run callbacks inline).
  template <typename F>
  void ForEachLive(F f);

  std::string NewRequestId() {
    return absl::StrCat("srv-", absl::ToUnixMillis(absl::Now()), "-",
                        next_id_.fetch_add(1));
  }

  const ServerOptions options;
  WorkerPool pool;
  AdmissionGate gate;
  std::atomic<bool> draining{false};
  MemoryBudget memory;
  ServerMetrics metrics;

  ServiceState State() const {
    ServiceState s;
    s.in_flight = gate.in_flight();
    s.capacity = gate.capacity();
    s.queued = pool.queued();
    s.workers = pool.threads();
    s.workers_busy = pool.busy();
    s.draining = draining.load();
    s.memory_reserved_bytes = memory.reserved();
    s.memory_budget_bytes = memory.capacity();
    return s;
  }

  // What a call's reactor needs of the service.
  CallServices Services() {
    CallServices s;
    s.options = &options;
    s.pool = &pool;
    s.gate = &gate;
    s.draining = &draining;
    s.memory = &memory;
    s.metrics = &metrics;
    s.new_request_id = [this] { return NewRequestId(); };
    s.register_call = [this](LiveCall* c) { Register(c); };
    s.unregister_call = [this](LiveCall* c) { Unregister(c); };
    return s;
  }

 private:
  void WatchDeadlines();
  // Gives freed memory back once no request has run for a moment (the
  // malloc policy keeps it otherwise; server/malloc_policy.h).
  void TrimWhenIdle(absl::Time now);

  std::atomic<uint64_t> next_id_{1};
  std::mutex live_mu_;
  std::set<LiveCall*> live_;
  std::thread watchdog_;
  std::mutex watch_mu_;
  std::condition_variable watch_cv_;
  bool stop_watch_ = false;
  int64_t admitted_at_trim_ = 0;
  absl::Time last_busy_ = absl::InfinitePast();
};

template <typename F>
void ServiceCore::ForEachLive(F f) {
  std::vector<LiveCall*> snapshot;
  {
    std::lock_guard<std::mutex> lock(live_mu_);
    for (LiveCall* r : live_) {
      r->Ref();
      snapshot.push_back(r);
    }
  }
  for (LiveCall* r : snapshot) {
    f(r);
    r->Unref();
  }
}

void ServiceCore::WatchDeadlines() {
  std::unique_lock<std::mutex> lock(watch_mu_);
  while (!watch_cv_.wait_for(lock, std::chrono::milliseconds(100),
                             [this] { return stop_watch_; })) {
    lock.unlock();
    const absl::Time now = absl::Now();
    ForEachLive([now](LiveCall* r) { r->CheckDeadline(now); });
    TrimWhenIdle(now);
    lock.lock();
  }
}

void ServiceCore::TrimWhenIdle(absl::Time now) {
  constexpr absl::Duration kIdleBeforeTrim = absl::Seconds(1);
  if (gate.in_flight() > 0) {
    last_busy_ = now;
    return;
  }
  const int64_t admitted = gate.admitted();
  if (admitted == admitted_at_trim_ || now - last_busy_ < kIdleBeforeTrim) {
    return;
  }
  ReleaseFreeMemory();
  admitted_at_trim_ = admitted;
}

FeatureService::FeatureService(const ServerOptions& options)
    : core_(std::make_unique<ServiceCore>(options)) {}

FeatureService::~FeatureService() = default;

grpc::ServerBidiReactor<v1::DetectRequest, v1::DetectResponse>*
FeatureService::Detect(grpc::CallbackServerContext* context) {
  return NewDetectReactor(context, core_->Services());
}

grpc::ServerBidiReactor<v1::MatchRequest, v1::MatchResponse>*
FeatureService::Match(grpc::CallbackServerContext* context) {
  return NewMatchReactor(context, core_->Services());
}

void FeatureService::BeginDrain() { core_->draining.store(true); }

int FeatureService::InFlight() const { return core_->gate.in_flight(); }

int FeatureService::workers() const { return core_->pool.threads(); }

int64_t FeatureService::memory_budget_bytes() const {
  return core_->memory.capacity();
}

ServerMetrics& FeatureService::metrics() { return core_->metrics; }

void FeatureService::StopAll() {
  core_->ForEachLive([](LiveCall* r) { r->Stop(); });
}

}  // namespace ridgeline
