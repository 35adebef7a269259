#ifndef RIDGELINE_SERVER_MATCH_UPLOAD_H_
#define RIDGELINE_SERVER_MATCH_UPLOAD_H_

#include <cstdint>

#include "absl/status/status.h"
#include "ridgeline/v1/feature_service.pb.h"
#include "server/match_job.h"
#include "server/mesh_upload.h"

namespace ridgeline {

// The request-stream state machine of one Match call, apart from gRPC: one
// header declaring both meshes (both declarations and the match parameters
// checked before any chunk is taken), then `chunk_a` and `chunk_b` messages,
// in any order, adding up to exactly each mesh's declared size. Errors
// about one mesh begin "mesh a: " or "mesh b: ". The caller checks the
// request id and encoding (AcceptHeaderBasics).
// Not thread-safe. Cost: O(chunk bytes) per message.
class MatchUpload {
 public:
  explicit MatchUpload(int64_t max_upload_bytes)
      : a_("mesh a: ", max_upload_bytes), b_("mesh b: ", max_upload_bytes) {}

  bool have_header() const { return have_header_; }
  const MeshUpload& a() const { return a_; }
  const MeshUpload& b() const { return b_; }
  // Both meshes' declared bytes (0 before the header) and bytes so far.
  uint64_t declared_bytes() const {
    return a_.total_bytes() + b_.total_bytes();
  }
  uint64_t received_bytes() const {
    return a_.buffer().size() + b_.buffer().size();
  }

  // One request message. Errors: InvalidArgument (a second header, a chunk
  // before the header or beyond its mesh's total_bytes, an empty message,
  // bad header fields), ResourceExhausted (a total_bytes over
  // max_upload_bytes).
  absl::Status Accept(const v1::MatchRequest& request);
  // The client closed its side: InvalidArgument unless a header came and
  // every declared byte of both meshes arrived.
  absl::Status Complete() const;
  // Hands both buffers, digests and options over (the upload is spent).
  MatchJob TakeJob();

 private:
  absl::Status AcceptHeader(const v1::MatchHeader& header);
  absl::Status AddChunk(MeshUpload& mesh, const std::string& chunk);

  bool have_header_ = false;
  MatchOptions options_;
  MeshUpload a_, b_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_MATCH_UPLOAD_H_
