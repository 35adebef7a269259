#include "server/feature_service.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <new>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "core/detect.h"
#include "core/status_macros.h"
#include "core/stop_token.h"
#include "proto/grpc_status.h"
#include "proto/wire_conversion.h"
#include "server/admission_gate.h"
#include "server/call_admission.h"
#include "server/detect_job.h"
#include "server/live_call.h"
#include "server/match_reactor.h"
#include "server/request_log.h"
#include "server/worker_pool.h"

namespace ridgeline {

// Told to a client refused for capacity, in trailing metadata.

class DetectReactor;

// State shared by all calls; outlives every reactor.
class ServiceCore {
 public:
  explicit ServiceCore(const ServerOptions& options)
      : options(options),
        pool(options.workers > 0
                 ? options.workers
                 : std::max(1u, std::thread::hardware_concurrency())),
        gate(pool.threads() + std::max(0, options.queue_length)) {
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

  // What a Match call's reactor needs of the service.
  CallServices Services() {
    CallServices s;
    s.options = &options;
    s.pool = &pool;
    s.gate = &gate;
    s.draining = &draining;
    s.new_request_id = [this] { return NewRequestId(); };
    s.register_call = [this](LiveCall* c) { Register(c); };
    s.unregister_call = [this](LiveCall* c) { Unregister(c); };
    return s;
  }

 private:
  void WatchDeadlines();

  std::atomic<uint64_t> next_id_{1};
  std::mutex live_mu_;
  std::set<LiveCall*> live_;
  std::thread watchdog_;
  std::mutex watch_mu_;
  std::condition_variable watch_cv_;
  bool stop_watch_ = false;
};

class DetectReactor final
    : public grpc::ServerBidiReactor<v1::DetectRequest, v1::DetectResponse>,
      public LiveCall {
 public:
  DetectReactor(grpc::CallbackServerContext* context, ServiceCore* core)
      : context_(context),
        core_(core),
        start_(absl::Now()),
        stop_(CallDeadline(context, start_,
                           core->options.max_request_duration)) {
    log_.peer = context->peer();
    core_->Register(this);
    if (grpc::Status refused = AdmitCall(context, core_->options,
                                         core_->draining.load(), core_->gate,
                                         slot_);
        !refused.ok()) {
      RequestFinish(std::move(refused));
      return;
    }
    StartRead(&request_);
    // Only now may other threads (watchdog, drain) finish the call: never
    // between a Finish and this constructor's StartRead.
    started_.store(true);
  }

  void OnReadDone(bool ok) override {
    absl::Status problem;
    bool submit = false;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (finish_requested_ || phase_ != Phase::kReceiving) return;
      if (!ok) {
        // The client closed its side (or the call died: OnCancel handles).
        if (context_->IsCancelled()) return;
        if (!have_header_) {
          problem = absl::InvalidArgumentError(
              "the request stream ended without a header");
        } else if (buffer_.size() < header_.total_bytes()) {
          problem = absl::InvalidArgumentError(absl::StrCat(
              "truncated upload: received ", buffer_.size(), " of the ",
              header_.total_bytes(), " bytes the header declared"));
        } else {
          phase_ = Phase::kQueued;
          submit = true;
        }
      } else {
        try {
          problem = Accept(request_);
        } catch (const std::bad_alloc&) {
          problem = absl::ResourceExhaustedError(
              "the server is out of memory for this upload");
        }
      }
    }
    if (!problem.ok()) {
      RequestFinish(ToGrpcStatus(problem));
    } else if (submit) {
      queued_at_ = absl::Now();
      core_->pool.Submit([this] { Work(); });
    } else {
      StartRead(&request_);
    }
  }

  void OnWriteDone(bool ok) override {
    const v1::DetectResponse* next = nullptr;
    bool finish = false;
    {
      std::lock_guard<std::mutex> lock(mu_);
      outbox_.pop_front();
      if (!ok) outbox_.clear();  // The client is gone; OnCancel stops work.
      if (!outbox_.empty()) {
        next = &outbox_.front();
      } else {
        writing_ = false;
        finish = finish_requested_ && !finished_;
        if (finish) finished_ = true;
      }
    }
    if (next != nullptr) {
      StartWrite(next);
    } else if (finish) {
      FinishNow();
    }
  }

  void OnCancel() override {
    stop_.RequestStop();
    // A worker that owns the call finishes it itself, promptly, since the
    // stop token fired.
    FinishIfReceiving(grpc::Status(grpc::StatusCode::CANCELLED,
                                   "the client cancelled the call"));
  }

  void OnDone() override {
    core_->Unregister(this);
    slot_.Release();
    Unref();
  }

  // For ServiceCore's snapshots: keeps `this` alive while it is used.
  void Ref() override { refs_.fetch_add(1); }
  void Unref() override {
    if (refs_.fetch_sub(1) == 1) delete this;
  }

  // Ends an upload that outlived its deadline (a detection's own stop token
  // watches the deadline while it runs).
  void CheckDeadline(absl::Time now) override {
    if (now < stop_.deadline()) return;
    FinishIfReceiving(grpc::Status(
        grpc::StatusCode::DEADLINE_EXCEEDED,
        "the upload did not complete before the call's deadline or the "
        "server's maximum request duration"));
  }

  // Draining past its grace period.
  void Stop() override {
    stop_.RequestStop();
    FinishIfReceiving(grpc::Status(grpc::StatusCode::UNAVAILABLE,
                                   "the server is shutting down"));
  }

 private:
  enum class Phase { kReceiving, kQueued, kWorking };

  ~DetectReactor() override = default;

  // One request message while receiving; under mu_.
  absl::Status Accept(const v1::DetectRequest& request) {
    switch (request.kind_case()) {
      case v1::DetectRequest::kHeader: {
        if (have_header_) {
          return absl::InvalidArgumentError("a second header arrived");
        }
        const v1::DetectHeader& h = request.header();
        RIDGELINE_RETURN_IF_ERROR(CheckRequestId(h.request_id()));
        log_.request_id =
            h.request_id().empty() ? core_->NewRequestId() : h.request_id();
        if (h.encoding() != v1::MESH_ENCODING_DRACO) {
          return absl::InvalidArgumentError(absl::StrCat(
              "unsupported encoding ", static_cast<int>(h.encoding()),
              "; only MESH_ENCODING_DRACO is accepted"));
        }
        if (h.total_bytes() == 0) {
          return absl::InvalidArgumentError("total_bytes must be positive");
        }
        if (h.total_bytes() >
            static_cast<uint64_t>(core_->options.max_upload_bytes)) {
          return absl::ResourceExhaustedError(absl::StrCat(
              "the mesh is ", h.total_bytes(),
              " bytes; this server accepts at most ",
              core_->options.max_upload_bytes, " (--max_upload_bytes)"));
        }
        if (!h.sha256().empty() && h.sha256().size() != 32) {
          return absl::InvalidArgumentError(absl::StrCat(
              "sha256 must be empty or 32 raw bytes, got ", h.sha256().size()));
        }
        // Bad parameters cost no upload.
        if (absl::Status s =
                ValidateDetectOptions(OptionsFromProto(h.parameters()));
            !s.ok()) {
          return s;
        }
        header_ = h;
        have_header_ = true;
        // Grown as chunks arrive, so a header alone cannot claim memory.
        buffer_.reserve(std::min<uint64_t>(h.total_bytes(), kInitialBufferBytes));
        return absl::OkStatus();
      }
      case v1::DetectRequest::kChunk: {
        if (!have_header_) {
          return absl::InvalidArgumentError(
              "the first message must be a header");
        }
        const std::string& chunk = request.chunk();
        if (chunk.size() > header_.total_bytes() - buffer_.size()) {
          return absl::InvalidArgumentError(absl::StrCat(
              "the chunks exceed the ", header_.total_bytes(),
              " bytes the header declared"));
        }
        buffer_ += chunk;
        log_.received_bytes = static_cast<int64_t>(buffer_.size());
        return absl::OkStatus();
      }
      default:
        return absl::InvalidArgumentError("an empty request message");
    }
  }

  // The worker's part. The call stays alive until RequestFinish below (only
  // this path finishes a call once it left kReceiving).
  void Work() {
    const absl::Time began = absl::Now();
    log_.queue_seconds = absl::ToDoubleSeconds(began - queued_at_);
    DetectJob job;
    {
      std::lock_guard<std::mutex> lock(mu_);
      phase_ = Phase::kWorking;
      job.encoded = std::move(buffer_);
      job.sha256 = header_.sha256();
      job.options = OptionsFromProto(header_.parameters());
    }
    grpc::Status status;
    try {
      RunControl control;
      control.stop = &stop_;
      control.progress = [this](std::string_view stage, double fraction) {
        v1::DetectResponse response;
        response.mutable_progress()->set_stage(std::string(stage));
        response.mutable_progress()->set_fraction(fraction);
        Enqueue(std::move(response));
      };
      absl::StatusOr<DetectionResult> result =
          RunDetectJob(job, MeshLimits{core_->options.max_vertices,
                                       core_->options.max_faces},
                       control);
      log_.work_seconds = absl::ToDoubleSeconds(absl::Now() - began);
      if (result.ok()) {
        log_.vertices = result->vertices;
        log_.faces = result->faces;
        log_.feature_edges = static_cast<int64_t>(result->edges.size());
        log_.curves = static_cast<int64_t>(result->curves.size());
        for (v1::DetectResponse& r : ResultToResponses(
                 *result, log_.request_id,
                 static_cast<int64_t>(job.encoded.size()))) {
          Enqueue(std::move(r));
        }
      } else if (result.status().code() == absl::StatusCode::kCancelled &&
                 core_->draining.load()) {
        status = grpc::Status(grpc::StatusCode::UNAVAILABLE,
                              "the server shut down during the detection");
      } else {
        status = ToGrpcStatus(result.status());
      }
    } catch (const std::exception& e) {
      status = grpc::Status(grpc::StatusCode::INTERNAL,
                            absl::StrCat("internal error: ", e.what()));
    } catch (...) {
      status = grpc::Status(grpc::StatusCode::INTERNAL, "internal error");
    }
    RequestFinish(status);  // `this` may be gone after this line.
  }

  void Enqueue(v1::DetectResponse response) {
    const v1::DetectResponse* next = nullptr;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (finish_requested_) return;
      // Only the newest unsent progress matters to a slow reader.
      if (response.has_progress() && outbox_.size() >= 2 &&
          outbox_.back().has_progress()) {
        outbox_.back() = std::move(response);
        return;
      }
      outbox_.push_back(std::move(response));
      if (writing_) return;
      writing_ = true;
      next = &outbox_.front();
    }
    StartWrite(next);
  }

  // Finishes the call now if it is still receiving. Checked and decided
  // under one lock: once a worker owns the call, only the worker may finish
  // it (the reactor must outlive the queued job).
  void FinishIfReceiving(grpc::Status status) {
    if (!started_.load()) return;  // Refused in the constructor, or starting.
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (phase_ != Phase::kReceiving || finish_requested_) return;
      finish_requested_ = true;
      finished_ = true;  // Nothing is written while receiving.
      final_status_ = std::move(status);
    }
    FinishNow();
  }

  // Finishes once, after the queued responses are written.
  void RequestFinish(grpc::Status status) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (finish_requested_) return;
      finish_requested_ = true;
      final_status_ = std::move(status);
      if (writing_) return;  // OnWriteDone finishes.
      finished_ = true;
    }
    FinishNow();
  }

  void FinishNow() {
    log_.finished = absl::Now();
    log_.total_seconds = absl::ToDoubleSeconds(log_.finished - start_);
    log_.status = absl::StatusCodeToString(
        static_cast<absl::StatusCode>(final_status_.error_code()));
    log_.message = final_status_.error_message();
    WriteRequestLog(log_);
    slot_.Release();
    Finish(final_status_);
  }

  grpc::CallbackServerContext* const context_;
  ServiceCore* const core_;
  const absl::Time start_;
  StopToken stop_;
  std::atomic<int> refs_{1};  // gRPC's, dropped in OnDone.
  std::atomic<bool> started_{false};
  AdmissionSlot slot_;
  absl::Time queued_at_;
  RequestLogEntry log_;

  std::mutex mu_;
  Phase phase_ = Phase::kReceiving;
  v1::DetectRequest request_;
  bool have_header_ = false;
  v1::DetectHeader header_;
  std::string buffer_;
  std::deque<v1::DetectResponse> outbox_;  // front() is being written.
  bool writing_ = false;
  bool finish_requested_ = false;
  bool finished_ = false;
  grpc::Status final_status_;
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
    lock.lock();
  }
}

FeatureService::FeatureService(const ServerOptions& options)
    : core_(std::make_unique<ServiceCore>(options)) {}

FeatureService::~FeatureService() = default;

grpc::ServerBidiReactor<v1::DetectRequest, v1::DetectResponse>*
FeatureService::Detect(grpc::CallbackServerContext* context) {
  return new DetectReactor(context, core_.get());
}

grpc::ServerBidiReactor<v1::MatchRequest, v1::MatchResponse>*
FeatureService::Match(grpc::CallbackServerContext* context) {
  return NewMatchReactor(context, core_->Services());
}

void FeatureService::BeginDrain() { core_->draining.store(true); }

int FeatureService::InFlight() const { return core_->gate.in_flight(); }

void FeatureService::StopAll() {
  core_->ForEachLive([](LiveCall* r) { r->Stop(); });
}

}  // namespace ridgeline
