#include "server/detect_upload.h"

#include <algorithm>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/detect_options.h"
#include "core/status_macros.h"
#include "proto/wire_conversion.h"
#include "server/call_admission.h"

namespace ridgeline {

void AppendChunk(const std::string& chunk, uint64_t total_bytes,
                 std::string* buffer) {
  const uint64_t needed = buffer->size() + chunk.size();
  if (needed > buffer->capacity()) {
    buffer->reserve(std::max<uint64_t>(total_bytes, needed));
  }
  buffer->append(chunk);
}

absl::Status DetectUpload::AcceptHeader(const v1::DetectHeader& h) {
  if (h.total_bytes() == 0) {
    return absl::InvalidArgumentError("total_bytes must be positive");
  }
  if (h.total_bytes() > static_cast<uint64_t>(max_upload_bytes_)) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "the mesh is ", h.total_bytes(), " bytes; this server accepts at most ",
        max_upload_bytes_, " (--max_upload_bytes)"));
  }
  if (!h.sha256().empty() && h.sha256().size() != 32) {
    return absl::InvalidArgumentError(absl::StrCat(
        "sha256 must be empty or 32 raw bytes, got ", h.sha256().size()));
  }
  // Bad parameters cost no upload.
  RIDGELINE_RETURN_IF_ERROR(
      ValidateDetectOptions(OptionsFromProto(h.parameters())));
  header_ = h;
  have_header_ = true;
  buffer_.reserve(std::min<uint64_t>(h.total_bytes(), kInitialBufferBytes));
  return absl::OkStatus();
}

absl::Status DetectUpload::Accept(const v1::DetectRequest& request) {
  switch (request.kind_case()) {
    case v1::DetectRequest::kHeader:
      if (have_header_) {
        return absl::InvalidArgumentError("a second header arrived");
      }
      return AcceptHeader(request.header());
    case v1::DetectRequest::kChunk: {
      if (!have_header_) {
        return absl::InvalidArgumentError("the first message must be a header");
      }
      const std::string& chunk = request.chunk();
      if (chunk.size() > header_.total_bytes() - buffer_.size()) {
        return absl::InvalidArgumentError(
            absl::StrCat("the chunks exceed the ", header_.total_bytes(),
                         " bytes the header declared"));
      }
      AppendChunk(chunk, header_.total_bytes(), &buffer_);
      return absl::OkStatus();
    }
    default:
      return absl::InvalidArgumentError("an empty request message");
  }
}

absl::Status DetectUpload::Complete() const {
  if (!have_header_) {
    return absl::InvalidArgumentError(
        "the request stream ended without a header");
  }
  if (buffer_.size() < header_.total_bytes()) {
    return absl::InvalidArgumentError(
        absl::StrCat("truncated upload: received ", buffer_.size(), " of the ",
                     header_.total_bytes(), " bytes the header declared"));
  }
  return absl::OkStatus();
}

}  // namespace ridgeline
