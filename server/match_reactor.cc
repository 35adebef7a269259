#include "server/match_reactor.h"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <new>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "core/status_macros.h"
#include "core/stop_token.h"
#include "proto/grpc_status.h"
#include "proto/match_conversion.h"
#include "proto/wire_conversion.h"
#include "server/call_admission.h"
#include "server/match_job.h"
#include "server/request_log.h"

namespace ridgeline {
namespace {

// One mesh's upload: its declaration and the bytes so far.
struct Upload {
  v1::MeshUpload header;
  std::string buffer;
};

// Checks one mesh's declaration; `name` is "a" or "b".
absl::Status CheckUpload(const v1::MeshUpload& u, const char* name,
                         int64_t max_upload_bytes) {
  auto error = [name](absl::StatusCode code, const std::string& message) {
    return absl::Status(code, absl::StrCat("mesh ", name, ": ", message));
  };
  if (u.total_bytes() == 0) {
    return error(absl::StatusCode::kInvalidArgument,
                 "total_bytes must be positive");
  }
  if (u.total_bytes() > static_cast<uint64_t>(max_upload_bytes)) {
    return error(absl::StatusCode::kResourceExhausted,
                 absl::StrCat("the mesh is ", u.total_bytes(),
                              " bytes; this server accepts at most ",
                              max_upload_bytes, " (--max_upload_bytes)"));
  }
  if (!u.sha256().empty() && u.sha256().size() != 32) {
    return error(absl::StatusCode::kInvalidArgument,
                 absl::StrCat("sha256 must be empty or 32 raw bytes, got ",
                              u.sha256().size()));
  }
  if (absl::Status s = ValidateDetectOptions(OptionsFromProto(u.parameters()));
      !s.ok()) {
    return error(s.code(), std::string(s.message()));
  }
  return absl::OkStatus();
}

class MatchReactor final
    : public grpc::ServerBidiReactor<v1::MatchRequest, v1::MatchResponse>,
      public LiveCall {
 public:
  MatchReactor(grpc::CallbackServerContext* context,
               const CallServices& services)
      : context_(context),
        services_(services),
        options_(*services.options),
        start_(absl::Now()),
        stop_(CallDeadline(context, start_, options_.max_request_duration)) {
    log_.event = "match";
    log_.peer = context->peer();
    services_.register_call(this);
    if (grpc::Status refused =
            AdmitCall(context, options_, services_.draining->load(),
                      *services_.gate, slot_);
        !refused.ok()) {
      RequestFinish(std::move(refused));
      return;
    }
    StartRead(&request_);
  }

  void OnReadDone(bool ok) override {
    absl::Status problem;
    bool submit = false;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (finish_requested_ || phase_ != Phase::kReceiving) return;
      if (!ok) {
        if (context_->IsCancelled()) return;
        if (!have_header_) {
          problem = absl::InvalidArgumentError(
              "the request stream ended without a header");
        } else if (absl::Status s = Complete(a_, "a"); !s.ok()) {
          problem = s;
        } else if (absl::Status s = Complete(b_, "b"); !s.ok()) {
          problem = s;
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
      services_.pool->Submit([this] { Work(); });
    } else {
      StartRead(&request_);
    }
  }

  void OnWriteDone(bool ok) override {
    const v1::MatchResponse* next = nullptr;
    bool finish = false;
    {
      std::lock_guard<std::mutex> lock(mu_);
      outbox_.pop_front();
      if (!ok) outbox_.clear();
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
    if (Receiving()) {
      RequestFinish(grpc::Status(grpc::StatusCode::CANCELLED,
                                 "the client cancelled the call"));
    }
  }

  void OnDone() override {
    services_.unregister_call(this);
    slot_.Release();
    Unref();
  }

  void Ref() override { refs_.fetch_add(1); }
  void Unref() override {
    if (refs_.fetch_sub(1) == 1) delete this;
  }

  void CheckDeadline(absl::Time now) override {
    if (now < stop_.deadline() || !Receiving()) return;
    RequestFinish(grpc::Status(
        grpc::StatusCode::DEADLINE_EXCEEDED,
        "the upload did not complete before the call's deadline or the "
        "server's maximum request duration"));
  }

  void Stop() override {
    stop_.RequestStop();
    if (Receiving()) {
      RequestFinish(grpc::Status(grpc::StatusCode::UNAVAILABLE,
                                 "the server is shutting down"));
    }
  }

 private:
  enum class Phase { kReceiving, kQueued, kWorking };

  ~MatchReactor() override = default;

  bool Receiving() {
    std::lock_guard<std::mutex> lock(mu_);
    return phase_ == Phase::kReceiving;
  }

  // Under mu_: the upload has all its declared bytes.
  static absl::Status Complete(const Upload& u, const char* name) {
    if (u.buffer.size() < u.header.total_bytes()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "mesh ", name, ": truncated upload: received ", u.buffer.size(),
          " of the ", u.header.total_bytes(), " bytes the header declared"));
    }
    return absl::OkStatus();
  }

  // One chunk for `u`; under mu_.
  absl::Status AddChunk(Upload& u, const char* name, const std::string& chunk) {
    if (!have_header_) {
      return absl::InvalidArgumentError("the first message must be a header");
    }
    if (chunk.size() > u.header.total_bytes() - u.buffer.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat("mesh ", name, ": the chunks exceed the ",
                       u.header.total_bytes(), " bytes the header declared"));
    }
    u.buffer += chunk;
    log_.received_bytes =
        static_cast<int64_t>(a_.buffer.size() + b_.buffer.size());
    return absl::OkStatus();
  }

  // One request message while receiving; under mu_.
  absl::Status Accept(const v1::MatchRequest& request) {
    switch (request.kind_case()) {
      case v1::MatchRequest::kHeader: {
        if (have_header_) {
          return absl::InvalidArgumentError("a second header arrived");
        }
        const v1::MatchHeader& h = request.header();
        RIDGELINE_RETURN_IF_ERROR(CheckRequestId(h.request_id()));
        log_.request_id = h.request_id().empty() ? services_.new_request_id()
                                                 : h.request_id();
        if (h.encoding() != v1::MESH_ENCODING_DRACO) {
          return absl::InvalidArgumentError(absl::StrCat(
              "unsupported encoding ", static_cast<int>(h.encoding()),
              "; only MESH_ENCODING_DRACO is accepted"));
        }
        RIDGELINE_RETURN_IF_ERROR(
            CheckUpload(h.mesh_a(), "a", options_.max_upload_bytes));
        RIDGELINE_RETURN_IF_ERROR(
            CheckUpload(h.mesh_b(), "b", options_.max_upload_bytes));
        // Bad parameters cost no upload.
        RIDGELINE_RETURN_IF_ERROR(
            ValidateMatchOptions(MatchOptionsFromProto(h.parameters())));
        header_ = h;
        have_header_ = true;
        a_.header = h.mesh_a();
        b_.header = h.mesh_b();
        a_.buffer.reserve(std::min<uint64_t>(a_.header.total_bytes(),
                                             kInitialBufferBytes));
        b_.buffer.reserve(std::min<uint64_t>(b_.header.total_bytes(),
                                             kInitialBufferBytes));
        return absl::OkStatus();
      }
      case v1::MatchRequest::kChunkA:
        return AddChunk(a_, "a", request.chunk_a());
      case v1::MatchRequest::kChunkB:
        return AddChunk(b_, "b", request.chunk_b());
      default:
        return absl::InvalidArgumentError("an empty request message");
    }
  }

  void Work() {
    const absl::Time began = absl::Now();
    log_.queue_seconds = absl::ToDoubleSeconds(began - queued_at_);
    MatchJob job;
    {
      std::lock_guard<std::mutex> lock(mu_);
      phase_ = Phase::kWorking;
      job.a.encoded = std::move(a_.buffer);
      job.a.sha256 = a_.header.sha256();
      job.a.options = OptionsFromProto(a_.header.parameters());
      job.b.encoded = std::move(b_.buffer);
      job.b.sha256 = b_.header.sha256();
      job.b.options = OptionsFromProto(b_.header.parameters());
      job.options = MatchOptionsFromProto(header_.parameters());
    }
    grpc::Status status;
    try {
      RunControl control;
      control.stop = &stop_;
      control.progress = [this](std::string_view stage, double fraction) {
        v1::MatchResponse response;
        response.mutable_progress()->set_stage(std::string(stage));
        response.mutable_progress()->set_fraction(fraction);
        Enqueue(std::move(response));
      };
      absl::StatusOr<MatchReport> report = RunMatchJob(
          job, MeshLimits{options_.max_vertices, options_.max_faces}, control);
      log_.work_seconds = absl::ToDoubleSeconds(absl::Now() - began);
      if (report.ok()) {
        log_.vertices = report->detection_a.vertices + report->detection_b.vertices;
        log_.faces = report->detection_a.faces + report->detection_b.faces;
        log_.feature_edges = static_cast<int64_t>(
            report->detection_a.edges.size() + report->detection_b.edges.size());
        log_.curves = static_cast<int64_t>(report->match.curves.size());
        for (v1::MatchResponse& r : MatchReportToResponses(
                 *report, log_.request_id,
                 static_cast<int64_t>(job.a.encoded.size()),
                 static_cast<int64_t>(job.b.encoded.size()))) {
          Enqueue(std::move(r));
        }
      } else if (report.status().code() == absl::StatusCode::kCancelled &&
                 services_.draining->load()) {
        status = grpc::Status(grpc::StatusCode::UNAVAILABLE,
                              "the server shut down during the matching");
      } else {
        status = ToGrpcStatus(report.status());
      }
    } catch (const std::exception& e) {
      status = grpc::Status(grpc::StatusCode::INTERNAL,
                            absl::StrCat("internal error: ", e.what()));
    } catch (...) {
      status = grpc::Status(grpc::StatusCode::INTERNAL, "internal error");
    }
    RequestFinish(status);  // `this` may be gone after this line.
  }

  void Enqueue(v1::MatchResponse response) {
    const v1::MatchResponse* next = nullptr;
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
      next = &outbox_.front();
    }
    StartWrite(next);
  }

  void RequestFinish(grpc::Status status) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (finish_requested_) return;
      finish_requested_ = true;
      final_status_ = std::move(status);
      if (writing_) return;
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
  const CallServices services_;
  const ServerOptions& options_;
  const absl::Time start_;
  StopToken stop_;
  std::atomic<int> refs_{1};  // gRPC's, dropped in OnDone.
  AdmissionSlot slot_;
  absl::Time queued_at_;
  RequestLogEntry log_;

  std::mutex mu_;
  Phase phase_ = Phase::kReceiving;
  v1::MatchRequest request_;
  bool have_header_ = false;
  v1::MatchHeader header_;
  Upload a_, b_;
  std::deque<v1::MatchResponse> outbox_;  // front() is being written.
  bool writing_ = false;
  bool finish_requested_ = false;
  bool finished_ = false;
  grpc::Status final_status_;
};

}  // namespace

grpc::ServerBidiReactor<v1::MatchRequest, v1::MatchResponse>* NewMatchReactor(
    grpc::CallbackServerContext* context, const CallServices& services) {
  return new MatchReactor(context, services);
}

}  // namespace ridgeline
