#include "core/staggered_runs.h"

#include <algorithm>
#include <cmath>

#include "core/edge_across.h"

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;

// The two ends of the straight line edge `e` lies on.
void LineEnds(const TriMesh& mesh, const std::vector<double>& face_angle, int e,
              Vec3 (&end)[2]) {
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  end[0] = mesh.point(
      mesh.to_vertex_handle(edge_across::LineEndArriving(mesh, face_angle, h)));
  end[1] = mesh.point(mesh.to_vertex_handle(edge_across::LineEndArriving(
      mesh, face_angle, mesh.opposite_halfedge_handle(h))));
}

}  // namespace

double BesideFraction(const TriMesh& mesh,
                      const std::vector<double>& face_angle, int e, int g) {
  Vec3 a[2], b[2];
  LineEnds(mesh, face_angle, e, a);
  LineEnds(mesh, face_angle, g, b);
  const Vec3 d = a[1] - a[0];
  const double length = d.norm();
  if (!(length > 0)) return 0;
  const Vec3 u = d / length;
  const double s0 = OpenMesh::dot(b[0] - a[0], u);
  const double s1 = OpenMesh::dot(b[1] - a[0], u);
  const double lo = std::min(s0, s1), hi = std::max(s0, s1);
  const double shorter = std::min(length, hi - lo);
  if (!(shorter > 0)) return 0;
  const double overlap = std::min(length, hi) - std::max(0.0, lo);
  return std::max(0.0, overlap) / shorter;
}

bool LiesBeside(const TriMesh& mesh, const std::vector<double>& face_angle,
                int e, int g) {
  return BesideFraction(mesh, face_angle, e, g) >= kBesideMinFraction;
}

}  // namespace ridgeline
