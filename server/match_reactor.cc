#include "server/match_reactor.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "core/status_macros.h"
#include "proto/grpc_status.h"
#include "proto/match_conversion.h"
#include "proto/wire_conversion.h"
#include "server/call_admission.h"
#include "server/detect_upload.h"
#include "server/match_job.h"
#include "server/streaming_call.h"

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
    : public StreamingCall<v1::MatchRequest, v1::MatchResponse> {
 public:
  MatchReactor(grpc::CallbackServerContext* context,
               const CallServices& services)
      : StreamingCall(context, services, "match") {
    Start();
  }

 private:
  ~MatchReactor() override = default;

  // One chunk for `u`; under the base's lock.
  absl::Status AddChunk(Upload& u, const char* name, const std::string& chunk) {
    if (!have_header_) {
      return absl::InvalidArgumentError("the first message must be a header");
    }
    if (chunk.size() > u.header.total_bytes() - u.buffer.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat("mesh ", name, ": the chunks exceed the ",
                       u.header.total_bytes(), " bytes the header declared"));
    }
    AppendChunk(chunk, u.header.total_bytes(), &u.buffer);
    log_.received_bytes =
        static_cast<int64_t>(a_.buffer.size() + b_.buffer.size());
    return absl::OkStatus();
  }

  absl::Status Accept(const v1::MatchRequest& request) override {
    switch (request.kind_case()) {
      case v1::MatchRequest::kHeader: {
        const v1::MatchHeader& h = request.header();
        RIDGELINE_RETURN_IF_ERROR(
            AcceptHeaderBasics(have_header_, h.request_id(), h.encoding()));
        RIDGELINE_RETURN_IF_ERROR(
            CheckUpload(h.mesh_a(), "a", options().max_upload_bytes));
        RIDGELINE_RETURN_IF_ERROR(
            CheckUpload(h.mesh_b(), "b", options().max_upload_bytes));
        // Bad parameters cost no upload.
        RIDGELINE_RETURN_IF_ERROR(
            ValidateMatchOptions(MatchOptionsFromProto(h.parameters())));
        RIDGELINE_RETURN_IF_ERROR(
            ReserveUpload(h.mesh_a().total_bytes() + h.mesh_b().total_bytes()));
        header_ = h;
        have_header_ = true;
        a_.header = h.mesh_a();
        b_.header = h.mesh_b();
        a_.buffer.reserve(
            std::min<uint64_t>(a_.header.total_bytes(), kInitialBufferBytes));
        b_.buffer.reserve(
            std::min<uint64_t>(b_.header.total_bytes(), kInitialBufferBytes));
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

  absl::Status UploadComplete() override {
    if (!have_header_) {
      return absl::InvalidArgumentError(
          "the request stream ended without a header");
    }
    RIDGELINE_RETURN_IF_ERROR(Complete(a_, "a"));
    return Complete(b_, "b");
  }

  static absl::Status Complete(const Upload& u, const char* name) {
    if (u.buffer.size() < u.header.total_bytes()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "mesh ", name, ": truncated upload: received ", u.buffer.size(),
          " of the ", u.header.total_bytes(), " bytes the header declared"));
    }
    return absl::OkStatus();
  }

  void TakeJob() override {
    job_.a.encoded = std::move(a_.buffer);
    job_.a.sha256 = a_.header.sha256();
    job_.a.options = OptionsFromProto(a_.header.parameters());
    job_.b.encoded = std::move(b_.buffer);
    job_.b.sha256 = b_.header.sha256();
    job_.b.options = OptionsFromProto(b_.header.parameters());
    job_.options = MatchOptionsFromProto(header_.parameters());
  }

  grpc::Status RunJob(const RunControl& control) override {
    const absl::Time began = absl::Now();
    absl::StatusOr<MatchReport> report =
        RunMatchJob(job_, mesh_limits(), control);
    log_.work_seconds = absl::ToDoubleSeconds(absl::Now() - began);
    if (!report.ok()) return FailedJobStatus(report.status(), "matching");
    log_.vertices = report->detection_a.vertices + report->detection_b.vertices;
    log_.faces = report->detection_a.faces + report->detection_b.faces;
    log_.feature_edges = static_cast<int64_t>(report->detection_a.edges.size() +
                                              report->detection_b.edges.size());
    log_.curves = static_cast<int64_t>(report->match.curves.size());
    for (v1::MatchResponse& r :
         MatchReportToResponses(*report, log_.request_id,
                                static_cast<int64_t>(job_.a.encoded.size()),
                                static_cast<int64_t>(job_.b.encoded.size()))) {
      Enqueue(std::move(r));
    }
    std::string().swap(job_.a.encoded);  // Not held until gRPC's OnDone.
    std::string().swap(job_.b.encoded);
    return grpc::Status::OK;
  }

  // The uploads, under the base's lock until TakeJob; then the job's.
  bool have_header_ = false;
  v1::MatchHeader header_;
  Upload a_, b_;
  MatchJob job_;
};

}  // namespace

grpc::ServerBidiReactor<v1::MatchRequest, v1::MatchResponse>* NewMatchReactor(
    grpc::CallbackServerContext* context, const CallServices& services) {
  return new MatchReactor(context, services);
}

}  // namespace ridgeline
