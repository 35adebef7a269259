#include "core/falseness.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/measures.h"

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

constexpr double kRadPerDeg = M_PI / 180.0;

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
            const std::vector<uint8_t>* between_flats) {
  if (s.closed || feature.empty() ||
      static_cast<int>(s.edges.size()) > kMaxRungEdges) {
    return false;
  }
  if (between_flats != nullptr &&
      std::all_of(s.edges.begin(), s.edges.end(),
                  [&](int e) { return (*between_flats)[e] != 0; })) {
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

bool IsLongFalse(const TriMesh& mesh, const Subcurve& s,
                 const std::vector<uint8_t>& known,
                 AngleDefectStrength& defect_strength,
                 const std::vector<double>& face_angle,
                 const std::vector<uint8_t>& feature,
                 const std::vector<uint8_t>& crisp) {
  if (!s.closed) {
    for (int end : {s.vertices.front(), s.vertices.back()}) {
      if (known[end] || defect_strength.IsStrong(end)) return false;
    }
  }
  for (int v : s.vertices) {
    if (known[v]) continue;
    bool near_known = false;
    for (auto u : mesh.vv_range(TriMesh::VertexHandle(v))) {
      if (known[u.idx()]) {
        near_known = true;
        break;
      }
    }
    if (!near_known) return false;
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
