#include "core/far_rims.h"

#include "core/edge_contrast.h"

namespace ridgeline {

bool FarAcrossPlane(const TriMesh& mesh, const std::vector<double>& face_angle,
                    int e, const edge_across::Neighbour& far,
                    const edge_across::Neighbour& other, double upper,
                    bool apart_strong) {
  if (far.edge < 0 || other.edge < 0 || other.angle < upper) return false;
  if (apart_strong && SharesVertex(mesh, face_angle, e, other.edge)) {
    return false;
  }
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  return far.width >=
         kFarRimAspect * edge_across::StraightLineLength(mesh, face_angle, h);
}

}  // namespace ridgeline
