#ifndef RIDGELINE_CORE_DETECT_H_
#define RIDGELINE_CORE_DETECT_H_

#include <functional>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/detect_options.h"
#include "core/detection_result.h"
#include "core/mesh_arrays.h"
#include "core/stop_token.h"

namespace ridgeline {

struct PreparedMesh;  // core/prepared_mesh.h

// Called from the detecting thread as stages start and advance; `fraction`
// is the whole detection's progress in [0, 1]. Must be cheap and must not
// throw.
using ProgressCallback =
    std::function<void(std::string_view stage, double fraction)>;

// How a caller steers a running detection. Both members may be empty.
struct RunControl {
  const StopToken* stop = nullptr;
  ProgressCallback progress;
};

// Finds the features of `mesh` (Jiao & Heath; the stages of
// docs/DETECTOR.md, "The algorithm"): intake, measures, Ridgeline's local
// noise, line averaging and edge contrast, url-strong curve growing,
// breaking, filtration, ranks and merging.
// Results are in the caller's vertex ids.
//
// Errors: InvalidArgument for bad options (naming the field) or a bad mesh
// (NaN/Inf coordinates naming the first bad vertex, an index out of range
// naming the face, no faces); Cancelled / DeadlineExceeded when `control.stop`
// fires. Deterministic: the same input gives the same output.
// Cost: O(n + m log m) for n mesh elements and m strong edges.
absl::StatusOr<DetectionResult> DetectFeatures(const MeshArrays& mesh,
                                               const DetectOptions& options,
                                               const RunControl& control = {});

// The same on a mesh already prepared (core/prepared_mesh.h), for a caller
// that reads it again (matching): no second intake or measures. The result
// is the one DetectFeatures(*mesh.arrays) gives, its timings starting with
// the preparation's; progress starts after them. Cost: as above without the
// preparation, plus one copy of the face angles and normals (detection
// overwrites its own crease angles).
absl::StatusOr<DetectionResult> DetectFeatures(const PreparedMesh& mesh,
                                               const DetectOptions& options,
                                               const RunControl& control = {});

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_DETECT_H_
