#ifndef RIDGELINE_PROTO_DRACO_HEADER_H_
#define RIDGELINE_PROTO_DRACO_HEADER_H_

#include <cstdint>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace ridgeline {

// The element counts a Draco mesh buffer declares ahead of its data: what
// Draco sizes (and zero-fills) its arrays from before it reads a single
// face, so they must be checked first.
struct DracoDeclaredCounts {
  uint64_t faces = 0;
  // Points (vertices as Draco numbers them; a vertex on an attribute seam
  // is several points). Edgebreaker declares its connectivity vertices
  // here, sequential coding its points.
  uint64_t points = 0;
};

// Reads the header, the metadata (skipped) and the start of the
// connectivity of a Draco triangle-mesh buffer, sequential or edgebreaker,
// any bitstream version Draco 1.5 decodes. Allocates only what the
// metadata holds (bounded by its bytes).
//
// Errors (InvalidArgument, naming the problem): not a Draco buffer, not a
// triangle mesh, an unknown coding, truncated before the counts, or counts
// no real mesh of the buffer's size declares: more than
// kMaxElementsPerByte faces or points per byte (plus kElementAllowance).
// Measured with draco_encoder -cl 10 on a 980k-face regular grid: 8 faces
// per byte at 8 quantization bits, 240 at 2; only 1 bit (8 distinct
// positions) reaches 473 and is refused. The cap is what bounds a bomb:
// a 1 KB header may make Draco allocate for 260k faces (~7 MiB).
// Cost: O(metadata bytes).
absl::StatusOr<DracoDeclaredCounts> ReadDracoDeclaredCounts(
    absl::string_view buffer);

// Elements (faces or points) one byte of Draco buffer may declare, beyond
// a fixed allowance for tiny meshes (kElementAllowance).
inline constexpr uint64_t kMaxElementsPerByte = 256;
inline constexpr uint64_t kElementAllowance = 4096;

}  // namespace ridgeline

#endif  // RIDGELINE_PROTO_DRACO_HEADER_H_
