#ifndef RIDGELINE_SERVER_BEARER_AUTH_H_
#define RIDGELINE_SERVER_BEARER_AUTH_H_

#include <map>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "grpcpp/support/string_ref.h"

namespace ridgeline {

// OK if the call's metadata carries exactly `authorization: Bearer
// <expected>`; Unauthenticated (saying only what is missing, never the
// token) otherwise. The comparison takes the same time wherever the tokens
// differ. Cost: O(token length); no other work is done before it.
absl::Status CheckBearerToken(
    const std::multimap<grpc::string_ref, grpc::string_ref>& metadata,
    absl::string_view expected);

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_BEARER_AUTH_H_
