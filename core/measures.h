#ifndef RIDGELINE_CORE_MEASURES_H_
#define RIDGELINE_CORE_MEASURES_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/stop_token.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// The per-element measures every later stage reads (docs/DETECTOR.md,
// "Definitions"; the paper's "Strong Edges" and "Strong Vertices"), computed
// once.
struct MeshMeasures {
  // Unit outward normal by face index. A face without area (collinear or
  // coincident corners) borrows the normal of its first neighbour that has
  // one, so that no angle is ever NaN; a face whose whole edge-connected
  // region has no area keeps the zero vector.
  std::vector<OpenMesh::Vec3d> face_normal;
  // Face angle A(e) in radians, in [0, pi], by edge index: the angle between
  // the normals of the edge's two faces; pi on boundary and non-manifold
  // edges; 0 where either face has no normal at all.
  std::vector<double> face_angle;
  // Angle defect d(v) = b*pi - sum of the facet angles at v, in radians, by
  // vertex index; b = 1 on boundary vertices, 2 elsewhere. An isolated
  // vertex (no face) has d = 0.
  std::vector<double> angle_defect;
  int64_t zero_area_faces = 0;   // Faces whose own normal is undefined.
  int64_t borrowed_normals = 0;  // Of those, how many borrowed one.
};

// Computes face normals, face angles and angle defects of `mesh` in three
// passes over flat arrays (faces, edges, vertices), each split into two
// fixed halves run on two threads for large meshes. The split is by index,
// not by timing, so the result is identical whether or not the second
// thread runs: deterministic byte for byte.
//
// `non_manifold_edge` (by edge index; may be empty) marks edges that were
// non-manifold in the input: their face angle is pi whatever the geometry.
// `normal_source_face` (by face index; may be empty) is intake's zero-area
// rule (IntakeMesh::normal_source_face): face f takes the normal of face
// normal_source_face[f]. Without it, a face without area borrows from its
// first neighbour (in halfedge order) that has a normal, repeatedly.
//
// Errors: Cancelled / DeadlineExceeded from `stop` (checked every few
// thousand elements). Cost: O(n), one atan2 per facet corner and one acos
// per edge; this is the performance baseline of the whole detector.
absl::StatusOr<MeshMeasures> ComputeMeasures(
    const TriMesh& mesh, const std::vector<bool>& non_manifold_edge,
    const std::vector<uint32_t>& normal_source_face = {},
    const StopToken* stop = nullptr);

// The turning angle B(e, g) in [0, pi] of the path u -> v -> w, where
// e = (u, v) arrives at v and g = (v, w) leaves it: 0 = straight on, pi =
// doubling back (docs/DETECTOR.md, "Definitions"). Zero-length edges turn by 0.
double TurningAngle(const OpenMesh::Vec3d& u, const OpenMesh::Vec3d& v,
                    const OpenMesh::Vec3d& w);

// Cosine of TurningAngle, without the acos; 1 for zero-length edges.
double TurningCosine(const OpenMesh::Vec3d& u, const OpenMesh::Vec3d& v,
                     const OpenMesh::Vec3d& w);

// +1 convex, -1 concave, 0 flat, boundary or non-manifold-split: where the
// far vertex of the face on one side of `edge` lies relative to the plane
// of the face on the other side. O(1).
int EdgeConvexity(const TriMesh& mesh, const MeshMeasures& measures, int edge);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_MEASURES_H_
