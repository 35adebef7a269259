#include "server/mesh_upload.h"

#include <algorithm>
#include <utility>

#include "absl/strings/str_cat.h"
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

absl::Status MeshUpload::Error(absl::StatusCode code,
                               const std::string& message) const {
  return absl::Status(code, absl::StrCat(label_, message));
}

absl::StatusOr<MeshDeclaration> MeshUpload::Check(
    uint64_t total_bytes, const std::string& sha256,
    const v1::DetectParameters& parameters) const {
  if (total_bytes == 0) {
    return Error(absl::StatusCode::kInvalidArgument,
                 "total_bytes must be positive");
  }
  if (total_bytes > static_cast<uint64_t>(max_upload_bytes_)) {
    return Error(absl::StatusCode::kResourceExhausted,
                 absl::StrCat("the mesh is ", total_bytes,
                              " bytes; this server accepts at most ",
                              max_upload_bytes_, " (--max_upload_bytes)"));
  }
  if (!sha256.empty() && sha256.size() != 32) {
    return Error(absl::StatusCode::kInvalidArgument,
                 absl::StrCat("sha256 must be empty or 32 raw bytes, got ",
                              sha256.size()));
  }
  absl::StatusOr<DetectOptions> options = OptionsFromProto(parameters);
  absl::Status valid =
      options.ok() ? ValidateDetectOptions(*options) : options.status();
  if (!valid.ok()) return Error(valid.code(), std::string(valid.message()));
  return MeshDeclaration{total_bytes, sha256, *std::move(options)};
}

void MeshUpload::Begin(MeshDeclaration declaration) {
  declaration_ = std::move(declaration);
  begun_ = true;
  buffer_.reserve(
      std::min<uint64_t>(declaration_.total_bytes, kInitialBufferBytes));
}

absl::Status MeshUpload::AddChunk(const std::string& chunk) {
  if (chunk.size() > declaration_.total_bytes - buffer_.size()) {
    return Error(
        absl::StatusCode::kInvalidArgument,
        absl::StrCat("the chunks exceed the ", declaration_.total_bytes,
                     " bytes the header declared"));
  }
  AppendChunk(chunk, declaration_.total_bytes, &buffer_);
  return absl::OkStatus();
}

absl::Status MeshUpload::Complete() const {
  if (buffer_.size() < declaration_.total_bytes) {
    return Error(
        absl::StatusCode::kInvalidArgument,
        absl::StrCat("truncated upload: received ", buffer_.size(), " of the ",
                     declaration_.total_bytes, " bytes the header declared"));
  }
  return absl::OkStatus();
}

DetectJob MeshUpload::TakeJob() {
  DetectJob job;
  job.encoded = std::move(buffer_);
  job.sha256 = std::move(declaration_.sha256);
  job.options = std::move(declaration_.options);
  return job;
}

}  // namespace ridgeline
