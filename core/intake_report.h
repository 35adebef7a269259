#ifndef RIDGELINE_CORE_INTAKE_REPORT_H_
#define RIDGELINE_CORE_INTAKE_REPORT_H_

#include <cstdint>

namespace ridgeline {

// What mesh intake found and did to the caller's arrays. Travels with every
// result so a caller can see why the mesh the detector saw differs from the
// one sent. Counts are of input elements unless said otherwise; first_* ids
// are input ids (meaningful only when the matching count is > 0).
struct IntakeReport {
  int64_t input_vertices = 0;
  int64_t input_faces = 0;
  int64_t unreferenced_vertices = 0;  // In no face; can carry no feature.

  // Faces with a repeated index (a,a,b): no area, cannot be held by the
  // half-edge mesh; counted here and not represented.
  int64_t repeated_index_faces = 0;
  int64_t first_repeated_index_face = 0;
  // Distinct indices but zero area (collinear corners): kept; their normal is
  // borrowed from a neighbour so no NaN reaches an angle.
  int64_t zero_area_faces = 0;
  int64_t first_zero_area_face = 0;
  // A face whose vertex set equals an earlier face's: the later copy is not
  // represented.
  int64_t duplicate_faces = 0;
  int64_t first_duplicate_face = 0;

  // Faces flipped so each component is consistently oriented.
  int64_t flipped_faces = 0;
  // Components that admit no consistent orientation (Moebius-like); each is
  // cut along the edges where orientation conflicts (those become boundary).
  int64_t non_orientable_components = 0;
  int64_t orientation_cut_edges = 0;

  // Edges with three or more faces, and vertices whose faces form more than
  // one fan. Both are split apart so the half-edge mesh can hold them; a
  // non-manifold edge is a feature, like a boundary edge.
  int64_t non_manifold_edges = 0;
  int64_t non_manifold_vertices = 0;
  int64_t split_vertex_copies = 0;  // Extra mesh vertices made by splitting.
  // Faces OpenMesh refused even after splitting (intake's construction
  // should make this 0): represented as separate triangles on their own
  // vertex copies (counted in split_vertex_copies too) rather than lost.
  int64_t detached_faces = 0;

  int64_t boundary_edges = 0;  // In the final mesh, including split ones.
  int64_t components = 0;      // Edge-connected components of the final mesh.

  int64_t mesh_vertices = 0;  // Vertices of the mesh the detector saw.
  int64_t mesh_faces = 0;     // Faces of the mesh the detector saw.
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_INTAKE_REPORT_H_
