#include "core/straight_lines.h"

#include <cmath>

#include "core/vector_angle.h"

namespace ridgeline {
namespace {

int OtherEnd(const TriMesh& mesh, int edge, int v) {
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(edge), 0);
  const int a = mesh.from_vertex_handle(h).idx();
  return a == v ? mesh.to_vertex_handle(h).idx() : a;
}

}  // namespace

std::array<int, 2> LineEdgesAt(const TriMesh& mesh,
                               const std::vector<double>& angle, int v) {
  const TriMesh::VertexHandle vh(v);
  std::array<int, 2> bent = {-1, -1};
  if (mesh.is_boundary(vh)) return bent;
  std::array<OpenMesh::Vec3d, 2> direction;
  int n = 0;
  for (auto h : mesh.voh_range(vh)) {
    const int e = mesh.edge_handle(h).idx();
    if (angle[e] < kLineFlatRad) continue;
    if (n == 2) return {-1, -1};
    direction[n] = mesh.point(mesh.to_vertex_handle(h)) - mesh.point(vh);
    bent[n++] = e;
  }
  if (n != 2) return {-1, -1};
  // Straight on: the angle between the two directions is pi.
  const double across = VectorAngle(direction[0], direction[1]);
  if (M_PI - across > kLineStraightRad) return {-1, -1};
  return bent;
}

int AlongLine(const TriMesh& mesh, const std::vector<double>& angle, int from,
              int edge) {
  int at = OtherEnd(mesh, edge, from);
  for (int step = 0; step < kMaxLineSteps; ++step) {
    const std::array<int, 2> line = LineEdgesAt(mesh, angle, at);
    if (line[0] != edge && line[1] != edge) break;
    edge = line[0] == edge ? line[1] : line[0];
    at = OtherEnd(mesh, edge, at);
  }
  return at;
}

StraightLines FindStraightLines(const TriMesh& mesh,
                                const std::vector<double>& face_angle) {
  const int n = static_cast<int>(mesh.n_vertices());
  StraightLines lines;
  lines.line_point.assign(n, 0);
  lines.ends.assign(n, {-1, -1});
  lines.line_edges.assign(n, {-1, -1});
  for (int v = 0; v < n; ++v) {
    lines.line_edges[v] = LineEdgesAt(mesh, face_angle, v);
    lines.line_point[v] = lines.line_edges[v][0] >= 0;
  }
  // Each line once, from its lowest-numbered point outwards both ways.
  std::vector<int> line;
  for (int start = 0; start < n; ++start) {
    if (!lines.line_point[start] || lines.ends[start][0] >= 0) continue;
    std::array<int, 2> end = {-1, -1};
    line.assign(1, start);
    bool closed = false;
    for (int side = 0; side < 2 && !closed; ++side) {
      int at = start, edge = lines.line_edges[start][side];
      while (true) {
        const int next = OtherEnd(mesh, edge, at);
        if (next == start) {
          closed = true;
          break;
        }
        if (!lines.line_point[next]) {
          end[side] = next;
          break;
        }
        const std::array<int, 2>& e = lines.line_edges[next];
        edge = e[0] == edge ? e[1] : e[0];
        at = next;
        line.push_back(at);
      }
    }
    for (int p : line) {
      // A closed chain of line points is no straight line (a circle of
      // very many segments within the tolerance): ordinary vertices.
      lines.line_point[p] = !closed;
      lines.ends[p] = closed ? std::array<int, 2>{p, p} : end;
    }
  }
  for (int v = 0; v < n; ++v) {
    if (!lines.line_point[v]) lines.ends[v] = {-1, -1};
  }
  return lines;
}

int StraightLines::NeighbourAcross(const TriMesh& mesh,
                                   TriMesh::HalfedgeHandle h) const {
  const int from = mesh.from_vertex_handle(h).idx();
  const int to = mesh.to_vertex_handle(h).idx();
  if (!line_point[to]) return to;
  const int e = mesh.edge_handle(h).idx();
  if (line_edges[to][0] != e && line_edges[to][1] != e) return to;
  return ends[to][0] == from ? ends[to][1] : ends[to][0];
}

}  // namespace ridgeline
