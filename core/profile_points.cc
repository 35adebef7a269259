#include "core/profile_points.h"

#include "core/vector_angle.h"

namespace ridgeline {
namespace profile {

int StraightOn(const TriMesh& mesh, VertexLines& lines, int from, int at,
               int edge) {
  if (lines.Boundary(at) || lines.Hub(at)) return -1;
  const std::array<int, 2>& line = lines.Line(at);
  if (line[0] == edge || line[1] == edge) {
    return line[0] == edge ? line[1] : line[0];
  }
  if (line[0] >= 0 || !lines.Flat(at)) return -1;
  const TriMesh::VertexHandle v(at);
  const Vec3 in = mesh.point(v) - mesh.point(TriMesh::VertexHandle(from));
  int straight = -1;
  for (auto out : mesh.voh_range(v)) {
    const int g = mesh.edge_handle(out).idx();
    const Vec3 d = mesh.point(mesh.to_vertex_handle(out)) - mesh.point(v);
    const double turn = VectorAngle(in, d);
    if (turn <= kLineStraightRad) straight = g;
  }
  return straight;
}

int Beyond(const TriMesh& mesh, VertexLines& lines, int from, int edge) {
  int at = mesh.from_vertex_handle(
                   mesh.halfedge_handle(TriMesh::EdgeHandle(edge), 0))
               .idx();
  if (at == from) {
    at = mesh.to_vertex_handle(
                 mesh.halfedge_handle(TriMesh::EdgeHandle(edge), 0))
             .idx();
  }
  for (int step = 0; step < kMaxLineSteps; ++step) {
    const int g = StraightOn(mesh, lines, from, at, edge);
    if (g < 0) break;
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(g), 0);
    from = at;
    edge = g;
    at = mesh.from_vertex_handle(h).idx() == at
             ? mesh.to_vertex_handle(h).idx()
             : mesh.from_vertex_handle(h).idx();
  }
  return at;
}

}  // namespace profile
}  // namespace ridgeline
