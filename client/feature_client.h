#ifndef RIDGELINE_CLIENT_FEATURE_CLIENT_H_
#define RIDGELINE_CLIENT_FEATURE_CLIENT_H_

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/time/time.h"
#include "core/detect_and_match.h"
#include "core/detection_result.h"
#include "grpcpp/channel.h"
#include "ridgeline/v1/feature_service.pb.h"

namespace ridgeline {

// Where and how to reach the servers.
struct ConnectionOptions {
  // "host:port"; a comma-separated list of them; or any gRPC target such as
  // "dns:///name:port". Calls are spread with gRPC's round_robin policy
  // over every address a target resolves to.
  std::string target;
  bool tls = false;
  std::string ca_pem;    // TLS roots; empty: the system's.
  std::string cert_pem;  // Client certificate and key, for mTLS.
  std::string key_pem;
  std::string token;  // Sent as `authorization: Bearer <token>` if set.
};

// What every call (Detect, Match) is sent with, apart from its mesh
// parameters.
struct CallSettings {
  std::string request_id;                  // Empty: the server makes one up.
  std::optional<absl::Duration> deadline;  // Per attempt.
  size_t chunk_bytes = 256 * 1024;         // 64 KiB .. 1 MiB is efficient.
  bool send_sha256 = true;  // Declare each mesh's digest in the header.
  // Called from the calling thread with the server's progress reports.
  std::function<void(absl::string_view stage, double fraction)> progress;
};

// One Detect call's settings.
struct DetectCall : CallSettings {
  v1::DetectParameters parameters;
};

// One Match call's settings (feature_service.proto, rpc Match).
struct MatchCall : CallSettings {
  v1::DetectParameters parameters_a;  // Detection parameters of mesh A.
  v1::DetectParameters parameters_b;  // ... and of mesh B.
  v1::MatchParameters match_parameters;
};

// Retry with exponential backoff (and jitter) on UNAVAILABLE and on
// RESOURCE_EXHAUSTED that came with a retry hint (a size limit gets none:
// retrying cannot help).
struct RetryPolicy {
  int max_attempts = 5;
  absl::Duration initial_backoff = absl::Milliseconds(200);
  absl::Duration max_backoff = absl::Seconds(5);
  // Told before each wait, so no retry is silent: the attempt that failed
  // (1-based), why, and how long the wait will be.
  std::function<void(int attempt, const absl::Status& status,
                     absl::Duration wait)>
      on_retry;
};

// The server's retry hint on a status, if it gave one.
std::optional<absl::Duration> RetryAfter(const absl::Status& status);

// A client of ridgeline.v1.FeatureService and grpc.health.v1.Health.
// Thread-safe: calls may run concurrently.
class FeatureClient {
 public:
  // InvalidArgument for an empty target; channels connect lazily.
  static absl::StatusOr<std::unique_ptr<FeatureClient>> Connect(
      const ConnectionOptions& options);

  // Streams `encoded` (a Draco mesh buffer) and assembles the result. One
  // attempt; the status is the server's (or gRPC's), with RetryAfter() set
  // when the server was at capacity.
  absl::StatusOr<DetectionResult> Detect(absl::string_view encoded,
                                         const DetectCall& call);

  // Detect, retried per `policy`; `attempts` (if given) receives the number
  // of calls made.
  absl::StatusOr<DetectionResult> DetectWithRetry(absl::string_view encoded,
                                                  const DetectCall& call,
                                                  const RetryPolicy& policy,
                                                  int* attempts = nullptr);

  // Streams both Draco buffers (all of A's chunks, then B's) and assembles
  // both detections and the matching. One attempt; statuses as Detect's.
  absl::StatusOr<MatchReport> Match(absl::string_view encoded_a,
                                    absl::string_view encoded_b,
                                    const MatchCall& call);

  // The health service's answer for `service` ("" = the whole server):
  // "SERVING", "NOT_SERVING", ... or the call's error.
  absl::StatusOr<std::string> Health(absl::string_view service,
                                     absl::Duration deadline);

 private:
  explicit FeatureClient(std::vector<std::shared_ptr<grpc::Channel>> channels,
                         std::string token)
      : channels_(std::move(channels)), token_(std::move(token)) {}
  std::shared_ptr<grpc::Channel> NextChannel();
  // The call's deadline (if any) and the bearer token (if configured).
  void PrepareContext(grpc::ClientContext* context,
                      const std::optional<absl::Duration>& deadline) const;

  std::vector<std::shared_ptr<grpc::Channel>> channels_;
  std::atomic<size_t> next_{0};
  std::string token_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_FEATURE_CLIENT_H_
