#include "core/vertex_weld.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <vector>

namespace ridgeline {
namespace {

using CellKey = std::array<int64_t, 3>;
constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

// Bit patterns, so +0 and -0 stay distinct exactly as "bit-identical" says.
CellKey ExactKey(const std::array<double, 3>& p) {
  CellKey key;
  for (int k = 0; k < 3; ++k) std::memcpy(&key[k], &p[k], sizeof(double));
  return key;
}

bool IsFinite(const std::array<double, 3>& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

// The sorted distinct cells of the finite vertices, and which cell each
// vertex is in (kNone for non-finite ones). A sort, not a hash: no input
// can make it slower than O(n log n).
class CellIndex {
 public:
  CellIndex(const std::vector<CellKey>& keys, const std::vector<bool>& finite,
            WeldCost* cost)
      : cost_(cost) {
    std::vector<uint32_t> order;
    order.reserve(keys.size());
    for (uint32_t v = 0; v < keys.size(); ++v) {
      if (finite[v]) order.push_back(v);
    }
    std::sort(order.begin(), order.end(),
              [&](uint32_t a, uint32_t b) { return Less(keys[a], keys[b]); });
    cell_of_.assign(keys.size(), kNone);
    for (uint32_t v : order) {
      if (cells_.empty() || cells_.back() != keys[v]) cells_.push_back(keys[v]);
      cell_of_[v] = static_cast<uint32_t>(cells_.size() - 1);
    }
  }

  size_t size() const { return cells_.size(); }
  uint32_t CellOf(uint32_t v) const { return cell_of_[v]; }
  // The id of `key`'s cell, or kNone if no vertex lies in it.
  uint32_t Find(const CellKey& key) const {
    auto it = std::lower_bound(
        cells_.begin(), cells_.end(), key,
        [this](const CellKey& a, const CellKey& b) { return Less(a, b); });
    if (it == cells_.end() || *it != key) return kNone;
    return static_cast<uint32_t>(it - cells_.begin());
  }

 private:
  bool Less(const CellKey& a, const CellKey& b) const {
    if (cost_ != nullptr) ++cost_->key_comparisons;
    return a < b;
  }

  WeldCost* const cost_;
  std::vector<CellKey> cells_;
  std::vector<uint32_t> cell_of_;
};

// Largest extent of the bounding box and largest |coordinate|, over finite
// coordinates.
void Measure(const std::vector<std::array<double, 3>>& positions,
             double* extent, double* magnitude) {
  *extent = 0;
  *magnitude = 0;
  if (positions.empty()) return;
  std::array<double, 3> lo = positions[0], hi = positions[0];
  for (const auto& p : positions) {
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(p[k])) continue;
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
      *magnitude = std::max(*magnitude, std::fabs(p[k]));
    }
  }
  for (int k = 0; k < 3; ++k) *extent = std::max(*extent, hi[k] - lo[k]);
}

}  // namespace

std::vector<uint32_t> WeldVertices(MeshArrays& mesh, double tolerance_rel,
                                   WeldCost* cost) {
  const size_t n = mesh.positions.size();
  double extent = 0;
  double magnitude = 0;
  Measure(mesh.positions, &extent, &magnitude);
  const double tolerance = tolerance_rel * extent;
  // Grid cells are int64: a tolerance too fine for the coordinates' size
  // could not be gridded, and would be below their precision anyway.
  const bool exact = !(tolerance > 0) || !std::isfinite(tolerance) ||
                     magnitude / tolerance > 1e15;

  std::vector<CellKey> keys(n);
  std::vector<bool> finite(n);
  for (size_t v = 0; v < n; ++v) {
    const auto& p = mesh.positions[v];
    // Non-finite vertices are never merged: intake must still see (and
    // name) them.
    finite[v] = IsFinite(p);
    if (!finite[v]) continue;
    if (exact) {
      keys[v] = ExactKey(p);
    } else {
      for (int k = 0; k < 3; ++k) {
        keys[v][k] = static_cast<int64_t>(std::floor(p[k] / tolerance));
      }
    }
  }
  const CellIndex index(keys, finite, cost);

  // Cell -> its representatives (new ids), increasing. Representatives in
  // one cell are more than a tolerance apart, so a cell holds a handful.
  std::vector<std::vector<uint32_t>> representatives(index.size());
  std::vector<uint32_t> map(n, kNone);
  std::vector<std::array<double, 3>> kept;
  kept.reserve(n);
  const double tolerance2 = tolerance * tolerance;
  for (size_t v = 0; v < n; ++v) {
    const auto& p = mesh.positions[v];
    uint32_t found = kNone;
    if (finite[v] && exact) {
      const auto& here = representatives[index.CellOf(v)];
      if (!here.empty()) found = here.front();
    } else if (finite[v]) {
      for (int d = 0; d < 27; ++d) {
        const CellKey near = {keys[v][0] + d % 3 - 1,
                              keys[v][1] + d / 3 % 3 - 1,
                              keys[v][2] + d / 9 - 1};
        const uint32_t cell = index.Find(near);
        if (cell == kNone) continue;
        for (uint32_t r : representatives[cell]) {
          if (r >= found) break;  // Sorted: no lower id further on.
          if (cost != nullptr) ++cost->distance_tests;
          const auto& q = kept[r];
          const double d0 = p[0] - q[0], d1 = p[1] - q[1], d2 = p[2] - q[2];
          if (d0 * d0 + d1 * d1 + d2 * d2 <= tolerance2) found = r;
        }
      }
    }
    if (found == kNone) {
      found = static_cast<uint32_t>(kept.size());
      kept.push_back(p);
      if (finite[v]) representatives[index.CellOf(v)].push_back(found);
    }
    map[v] = found;
  }
  for (auto& t : mesh.triangles) {
    for (auto& i : t) {
      if (i < n) i = map[i];  // Out-of-range ids stay out of range (>= n).
    }
  }
  mesh.positions = std::move(kept);
  return map;
}

}  // namespace ridgeline
