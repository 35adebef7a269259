#ifndef RIDGELINE_PROTO_DRACO_REPLY_H_
#define RIDGELINE_PROTO_DRACO_REPLY_H_

#include <cstdint>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "core/mesh_arrays.h"

namespace ridgeline {

// What ridgeline-draco-decoder (server/draco_decoder_main.cc) writes on its
// stdout: the outcome of DecodeDracoMesh on the buffer it read from stdin.
// The server decodes uploads in that child process because Draco has
// memory-safety bugs on corrupt buffers that we cannot fix; a crash there
// must cost one request, not the server. Layout, host byte order (the two
// processes are one build on one machine):
//   "RLDRACO1"                         8 bytes
//   kind                               uint32: 0 mesh, 1 error
//   mesh:  vertices, faces             uint64 each
//          positions                   vertices x 3 float64
//          triangles                   faces x 3 uint32
//   error: code (absl::StatusCode)     uint32
//          message length, message     uint32, bytes
// Nothing may follow.
std::string EncodeDracoReply(const absl::StatusOr<MeshArrays>& decoded);

// The start of a mesh reply, which the arrays' bytes follow: the child
// writes them from the arrays rather than copying a 1M-face mesh's 24 MiB.
std::string DracoMeshReplyHeader(const MeshArrays& mesh);

// Runs DecodeDracoMesh on `buffer` and encodes its outcome: the child's
// whole job, shared with the test decoders.
std::string DecodeToDracoReply(absl::string_view buffer);

// Reads a reply, trusting nothing in it: the child ran Draco on untrusted
// bytes and may be anything by now. Refuses (InvalidArgument, "malformed
// decoder reply: ...") a wrong magic or kind, sizes that disagree with the
// reply's length, more than `max_vertices` / `max_faces`, a triangle index
// not below the vertex count, an error code outside InvalidArgument and
// ResourceExhausted or a message over 4 KiB. A valid error reply is
// returned as that error. Cost: O(reply size).
absl::StatusOr<MeshArrays> ParseDracoReply(absl::string_view reply,
                                           int64_t max_vertices,
                                           int64_t max_faces);

// The counts a mesh reply declares, once `prefix` (its first bytes) holds
// them: so the reader can refuse a mesh over its caps, naming them, before
// it has read the rest. nullopt for a shorter prefix or another reply.
struct DracoReplyCounts {
  uint64_t vertices = 0;
  uint64_t faces = 0;
};
std::optional<DracoReplyCounts> PeekDracoReplyCounts(absl::string_view prefix);

// The largest reply a mesh within the caps can produce, bytes.
int64_t MaxDracoReplyBytes(int64_t max_vertices, int64_t max_faces);

}  // namespace ridgeline

#endif  // RIDGELINE_PROTO_DRACO_REPLY_H_
