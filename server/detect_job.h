#ifndef RIDGELINE_SERVER_DETECT_JOB_H_
#define RIDGELINE_SERVER_DETECT_JOB_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "core/detect.h"
#include "core/detect_options.h"
#include "core/detection_result.h"
#include "core/mesh_arrays.h"
#include "server/memory_budget.h"

namespace ridgeline {

// What one Detect request asks for, once its stream has been received.
struct DetectJob {
  std::string encoded;  // The Draco buffer.
  std::string sha256;   // Empty, or the 32-byte digest the client declared.
  DetectOptions options;
};

// Caps on what a decoded mesh may hold.
struct MeshLimits {
  int64_t max_vertices = 0;
  int64_t max_faces = 0;
  // Set: a decoded mesh's detection must fit in it (see
  // ReserveDetectionMemory).
  MemoryBudget* memory = nullptr;
  // The ridgeline-draco-decoder that decodes uploads out of this process
  // (server/isolated_decode.h); empty: DefaultDracoDecoderPath().
  std::string draco_decoder;
};

// Holds the memory detecting meshes of these sizes needs
// (DetectionMemoryEstimate, summed) in `limits.memory` while the returned
// reservation lives; nothing without a budget. ResourceExhausted naming
// --memory_budget when it cannot fit.
absl::StatusOr<MemoryReservation> ReserveDetectionMemory(
    const MeshLimits& limits, int64_t vertices, int64_t faces);

// Checks `encoded` against `sha256` (if set), checks the counts its header
// declares against the caps, decodes and validates the Draco mesh in a
// ridgeline-draco-decoder child (DecodeDracoMeshIsolated: a Draco crash
// fails this upload, not the server) and applies the size caps: what every
// uploaded mesh goes through. `stop`, if set, kills the child. Sets
// `decode_seconds`. Errors: InvalidArgument (digest mismatch, a malformed
// buffer or mesh, a decoder that crashed on it or replied garbage),
// ResourceExhausted (over a cap, naming it and its flag), the stop's
// Cancelled / DeadlineExceeded, Internal (the decoder cannot start).
absl::StatusOr<MeshArrays> DecodeUploadedMesh(const std::string& encoded,
                                              const std::string& sha256,
                                              const MeshLimits& limits,
                                              double* decode_seconds,
                                              const StopToken* stop = nullptr);

// The worker's whole task: checks the digest, decodes and validates the
// mesh, applies the size caps, then runs the core's DetectFeatures. The
// result's timings start with a "decode" stage. Progress reports a "decode"
// stage at 0 before handing on to the core's own reports.
//
// Errors: InvalidArgument (digest mismatch, a malformed buffer or mesh, bad
// options), ResourceExhausted (over a cap or the memory budget, naming the
// flag),
// Cancelled / DeadlineExceeded from `control.stop`, and whatever the core
// returns. Cost: decoding plus detection, O(n log n).
absl::StatusOr<DetectionResult> RunDetectJob(const DetectJob& job,
                                             const MeshLimits& limits,
                                             const RunControl& control);

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_DETECT_JOB_H_
