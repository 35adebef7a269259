#ifndef RIDGELINE_CORE_DETECT_AND_MATCH_H_
#define RIDGELINE_CORE_DETECT_AND_MATCH_H_

#include "absl/status/statusor.h"
#include "core/detect.h"
#include "core/detection_result.h"
#include "core/feature_matching.h"
#include "core/mesh_arrays.h"

namespace ridgeline {

// Both detections and their matching: what a Match request computes.
struct MatchReport {
  DetectionResult detection_a;
  DetectionResult detection_b;
  MatchResult match;
};

// Detects the features of `mesh_a` with `options_a` and of `mesh_b` with
// `options_b` (DetectFeatures), then matches them (MatchFeatures). The one
// path both the server and the CLI's --local mode take, so their results
// agree exactly. Progress reports the stages as "a/<stage>", "b/<stage>"
// and "match/<stage>", the fraction over the whole task (detections 0-0.4
// and 0.4-0.8, matching 0.8-1).
//
// Errors: those of DetectFeatures (the message prefixed "mesh a: " or
// "mesh b: ") and MatchFeatures; Cancelled / DeadlineExceeded from
// `control.stop`. Cost: two detections plus one matching, O(n log n).
absl::StatusOr<MatchReport> DetectAndMatch(const MeshArrays& mesh_a,
                                           const DetectOptions& options_a,
                                           const MeshArrays& mesh_b,
                                           const DetectOptions& options_b,
                                           const MatchOptions& match_options,
                                           const RunControl& control = {});

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_DETECT_AND_MATCH_H_
