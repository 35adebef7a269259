#ifndef RIDGELINE_CORE_HUB_INDEX_H_
#define RIDGELINE_CORE_HUB_INDEX_H_

#include <cstdint>
#include <memory>
#include <queue>
#include <unordered_map>
#include <vector>

#include "core/bounded_valence.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// The edges leaving a vertex of high valence (a hub: the centre of a fan of
// thousands of spokes), indexed by direction, so that a curve arriving at
// the hub finds its url-strongest continuation in about O(log valence)
// instead of O(valence) (docs/DETECTOR.md, "Cost"). Without it, k curves
// arriving at a hub of valence k cost k^2: 20k spokes took 21.8 s.
//
// Vertices of valence below kHubMinValence are not indexed: a scan of a
// few edges is cheaper than any tree.
inline constexpr int kHubMinValence = 64;

// What a curve arriving at a hub needs to know of its candidates g (the
// edges leaving the hub but the one it arrives by), weighted face angle
// w(g) = |cos B(e, g)| * A(g).
struct HubBest {
  // The candidate of largest w (ties: EdgeBeforeByGeometry); invalid when
  // there is no candidate. Exact when `strong`, or when asked for with
  // `ratio` 0; otherwise only some candidate with large w.
  TriMesh::HalfedgeHandle best;
  double best_weighted = 0;
  double best_cos = 1;  // cos B(e, best).
  // w(best) >= ratio * w(h) for every other candidate h.
  bool strong = false;
  // The candidate of largest face angle A(g) (ties: EdgeBeforeByGeometry).
  TriMesh::HalfedgeHandle largest;
};

// Indexes hubs lazily, once each, for one face-angle vector; not
// thread-safe. `evaluations` counts candidate edges and tree nodes looked
// at, for tests that prove the work bounded.
class HubIndex {
 public:
  HubIndex(const TriMesh& mesh, const std::vector<double>& face_angle);
  ~HubIndex();
  HubIndex(const HubIndex&) = delete;
  HubIndex& operator=(const HubIndex&) = delete;

  // O(kHubMinValence).
  static bool IsHub(const TriMesh& mesh, TriMesh::VertexHandle v) {
    return ValenceAbove(mesh, v, kHubMinValence - 1);
  }

  // For the curve arriving at hub v by halfedge `arriving`: a best-first
  // search over the tree that stops as soon as the ratio test is decided
  // (`ratio` >= 1), or, with `ratio` 0, once the best is certain.
  // O(valence log valence) the first time at v, then about O(log valence):
  // many near-equal rivals decide the ratio test at once.
  HubBest Query(TriMesh::HalfedgeHandle arriving, double ratio);

  int64_t evaluations() const { return evaluations_; }
  void Count(int64_t n) { evaluations_ += n; }

 private:
  struct Tree;
  const Tree& TreeAt(int vertex);

  const TriMesh& mesh_;
  const std::vector<double>& face_angle_;
  std::unordered_map<int, std::unique_ptr<Tree>> trees_;
  int64_t evaluations_ = 0;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_HUB_INDEX_H_
