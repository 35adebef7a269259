#include "core/prepared_mesh.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "core/stage_clock.h"
#include "core/status_macros.h"

namespace ridgeline {

absl::StatusOr<PreparedMesh> PrepareMesh(const MeshArrays& arrays,
                                         const RunControl& control) {
  PreparedMesh prepared;
  prepared.arrays = &arrays;
  StageClock clock(control, prepared.timings);
  RIDGELINE_RETURN_IF_ERROR(clock.Start("intake", 0.0));
  RIDGELINE_ASSIGN_OR_RETURN(std::unique_ptr<IntakeMesh> intake,
                             BuildIntakeMeshOnHeap(arrays, control.stop));
  RIDGELINE_RETURN_IF_ERROR(clock.Start("measures", 0.2));
  RIDGELINE_ASSIGN_OR_RETURN(
      prepared.measures,
      ComputeMeasures(intake->mesh, intake->non_manifold_edge,
                      intake->normal_source_face, control.stop));
  clock.Close();
  prepared.intake = std::move(intake);
  return prepared;
}

absl::Status NameMesh(const char* name, const absl::Status& status) {
  if (status.ok() || status.code() == absl::StatusCode::kCancelled ||
      status.code() == absl::StatusCode::kDeadlineExceeded) {
    return status;
  }
  return absl::Status(status.code(),
                      absl::StrCat("mesh ", name, ": ", status.message()));
}

}  // namespace ridgeline
