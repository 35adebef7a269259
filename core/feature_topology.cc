#include "core/feature_topology.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/measures.h"

namespace ridgeline {
namespace {

using HalfedgeHandle = TriMesh::HalfedgeHandle;
using VertexHandle = TriMesh::VertexHandle;

// The asserted edges by edge index and each vertex's rank (its number of
// feature edges), with the vertices of rank >= 1 in ascending order.
struct FeatureRanks {
  std::vector<uint8_t> is_feature;
  std::vector<int> rank;
  std::vector<int> feature_vertices;
};

FeatureRanks RankVertices(const TriMesh& mesh,
                          const std::vector<int>& feature_edges) {
  FeatureRanks r;
  r.is_feature.assign(mesh.n_edges(), 0);
  r.rank.assign(mesh.n_vertices(), 0);
  for (int e : feature_edges) {
    r.is_feature[e] = 1;
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    for (int v :
         {mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx()}) {
      if (r.rank[v]++ == 0) r.feature_vertices.push_back(v);
    }
  }
  std::sort(r.feature_vertices.begin(), r.feature_vertices.end());
  return r;
}

// Walks the merged curves through rank-2 vertices.
class MergedCurves {
 public:
  MergedCurves(const TriMesh& mesh, const FeatureRanks& ranks)
      : mesh_(mesh), ranks_(ranks) {}

  // The other ends of rank-2 vertex v's two feature edges.
  void FeatureNeighbours(int v, int out[2]) const {
    int k = 0;
    for (auto h : mesh_.voh_range(VertexHandle(v))) {
      if (ranks_.is_feature[mesh_.edge_handle(h).idx()] && k < 2) {
        out[k++] = mesh_.to_vertex_handle(h).idx();
      }
    }
  }

  // The other feature neighbour of rank-2 vertex v, coming from `from`.
  int Onward(int v, int from) const {
    int nb[2];
    FeatureNeighbours(v, nb);
    return nb[0] == from ? nb[1] : nb[0];
  }

  // Turning angle at v in the merged curve through it: its real turn if it
  // has rank 2, else pi (the merged curve ends there).
  double Turn(int prev, int v, int next) const {
    if (ranks_.rank[v] != 2) return M_PI;
    return TurningAngle(mesh_.point(VertexHandle(prev)),
                        mesh_.point(VertexHandle(v)),
                        mesh_.point(VertexHandle(next)));
  }

  // Is rank-2 vertex v strong in the merged curve? Its edge angle against
  // those within `reach` positions along the curve.
  bool IsStrong(int v, const UrlThresholds& edge_angle, int reach) const {
    int nb[2];
    FeatureNeighbours(v, nb);
    // Walk up to reach + 1 vertices each way (one more than compared, to
    // measure the outermost turns), stopping where the curve ends.
    const int far = reach + 1;
    std::vector<int> left{v}, right{v};
    for (auto [side, first] :
         {std::pair{&left, nb[0]}, std::pair{&right, nb[1]}}) {
      int prev = v, cur = first;
      side->push_back(cur);
      while (static_cast<int>(side->size()) <= far && ranks_.rank[cur] == 2 &&
             cur != v) {
        const int next = Onward(cur, prev);
        prev = cur;
        cur = next;
        side->push_back(cur);
      }
    }
    // Chain from the far left to the far right through v.
    std::vector<int> chain(left.rbegin(), left.rend());
    chain.insert(chain.end(), right.begin() + 1, right.end());
    const size_t at = left.size() - 1;
    std::vector<double> angles(chain.size(), M_PI);
    for (size_t i = 1; i + 1 < chain.size(); ++i) {
      angles[i] = Turn(chain[i - 1], chain[i], chain[i + 1]);
    }
    return IsStrongInCurve(angles, at, false, edge_angle, reach);
  }

 private:
  const TriMesh& mesh_;
  const FeatureRanks& ranks_;
};

// The corners on feature edges (termini, open ends, junctions, turns), by
// vertex ascending; rank-2 vertices merged away are counted in `merges`
// when they ended an asserted subcurve.
std::vector<MeshCorner> CornersOnCurves(
    const TriMesh& mesh, const FeatureRanks& ranks,
    AngleDefectStrength& defect_strength, const UrlThresholds& edge_angle,
    const std::vector<uint8_t>& subcurve_end, bool adaptive_rules,
    const std::vector<uint8_t>& false_corner, int64_t& merges) {
  const int reach = adaptive_rules ? kCurveNeighbourhood : 1;
  const MergedCurves merged(mesh, ranks);
  std::vector<MeshCorner> corners;
  for (int v : ranks.feature_vertices) {
    MeshCorner c;
    c.vertex = v;
    if (ranks.rank[v] == 1) {
      const bool strong = defect_strength.IsStrong(v);
      c.rank = strong ? 1 : -1;
      c.kind = strong ? CornerKind::kTerminus : CornerKind::kOpenEnd;
    } else if (ranks.rank[v] >= 3) {
      c.rank = ranks.rank[v];
      c.kind = CornerKind::kJunction;
    } else {
      // Step 6 merges unless v is strong in the merged curve; the paper's
      // outputs also name angle defect for turns, but a vertex merged
      // away is no curve's end, so edge angle alone decides (a coarse
      // circle's vertices have large defects and are no corners).
      const bool is_false = !false_corner.empty() && false_corner[v];
      if (is_false || (!merged.IsStrong(v, edge_angle, reach) &&
                       (adaptive_rules || !defect_strength.IsStrong(v)))) {
        if (!subcurve_end.empty() && subcurve_end[v]) ++merges;
        continue;
      }
      c.rank = 2;
      c.kind = CornerKind::kTurn;
    }
    corners.push_back(c);
  }
  return corners;
}

// Tips: strong in angle defect with no feature edge. The cheap absolute
// bound filters all but a handful before the one-ring test. With
// adaptive_rules a tip must pass theta_u itself: the relative rule is
// what noise satisfies at high-valence fan vertices (a cylinder cap's
// centre with 48 spokes, moved by 5% of the spoke, reads -24 degrees
// against a ring of at most 6), and a lone vertex, unlike a curve's end,
// has nothing else to vouch for it.
void AppendTips(const std::vector<int>& rank,
                const std::vector<double>& angle_defect,
                AngleDefectStrength& defect_strength,
                const UrlThresholds& angle_defect_group, bool adaptive_rules,
                const std::vector<uint8_t>& false_corner,
                std::vector<MeshCorner>& corners) {
  const double tip_min = adaptive_rules ? angle_defect_group.upper_rad
                                        : angle_defect_group.lower_rad;
  for (size_t v = 0; v < rank.size(); ++v) {
    if (rank[v] != 0 || std::fabs(angle_defect[v]) < tip_min) continue;
    if (!false_corner.empty() && false_corner[v]) continue;
    if (!defect_strength.IsStrong(static_cast<int>(v))) continue;
    corners.push_back(MeshCorner{static_cast<int>(v), 0, CornerKind::kTip});
  }
}

// Traces links from the corners (in their order), then whatever is left,
// which is loops (from the lowest unused edge index).
std::vector<MeshCurve> TraceCurves(const TriMesh& mesh,
                                   const FeatureRanks& ranks,
                                   const std::vector<MeshCorner>& corners,
                                   const std::vector<int>& feature_edges) {
  const std::vector<uint8_t>& is_feature = ranks.is_feature;
  std::vector<uint8_t> is_corner(mesh.n_vertices(), 0);
  for (const MeshCorner& c : corners) {
    if (c.rank != 0) is_corner[c.vertex] = 1;
  }
  std::vector<uint8_t> used(mesh.n_edges(), 0);
  auto next_feature = [&](int v, int came_by) -> HalfedgeHandle {
    for (auto h : mesh.voh_range(VertexHandle(v))) {
      const int e = mesh.edge_handle(h).idx();
      if (is_feature[e] && e != came_by && !used[e]) return h;
    }
    return HalfedgeHandle();
  };
  auto walk = [&](HalfedgeHandle h, MeshCurve& curve) {
    curve.vertices.push_back(mesh.from_vertex_handle(h).idx());
    while (h.is_valid()) {
      const int e = mesh.edge_handle(h).idx();
      used[e] = 1;
      const int w = mesh.to_vertex_handle(h).idx();
      if (is_corner[w] || w == curve.vertices.front()) {
        curve.vertices.push_back(w);
        return;
      }
      curve.vertices.push_back(w);
      h = next_feature(w, e);
    }
  };
  std::vector<MeshCurve> curves;
  for (const MeshCorner& c : corners) {
    if (c.rank == 0) continue;
    for (auto h : mesh.voh_range(VertexHandle(c.vertex))) {
      const int e = mesh.edge_handle(h).idx();
      if (!is_feature[e] || used[e]) continue;
      MeshCurve curve;
      walk(h, curve);
      curves.push_back(std::move(curve));
    }
  }
  std::vector<int> sorted_edges = feature_edges;
  std::sort(sorted_edges.begin(), sorted_edges.end());
  for (int e : sorted_edges) {
    if (used[e]) continue;
    MeshCurve curve;
    walk(mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0), curve);
    // Came back to its start: drop the repeat, it is a loop.
    curve.vertices.pop_back();
    curve.closed = true;
    curves.push_back(std::move(curve));
  }
  return curves;
}

}  // namespace

FeatureTopology BuildFeatureTopology(const TriMesh& mesh,
                                     const std::vector<int>& feature_edges,
                                     const std::vector<double>& angle_defect,
                                     AngleDefectStrength& defect_strength,
                                     const UrlThresholds& angle_defect_group,
                                     const UrlThresholds& edge_angle,
                                     const std::vector<uint8_t>& subcurve_end,
                                     bool adaptive_rules,
                                     const std::vector<uint8_t>& false_corner) {
  const FeatureRanks ranks = RankVertices(mesh, feature_edges);
  FeatureTopology out;
  std::vector<MeshCorner> corners =
      CornersOnCurves(mesh, ranks, defect_strength, edge_angle, subcurve_end,
                      adaptive_rules, false_corner, out.merges);
  AppendTips(ranks.rank, angle_defect, defect_strength, angle_defect_group,
             adaptive_rules, false_corner, corners);
  std::sort(corners.begin(), corners.end(),
            [](const MeshCorner& a, const MeshCorner& b) {
              return a.vertex < b.vertex;
            });
  out.corners = std::move(corners);
  out.curves = TraceCurves(mesh, ranks, out.corners, feature_edges);
  return out;
}

}  // namespace ridgeline
