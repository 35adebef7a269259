#ifndef RIDGELINE_SERVER_DETECT_UPLOAD_H_
#define RIDGELINE_SERVER_DETECT_UPLOAD_H_

#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "ridgeline/v1/feature_service.pb.h"

namespace ridgeline {

// Appends `chunk` to an upload of `total_bytes` (the caller checked it
// fits). Once the buffer's first reservation (kInitialBufferBytes, made at
// the header) is full, it reserves exactly `total_bytes`: pages become
// resident only as chunks fill them, so the upload's RSS is what arrived
// plus that first block. Doubling instead peaks near 2x, since the malloc
// policy keeps every outgrown block resident.
void AppendChunk(const std::string& chunk, uint64_t total_bytes,
                 std::string* buffer);

// The request-stream state machine of one Detect call, apart from gRPC:
// one header (checked for size, digest length and parameters before any
// chunk is taken), then chunks adding up to exactly header.total_bytes.
// The buffer grows with the chunks, so a header alone cannot claim memory.
// The caller checks the request id and encoding (AcceptHeaderBasics).
// Not thread-safe. Cost: O(chunk bytes) per message.
class DetectUpload {
 public:
  explicit DetectUpload(int64_t max_upload_bytes)
      : max_upload_bytes_(max_upload_bytes) {}

  bool have_header() const { return have_header_; }
  const v1::DetectHeader& header() const { return header_; }
  const std::string& buffer() const { return buffer_; }

  // One request message. Errors: InvalidArgument (a second header, a chunk
  // before the header or beyond total_bytes, an empty message, bad header
  // fields), ResourceExhausted (total_bytes over max_upload_bytes).
  absl::Status Accept(const v1::DetectRequest& request);
  // The client closed its side: InvalidArgument unless a header came and
  // every declared byte arrived.
  absl::Status Complete() const;
  // Hands the received buffer over (the upload is spent).
  std::string TakeBuffer() { return std::move(buffer_); }

 private:
  absl::Status AcceptHeader(const v1::DetectHeader& header);

  const int64_t max_upload_bytes_;
  bool have_header_ = false;
  v1::DetectHeader header_;
  std::string buffer_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_DETECT_UPLOAD_H_
