#include "core/falseness.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "core/angles.h"
#include "core/bounded_valence.h"
#include "core/measures.h"
#include "core/straight_lines.h"

namespace ridgeline {

bool IsShortFalse(const Subcurve& s, const std::vector<uint8_t>& known,
                  AngleDefectStrength& defect_strength, int short_length_edges,
                  bool corner_ends_strong, double length_in_edges) {
  if (s.closed) return false;
  const int p = s.vertices.front();
  const int q = s.vertices.back();
  if (known[p] && known[q]) return false;
  const int64_t weak_ends =
      ((corner_ends_strong && s.corner_front) || defect_strength.IsStrong(p)
           ? 0
           : 1) +
      ((corner_ends_strong && s.corner_back) || defect_strength.IsStrong(q)
           ? 0
           : 1);
  const double edges = length_in_edges > 0
                           ? length_in_edges
                           : static_cast<double>(s.edges.size());
  return edges < static_cast<double>(weak_ends * short_length_edges);
}

double MedianEdgeLength(const TriMesh& mesh) {
  std::vector<double> length;
  length.reserve(mesh.n_edges());
  for (auto e : mesh.edges()) length.push_back(mesh.calc_edge_length(e));
  if (length.empty()) return 0;
  auto mid = length.begin() + static_cast<std::ptrdiff_t>(length.size() / 2);
  std::nth_element(length.begin(), mid, length.end());
  return *mid;
}

double PieceLengthInEdges(const TriMesh& mesh, const Subcurve& s, double unit) {
  if (!(unit > 0)) return 0;
  double length = 0;
  for (size_t i = 0; i + 1 < s.vertices.size(); ++i) {
    length += (mesh.point(TriMesh::VertexHandle(s.vertices[i + 1])) -
               mesh.point(TriMesh::VertexHandle(s.vertices[i])))
                  .norm();
  }
  return length / unit;
}

double PieceSamples(const TriMesh& mesh, const Subcurve& s, double unit) {
  if (!(unit > 0)) return 0;
  double samples = 0;
  for (size_t i = 0; i + 1 < s.vertices.size(); ++i) {
    const double length =
        (mesh.point(TriMesh::VertexHandle(s.vertices[i + 1])) -
         mesh.point(TriMesh::VertexHandle(s.vertices[i])))
            .norm();
    samples += std::max(1.0, length / unit);
  }
  return samples;
}

namespace {

using VertexHandle = TriMesh::VertexHandle;

// The two known feature edges at `end` (by their far vertices) when there
// are exactly two; false otherwise.
bool TwoFeaturesAt(const TriMesh& mesh, int end,
                   const std::vector<uint8_t>& feature, int far[2],
                   int edge[2]) {
  int k = 0;
  for (auto h : mesh.voh_range(VertexHandle(end))) {
    const int e = mesh.edge_handle(h).idx();
    if (!feature[e]) continue;
    if (k == 2) return false;
    far[k] = mesh.to_vertex_handle(h).idx();
    edge[k++] = e;
  }
  return k == 2;
}

}  // namespace

bool IsRung(const TriMesh& mesh, const Subcurve& s,
            const std::vector<double>& face_angle,
            const std::vector<uint8_t>& feature,
            const std::vector<uint8_t>* between_planes) {
  if (s.closed || feature.empty() ||
      static_cast<int>(s.edges.size()) > kMaxRungEdges) {
    return false;
  }
  if (between_planes != nullptr &&
      std::all_of(s.edges.begin(), s.edges.end(),
                  [&](int e) { return (*between_planes)[e] != 0; })) {
    return false;
  }
  const double max_through = kRungMaxThroughDeg * kRadPerDeg;
  const double min_across = kRungMinAcrossDeg * kRadPerDeg;
  double theirs = 0;
  for (int side = 0; side < 2; ++side) {
    const int end = side == 0 ? s.vertices.front() : s.vertices.back();
    const int inner =
        side == 0 ? s.vertices[1] : s.vertices[s.vertices.size() - 2];
    int far[2], edge[2];
    if (!TwoFeaturesAt(mesh, end, feature, far, edge)) return false;
    const auto& p = mesh.point(VertexHandle(end));
    if (TurningAngle(mesh.point(VertexHandle(far[0])), p,
                     mesh.point(VertexHandle(far[1]))) > max_through) {
      return false;
    }
    for (int k = 0; k < 2; ++k) {
      const double b = TurningAngle(mesh.point(VertexHandle(inner)), p,
                                    mesh.point(VertexHandle(far[k])));
      if (b < min_across || b > M_PI - min_across) return false;
      theirs += face_angle[edge[k]];
    }
  }
  theirs /= 4;
  double own = 0;
  for (int e : s.edges) own += face_angle[e];
  own /= static_cast<double>(s.edges.size());
  return own < kParallelStrengthRatio * theirs;
}

namespace {

// Near lines (rule near_past_lines, docs/DETECTOR.md, "Filtration and
// breaking"): is `s`'s i-th vertex a line point that `s` runs through along
// its line? Such a point is no vertex of the surface (a 1-to-4 split puts
// one inside every bent edge): its line's ends, on `s`, are judged instead.
bool ThroughLinePoint(const TriMesh& mesh, const std::vector<double>& angle,
                      const Subcurve& s, size_t i) {
  const size_t n = s.vertices.size();
  if (!s.closed && (i == 0 || i + 1 == n)) return false;
  const int before = i > 0 ? s.edges[i - 1] : s.edges.back();
  const int after = i < s.edges.size() ? s.edges[i] : s.edges.front();
  if (ValenceAbove(mesh, TriMesh::VertexHandle(s.vertices[i]),
                   kLinePointMaxValence)) {
    return false;
  }
  const std::array<int, 2> line = LineEdgesAt(mesh, angle, s.vertices[i]);
  return (line[0] == before && line[1] == after) ||
         (line[0] == after && line[1] == before);
}

// Is `v` next to a known vertex, by an edge or (with `line_angle`) along
// a straight line through line points: split 1-to-4, a vertex's neighbour
// across a bent edge is that edge's midpoint, and the known vertex lies
// one line point further on.
bool NearKnown(const TriMesh& mesh, const std::vector<uint8_t>& known,
               const std::vector<double>* line_angle, int v) {
  for (auto h : mesh.voh_range(TriMesh::VertexHandle(v))) {
    if (known[mesh.to_vertex_handle(h).idx()]) return true;
  }
  if (line_angle == nullptr) return false;
  for (auto h : mesh.voh_range(TriMesh::VertexHandle(v))) {
    const auto u = mesh.to_vertex_handle(h);
    if (ValenceAbove(mesh, u, kLinePointMaxValence) ||
        LineEdgesAt(mesh, *line_angle, u.idx())[0] < 0) {
      continue;
    }
    if (known[AlongLine(mesh, *line_angle, v, mesh.edge_handle(h).idx())]) {
      return true;
    }
  }
  return false;
}

}  // namespace

bool IsLongFalse(const TriMesh& mesh, const Subcurve& s,
                 const std::vector<uint8_t>& known,
                 AngleDefectStrength& defect_strength,
                 const std::vector<double>& face_angle,
                 const std::vector<uint8_t>& feature,
                 const std::vector<uint8_t>& crisp,
                 const std::vector<double>* line_angle) {
  if (!s.closed) {
    for (int end : {s.vertices.front(), s.vertices.back()}) {
      if (known[end] || defect_strength.IsStrong(end)) return false;
    }
  }
  for (size_t i = 0; i < s.vertices.size(); ++i) {
    const int v = s.vertices[i];
    if (known[v]) continue;
    if (line_angle != nullptr && ThroughLinePoint(mesh, *line_angle, s, i)) {
      continue;
    }
    if (!NearKnown(mesh, known, line_angle, v)) return false;
  }
  if (feature.empty()) return true;
  // A curve whose every edge is a crisp crease on its own is a feature
  // however close a sharper one runs (a narrow chamfer beside a square
  // edge across one row of triangles); boundary layers are weak somewhere.
  double weakest = M_PI;
  for (int e : s.edges) weakest = std::min(weakest, face_angle[e]);
  if (weakest >= kUniformCreaseDeg * kRadPerDeg) return false;
  if (!crisp.empty()) {
    bool all_crisp = true;
    for (int e : s.edges) {
      all_crisp =
          all_crisp &&
          (crisp[e] != 0 || face_angle[e] >= kUniformCreaseDeg * kRadPerDeg);
    }
    if (all_crisp) return false;
  }
  // Every vertex hugs a known feature: compare strengths. The known
  // feature edges beside s are those at its vertices and their neighbours.
  std::vector<int> beside;
  for (int v : s.vertices) {
    for (auto u : mesh.vv_range(TriMesh::VertexHandle(v))) {
      for (auto h : mesh.voh_range(u)) {
        const int e = mesh.edge_handle(h).idx();
        if (feature[e]) beside.push_back(e);
      }
    }
  }
  std::sort(beside.begin(), beside.end());
  beside.erase(std::unique(beside.begin(), beside.end()), beside.end());
  if (beside.empty()) return true;
  double own = 0;
  for (int e : s.edges) own += face_angle[e];
  own /= static_cast<double>(s.edges.size());
  double theirs = 0;
  for (int e : beside) theirs += face_angle[e];
  theirs /= static_cast<double>(beside.size());
  return own < kParallelStrengthRatio * theirs;
}

}  // namespace ridgeline
