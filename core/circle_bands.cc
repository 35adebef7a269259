#include "core/circle_bands.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "core/space_circle.h"

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;

// Is w the midpoint of a and b (a 1-to-4 split's)?
bool Midpoint(const Vec3& w, const Vec3& a, const Vec3& b) {
  return (w - (a + b) * 0.5).norm() <= kBandOnCircle * (a - b).norm();
}

// The circle of a loop's vertices, through three a third of the way round
// each other, the midpoints of its chords a split adds looked past; none
// (radius 0) when any other vertex is off it.
SpaceCircle LoopCircle(const TriMesh& mesh, const std::vector<int>& loop) {
  std::vector<Vec3> all, p;
  for (int h : loop) {
    all.push_back(
        mesh.point(mesh.to_vertex_handle(TriMesh::HalfedgeHandle(h))));
  }
  const size_t n = all.size();
  for (size_t i = 0; i < n; ++i) {
    if (!Midpoint(all[i], all[(i + n - 1) % n], all[(i + 1) % n])) {
      p.push_back(all[i]);
    }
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

// Is vertex w on loop a or b, or (on a split mesh) the midpoint of an
// edge from one to the other, inside a facet of the band?
bool InBand(const TriMesh& mesh, const std::vector<int>& loop_of, int w, int a,
            int b) {
  if (loop_of[w] == a || loop_of[w] == b) return true;
  if (loop_of[w] >= 0) return false;
  const TriMesh::VertexHandle v(w);
  if (mesh.valence(v) != 6) return false;
  for (auto h : mesh.voh_range(v)) {
    const auto p = mesh.to_vertex_handle(h);
    if (loop_of[p.idx()] != a) continue;
    for (auto g : mesh.voh_range(v)) {
      const auto q = mesh.to_vertex_handle(g);
      if (loop_of[q.idx()] == b &&
          Midpoint(mesh.point(v), mesh.point(p), mesh.point(q))) {
        return true;
      }
    }
  }
  return false;
}

// The loop halfedge g (from a loop's vertex) goes to: its end's, or, when
// its end is on none, the loop of the vertex straight on beyond it whose
// midpoint it is (a split's); -1 if none.
int OtherLoop(const TriMesh& mesh, const std::vector<int>& loop_of,
              TriMesh::HalfedgeHandle g) {
  const auto w = mesh.to_vertex_handle(g);
  if (loop_of[w.idx()] >= 0) return loop_of[w.idx()];
  const Vec3& u = mesh.point(mesh.from_vertex_handle(g));
  for (auto h : mesh.voh_range(w)) {
    const auto q = mesh.to_vertex_handle(h);
    if (loop_of[q.idx()] >= 0 && Midpoint(mesh.point(w), u, mesh.point(q))) {
      return loop_of[q.idx()];
    }
  }
  return -1;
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
        // Each edge once: from the lower loop's end, or from its one end
        // on a loop when its other is a split's midpoint.
        const int b = OtherLoop(mesh, loop_of, g);
        if (b <= a && loop_of[mesh.to_vertex_handle(g).idx()] >= 0) continue;
        if (b < 0 || b == a) continue;
        const int w0 = ThirdVertex(mesh, g);
        const int w1 = ThirdVertex(mesh, mesh.opposite_halfedge_handle(g));
        if (w0 < 0 || w1 < 0) continue;
        if (!InBand(mesh, loop_of, w0, a, b) ||
            !InBand(mesh, loop_of, w1, a, b)) {
          continue;
        }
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
