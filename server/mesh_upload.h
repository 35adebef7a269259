#ifndef RIDGELINE_SERVER_MESH_UPLOAD_H_
#define RIDGELINE_SERVER_MESH_UPLOAD_H_

#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/detect_options.h"
#include "ridgeline/v1/feature_service.pb.h"
#include "server/detect_job.h"

namespace ridgeline {

// Appends `chunk` to an upload of `total_bytes` (the caller checked it
// fits). Once the buffer's first reservation (kInitialBufferBytes, made at
// the header) is full, it reserves exactly `total_bytes`: pages become
// resident only as chunks fill them, so the upload's RSS is what arrived
// plus that first block. Doubling instead peaks near 2x, since the malloc
// policy keeps every outgrown block resident.
void AppendChunk(const std::string& chunk, uint64_t total_bytes,
                 std::string* buffer);

// What a header declares about one mesh, once checked.
struct MeshDeclaration {
  uint64_t total_bytes = 0;  // > 0 and <= the server's --max_upload_bytes.
  std::string sha256;        // Empty, or 32 raw bytes.
  DetectOptions options;     // Valid (ValidateDetectOptions).
};

// The upload of one Draco mesh, as every rpc receives it (Detect's one
// mesh, Match's two): a declaration checked before any chunk is taken, then
// chunks adding up to exactly the declared size. The buffer grows with the
// chunks (AppendChunk), so a header alone cannot claim memory. The request
// stream's own rules (which message is a header, request id, encoding) are
// the caller's. Not thread-safe. Cost: O(chunk bytes) per chunk.
class MeshUpload {
 public:
  // `label` begins every error message: "" for Detect's one mesh, "mesh a: "
  // for Match's first.
  MeshUpload(std::string label, int64_t max_upload_bytes)
      : label_(std::move(label)), max_upload_bytes_(max_upload_bytes) {}

  // Checks one mesh's declaration, cheapest first; takes nothing, so a
  // caller can check every mesh before it begins any. Errors:
  // InvalidArgument (total_bytes zero, a digest not 32 bytes, bad
  // parameters), ResourceExhausted (total_bytes over max_upload_bytes,
  // naming the flag).
  absl::StatusOr<MeshDeclaration> Check(
      uint64_t total_bytes, const std::string& sha256,
      const v1::DetectParameters& parameters) const;
  // Takes a checked declaration and reserves the buffer's first block.
  void Begin(MeshDeclaration declaration);

  bool begun() const { return begun_; }
  uint64_t total_bytes() const { return declaration_.total_bytes; }
  const std::string& buffer() const { return buffer_; }

  // One chunk, after Begin. InvalidArgument if the chunks would exceed the
  // declared size.
  absl::Status AddChunk(const std::string& chunk);
  // The client closed its side: InvalidArgument (truncated) unless every
  // declared byte arrived. Call after Begin.
  absl::Status Complete() const;
  // Hands the buffer, digest and options over as a job (the upload is
  // spent).
  DetectJob TakeJob();

 private:
  absl::Status Error(absl::StatusCode code, const std::string& message) const;

  const std::string label_;
  const int64_t max_upload_bytes_;
  bool begun_ = false;
  MeshDeclaration declaration_;
  std::string buffer_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_MESH_UPLOAD_H_
