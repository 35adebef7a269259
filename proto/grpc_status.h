#ifndef RIDGELINE_PROTO_GRPC_STATUS_H_
#define RIDGELINE_PROTO_GRPC_STATUS_H_

#include "absl/status/status.h"
#include "grpcpp/support/status.h"

namespace ridgeline {

// The one bridge between Abseil and gRPC status codes. The two enums name the
// same canonical codes (absl/status/status.h); codes either side does not
// know become UNKNOWN. The message is carried unchanged; an OK status drops
// its message.
grpc::Status ToGrpcStatus(const absl::Status& status);
absl::Status FromGrpcStatus(const grpc::Status& status);

}  // namespace ridgeline

#endif  // RIDGELINE_PROTO_GRPC_STATUS_H_
