#include "core/turning_sides.h"

#include <algorithm>

namespace ridgeline {
namespace {

using edge_across::Neighbour;
using HalfedgeHandle = TriMesh::HalfedgeHandle;
using Vec3 = OpenMesh::Vec3d;

// Twice the area of the triangle of e's line and point q: how far q lies
// from e's line, up to e's length.
double OffLine(const TriMesh& mesh, int e, const Vec3& q) {
  const auto he = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  const Vec3& p = mesh.point(mesh.from_vertex_handle(he));
  return OpenMesh::cross(q - p, mesh.point(mesh.to_vertex_handle(he)) - p)
      .norm();
}

// The neighbour across n (found beside e) on n's side away from e: the
// next parallel line out. None (edge -1) at a border or a degenerate edge.
Neighbour Beyond(const TriMesh& mesh, const std::vector<double>& angle,
                 const std::vector<double>& face_angle, double min_cos,
                 bool along_faces, int e, const Neighbour& n) {
  const HalfedgeHandle h = mesh.halfedge_handle(TriMesh::EdgeHandle(n.edge), 0);
  const HalfedgeHandle o = mesh.opposite_halfedge_handle(h);
  if (!mesh.face_handle(h).is_valid() || !mesh.face_handle(o).is_valid()) {
    return Neighbour{};
  }
  const auto apex = [&](HalfedgeHandle x) {
    return mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(x)));
  };
  const HalfedgeHandle out =
      OffLine(mesh, e, apex(h)) > OffLine(mesh, e, apex(o)) ? h : o;
  const double len = mesh.calc_edge_length(out);
  if (!(len > 0)) return Neighbour{};
  const Vec3 dir = (mesh.point(mesh.to_vertex_handle(out)) -
                    mesh.point(mesh.from_vertex_handle(out))) /
                   len;
  return edge_across::Across(mesh, angle, face_angle, out, dir, min_cos,
                             angle[n.edge], true, along_faces);
}

}  // namespace

bool TurnsOnBothSides(const TriMesh& mesh, const std::vector<double>& angle,
                      const std::vector<double>& face_angle,
                      const std::vector<int8_t>& convexity, double upper_rad,
                      double min_cos, bool along_faces, int e, double a,
                      const Neighbour (&side)[2]) {
  const int own = convexity[e];
  if (own == 0) return false;
  // e's way counts up, the other way down, a flat line 0.
  const auto bend = [&](const Neighbour& n) {
    return convexity[n.edge] == own ? n.angle : -n.angle;
  };
  for (int k = 0; k < 2; ++k) {
    const Neighbour& n = side[k];
    if (n.edge < 0 || n.angle >= upper_rad) return false;
    double turn = bend(n);
    const Neighbour m =
        Beyond(mesh, angle, face_angle, min_cos, along_faces, e, n);
    if (m.edge >= 0 && m.edge != e) {
      if (m.angle >= upper_rad) return false;
      turn += bend(m);
    }
    if (turn < kTurningSideShare * a) return false;
  }
  return true;
}

}  // namespace ridgeline
