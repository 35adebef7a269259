#ifndef RIDGELINE_CORE_MESH_INTAKE_H_
#define RIDGELINE_CORE_MESH_INTAKE_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/intake_report.h"
#include "core/mesh_arrays.h"
#include "core/stop_token.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// The mesh the detector works on, and the way back to the caller's ids.
struct IntakeMesh {
  TriMesh mesh;
  // input_vertex[v.idx()]: the input vertex a mesh vertex stands for. Several
  // mesh vertices map to one input vertex where a non-manifold vertex or edge
  // was split.
  std::vector<uint32_t> input_vertex;
  // input_face[f.idx()]: the input face a mesh face came from.
  std::vector<uint32_t> input_face;
  // True for mesh edges that were non-manifold in the input (3+ faces) and so
  // are features by definition even where the split left them looking like
  // ordinary boundary.
  std::vector<bool> non_manifold_edge;  // By edge index.
  IntakeReport report;
};

// Builds the half-edge mesh from the caller's arrays without ever letting
// OpenMesh see an index it would assert on (Debian's build aborts). Handles
// and reports what real meshes break: repeated-index, zero-area and duplicate
// faces, inconsistent orientation (re-oriented per component, non-orientable
// components cut), non-manifold edges and vertices (split), unreferenced
// vertices. No input face is lost without being counted in the report.
//
// Errors: InvalidArgument naming the first vertex with a NaN/Inf coordinate,
// the first face with an out-of-range index, or an empty face list.
// Cancelled / DeadlineExceeded from `stop`.
// Cost: O(n log n) in the number of faces (sorting for duplicates).
absl::StatusOr<IntakeMesh> BuildIntakeMesh(const MeshArrays& arrays,
                                           const StopToken* stop = nullptr);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_MESH_INTAKE_H_
