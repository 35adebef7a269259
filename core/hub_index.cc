#include "core/hub_index.h"

#include <algorithm>
#include <cmath>

#include "core/geometric_order.h"

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;
constexpr int kLeafSize = 8;

}  // namespace

struct HubIndex::Tree {
  struct Item {
    Vec3 dir;  // Unit, leaving the hub; zero for a zero-length edge.
    double angle = 0;
    int halfedge = -1;
    int edge = -1;
  };
  struct Node {
    Vec3 lo, hi;
    double max_angle = 0;
    int begin = 0, end = 0;
    int left = -1, right = -1;
  };
  std::vector<Item> items;
  std::vector<Node> nodes;
  std::vector<int> by_angle;  // Item positions, largest angle first.

  int Build(int begin, int end) {
    Node node;
    node.begin = begin;
    node.end = end;
    node.lo = node.hi = items[begin].dir;
    for (int i = begin; i < end; ++i) {
      node.lo.minimize(items[i].dir);
      node.hi.maximize(items[i].dir);
      node.max_angle = std::max(node.max_angle, items[i].angle);
    }
    const int at = static_cast<int>(nodes.size());
    nodes.push_back(node);
    if (end - begin <= kLeafSize) return at;
    const Vec3 extent = node.hi - node.lo;
    const int axis = extent[0] >= extent[1] && extent[0] >= extent[2]
                         ? 0
                         : (extent[1] >= extent[2] ? 1 : 2);
    const int mid = (begin + end) / 2;
    std::nth_element(items.begin() + begin, items.begin() + mid,
                     items.begin() + end, [axis](const Item& a, const Item& b) {
                       if (a.dir[axis] != b.dir[axis]) {
                         return a.dir[axis] < b.dir[axis];
                       }
                       return a.edge < b.edge;
                     });
    const int left = Build(begin, mid);
    const int right = Build(mid, end);
    nodes[at].left = left;
    nodes[at].right = right;
    return at;
  }
};

HubIndex::HubIndex(const TriMesh& mesh, const std::vector<double>& face_angle)
    : mesh_(mesh), face_angle_(face_angle) {}

HubIndex::~HubIndex() = default;

const HubIndex::Tree& HubIndex::TreeAt(int vertex) {
  auto [it, added] = trees_.emplace(vertex, nullptr);
  if (!added) return *it->second;
  auto tree = std::make_unique<Tree>();
  const auto v = TriMesh::VertexHandle(vertex);
  const Vec3& pv = mesh_.point(v);
  for (auto h : mesh_.voh_range(v)) {
    Tree::Item item;
    item.dir = mesh_.point(mesh_.to_vertex_handle(h)) - pv;
    const double len = item.dir.norm();
    item.dir = len > 0 ? item.dir / len : Vec3(0, 0, 0);
    item.edge = mesh_.edge_handle(h).idx();
    item.angle = face_angle_[item.edge];
    item.halfedge = h.idx();
    tree->items.push_back(item);
  }
  evaluations_ += static_cast<int64_t>(tree->items.size());
  if (!tree->items.empty())
    tree->Build(0, static_cast<int>(tree->items.size()));
  tree->by_angle.resize(tree->items.size());
  for (size_t i = 0; i < tree->by_angle.size(); ++i) {
    tree->by_angle[i] = static_cast<int>(i);
  }
  const std::vector<Tree::Item>& items = tree->items;
  std::sort(tree->by_angle.begin(), tree->by_angle.end(), [&](int a, int b) {
    if (items[a].angle != items[b].angle)
      return items[a].angle > items[b].angle;
    return EdgeBeforeByGeometry(mesh_, items[a].edge, items[b].edge);
  });
  it->second = std::move(tree);
  return *it->second;
}

HubBest HubIndex::Query(TriMesh::HalfedgeHandle arriving, double ratio) {
  const int v = mesh_.to_vertex_handle(arriving).idx();
  const Tree& tree = TreeAt(v);
  const int back = mesh_.edge_handle(arriving).idx();
  HubBest out;
  for (int i : tree.by_angle) {
    ++evaluations_;
    if (tree.items[i].edge != back) {
      out.largest = TriMesh::HalfedgeHandle(tree.items[i].halfedge);
      break;
    }
  }
  if (tree.nodes.empty()) return out;
  Vec3 q = mesh_.point(TriMesh::VertexHandle(v)) -
           mesh_.point(mesh_.from_vertex_handle(arriving));
  const double len = q.norm();
  q = len > 0 ? q / len : Vec3(0, 0, 0);
  // The largest |q . x| * angle over a node's box: an upper bound for its
  // items' weighted angles.
  auto bound = [&](const Tree::Node& n) {
    double hi = 0, lo = 0;
    for (int k = 0; k < 3; ++k) {
      hi += std::max(q[k] * n.lo[k], q[k] * n.hi[k]);
      lo += std::min(q[k] * n.lo[k], q[k] * n.hi[k]);
    }
    return std::max(hi, -lo) * n.max_angle;
  };
  int best_edge = -1;
  double second = 0;
  bool has_second = false;
  std::priority_queue<std::pair<double, int>> open;  // (bound, node)
  open.emplace(bound(tree.nodes[0]), 0);
  while (!open.empty()) {
    const double rest = open.top().first;  // No unseen w exceeds it.
    if (best_edge >= 0 && rest < out.best_weighted) {
      // The best is certain; the ratio test too once no unseen w can
      // reach best / ratio.
      if (ratio == 0 || rest * ratio < out.best_weighted) break;
    }
    if (ratio > 0 && has_second &&
        second * ratio > std::max(out.best_weighted, rest)) {
      return out;  // Not strong, whatever is unseen.
    }
    const Tree::Node& n = tree.nodes[open.top().second];
    open.pop();
    ++evaluations_;
    if (n.left >= 0) {
      open.emplace(bound(tree.nodes[n.left]), n.left);
      open.emplace(bound(tree.nodes[n.right]), n.right);
      continue;
    }
    for (int i = n.begin; i < n.end; ++i) {
      const Tree::Item& item = tree.items[i];
      ++evaluations_;
      if (item.edge == back) continue;
      const double c = item.dir.sqrnorm() == 0 || len == 0
                           ? 1.0
                           : std::clamp(OpenMesh::dot(q, item.dir), -1.0, 1.0);
      const double w = std::fabs(c) * item.angle;
      if (best_edge < 0 || w > out.best_weighted ||
          (w == out.best_weighted &&
           EdgeBeforeByGeometry(mesh_, item.edge, best_edge))) {
        if (best_edge >= 0) {
          second = std::max(second, out.best_weighted);
          has_second = true;
        }
        best_edge = item.edge;
        out.best = TriMesh::HalfedgeHandle(item.halfedge);
        out.best_weighted = w;
        out.best_cos = c;
      } else {
        second = std::max(second, w);
        has_second = true;
      }
    }
  }
  out.strong = best_edge >= 0 && ratio > 0 &&
               (!has_second || out.best_weighted >= ratio * second);
  return out;
}

}  // namespace ridgeline
