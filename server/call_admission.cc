#include "server/call_admission.h"

#include <algorithm>
#include <chrono>
#include <string>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "proto/grpc_status.h"
#include "server/bearer_auth.h"

namespace ridgeline {

absl::Time CallDeadline(const grpc::CallbackServerContext* context,
                        absl::Time start, absl::Duration max_duration) {
  absl::Time deadline = start + max_duration;
  const auto client = context->deadline();
  if (client != std::chrono::system_clock::time_point::max()) {
    deadline = std::min(deadline, absl::FromChrono(client));
  }
  return deadline;
}

grpc::Status AdmitCall(grpc::CallbackServerContext* context,
                       const ServerOptions& options, bool draining,
                       AdmissionGate& gate, AdmissionSlot& slot) {
  if (draining) {
    return grpc::Status(grpc::StatusCode::UNAVAILABLE,
                        "the server is draining; retry elsewhere");
  }
  if (options.bearer_token.has_value()) {
    const absl::Status auth =
        CheckBearerToken(context->client_metadata(), *options.bearer_token);
    if (!auth.ok()) return ToGrpcStatus(auth);
  }
  if (!slot.TryHold(gate)) {
    context->AddTrailingMetadata(kRetryAfterKey, std::to_string(kRetryAfterMs));
    return grpc::Status(
        grpc::StatusCode::RESOURCE_EXHAUSTED,
        absl::StrCat("the server is at capacity (", gate.capacity(),
                     " requests in flight); retry after ", kRetryAfterMs,
                     " ms"));
  }
  return grpc::Status::OK;
}

absl::Status CheckRequestId(absl::string_view id) {
  const bool printable = std::all_of(id.begin(), id.end(), [](char c) {
    return absl::ascii_isprint(static_cast<unsigned char>(c));
  });
  if (id.size() > kMaxRequestIdLength || !printable) {
    return absl::InvalidArgumentError(
        absl::StrCat("request_id must be at most ", kMaxRequestIdLength,
                     " printable ASCII characters"));
  }
  return absl::OkStatus();
}

}  // namespace ridgeline
