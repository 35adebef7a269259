#ifndef RIDGELINE_SERVER_CALL_ADMISSION_H_
#define RIDGELINE_SERVER_CALL_ADMISSION_H_

#include <grpcpp/grpcpp.h>

#include <cstddef>
#include <cstdint>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "absl/time/time.h"
#include "server/admission_gate.h"
#include "server/server_options.h"

namespace ridgeline {

// The client-visible admission policy every streaming rpc (Detect, Match)
// shares, so the two cannot drift apart.

// Trailing metadata on a RESOURCE_EXHAUSTED refusal: when to try again, ms.
inline constexpr char kRetryAfterKey[] = "retry-after-ms";
inline constexpr int kRetryAfterMs = 500;
// Longest request id accepted, characters.
inline constexpr size_t kMaxRequestIdLength = 128;
// Upload buffers grow from this as chunks arrive, never from the header's
// declared size (a header costs no memory).
inline constexpr uint64_t kInitialBufferBytes = 4 << 20;

// The earlier of the client's deadline and start + the server's maximum
// request duration.
absl::Time CallDeadline(const grpc::CallbackServerContext* context,
                        absl::Time start, absl::Duration max_duration);

// Decides whether a new call may start, cheapest check first and before any
// byte is read: draining -> UNAVAILABLE; a configured bearer token missing or
// wrong -> UNAUTHENTICATED; no room in `gate` -> RESOURCE_EXHAUSTED with the
// retry hint added to `context`'s trailers. OK means `slot` now holds the
// call's place in `gate`.
grpc::Status AdmitCall(grpc::CallbackServerContext* context,
                       const ServerOptions& options, bool draining,
                       AdmissionGate& gate, AdmissionSlot& slot);

// OK, or InvalidArgument if `id` is longer than kMaxRequestIdLength or not
// printable ASCII (it goes into log lines verbatim).
absl::Status CheckRequestId(absl::string_view id);

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_CALL_ADMISSION_H_
