#ifndef RIDGELINE_TESTS_SERVER_RAW_DETECT_H_
#define RIDGELINE_TESTS_SERVER_RAW_DETECT_H_

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/time/time.h"
#include "grpcpp/channel.h"
#include "grpcpp/support/status.h"
#include "ridgeline/v1/feature_service.pb.h"

namespace ridgeline {

// Hand-built Detect streams, for tests that must break the protocol on
// purpose (the client library never does).
struct RawOutcome {
  grpc::Status status;
  std::vector<v1::DetectResponse> responses;
  std::multimap<std::string, std::string> trailers;
};

struct RawOptions {
  std::string token;  // Sent as a bearer token when set.
  std::optional<absl::Duration> deadline;
  bool close_writes = true;  // WritesDone after the last request.
};

// Sends `requests` in order on one stream (stopping at the first failed
// write), then reads every response and the status.
RawOutcome RawDetect(const std::shared_ptr<grpc::Channel>& channel,
                     const std::vector<v1::DetectRequest>& requests,
                     const RawOptions& options = {});

// A plaintext channel to `target`.
std::shared_ptr<grpc::Channel> PlainChannel(const std::string& target);

// A header for `encoded` (with its SHA-256) and the chunks that carry it.
v1::DetectRequest Header(const std::string& encoded);
std::vector<v1::DetectRequest> Requests(const std::string& encoded,
                                        size_t chunk_bytes = 64 * 1024);

}  // namespace ridgeline

#endif  // RIDGELINE_TESTS_SERVER_RAW_DETECT_H_
