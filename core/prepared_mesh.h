#ifndef RIDGELINE_CORE_PREPARED_MESH_H_
#define RIDGELINE_CORE_PREPARED_MESH_H_

#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "core/detect.h"
#include "core/detection_result.h"
#include "core/measures.h"
#include "core/mesh_arrays.h"
#include "core/mesh_intake.h"

namespace ridgeline {

// A mesh made ready once for everything that reads it: intake's half-edge
// mesh (core/mesh_intake.h) and its measures (core/measures.h). Detection
// and matching both take it, so a Match request builds each mesh once.
// Cheap to move: the OpenMesh mesh, which cannot be moved, only copied, is
// on the heap. Read-only once built (pass it as const&).
struct PreparedMesh {
  // The caller's arrays the mesh was built from; they must outlive it.
  const MeshArrays* arrays = nullptr;
  std::unique_ptr<const IntakeMesh> intake;
  MeshMeasures measures;
  // The preparation's stages ("intake", "measures") as PrepareMesh timed
  // them: a detection of this mesh reports them before its own.
  std::vector<StageTiming> timings;
};

// Builds the intake of `arrays` and then its measures, as stages "intake"
// (at progress 0) and "measures" (at 0.2) of `control`, the first two of a
// detection. `arrays` must outlive the result.
// Errors: intake's (InvalidArgument naming the first bad vertex or face, or
// an empty face list); Cancelled / DeadlineExceeded from `control.stop`.
// Cost: O(n), intake's and the measures' (see there).
absl::StatusOr<PreparedMesh> PrepareMesh(const MeshArrays& arrays,
                                         const RunControl& control = {});

// `status` with its message prefixed "mesh NAME: " (name "a", "b": which of
// two meshes it is about); Cancelled and DeadlineExceeded as they are, since
// they are about the run, not a mesh. OK stays OK.
absl::Status NameMesh(const char* name, const absl::Status& status);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_PREPARED_MESH_H_
