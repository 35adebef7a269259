#include "server/match_reactor.h"

#include <cstdint>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "proto/grpc_status.h"
#include "proto/match_conversion.h"
#include "proto/wire_conversion.h"
#include "server/match_job.h"
#include "server/match_upload.h"
#include "server/streaming_call.h"

namespace ridgeline {
namespace {

class MatchReactor final
    : public StreamingCall<v1::MatchRequest, v1::MatchResponse> {
 public:
  MatchReactor(grpc::CallbackServerContext* context,
               const CallServices& services)
      : StreamingCall(context, services, "match"),
        upload_(services.options->max_upload_bytes) {
    Start();
  }

 private:
  ~MatchReactor() override = default;

  absl::Status Accept(const v1::MatchRequest& request) override {
    return AcceptIntoUpload(upload_, request);
  }

  absl::Status UploadComplete() override { return upload_.Complete(); }

  void TakeJob() override { job_ = upload_.TakeJob(); }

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
  MatchUpload upload_;
  MatchJob job_;
};

}  // namespace

grpc::ServerBidiReactor<v1::MatchRequest, v1::MatchResponse>* NewMatchReactor(
    grpc::CallbackServerContext* context, const CallServices& services) {
  return new MatchReactor(context, services);
}

}  // namespace ridgeline
