#ifndef RIDGELINE_PROTO_SHA256_H_
#define RIDGELINE_PROTO_SHA256_H_

#include <string>

#include "absl/strings/string_view.h"

namespace ridgeline {

// The SHA-256 digest of `bytes` as 32 raw bytes (DetectHeader.sha256).
// Cost: O(n), OpenSSL's implementation.
std::string Sha256Digest(absl::string_view bytes);

}  // namespace ridgeline

#endif  // RIDGELINE_PROTO_SHA256_H_
