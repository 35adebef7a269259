#ifndef RIDGELINE_PROTO_DRACO_CODEC_H_
#define RIDGELINE_PROTO_DRACO_CODEC_H_

#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "core/mesh_arrays.h"

namespace ridgeline {

// Draco's two mesh connectivity codings. Edgebreaker compresses far better
// but reorders vertices and faces; sequential keeps the order.
enum class DracoMethod { kEdgebreaker, kSequential };

struct DracoEncodeOptions {
  DracoMethod method = DracoMethod::kEdgebreaker;
  // Unset: positions travel as exact float64 (lossless). Set (1..30):
  // positions are quantized to that many bits per axis over the mesh's
  // bounding box, trading exactness for size.
  std::optional<int> quantization_bits;
  // Draco's speed/compression trade-off, 0 (smallest) .. 10 (fastest).
  int speed = 5;
};

// Encodes `mesh` as a Draco mesh buffer following the vertex-id rule of
// proto/ridgeline/v1/feature_service.proto: every point carries its input
// vertex id in a GENERIC uint32 attribute named "ridgeline_vertex_id", the
// geometry metadata records the vertex count, and vertices no face uses
// (which edgebreaker would drop) travel in the metadata. Faces keep their
// order and corner rotation too: the buffer is decoded once here, matched
// to the input, and re-encoded with the permutation (and any face Draco
// dropped) in the metadata when Draco changed anything. So DecodeDracoMesh
// returns the input arrays exactly (positions too, unless quantized),
// whatever the method, and the core computes the same result from them.
//
// Errors: InvalidArgument for a face index out of range (naming the face),
// more than 2^31-1 vertices or 2^28 faces, or bad quantization bits;
// Internal when Draco itself fails. Cost: O(n log n); up to two Draco
// encodings and two decodings (one of each when Draco keeps the order, as
// sequential coding does).
absl::StatusOr<std::string> EncodeDracoMesh(const MeshArrays& mesh,
                                            const DracoEncodeOptions& options);

// Decodes a Draco buffer into arrays in the numbering of the rule above:
// with a "ridgeline_vertex_id" attribute, its ids (points sharing an id are
// welded); otherwise Draco's point order with bitwise-equal positions
// welded. Every decoded index and attribute mapping is checked before use,
// because Draco can "successfully" decode corrupted buffers into
// out-of-range indices. Positions are not checked for NaN/Inf (the core
// reports those, naming the vertex).
//
// The counts the header declares are checked against the buffer's size
// before Draco allocates anything (ReadDracoDeclaredCounts).
//
// Errors (all InvalidArgument, naming the problem): not a Draco buffer,
// counts no buffer of its size holds, truncated or corrupted data, a point
// cloud where a mesh is required, no position attribute, an index or mapping
// out of range, a vertex id out of range or carrying two different positions, a
// vertex with no position. Cost: O(n log n) (the weld sorts) plus Draco's
// decoding time; memory O(buffer size) before the counts are known.
absl::StatusOr<MeshArrays> DecodeDracoMesh(absl::string_view buffer);

}  // namespace ridgeline

#endif  // RIDGELINE_PROTO_DRACO_CODEC_H_
