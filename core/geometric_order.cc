#include "core/geometric_order.h"

#include <algorithm>
#include <tuple>
#include <utility>

namespace ridgeline {

EdgeGeometryKey EdgeGeometryKey::Of(const TriMesh& mesh, int e) {
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  const OpenMesh::Vec3d p = mesh.point(mesh.from_vertex_handle(h));
  const OpenMesh::Vec3d q = mesh.point(mesh.to_vertex_handle(h));
  // Sums, not halves: exact in either end order.
  const OpenMesh::Vec3d m = p + q;
  return {(q - p).sqrnorm(), {m[0], m[1], m[2]}, e};
}

bool EdgeBeforeByGeometry(const TriMesh& mesh, int a, int b) {
  if (a == b) return false;
  return EdgeGeometryKey::Of(mesh, a) < EdgeGeometryKey::Of(mesh, b);
}

namespace {

// -1, 0 or 1 as a has fewer, as many or more edges than b. The two stars
// are walked in step, so the cost is the smaller valence: a hub of
// valence k compared with each of its k neighbours costs k times theirs,
// not k squared (OpenMesh's valence() walks the whole star).
int CompareValence(const TriMesh& mesh, TriMesh::VertexHandle a,
                   TriMesh::VertexHandle b) {
  auto ia = mesh.cvv_begin(a), ib = mesh.cvv_begin(b);
  const auto ea = mesh.cvv_end(a), eb = mesh.cvv_end(b);
  for (; ia != ea && ib != eb; ++ia, ++ib) {
  }
  if (ia == ea) return ib == eb ? 0 : -1;
  return 1;
}

// The longest and shortest squared edge length at v, negated longest
// first so that a smaller tuple means a longer longest edge (exact in any
// order round the star, unlike a sum).
std::pair<double, double> StarExtremes(const TriMesh& mesh,
                                       TriMesh::VertexHandle v) {
  const OpenMesh::Vec3d& p = mesh.point(v);
  bool first = true;
  double longest = 0, shortest = 0;
  for (auto w : mesh.vv_range(v)) {
    const double l = (mesh.point(w) - p).sqrnorm();
    longest = first ? l : std::max(longest, l);
    shortest = first ? l : std::min(shortest, l);
    first = false;
  }
  return {-longest, shortest};
}

}  // namespace

bool VertexBeforeByGeometry(const TriMesh& mesh, int a, int b) {
  if (a == b) return false;
  const auto va = TriMesh::VertexHandle(a), vb = TriMesh::VertexHandle(b);
  if (const int c = CompareValence(mesh, va, vb); c != 0) return c < 0;
  // As many edges: each star costs the same, whatever the valence.
  const auto sa = StarExtremes(mesh, va), sb = StarExtremes(mesh, vb);
  if (sa != sb) return sa < sb;
  const OpenMesh::Vec3d& pa = mesh.point(va);
  const OpenMesh::Vec3d& pb = mesh.point(vb);
  return std::tie(pa[0], pa[1], pa[2], a) < std::tie(pb[0], pb[1], pb[2], b);
}

}  // namespace ridgeline
