#ifndef RIDGELINE_SERVER_DETECT_UPLOAD_H_
#define RIDGELINE_SERVER_DETECT_UPLOAD_H_

#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "ridgeline/v1/feature_service.pb.h"
#include "server/detect_job.h"
#include "server/mesh_upload.h"

namespace ridgeline {

// The request-stream state machine of one Detect call, apart from gRPC:
// one header (its mesh declaration checked by MeshUpload before any chunk
// is taken), then chunks adding up to exactly header.total_bytes.
// The caller checks the request id and encoding (AcceptHeaderBasics).
// Not thread-safe. Cost: O(chunk bytes) per message.
class DetectUpload {
 public:
  explicit DetectUpload(int64_t max_upload_bytes)
      : mesh_(/*label=*/"", max_upload_bytes) {}

  bool have_header() const { return mesh_.begun(); }
  const MeshUpload& mesh() const { return mesh_; }
  // The declared bytes (0 before the header) and the bytes so far.
  uint64_t declared_bytes() const { return mesh_.total_bytes(); }
  uint64_t received_bytes() const { return mesh_.buffer().size(); }

  // One request message. Errors: InvalidArgument (a second header, a chunk
  // before the header or beyond total_bytes, an empty message, bad header
  // fields), ResourceExhausted (total_bytes over max_upload_bytes).
  absl::Status Accept(const v1::DetectRequest& request);
  // The client closed its side: InvalidArgument unless a header came and
  // every declared byte arrived.
  absl::Status Complete() const;
  // Hands the buffer, digest and options over (the upload is spent).
  DetectJob TakeJob() { return mesh_.TakeJob(); }

 private:
  MeshUpload mesh_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_DETECT_UPLOAD_H_
