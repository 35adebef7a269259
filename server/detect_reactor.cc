#include "server/detect_reactor.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "core/detect.h"
#include "core/status_macros.h"
#include "proto/grpc_status.h"
#include "proto/wire_conversion.h"
#include "server/call_admission.h"
#include "server/detect_job.h"
#include "server/streaming_call.h"

namespace ridgeline {
namespace {

class DetectReactor final
    : public StreamingCall<v1::DetectRequest, v1::DetectResponse> {
 public:
  DetectReactor(grpc::CallbackServerContext* context,
                const CallServices& services)
      : StreamingCall(context, services, "detect") {
    Start();
  }

 private:
  ~DetectReactor() override = default;

  absl::Status Accept(const v1::DetectRequest& request) override {
    switch (request.kind_case()) {
      case v1::DetectRequest::kHeader: {
        const v1::DetectHeader& h = request.header();
        RIDGELINE_RETURN_IF_ERROR(
            AcceptHeaderBasics(have_header_, h.request_id(), h.encoding()));
        if (h.total_bytes() == 0) {
          return absl::InvalidArgumentError("total_bytes must be positive");
        }
        if (h.total_bytes() >
            static_cast<uint64_t>(options().max_upload_bytes)) {
          return absl::ResourceExhaustedError(absl::StrCat(
              "the mesh is ", h.total_bytes(),
              " bytes; this server accepts at most ",
              options().max_upload_bytes, " (--max_upload_bytes)"));
        }
        if (!h.sha256().empty() && h.sha256().size() != 32) {
          return absl::InvalidArgumentError(absl::StrCat(
              "sha256 must be empty or 32 raw bytes, got ", h.sha256().size()));
        }
        // Bad parameters cost no upload.
        RIDGELINE_RETURN_IF_ERROR(
            ValidateDetectOptions(OptionsFromProto(h.parameters())));
        RIDGELINE_RETURN_IF_ERROR(ReserveUpload(h.total_bytes()));
        header_ = h;
        have_header_ = true;
        // Grown as chunks arrive, so a header alone cannot claim memory.
        buffer_.reserve(
            std::min<uint64_t>(h.total_bytes(), kInitialBufferBytes));
        return absl::OkStatus();
      }
      case v1::DetectRequest::kChunk: {
        if (!have_header_) {
          return absl::InvalidArgumentError(
              "the first message must be a header");
        }
        const std::string& chunk = request.chunk();
        if (chunk.size() > header_.total_bytes() - buffer_.size()) {
          return absl::InvalidArgumentError(
              absl::StrCat("the chunks exceed the ", header_.total_bytes(),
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

  absl::Status UploadComplete() override {
    if (!have_header_) {
      return absl::InvalidArgumentError(
          "the request stream ended without a header");
    }
    if (buffer_.size() < header_.total_bytes()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "truncated upload: received ", buffer_.size(), " of the ",
          header_.total_bytes(), " bytes the header declared"));
    }
    return absl::OkStatus();
  }

  void TakeJob() override {
    job_.encoded = std::move(buffer_);
    job_.sha256 = header_.sha256();
    job_.options = OptionsFromProto(header_.parameters());
  }

  grpc::Status RunJob(const RunControl& control) override {
    const absl::Time began = absl::Now();
    absl::StatusOr<DetectionResult> result =
        RunDetectJob(job_, mesh_limits(), control);
    log_.work_seconds = absl::ToDoubleSeconds(absl::Now() - began);
    if (!result.ok()) return FailedJobStatus(result.status(), "detection");
    log_.vertices = result->vertices;
    log_.faces = result->faces;
    log_.feature_edges = static_cast<int64_t>(result->edges.size());
    log_.curves = static_cast<int64_t>(result->curves.size());
    log_.stages = result->timings;
    for (v1::DetectResponse& r :
         ResultToResponses(*result, log_.request_id,
                           static_cast<int64_t>(job_.encoded.size()))) {
      Enqueue(std::move(r));
    }
    std::string().swap(job_.encoded);  // Not held until gRPC's OnDone.
    return grpc::Status::OK;
  }

  // The upload, under the base's lock until TakeJob; then the job's.
  bool have_header_ = false;
  v1::DetectHeader header_;
  std::string buffer_;
  DetectJob job_;
};

}  // namespace

grpc::ServerBidiReactor<v1::DetectRequest, v1::DetectResponse>*
NewDetectReactor(grpc::CallbackServerContext* context,
                 const CallServices& services) {
  return new DetectReactor(context, services);
}

}  // namespace ridgeline
