#include "core/crease_gaps.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <utility>

#include "absl/container/flat_hash_map.h"
#include "core/angles.h"
#include "core/measures.h"
#include "core/true_face_angle.h"

namespace ridgeline {
namespace {

using HalfedgeHandle = TriMesh::HalfedgeHandle;
using VertexHandle = TriMesh::VertexHandle;

// An open end: its vertex, the vertex before it on its curve and the face
// angle of the curve's last edge.
struct OpenEnd {
  int vertex = -1;
  int previous = -1;
  double angle = 0;
};

// One candidate path from an open end: its edges and its far open end.
struct GapPath {
  std::vector<int> edges;
  int far_end = -1;
};

class GapSearch {
 public:
  GapSearch(const TriMesh& mesh,
            const std::vector<OpenMesh::Vec3d>& face_normal,
            const std::vector<uint8_t>& is_feature,
            const std::vector<uint8_t>& rank,
            const absl::flat_hash_map<int, int>& end_index,
            const std::vector<OpenEnd>& ends)
      : mesh_(mesh),
        face_normal_(face_normal),
        is_feature_(is_feature),
        rank_(rank),
        end_index_(end_index),
        ends_(ends) {}

  // The best path from open end `from` to another open end not yet `taken`.
  GapPath Best(const OpenEnd& from, const std::vector<uint8_t>& taken) {
    best_ = GapPath();
    from_ = &from;
    taken_ = &taken;
    path_.clear();
    visited_.assign(1, from.vertex);
    Extend(from.previous, from.vertex);
    return best_;
  }

 private:
  double Turn(int a, int b, int c) const {
    return TurningAngle(mesh_.point(VertexHandle(a)),
                        mesh_.point(VertexHandle(b)),
                        mesh_.point(VertexHandle(c)));
  }

  // One edge a gap may take from a vertex: its far end and face angle.
  struct Step {
    int edge, to;
    double angle;
  };

  // The non-feature edges at `at` of kGapMinDeg or more, in star order,
  // found once per vertex: every search through a vertex reads them. Empty
  // at a vertex with more than kMaxGapStarEdges of them: a crease's vertex
  // has two (its own line's edges), so no gap passes there, and a hub of
  // sharp spokes is not scanned again by every open end near it.
  const std::vector<Step>& Steps(int at) {
    auto it = steps_.find(at);
    if (it != steps_.end()) return it->second;
    const double min_angle = kGapMinDeg * kRadPerDeg;
    std::vector<Step> steps;
    for (auto h : mesh_.voh_range(VertexHandle(at))) {
      const int e = mesh_.edge_handle(h).idx();
      const double a = TrueFaceAngle(mesh_, face_normal_, e);
      if (is_feature_[e] || a < min_angle) continue;
      if (steps.size() == kMaxGapStarEdges) {
        steps.clear();
        break;
      }
      steps.push_back({e, mesh_.to_vertex_handle(h).idx(), a});
    }
    return steps_.emplace(at, std::move(steps)).first->second;
  }

  // Depth-first over the sharp edges leaving `at` (arrived from `prev`).
  void Extend(int prev, int at) {
    const double max_turn = kGapMaxTurnDeg * kRadPerDeg;
    // A copy: the searches below add other vertices' steps to the table.
    const std::vector<Step> steps = Steps(at);
    for (const Step& step : steps) {
      const int e = step.edge, w = step.to;
      if (!WithinFactor(step.angle, from_->angle, kGapSimilarRatio)) continue;
      if (std::find(visited_.begin(), visited_.end(), w) != visited_.end()) {
        continue;
      }
      if (Turn(prev, at, w) > max_turn) continue;
      path_.push_back(e);
      if (rank_[w] == 0 && static_cast<int>(path_.size()) < kMaxGapEdges) {
        visited_.push_back(w);
        Extend(at, w);
        visited_.pop_back();
      } else if (const auto it = end_index_.find(w);
                 it != end_index_.end() && !(*taken_)[it->second]) {
        Consider(at, w, ends_[it->second]);
      }
      path_.pop_back();
    }
  }

  // Path_ reaches open end w (`to`) from `at`: keep it if it goes on into w's
  // curve and beats the best so far.
  void Consider(int at, int w, const OpenEnd& to) {
    if (!WithinFactor(to.angle, from_->angle, kGapSimilarRatio)) return;
    for (int e : path_) {
      if (!WithinFactor(TrueFaceAngle(mesh_, face_normal_, e), to.angle,
                        kGapSimilarRatio))
        return;
    }
    if (Turn(at, w, to.previous) > kGapMaxTurnDeg * kRadPerDeg) return;
    std::vector<int> sorted = path_;
    std::sort(sorted.begin(), sorted.end());
    const size_t length = path_.size();
    const size_t best_length = best_.edges.size();
    if (best_.far_end < 0 ||
        std::tie(length, w, sorted) <
            std::tie(best_length, best_.far_end, best_sorted_)) {
      best_.edges = path_;
      best_.far_end = w;
      best_sorted_ = std::move(sorted);
    }
  }

  const TriMesh& mesh_;
  const std::vector<OpenMesh::Vec3d>& face_normal_;
  const std::vector<uint8_t>& is_feature_;
  const std::vector<uint8_t>& rank_;
  const absl::flat_hash_map<int, int>& end_index_;
  const std::vector<OpenEnd>& ends_;
  const OpenEnd* from_ = nullptr;
  const std::vector<uint8_t>* taken_ = nullptr;
  std::vector<int> path_;
  std::vector<int> visited_;
  absl::flat_hash_map<int, std::vector<Step>> steps_;
  GapPath best_;
  std::vector<int> best_sorted_;
};

// The one feature edge at `v`, a vertex of rank 1.
int OnlyFeatureEdge(const TriMesh& mesh, const std::vector<uint8_t>& is_feature,
                    int v) {
  for (auto h : mesh.voh_range(VertexHandle(v))) {
    const int e = mesh.edge_handle(h).idx();
    if (is_feature[e]) return e;
  }
  return -1;
}

}  // namespace

std::vector<int> CreaseGapEdges(const TriMesh& mesh,
                                const std::vector<OpenMesh::Vec3d>& face_normal,
                                const std::vector<int>& feature_edges,
                                AngleDefectStrength& defect_strength) {
  // Only rank 0, 1 and more are told apart, so a byte saturating at 2 holds
  // it: the tables by vertex are one byte each, read by every search step,
  // and a hub mesh's large tables cost more in memory than in work.
  std::vector<uint8_t> is_feature(mesh.n_edges(), 0);
  std::vector<uint8_t> rank(mesh.n_vertices(), 0);
  for (int e : feature_edges) {
    is_feature[e] = 1;
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    for (const auto v :
         {mesh.from_vertex_handle(h), mesh.to_vertex_handle(h)}) {
      uint8_t& r = rank[v.idx()];
      if (r < 2) ++r;
    }
  }
  // Open ends are few: their index by vertex in a map.
  std::vector<OpenEnd> ends;
  absl::flat_hash_map<int, int> end_index;
  for (size_t v = 0; v < rank.size(); ++v) {
    if (rank[v] != 1 || defect_strength.IsStrong(static_cast<int>(v))) {
      continue;
    }
    const int e = OnlyFeatureEdge(mesh, is_feature, static_cast<int>(v));
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    const int a = mesh.from_vertex_handle(h).idx();
    const int other =
        a == static_cast<int>(v) ? mesh.to_vertex_handle(h).idx() : a;
    end_index[static_cast<int>(v)] = static_cast<int>(ends.size());
    ends.push_back(OpenEnd{static_cast<int>(v), other,
                           TrueFaceAngle(mesh, face_normal, e)});
  }
  GapSearch search(mesh, face_normal, is_feature, rank, end_index, ends);
  std::vector<uint8_t> taken(ends.size(), 0);
  std::vector<int> out;
  for (size_t i = 0; i < ends.size(); ++i) {
    if (taken[i]) continue;
    taken[i] = 1;
    const GapPath path = search.Best(ends[i], taken);
    if (path.far_end < 0) {
      taken[i] = 0;
      continue;
    }
    taken[end_index.at(path.far_end)] = 1;
    out.insert(out.end(), path.edges.begin(), path.edges.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace ridgeline
