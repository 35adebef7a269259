#ifndef RIDGELINE_SERVER_STREAMING_CALL_H_
#define RIDGELINE_SERVER_STREAMING_CALL_H_

#include <atomic>
#include <chrono>
#include <deque>
#include <exception>
#include <mutex>
#include <new>
#include <optional>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "core/detect.h"
#include "core/stop_token.h"
#include "grpcpp/grpcpp.h"
#include "proto/grpc_status.h"
#include "ridgeline/v1/feature_service.pb.h"
#include "server/call_admission.h"
#include "server/call_time_bounds.h"
#include "server/detect_job.h"
#include "server/live_call.h"
#include "server/memory_budget.h"
#include "server/request_log.h"

namespace ridgeline {

// The life of one streaming call, Detect's or Match's: admission, the
// upload (one message at a time, checked as it comes), the queued job on
// the worker pool, the responses written in order while the job runs, and
// one Finish. A derived reactor supplies only what its rpc means: how a
// request message is accepted, when the upload is complete, and the job.
//
// Who may finish. While the call is receiving, whoever ends it first (the
// reactor on a bad message or end of stream, the watchdog on the deadline,
// the drain, a cancel); once a worker owns the job (kQueued, kWorking),
// only the worker, when the job returns: the reactor must outlive the job
// that points at it. The phase and the finish are decided under one lock
// (FinishIfReceiving), so the two can never both happen.
//
// What the log says is what the client got: when the client cancels, its
// deadline passes, the server shuts down or a response write fails, the
// status the client saw (lost_) replaces the one the job returned.
//
// Threads: gRPC's callbacks, one worker, the watchdog and the drain. mu_
// guards the phase, the upload, the outbox and the finish flags; gRPC is
// never called with mu_ held (it may run callbacks inline).
template <typename Request, typename Response>
class StreamingCall : public grpc::ServerBidiReactor<Request, Response>,
                      public LiveCall {
 public:
  void OnReadDone(bool ok) override {
    absl::Status problem;
    bool submit = false;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (finish_requested_ || phase_ != Phase::kReceiving) return;
      if (ok) {
        bounds_.OnMessage(static_cast<int64_t>(request_.ByteSizeLong()),
                          absl::Now());
      }
      if (!ok) {
        // The client closed its side (or the call died: OnCancel handles).
        if (context_->IsCancelled()) return;
        problem = UploadComplete();
        if (problem.ok()) {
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
      services_.pool->Submit([this] { Work(); });
    } else {
      this->StartRead(&request_);
    }
  }

  void OnWriteDone(bool ok) override {
    const Response* next = nullptr;
    bool finish = false;
    {
      std::lock_guard<std::mutex> lock(mu_);
      outbox_.pop_front();
      bounds_.OnWriteDone();
      if (!ok) {
        outbox_.clear();  // The client is gone; OnCancel stops work.
        NoteLost(stopped_by_server_.load()
                     ? grpc::Status(grpc::StatusCode::UNAVAILABLE,
                                    "the server shut down before the "
                                    "responses were sent")
                     : grpc::Status(grpc::StatusCode::CANCELLED,
                                    "the client went away before reading "
                                    "its responses"));
      }
      if (!outbox_.empty()) {
        next = &outbox_.front();
        bounds_.OnWriteStarted(absl::Now());
      } else {
        writing_ = false;
        finish = finish_requested_ && !finished_;
        if (finish) finished_ = true;
      }
    }
    if (next != nullptr) {
      this->StartWrite(next);
    } else if (finish) {
      FinishNow();
    }
  }

  void OnCancel() override {
    stop_.RequestStop();
    {
      std::lock_guard<std::mutex> lock(mu_);
      NoteLost(CancelSeenByClient());
    }
    // A worker that owns the call finishes it itself, promptly, since the
    // stop token fired.
    FinishIfReceiving(grpc::Status(grpc::StatusCode::CANCELLED,
                                   "the client cancelled the call"));
  }

  void OnDone() override {
    // The context dies after OnDone: wait out a watchdog's TryCancel.
    { std::lock_guard<std::recursive_mutex> lock(cancel_mu_); }
    services_.unregister_call(this);
    slot_.Release();
    Unref();
  }

  // For the registry's snapshots: keeps `this` alive while it is used.
  void Ref() override { refs_.fetch_add(1); }
  void Unref() override {
    if (refs_.fetch_sub(1) == 1) delete this;
  }

  // Ends an upload past its deadline or its idle / rate bounds (a job's
  // own stop token watches the deadline while it runs), and cancels a call
  // whose client has not taken a response for --write_timeout.
  void CheckDeadline(absl::Time now) override {
    absl::Status upload;
    absl::Status write;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (finished_) return;
      if (phase_ == Phase::kReceiving) {
        upload = bounds_.CheckUpload(now);
      } else if (!lost_.has_value()) {
        write = bounds_.CheckWrite(now);
        if (!write.ok()) NoteLost(ToGrpcStatus(write));
      }
    }
    if (now >= stop_.deadline()) {
      FinishIfReceiving(grpc::Status(
          grpc::StatusCode::DEADLINE_EXCEEDED,
          "the upload did not complete before the call's deadline or the "
          "server's maximum request duration"));
    } else if (!upload.ok()) {
      FinishIfReceiving(ToGrpcStatus(upload));
    }
    if (!write.ok()) {
      // The pending write then fails (OnWriteDone), the job stops (OnCancel)
      // and the call finishes, releasing its slot and its responses.
      stop_.RequestStop();
      std::lock_guard<std::recursive_mutex> lock(cancel_mu_);
      context_->TryCancel();
    }
  }

  // Draining past its grace period.
  void Stop() override {
    stopped_by_server_.store(true);
    stop_.RequestStop();
    FinishIfReceiving(grpc::Status(grpc::StatusCode::UNAVAILABLE,
                                   "the server is shutting down"));
  }

 protected:
  // `event` names the rpc in the request log ("detect", "match").
  StreamingCall(grpc::CallbackServerContext* context,
                const CallServices& services, const char* event)
      : context_(context),
        services_(services),
        start_(absl::Now()),
        stop_(CallDeadline(context, start_,
                           services.options->max_request_duration)),
        bounds_(*services.options, start_) {
    log_.event = event;
    log_.peer = context->peer();
  }
  ~StreamingCall() override = default;

  // The derived constructor's last step (virtual calls are only safe once
  // the derived object exists): registers the call, admits it or finishes
  // it refused, and starts reading.
  void Start() {
    services_.register_call(this);
    if (grpc::Status refused =
            AdmitCall(context_, *services_.options, services_.draining->load(),
                      *services_.gate, slot_);
        !refused.ok()) {
      RequestFinish(std::move(refused));
      return;
    }
    this->StartRead(&request_);
    // Only now may other threads (watchdog, drain) finish the call: never
    // between a Finish and this StartRead.
    started_.store(true);
  }

  // One request message while receiving; under mu_.
  virtual absl::Status Accept(const Request& request) = 0;
  // At the end of the request stream; under mu_. OK queues the job.
  virtual absl::Status UploadComplete() = 0;
  // Under mu_, once, as the worker takes the call: move the upload into
  // the job (the reactor's buffers are not touched again).
  virtual void TakeJob() = 0;
  // On the worker, without mu_: runs the job, Enqueue()s the responses and
  // fills log_'s work fields (work_seconds, sizes); returns the call's
  // final status. May throw: the call then ends INTERNAL.
  virtual grpc::Status RunJob(const RunControl& control) = 0;

  // Sends `response` after those already queued. Only the newest unsent
  // progress matters to a slow reader, so progress replaces progress.
  void Enqueue(Response response) {
    const Response* next = nullptr;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (finish_requested_) return;
      if (response.has_progress() && outbox_.size() >= 2 &&
          outbox_.back().has_progress()) {
        outbox_.back() = std::move(response);
        return;
      }
      outbox_.push_back(std::move(response));
      if (writing_) return;
      writing_ = true;
      bounds_.OnWriteStarted(absl::Now());
      next = &outbox_.front();
    }
    this->StartWrite(next);
  }

  // The header checks every rpc shares, cheapest first: one header only, a
  // request id fit for the log (or a fresh one: log_.request_id is set),
  // Draco encoding. Under mu_, from Accept.
  absl::Status AcceptHeaderBasics(bool have_header,
                                  const std::string& request_id,
                                  v1::MeshEncoding encoding) {
    if (have_header) {
      return absl::InvalidArgumentError("a second header arrived");
    }
    if (absl::Status s = CheckRequestId(request_id); !s.ok()) return s;
    log_.request_id = request_id.empty() ? NewRequestId() : request_id;
    if (encoding != v1::MESH_ENCODING_DRACO) {
      return absl::InvalidArgumentError(
          absl::StrCat("unsupported encoding ", static_cast<int>(encoding),
                       "; only MESH_ENCODING_DRACO is accepted"));
    }
    return absl::OkStatus();
  }

  // Accept for an rpc whose request stream is `upload` (DetectUpload,
  // MatchUpload): the shared header checks, then the upload's own, then
  // the declared bytes held against the memory budget from the header on.
  // Under mu_.
  template <typename Upload>
  absl::Status AcceptIntoUpload(Upload& upload, const Request& request) {
    if (request.has_header()) {
      absl::Status basics = AcceptHeaderBasics(upload.have_header(),
                                               request.header().request_id(),
                                               request.header().encoding());
      if (!basics.ok()) return basics;
    }
    if (absl::Status s = upload.Accept(request); !s.ok()) return s;
    if (request.has_header()) {
      if (absl::Status s = ReserveUpload(upload.declared_bytes()); !s.ok()) {
        return s;
      }
    }
    log_.received_bytes = static_cast<int64_t>(upload.received_bytes());
    return absl::OkStatus();
  }

  // A failed job's final status: a cancel the drain caused is UNAVAILABLE
  // (the client may retry elsewhere), anything else what the job said.
  // `job` names it for the message ("detection", "matching").
  grpc::Status FailedJobStatus(const absl::Status& status,
                               const char* job) const {
    if (status.code() == absl::StatusCode::kCancelled &&
        stopped_by_server_.load()) {
      return grpc::Status(
          grpc::StatusCode::UNAVAILABLE,
          absl::StrCat("the server shut down during the ", job));
    }
    return ToGrpcStatus(status);
  }

  const ServerOptions& options() const { return *services_.options; }
  // The size caps and memory budget a decoded mesh is held to.
  MeshLimits mesh_limits() const {
    return MeshLimits{options().max_vertices, options().max_faces,
                      services_.memory, options().draco_decoder};
  }
  // Holds `bytes` of the memory budget for the upload's buffers until the
  // call finishes; ResourceExhausted (naming --memory_budget) if they do
  // not fit. Once per call, under mu_, from Accept.
  absl::Status ReserveUpload(uint64_t bytes) {
    absl::StatusOr<MemoryReservation> held =
        services_.memory->Reserve(static_cast<int64_t>(bytes), "the upload");
    if (!held.ok()) return held.status();
    upload_memory_ = *std::move(held);
    return absl::OkStatus();
  }
  std::string NewRequestId() const { return services_.new_request_id(); }

  RequestLogEntry log_;  // Written by the one thread that owns each phase.

 private:
  enum class Phase { kReceiving, kQueued, kWorking };

  // The worker's part. The call stays alive until RequestFinish below
  // (only this path finishes a call once it left kReceiving).
  void Work() {
    const absl::Time began = absl::Now();
    log_.queue_seconds = absl::ToDoubleSeconds(began - queued_at_);
    {
      std::lock_guard<std::mutex> lock(mu_);
      phase_ = Phase::kWorking;
      TakeJob();
    }
    grpc::Status status;
    if (absl::Status before = stop_.Check(); !before.ok()) {
      status = NotStartedStatus(before);
      RequestFinish(status);  // `this` may be gone after this line.
      return;
    }
    try {
      RunControl control;
      control.stop = &stop_;
      control.progress = [this](std::string_view stage, double fraction) {
        Response response;
        response.mutable_progress()->set_stage(std::string(stage));
        response.mutable_progress()->set_fraction(fraction);
        Enqueue(std::move(response));
      };
      status = RunJob(control);
    } catch (const std::exception& e) {
      status = grpc::Status(grpc::StatusCode::INTERNAL,
                            absl::StrCat("internal error: ", e.what()));
    } catch (...) {
      status = grpc::Status(grpc::StatusCode::INTERNAL, "internal error");
    }
    RequestFinish(status);  // `this` may be gone after this line.
  }

  // Finishes the call now if it is still receiving. Checked and decided
  // under one lock: once a worker owns the call, only the worker may finish
  // it (the reactor must outlive the queued job).
  void FinishIfReceiving(grpc::Status status) {
    if (!started_.load()) return;  // Refused in Start(), or starting.
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (phase_ != Phase::kReceiving || finish_requested_) return;
      finish_requested_ = true;
      finished_ = true;  // Nothing is written while receiving.
      final_status_ = std::move(status);
    }
    FinishNow();
  }

  // Why a job that never ran ends, in the client's terms.
  grpc::Status NotStartedStatus(const absl::Status& stopped) const {
    if (stopped.code() == absl::StatusCode::kDeadlineExceeded) {
      return grpc::Status(grpc::StatusCode::DEADLINE_EXCEEDED,
                          "the call's deadline passed while it waited for a "
                          "worker");
    }
    if (stopped_by_server_.load()) {
      return grpc::Status(grpc::StatusCode::UNAVAILABLE,
                          "the server shut down before this request started; "
                          "retry elsewhere");
    }
    return grpc::Status(grpc::StatusCode::CANCELLED,
                        "the call was cancelled before it started");
  }

  // The status a client sees when its call is cancelled under it.
  grpc::Status CancelSeenByClient() const {
    if (stopped_by_server_.load()) {
      return grpc::Status(grpc::StatusCode::UNAVAILABLE,
                          "the server shut down before the call finished");
    }
    const auto deadline = context_->deadline();
    if (deadline != std::chrono::system_clock::time_point::max() &&
        std::chrono::system_clock::now() >= deadline) {
      return grpc::Status(grpc::StatusCode::DEADLINE_EXCEEDED,
                          "the call's deadline passed");
    }
    return grpc::Status(grpc::StatusCode::CANCELLED,
                        "the client cancelled the call");
  }

  // Records, once, that the client will not see the status this call would
  // finish with, but `seen`. Under mu_.
  void NoteLost(grpc::Status seen) {
    if (!finished_ && !lost_.has_value()) lost_ = std::move(seen);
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
    // lost_ is settled: finished_ was set under mu_ before this call.
    const grpc::Status& seen = lost_.has_value() ? *lost_ : final_status_;
    log_.status = absl::StatusCodeToString(
        static_cast<absl::StatusCode>(seen.error_code()));
    log_.message = seen.error_message();
    WriteRequestLog(log_);
    services_.metrics->RecordCall(log_);
    upload_memory_.Release();
    slot_.Release();
    this->Finish(final_status_);
  }

  grpc::CallbackServerContext* const context_;
  const CallServices services_;
  const absl::Time start_;
  StopToken stop_;
  std::atomic<int> refs_{1};  // gRPC's, dropped in OnDone.
  std::atomic<bool> started_{false};
  // Stop() ran: the drain, past its grace, ends this call (then shuts the
  // server down, which cancels what is left: the client sees UNAVAILABLE).
  std::atomic<bool> stopped_by_server_{false};
  AdmissionSlot slot_;
  MemoryReservation upload_memory_;
  absl::Time queued_at_;

  std::mutex mu_;
  Phase phase_ = Phase::kReceiving;
  Request request_;
  std::deque<Response> outbox_;  // front() is being written.
  bool writing_ = false;
  bool finish_requested_ = false;
  bool finished_ = false;
  grpc::Status final_status_;
  std::optional<grpc::Status> lost_;  // What the client saw instead.
  CallTimeBounds bounds_;
  std::recursive_mutex cancel_mu_;  // Keeps context_ alive for TryCancel.
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_STREAMING_CALL_H_
