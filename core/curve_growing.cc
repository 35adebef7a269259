#include "core/curve_growing.h"

#include <algorithm>
#include <deque>

#include "core/edge_strength.h"
#include "core/geometric_order.h"

namespace ridgeline {

std::vector<int> SortedSeeds(const TriMesh& mesh,
                             const std::vector<double>& face_angle,
                             double upper_rad, const std::vector<int>& extra) {
  std::vector<int> seeds;
  for (size_t e = 0; e < face_angle.size(); ++e) {
    if (face_angle[e] >= upper_rad) seeds.push_back(static_cast<int>(e));
  }
  for (int e : extra) {
    if (face_angle[e] > 0 && face_angle[e] < upper_rad) seeds.push_back(e);
  }
  std::sort(seeds.begin(), seeds.end(), [&](int a, int b) {
    if (face_angle[a] != face_angle[b]) return face_angle[a] > face_angle[b];
    return EdgeBeforeByGeometry(mesh, a, b);
  });
  return seeds;
}

namespace {

// The seed's direction by geometry: growing goes first towards the end
// that comes later by VertexBeforeByGeometry, whatever halfedge 0 is.
TriMesh::HalfedgeHandle SeedHalfedge(const TriMesh& mesh, int seed) {
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(seed), 0);
  const bool forward = VertexBeforeByGeometry(
      mesh, mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx());
  return forward ? h : mesh.opposite_halfedge_handle(h);
}

}  // namespace

GrownCurve GrowCurve(const TriMesh& mesh, const std::vector<double>& face_angle,
                     const UrlThresholds& thresholds, int seed,
                     std::vector<uint8_t>& visited,
                     absl::FunctionRef<bool(int vertex)> known_or_strong) {
  return GrowCurve(
      mesh, face_angle, [&](int) { return thresholds; }, seed, visited,
      known_or_strong);
}

GrownCurve GrowCurve(const TriMesh& mesh, const std::vector<double>& face_angle,
                     ThresholdsAt thresholds, int seed,
                     std::vector<uint8_t>& visited,
                     absl::FunctionRef<bool(int vertex)> known_or_strong,
                     HubIndex* hubs, const CurveContinuation* continuation) {
  GrownCurve curve;
  std::deque<int> vertices;
  std::deque<int> edges;
  const auto seed_h = SeedHalfedge(mesh, seed);
  vertices.push_back(mesh.from_vertex_handle(seed_h).idx());
  vertices.push_back(mesh.to_vertex_handle(seed_h).idx());
  edges.push_back(seed);
  visited[seed] = 1;

  // Grows one end from `arriving` (a halfedge into that end) until it
  // stops; `at_back` says which end of the deques to extend.
  auto grow = [&](TriMesh::HalfedgeHandle arriving, bool at_back) {
    // The curve behind this end, nearest first (CurveBehind).
    auto behind = [&](int i) {
      const int n = static_cast<int>(vertices.size());
      const int at = at_back ? n - 2 - i : 1 + i;
      return at >= 0 && at < n ? vertices[at] : -1;
    };
    while (true) {
      auto next = UrlStrongestEdge(
          mesh, face_angle, thresholds(mesh.to_vertex_handle(arriving).idx()),
          arriving, known_or_strong, hubs);
      bool continued = false;
      if (!next.has_value() && continuation != nullptr) {
        const auto c = continuation->Next(arriving, behind, known_or_strong);
        if (c.has_value()) next = StrongestEdge{*c, false};
        continued = c.has_value();
      }
      if (!next.has_value()) return;
      const int e = mesh.edge_handle(next->leaving).idx();
      if (visited[e]) return;
      visited[e] = 1;
      if (next->relaxed) ++curve.relaxed_steps;
      if (continued) ++curve.continued_steps;
      const int w = mesh.to_vertex_handle(next->leaving).idx();
      if (at_back) {
        vertices.push_back(w);
        edges.push_back(e);
      } else {
        vertices.push_front(w);
        edges.push_front(e);
      }
      arriving = next->leaving;
    }
  };
  grow(seed_h, /*at_back=*/true);
  // If the back end came round to the start, the curve is a loop and the
  // front has nothing left to grow into.
  if (vertices.back() != vertices.front()) {
    grow(mesh.opposite_halfedge_handle(seed_h), /*at_back=*/false);
  }
  curve.vertices.assign(vertices.begin(), vertices.end());
  curve.edges.assign(edges.begin(), edges.end());
  curve.closed = curve.edges.size() >= 3 &&
                 curve.vertices.front() == curve.vertices.back();
  return curve;
}

}  // namespace ridgeline
