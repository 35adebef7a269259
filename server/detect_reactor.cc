#include "server/detect_reactor.h"

#include <cstdint>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "core/detect.h"
#include "proto/grpc_status.h"
#include "proto/wire_conversion.h"
#include "server/detect_job.h"
#include "server/detect_upload.h"
#include "server/streaming_call.h"

namespace ridgeline {
namespace {

class DetectReactor final
    : public StreamingCall<v1::DetectRequest, v1::DetectResponse> {
 public:
  DetectReactor(grpc::CallbackServerContext* context,
                const CallServices& services)
      : StreamingCall(context, services, "detect"),
        upload_(services.options->max_upload_bytes) {
    Start();
  }

 private:
  ~DetectReactor() override = default;

  absl::Status Accept(const v1::DetectRequest& request) override {
    return AcceptIntoUpload(upload_, request);
  }

  absl::Status UploadComplete() override { return upload_.Complete(); }

  void TakeJob() override { job_ = upload_.TakeJob(); }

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
  DetectUpload upload_;
  DetectJob job_;
};

}  // namespace

grpc::ServerBidiReactor<v1::DetectRequest, v1::DetectResponse>*
NewDetectReactor(grpc::CallbackServerContext* context,
                 const CallServices& services) {
  return new DetectReactor(context, services);
}

}  // namespace ridgeline
