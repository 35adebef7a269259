#ifndef RIDGELINE_CORE_INTAKE_HALFEDGES_H_
#define RIDGELINE_CORE_INTAKE_HALFEDGES_H_

#include <array>
#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "core/intake_edges.h"
#include "core/intake_fans.h"
#include "core/intake_orientation.h"
#include "core/mesh_arrays.h"
#include "core/mesh_intake.h"
#include "core/stop_token.h"

namespace ridgeline {

// Intake's half-edge step (core/mesh_intake.h): the OpenMesh mesh of the
// live faces on the fans' vertices, never letting OpenMesh see an index it
// would assert on.
namespace intake {

// Fills out.mesh (points: input positions minus `origin`), out.input_face
// and out.zero_area_face (report.zero_area_faces, first_zero_area_face);
// out.input_vertex and `vertices` come from NumberFanVertices. Without
// non-manifold edges the links are set straight from intake's adjacency
// (consuming edges.partner), else add_face builds the mesh, and a face it
// refuses is added on three fresh vertex copies (report.detached_faces).
// Cancelled / DeadlineExceeded from `stop`; Internal if the edge count
// disagrees (a bug). O(n).
absl::Status BuildHalfedgeMesh(const MeshArrays& arrays,
                               const std::array<double, 3>& origin,
                               const std::vector<uint8_t>& live,
                               EdgeTable& edges, const Orientation& orientation,
                               const FanVertices& vertices,
                               const StopToken* stop, IntakeMesh& out);

}  // namespace intake

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_INTAKE_HALFEDGES_H_
