#ifndef RIDGELINE_SERVER_MATCH_JOB_H_
#define RIDGELINE_SERVER_MATCH_JOB_H_

#include <string>

#include "absl/status/statusor.h"
#include "core/detect.h"
#include "core/detect_and_match.h"
#include "core/detect_options.h"
#include "core/feature_matching.h"
#include "server/detect_job.h"

namespace ridgeline {

// What one Match request asks for, once its stream has been received.
struct MatchJob {
  DetectJob a;  // Mesh A's buffer, digest and detection options.
  DetectJob b;
  MatchOptions options;
};

// The worker's whole task: both meshes checked and decoded exactly as a
// Detect upload (DecodeUploadedMesh: digest, Draco, size caps), then
// DetectAndMatch. The detections' timings start with their "decode" stage.
//
// Errors: those of DecodeUploadedMesh, prefixed "mesh a: " / "mesh b: ";
// InvalidArgument for bad options; whatever DetectAndMatch returns.
// Cost: decoding plus two detections and one matching.
absl::StatusOr<MatchReport> RunMatchJob(const MatchJob& job,
                                        const MeshLimits& limits,
                                        const RunControl& control);

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_MATCH_JOB_H_
