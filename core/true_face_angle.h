#ifndef RIDGELINE_CORE_TRUE_FACE_ANGLE_H_
#define RIDGELINE_CORE_TRUE_FACE_ANGLE_H_

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/tri_mesh.h"

namespace ridgeline {

// The angle between the normals of e's two faces, as the geometry has it
// (crease angles may have been flattened by smooth-turning); -1 on a
// boundary edge.
inline double TrueFaceAngle(const TriMesh& mesh,
                            const std::vector<OpenMesh::Vec3d>& face_normal,
                            int e) {
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  const auto f0 = mesh.face_handle(h);
  const auto f1 = mesh.face_handle(mesh.opposite_halfedge_handle(h));
  if (!f0.is_valid() || !f1.is_valid()) return -1;
  const double c = OpenMesh::dot(face_normal[f0.idx()], face_normal[f1.idx()]);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_TRUE_FACE_ANGLE_H_
