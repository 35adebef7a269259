#ifndef RIDGELINE_CORE_BOX_TREE_H_
#define RIDGELINE_CORE_BOX_TREE_H_

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "absl/functional/function_ref.h"

namespace ridgeline {

// An axis-aligned box; a point is a box with lo == hi.
struct Box3 {
  std::array<double, 3> lo{};
  std::array<double, 3> hi{};

  static Box3 Point(const std::array<double, 3>& p) { return Box3{p, p}; }
  // The box of segment a-b.
  static Box3 Segment(const std::array<double, 3>& a,
                      const std::array<double, 3>& b);
  // The infinity-norm ball of `radius` about p.
  static Box3 Around(const std::array<double, 3>& p, double radius);
};

// A static bounding-box hierarchy (a k-d tree over box centres, each node
// holding the box of its items) for the spatial queries of feature matching
// (paper, "Application": the paper uses a 3-D range tree; this does the same
// queries with O(k) memory).
//
// Items are the indices 0..k-1 of the boxes given to the constructor. The
// tree is built once, O(k log k); it never changes. Queries are
// deterministic: they do not depend on memory layout or timing, and ties are
// broken towards the smaller item index. Thread-compatible (const queries
// may run concurrently).
class BoxTree {
 public:
  explicit BoxTree(std::vector<Box3> boxes);

  int size() const { return static_cast<int>(boxes_.size()); }

  // Calls `visit(item)` for every item whose box meets `query` (closed
  // boxes: touching counts). Order: by tree traversal, deterministic.
  // O(log k + hits) for small query boxes.
  void ForEachOverlapping(const Box3& query,
                          absl::FunctionRef<void(int item)> visit) const;

  // The item nearest to `p` by the caller's `distance(item)`, which must be
  // at least the Euclidean distance from p to the item's box (the pruning
  // bound). Returns {item, distance}, the smaller index on ties; nullopt
  // for an empty tree. Items for which `distance` returns +infinity are
  // never returned. O(log k) expected for well-spread items.
  struct Hit {
    int item = -1;
    double distance = 0;
  };
  std::optional<Hit> Nearest(
      const std::array<double, 3>& p,
      absl::FunctionRef<double(int item)> distance) const;

 private:
  struct Node {
    Box3 box;
    int32_t begin = 0;  // Range into order_ (leaves) ...
    int32_t end = 0;
    int32_t left = -1;  // ... or two children (inner nodes).
    int32_t right = -1;
  };

  int Build(int begin, int end);
  void Overlapping(int node, const Box3& query,
                   absl::FunctionRef<void(int)> visit) const;
  void Nearest(int node, const std::array<double, 3>& p,
               absl::FunctionRef<double(int)> distance, Hit& best) const;

  std::vector<Box3> boxes_;
  std::vector<int> order_;  // Item indices, grouped by leaf.
  std::vector<Node> nodes_;
};

// Euclidean distance from p to the box (0 inside).
double DistanceToBox(const std::array<double, 3>& p, const Box3& box);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_BOX_TREE_H_
