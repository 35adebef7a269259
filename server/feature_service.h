#ifndef RIDGELINE_SERVER_FEATURE_SERVICE_H_
#define RIDGELINE_SERVER_FEATURE_SERVICE_H_

#include <cstdint>
#include <memory>

#include "ridgeline/v1/feature_service.grpc.pb.h"
#include "server/metrics.h"
#include "server/server_options.h"

namespace ridgeline {

class ServiceCore;

// The ridgeline.v1.FeatureService implementation (callback API). gRPC
// threads only move bytes: each Detect call is a reactor that checks the
// token, takes an admission slot, receives the stream, and hands the work to
// a bounded worker pool; the worker decodes, detects and queues the response
// stream. Overload is RESOURCE_EXHAUSTED at once (trailing metadata
// `retry-after-ms`). A call's deadline, the server's max request duration
// and client cancellation all reach the core's StopToken. Every finished
// call writes one log line on stderr. Thread-safe.
class FeatureService final : public v1::FeatureService::CallbackService {
 public:
  explicit FeatureService(const ServerOptions& options);
  // Joins the workers. The gRPC server must have been shut down first.
  ~FeatureService() override;

  grpc::ServerBidiReactor<v1::DetectRequest, v1::DetectResponse>* Detect(
      grpc::CallbackServerContext* context) override;
  // Two uploads, both detections and their matching (server/match_reactor.h).
  grpc::ServerBidiReactor<v1::MatchRequest, v1::MatchResponse>* Match(
      grpc::CallbackServerContext* context) override;

  // From now on new calls get UNAVAILABLE; running ones go on.
  void BeginDrain();
  // Calls admitted and not yet finished.
  int InFlight() const;
  // Stops every running detection (they end UNAVAILABLE) and ends uploads.
  void StopAll();

  // The effective sizes, defaults resolved (server/resources.h).
  int workers() const;
  int64_t memory_budget_bytes() const;
  // Counters, histograms and gauges for an exposer.
  ServerMetrics& metrics();

 private:
  std::unique_ptr<ServiceCore> core_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_FEATURE_SERVICE_H_
