#ifndef RIDGELINE_CORE_CIRCLE_WALK_H_
#define RIDGELINE_CORE_CIRCLE_WALK_H_

#include <cstdint>
#include <vector>

#include "core/tri_mesh.h"

namespace ridgeline {

// The walk round a closed loop of mesh edges that uniform circles
// (uniform_circles.h) and profile circles (profile_circles.h) share: they
// differ only in where a walk may start, which edge each step goes on to
// and how a closed loop is judged, all given by a `Rule`:
//   bool Start(int e) const;          may a walk start on edge e?
//   void Begin(HalfedgeHandle h0);    a walk starts along h0;
//   HalfedgeHandle Next(HalfedgeHandle h);  the halfedge leaving h's end
//                                     that goes on round, or invalid;
//   bool Keep(const std::vector<HalfedgeHandle>& loop);  is the closed
//                                     loop a circle?
//   int min_edges;                    a closed loop of fewer edges is a
//                                     failed walk.
// A walk closes when it arrives back at its start; it fails when a step
// finds no edge, when it meets a vertex twice (it ran into a loop it is not
// on) or when it has kCircleMaxEdges edges and has not closed.
inline constexpr int kCircleMaxEdges = 512;

class CircleWalk {
 public:
  using HalfedgeHandle = TriMesh::HalfedgeHandle;

  explicit CircleWalk(const TriMesh& mesh)
      : mesh_(mesh), seen_(mesh.n_vertices(), 0) {}

  // The walk from h0, as halfedges, into `loop` (halfedge i + 1 leaves the
  // vertex halfedge i arrives at); true when it closes at h0's start.
  template <typename Rule>
  bool Loop(HalfedgeHandle h0, Rule& rule, std::vector<HalfedgeHandle>& loop) {
    loop.assign(1, h0);
    const auto start = mesh_.from_vertex_handle(h0);
    ++walk_id_;
    seen_[start.idx()] = walk_id_;
    seen_[mesh_.to_vertex_handle(h0).idx()] = walk_id_;
    rule.Begin(h0);
    for (HalfedgeHandle h = h0;;) {
      if (static_cast<int>(loop.size()) >= kCircleMaxEdges) return false;
      h = rule.Next(h);
      if (!h.is_valid()) return false;
      loop.push_back(h);
      const int v = mesh_.to_vertex_handle(h).idx();
      if (v == start.idx()) return true;
      if (seen_[v] == walk_id_) return false;
      seen_[v] = walk_id_;
    }
  }

 private:
  const TriMesh& mesh_;
  std::vector<int> seen_;  // The vertices a walk has met, by walk number.
  int walk_id_ = 0;
};

// Every circle the rule keeps, each as its halfedges (by index) in walk
// order. Edges are tried as starts in index order, each walked along its
// first halfedge. A closed loop's edges are walked once (no later walk
// starts on them, kept or not); a walk that fails marks only its start,
// since a walk from elsewhere may yet close where this one did not. Cost:
// one walk per start edge, each at most kCircleMaxEdges steps. `starts`,
// when given, holds every edge rule.Start accepts (it may hold more),
// ascending: only those are tried, the same starts in the same order
// without a pass over every edge.
template <typename Rule>
std::vector<std::vector<int>> WalkCircles(
    const TriMesh& mesh, Rule& rule, const std::vector<int>* starts = nullptr) {
  CircleWalk walk(mesh);
  std::vector<uint8_t> walked(mesh.n_edges(), 0);
  std::vector<std::vector<int>> out;
  std::vector<TriMesh::HalfedgeHandle> loop;
  const auto from = [&](int e) {
    if (walked[e] || !rule.Start(e)) return;
    walked[e] = 1;
    if (!walk.Loop(mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0), rule,
                   loop) ||
        static_cast<int>(loop.size()) < rule.min_edges) {
      return;
    }
    for (auto h : loop) walked[mesh.edge_handle(h).idx()] = 1;
    if (!rule.Keep(loop)) return;
    out.emplace_back();
    for (auto h : loop) out.back().push_back(h.idx());
  };
  if (starts != nullptr) {
    for (int e : *starts) from(e);
    return out;
  }
  // The count once: n_edges() is a virtual call, and this loop visits
  // every edge of the mesh.
  const int n_edges = static_cast<int>(mesh.n_edges());
  for (int e = 0; e < n_edges; ++e) from(e);
  return out;
}

// The edges whose face angle is at least `min_rad` and under `max_rad`,
// ascending: with min_rad at or under a walk's own start angle, every edge
// it may start from (WalkCircles' `starts`). One pass over the edges, which
// the uniform circles and the profile circles and arcs then share; or,
// when `among` is given (ascending, holding every such edge), a pass over
// those alone.
inline std::vector<int> WalkStarts(const std::vector<double>& face_angle,
                                   double min_rad, double max_rad,
                                   const std::vector<int>* among = nullptr) {
  std::vector<int> starts;
  const auto take = [&](int e) {
    const double a = face_angle[e];
    if (a >= min_rad && a < max_rad) starts.push_back(e);
  };
  if (among != nullptr) {
    for (int e : *among) take(e);
    return starts;
  }
  const int n_edges = static_cast<int>(face_angle.size());
  for (int e = 0; e < n_edges; ++e) take(e);
  return starts;
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CIRCLE_WALK_H_
