#include "core/geometric_order.h"

#include <algorithm>
#include <tuple>

namespace ridgeline {

bool EdgeBeforeByGeometry(const TriMesh& mesh, int a, int b) {
  if (a == b) return false;
  const auto ha = mesh.halfedge_handle(TriMesh::EdgeHandle(a), 0);
  const auto hb = mesh.halfedge_handle(TriMesh::EdgeHandle(b), 0);
  const OpenMesh::Vec3d pa = mesh.point(mesh.from_vertex_handle(ha));
  const OpenMesh::Vec3d qa = mesh.point(mesh.to_vertex_handle(ha));
  const OpenMesh::Vec3d pb = mesh.point(mesh.from_vertex_handle(hb));
  const OpenMesh::Vec3d qb = mesh.point(mesh.to_vertex_handle(hb));
  const double la = (qa - pa).sqrnorm(), lb = (qb - pb).sqrnorm();
  if (la != lb) return la > lb;
  // Sums, not halves: exact in either end order.
  const OpenMesh::Vec3d ma = pa + qa, mb = pb + qb;
  return std::tie(ma[0], ma[1], ma[2], a) < std::tie(mb[0], mb[1], mb[2], b);
}

namespace {

// Valence and the longest and shortest squared edge length at v (exact
// in any order round the star, unlike a sum).
std::tuple<int, double, double> Star(const TriMesh& mesh, int v) {
  const auto vh = TriMesh::VertexHandle(v);
  const OpenMesh::Vec3d& p = mesh.point(vh);
  int valence = 0;
  double longest = 0, shortest = 0;
  for (auto w : mesh.vv_range(vh)) {
    const double l = (mesh.point(w) - p).sqrnorm();
    longest = valence == 0 ? l : std::max(longest, l);
    shortest = valence == 0 ? l : std::min(shortest, l);
    ++valence;
  }
  return {valence, -longest, shortest};
}

}  // namespace

bool VertexBeforeByGeometry(const TriMesh& mesh, int a, int b) {
  if (a == b) return false;
  const auto sa = Star(mesh, a), sb = Star(mesh, b);
  if (sa != sb) return sa < sb;
  const OpenMesh::Vec3d& pa = mesh.point(TriMesh::VertexHandle(a));
  const OpenMesh::Vec3d& pb = mesh.point(TriMesh::VertexHandle(b));
  return std::tie(pa[0], pa[1], pa[2], a) < std::tie(pb[0], pb[1], pb[2], b);
}

}  // namespace ridgeline
