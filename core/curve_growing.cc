#include "core/curve_growing.h"

#include <algorithm>
#include <deque>
#include <utility>

#include "core/bounded_valence.h"
#include "core/corner_stops.h"
#include "core/edge_strength.h"
#include "core/geometric_order.h"
#include "core/straight_lines.h"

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
  // Each seed's angle and geometry key made once, not at every comparison:
  // the same order as EdgeBeforeByGeometry's.
  std::vector<std::pair<double, EdgeGeometryKey>> keyed;
  keyed.reserve(seeds.size());
  for (int e : seeds) {
    keyed.push_back({face_angle[e], EdgeGeometryKey::Of(mesh, e)});
  }
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first > b.first;
    return a.second < b.second;
  });
  for (size_t i = 0; i < keyed.size(); ++i) seeds[i] = keyed[i].second.edge;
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

// Relaxed past lines: is the vertex that ends the straight line of line
// points from `at` through its neighbour `w` known or strong? False when
// `w` is no line point joined to `at` by one of its line edges. O(line
// length * valence).
bool KnownPastLine(const TriMesh& mesh, const std::vector<double>& line_angle,
                   int at, int w,
                   absl::FunctionRef<bool(int vertex)> known_or_strong) {
  if (ValenceAbove(mesh, TriMesh::VertexHandle(w), kLinePointMaxValence)) {
    return false;
  }
  for (int e : LineEdgesAt(mesh, line_angle, w)) {
    if (e < 0) return false;
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    const int a = mesh.from_vertex_handle(h).idx();
    const int b = mesh.to_vertex_handle(h).idx();
    if (a != at && b != at) continue;
    const int end = AlongLine(mesh, line_angle, at, e);
    return end != w && known_or_strong(end);
  }
  return false;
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
                     HubIndex* hubs, const CurveContinuation* continuation,
                     const std::vector<double>* line_angle, bool corner_stops) {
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
      const int at = mesh.to_vertex_handle(arriving).idx();
      auto far_end_ok = [&](int w) {
        return known_or_strong(w) ||
               (line_angle != nullptr &&
                KnownPastLine(mesh, *line_angle, at, w, known_or_strong));
      };
      const UrlThresholds at_thresholds = thresholds(at);
      auto next = UrlStrongestEdge(mesh, face_angle, at_thresholds, arriving,
                                   far_end_ok, hubs);
      bool continued = false;
      if (!next.has_value() && continuation != nullptr) {
        const auto c = continuation->Next(arriving, behind, known_or_strong);
        if (c.has_value()) next = StrongestEdge{*c, false};
        continued = c.has_value();
      }
      if (!next.has_value()) return;
      if (corner_stops &&
          StopsAtCorner(mesh, face_angle, at_thresholds.upper_rad, arriving,
                        next->leaving)) {
        return;
      }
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
