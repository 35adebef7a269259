#include "server/detect_upload.h"

#include <utility>

namespace ridgeline {

absl::Status DetectUpload::Accept(const v1::DetectRequest& request) {
  switch (request.kind_case()) {
    case v1::DetectRequest::kHeader: {
      if (have_header()) {
        return absl::InvalidArgumentError("a second header arrived");
      }
      const v1::DetectHeader& h = request.header();
      absl::StatusOr<MeshDeclaration> declared =
          mesh_.Check(h.total_bytes(), h.sha256(), h.parameters());
      if (!declared.ok()) return declared.status();
      mesh_.Begin(*std::move(declared));
      return absl::OkStatus();
    }
    case v1::DetectRequest::kChunk:
      if (!have_header()) {
        return absl::InvalidArgumentError("the first message must be a header");
      }
      return mesh_.AddChunk(request.chunk());
    default:
      return absl::InvalidArgumentError("an empty request message");
  }
}

absl::Status DetectUpload::Complete() const {
  if (!have_header()) {
    return absl::InvalidArgumentError(
        "the request stream ended without a header");
  }
  return mesh_.Complete();
}

}  // namespace ridgeline
