#include "core/circle_bands.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "core/space_circle.h"

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;

// The circle of a loop's vertices, through three a third of the way round
// each other; none (radius 0) when any vertex is off it.
SpaceCircle LoopCircle(const TriMesh& mesh, const std::vector<int>& loop) {
  std::vector<Vec3> p;
  for (int h : loop) {
    p.push_back(mesh.point(mesh.to_vertex_handle(TriMesh::HalfedgeHandle(h))));
  }
  const size_t m = p.size();
  if (m < 3) return SpaceCircle();
  const SpaceCircle c = CircleThrough(p[0], p[m / 3], p[2 * m / 3]);
  if (!(c.radius > 0)) return SpaceCircle();
  for (const Vec3& q : p) {
    if (!c.On(q, kBandOnCircle)) return SpaceCircle();
  }
  return c;
}

// One axis: normals parallel, each centre on the other's axis.
bool Coaxial(const SpaceCircle& a, const SpaceCircle& b) {
  if (OpenMesh::cross(a.normal, b.normal).norm() > kBandOnCircle) {
    return false;
  }
  const Vec3 d = b.centre - a.centre;
  const Vec3 off = d - a.normal * OpenMesh::dot(d, a.normal);
  return off.norm() <= kBandOnCircle * std::min(a.radius, b.radius);
}

// The vertex of face f that is neither end of edge e (-1: no face).
int ThirdVertex(const TriMesh& mesh, TriMesh::HalfedgeHandle h) {
  if (mesh.is_boundary(h)) return -1;
  return mesh.to_vertex_handle(mesh.next_halfedge_handle(h)).idx();
}

}  // namespace

std::vector<int> CircleBandEdges(const TriMesh& mesh,
                                 const std::vector<std::vector<int>>& loops) {
  std::vector<int> out;
  if (loops.size() < 2) return out;
  std::vector<SpaceCircle> circle;
  std::vector<int> loop_of(mesh.n_vertices(), -1);
  for (size_t i = 0; i < loops.size(); ++i) {
    circle.push_back(LoopCircle(mesh, loops[i]));
    if (!(circle.back().radius > 0)) continue;
    for (int h : loops[i]) {
      int& l = loop_of[mesh.to_vertex_handle(TriMesh::HalfedgeHandle(h)).idx()];
      if (l < 0) l = static_cast<int>(i);
    }
  }
  std::map<std::pair<int, int>, bool> coaxial;
  for (size_t i = 0; i < loops.size(); ++i) {
    if (!(circle[i].radius > 0)) continue;
    const int a = static_cast<int>(i);
    for (int h : loops[i]) {
      const auto u = mesh.to_vertex_handle(TriMesh::HalfedgeHandle(h));
      if (loop_of[u.idx()] != a) continue;
      for (auto g : mesh.voh_range(u)) {
        // Each edge once: from the lower loop's end.
        const int b = loop_of[mesh.to_vertex_handle(g).idx()];
        if (b <= a) continue;
        const int w0 = ThirdVertex(mesh, g);
        const int w1 = ThirdVertex(mesh, mesh.opposite_halfedge_handle(g));
        if (w0 < 0 || w1 < 0) continue;
        const int l0 = loop_of[w0], l1 = loop_of[w1];
        if ((l0 != a && l0 != b) || (l1 != a && l1 != b)) continue;
        const auto key = std::make_pair(a, b);
        auto it = coaxial.find(key);
        if (it == coaxial.end()) {
          it = coaxial.emplace(key, Coaxial(circle[a], circle[b])).first;
        }
        if (it->second) out.push_back(mesh.edge_handle(g).idx());
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace ridgeline
