#include "server/match_upload.h"

#include <utility>

#include "core/feature_matching.h"
#include "core/status_macros.h"
#include "proto/match_conversion.h"

namespace ridgeline {

absl::Status MatchUpload::AcceptHeader(const v1::MatchHeader& h) {
  if (have_header_) {
    return absl::InvalidArgumentError("a second header arrived");
  }
  absl::StatusOr<MeshDeclaration> a = a_.Check(
      h.mesh_a().total_bytes(), h.mesh_a().sha256(), h.mesh_a().parameters());
  if (!a.ok()) return a.status();
  absl::StatusOr<MeshDeclaration> b = b_.Check(
      h.mesh_b().total_bytes(), h.mesh_b().sha256(), h.mesh_b().parameters());
  if (!b.ok()) return b.status();
  // Bad parameters cost no upload.
  MatchOptions options = MatchOptionsFromProto(h.parameters());
  RIDGELINE_RETURN_IF_ERROR(ValidateMatchOptions(options));
  options_ = std::move(options);
  have_header_ = true;
  a_.Begin(*std::move(a));
  b_.Begin(*std::move(b));
  return absl::OkStatus();
}

absl::Status MatchUpload::AddChunk(MeshUpload& mesh, const std::string& chunk) {
  if (!have_header_) {
    return absl::InvalidArgumentError("the first message must be a header");
  }
  return mesh.AddChunk(chunk);
}

absl::Status MatchUpload::Accept(const v1::MatchRequest& request) {
  switch (request.kind_case()) {
    case v1::MatchRequest::kHeader:
      return AcceptHeader(request.header());
    case v1::MatchRequest::kChunkA:
      return AddChunk(a_, request.chunk_a());
    case v1::MatchRequest::kChunkB:
      return AddChunk(b_, request.chunk_b());
    default:
      return absl::InvalidArgumentError("an empty request message");
  }
}

absl::Status MatchUpload::Complete() const {
  if (!have_header_) {
    return absl::InvalidArgumentError(
        "the request stream ended without a header");
  }
  RIDGELINE_RETURN_IF_ERROR(a_.Complete());
  return b_.Complete();
}

MatchJob MatchUpload::TakeJob() {
  MatchJob job;
  job.a = a_.TakeJob();
  job.b = b_.TakeJob();
  job.options = options_;
  return job;
}

}  // namespace ridgeline
