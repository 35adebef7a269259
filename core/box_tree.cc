#include "core/box_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace ridgeline {
namespace {

// Small enough that a leaf is a few cache lines of work, large enough that
// the tree stays shallow.
constexpr int kLeafSize = 8;

Box3 Empty() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return Box3{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}};
}

void Grow(Box3& box, const Box3& other) {
  for (int k = 0; k < 3; ++k) {
    box.lo[k] = std::min(box.lo[k], other.lo[k]);
    box.hi[k] = std::max(box.hi[k], other.hi[k]);
  }
}

bool Meets(const Box3& a, const Box3& b) {
  for (int k = 0; k < 3; ++k) {
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  }
  return true;
}

double Centre(const Box3& box, int axis) {
  return 0.5 * (box.lo[axis] + box.hi[axis]);
}

}  // namespace

Box3 Box3::Segment(const std::array<double, 3>& a,
                   const std::array<double, 3>& b) {
  Box3 box;
  for (int k = 0; k < 3; ++k) {
    box.lo[k] = std::min(a[k], b[k]);
    box.hi[k] = std::max(a[k], b[k]);
  }
  return box;
}

Box3 Box3::Around(const std::array<double, 3>& p, double radius) {
  return Box3{{p[0] - radius, p[1] - radius, p[2] - radius},
              {p[0] + radius, p[1] + radius, p[2] + radius}};
}

double DistanceToBox(const std::array<double, 3>& p, const Box3& box) {
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = std::max({box.lo[k] - p[k], 0.0, p[k] - box.hi[k]});
    sum += d * d;
  }
  return std::sqrt(sum);
}

BoxTree::BoxTree(std::vector<Box3> boxes) : boxes_(std::move(boxes)) {
  order_.resize(boxes_.size());
  for (size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
  if (!boxes_.empty()) {
    nodes_.reserve(2 * boxes_.size() / kLeafSize + 2);
    Build(0, static_cast<int>(boxes_.size()));
  }
}

int BoxTree::Build(int begin, int end) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{});
  Box3 box = Empty();
  Box3 centres = Empty();
  for (int i = begin; i < end; ++i) {
    const Box3& b = boxes_[order_[i]];
    Grow(box, b);
    const std::array<double, 3> c{Centre(b, 0), Centre(b, 1), Centre(b, 2)};
    Grow(centres, Box3::Point(c));
  }
  nodes_[id].box = box;
  nodes_[id].begin = begin;
  nodes_[id].end = end;
  if (end - begin <= kLeafSize) return id;

  int axis = 0;
  for (int k = 1; k < 3; ++k) {
    if (centres.hi[k] - centres.lo[k] > centres.hi[axis] - centres.lo[axis]) {
      axis = k;
    }
  }
  const int mid = begin + (end - begin) / 2;
  // Ties by index: the split, hence every answer, is a function of the
  // input alone.
  std::nth_element(order_.begin() + begin, order_.begin() + mid,
                   order_.begin() + end, [&](int a, int b) {
                     const double ca = Centre(boxes_[a], axis);
                     const double cb = Centre(boxes_[b], axis);
                     return ca < cb || (ca == cb && a < b);
                   });
  const int left = Build(begin, mid);
  const int right = Build(mid, end);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

void BoxTree::ForEachOverlapping(const Box3& query,
                                 absl::FunctionRef<void(int)> visit) const {
  if (!nodes_.empty()) Overlapping(0, query, visit);
}

void BoxTree::Overlapping(int node, const Box3& query,
                          absl::FunctionRef<void(int)> visit) const {
  const Node& n = nodes_[node];
  if (!Meets(n.box, query)) return;
  if (n.left < 0) {
    for (int i = n.begin; i < n.end; ++i) {
      if (Meets(boxes_[order_[i]], query)) visit(order_[i]);
    }
    return;
  }
  Overlapping(n.left, query, visit);
  Overlapping(n.right, query, visit);
}

std::optional<BoxTree::Hit> BoxTree::Nearest(
    const std::array<double, 3>& p,
    absl::FunctionRef<double(int)> distance) const {
  Hit best{-1, std::numeric_limits<double>::infinity()};
  if (!nodes_.empty()) Nearest(0, p, distance, best);
  if (best.item < 0) return std::nullopt;
  return best;
}

void BoxTree::Nearest(int node, const std::array<double, 3>& p,
                      absl::FunctionRef<double(int)> distance,
                      Hit& best) const {
  const Node& n = nodes_[node];
  // Equal bounds are still visited: a tie there may hold a smaller index.
  if (DistanceToBox(p, n.box) > best.distance) return;
  if (n.left < 0) {
    for (int i = n.begin; i < n.end; ++i) {
      const int item = order_[i];
      if (DistanceToBox(p, boxes_[item]) > best.distance) continue;
      const double d = distance(item);
      if (d < best.distance ||
          (d == best.distance && best.item >= 0 && item < best.item) ||
          (best.item < 0 && d < std::numeric_limits<double>::infinity())) {
        best = Hit{item, d};
      }
    }
    return;
  }
  const double dl = DistanceToBox(p, nodes_[n.left].box);
  const double dr = DistanceToBox(p, nodes_[n.right].box);
  if (dl <= dr) {
    Nearest(n.left, p, distance, best);
    Nearest(n.right, p, distance, best);
  } else {
    Nearest(n.right, p, distance, best);
    Nearest(n.left, p, distance, best);
  }
}

}  // namespace ridgeline
