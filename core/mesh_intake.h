#ifndef RIDGELINE_CORE_MESH_INTAKE_H_
#define RIDGELINE_CORE_MESH_INTAKE_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "core/intake_report.h"
#include "core/mesh_arrays.h"
#include "core/stop_token.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// The mesh the detector works on, and the way back to the caller's ids.
// Expensive to copy, and OpenMesh meshes have no move constructor (a "move"
// copies): detection and matching hold it through PreparedMesh
// (core/prepared_mesh.h), which keeps it on the heap. A caller of
// BuildIntakeMesh keeps the StatusOr and uses it in place
// (`auto intake = BuildIntakeMesh(a); ... intake->mesh`), never
// `IntakeMesh m = *std::move(intake)`.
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
  // True for mesh faces whose corners are (nearly) collinear or coincident:
  // |(b-a) x (c-a)| <= kZeroAreaRel * (longest edge)^2. Their own normal is
  // noise or a zero vector and must never be normalized.
  std::vector<bool> zero_area_face;  // By face index.
  // THE ZERO-AREA RULE: measures take the
  // normal of face f from face normal_source_face[f]. It is f itself for a
  // face with area; for a zero-area face it is the nearest face with area,
  // found by a breadth-first walk across interior edges from all faces with
  // area at once (seeds and neighbours visited in index order, so the choice
  // is deterministic). A sliver inside a crease thus takes one side's normal:
  // the crease survives on its other side, and no NaN reaches any angle.
  // In a component with no face of positive area at all, the entry stays f
  // and zero_area_face[f] is true: measures must give every edge between two
  // such faces A(e) = 0 (there is no surface direction to disagree about).
  std::vector<uint32_t> normal_source_face;  // By face index.
  IntakeReport report;
};

// Relative area below which a face counts as zero-area (see
// IntakeMesh::zero_area_face): the face's height over its longest edge,
// roughly, below which a double-precision normal is not trustworthy.
inline constexpr double kZeroAreaRel = 1e-12;

// Builds the half-edge mesh from the caller's arrays without ever letting
// OpenMesh see an index it would assert on (Debian's build aborts). Handles
// and reports what real meshes break: repeated-index, zero-area and duplicate
// faces, inconsistent orientation (re-oriented per component, non-orientable
// components cut), non-manifold edges and vertices (split), unreferenced
// vertices. No input face is lost without being counted in the report.
//
// What the mesh looks like, exactly:
// - Mesh points are the input positions minus the centre of their bounding
//   box (in double), so that everything downstream computes on small
//   coordinates whatever the caller's origin: a mesh translated by 1e5 gives
//   the same features as far as double rounding of its input allows. Results
//   are keyed to input ids; no position is ever reported from the mesh.
// - The order: when the input's order is local (core/locality_order.h:
//   NeedsLocalityOrder), mesh faces are the represented input faces in input
//   order and mesh vertices the referenced input vertices in input order,
//   each followed by its extra copies; a clean mesh with no unreferenced
//   vertex then gets identity maps. When it is scattered, the same holds of
//   the locality order (ComputeLocalityOrder) in its place, so intake and
//   every stage after it take the same time per triangle in any input
//   order; input_vertex and input_face map back, and the report's first_*
//   ids are the first in input order all the same.
// - Faces with a repeated index are not represented; of faces with the same
//   vertex set (in either orientation) only the first in input order is.
// - Orientation: faces are joined across edges with exactly two faces and
//   flipped (breadth first, per component) to agree; then the whole
//   component is flipped back if that changed more than half its faces, so
//   `flipped_faces` counts the minority. An edge whose two faces still
//   disagree (a non-orientable component) is cut: the faces are not joined
//   there and it becomes boundary.
// - Splitting: each input vertex becomes one mesh vertex per fan, a fan being
//   its faces linked across joined edges at that vertex. Faces on an edge
//   with three or more faces are never joined across it. So every mesh
//   vertex is manifold. Without non-manifold edges the half-edge links are
//   set directly from this adjacency (no add_face); otherwise add_face
//   builds the mesh, never meeting a complex edge, and should OpenMesh
//   refuse a face anyway, it is added on three fresh vertex copies and
//   counted in IntakeReport::detached_faces.
// - report.non_manifold_vertices counts input vertices with several fans
//   when faces are linked across all two-face edges (orientation cuts do not
//   count); endpoints of non-manifold edges usually are such vertices.
//
// Errors: InvalidArgument naming the first vertex with a NaN/Inf coordinate,
// the first face with an out-of-range index, or an empty face list.
// Cancelled / DeadlineExceeded from `stop`.
// Cost: O(n) plus sorts of each vertex's few edges and faces; page faults
// on fresh memory dominate at 1M triangles, so huge-page malloc
// (GLIBC_TUNABLES=glibc.malloc.hugetlb=1) makes it several times faster
// (figures: ridgeline-file-bench).
absl::StatusOr<IntakeMesh> BuildIntakeMesh(const MeshArrays& arrays,
                                           const StopToken* stop = nullptr);

// The same, on the heap: cheap to move (PreparedMesh holds it so).
absl::StatusOr<std::unique_ptr<IntakeMesh>> BuildIntakeMeshOnHeap(
    const MeshArrays& arrays, const StopToken* stop = nullptr);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_MESH_INTAKE_H_
