#include "core/vertex_weld.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <vector>

namespace ridgeline {
namespace {

struct CellHash {
  size_t operator()(const std::array<int64_t, 3>& c) const {
    uint64_t h = 1469598103934665603ull;
    for (int64_t x : c) {
      h ^= static_cast<uint64_t>(x);
      h *= 1099511628211ull;
      h ^= h >> 29;
    }
    return static_cast<size_t>(h);
  }
};

// Bit patterns, so +0 and -0 stay distinct exactly as "bit-identical" says.
std::array<int64_t, 3> ExactKey(const std::array<double, 3>& p) {
  std::array<int64_t, 3> key;
  for (int k = 0; k < 3; ++k) std::memcpy(&key[k], &p[k], sizeof(double));
  return key;
}

}  // namespace

std::vector<uint32_t> WeldVertices(MeshArrays& mesh, double tolerance_rel) {
  const size_t n = mesh.positions.size();
  constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> map(n, kNone);
  std::vector<std::array<double, 3>> kept;
  kept.reserve(n);

  double extent = 0;
  double magnitude = 0;
  if (n > 0) {
    std::array<double, 3> lo = mesh.positions[0], hi = mesh.positions[0];
    for (const auto& p : mesh.positions) {
      for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(p[k])) continue;
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
        magnitude = std::max(magnitude, std::fabs(p[k]));
      }
    }
    for (int k = 0; k < 3; ++k) extent = std::max(extent, hi[k] - lo[k]);
  }
  const double tolerance = tolerance_rel * extent;
  // Grid cells are int64: a tolerance too fine for the coordinates' size
  // could not be gridded, and would be below their precision anyway.
  const bool exact = !(tolerance > 0) || !std::isfinite(tolerance) ||
                     magnitude / tolerance > 1e15;

  // Cell -> representatives (new ids) in increasing order.
  std::unordered_map<std::array<int64_t, 3>, std::vector<uint32_t>, CellHash>
      cells;
  cells.reserve(n);
  const double tolerance2 = tolerance * tolerance;
  for (size_t v = 0; v < n; ++v) {
    const auto& p = mesh.positions[v];
    const bool finite =
        std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
    uint32_t found = kNone;
    std::array<int64_t, 3> cell{};
    if (!finite) {
      // Never merged: intake must still see (and name) it.
    } else if (exact) {
      cell = ExactKey(p);
      auto it = cells.find(cell);
      if (it != cells.end()) found = it->second.front();
    } else {
      for (int k = 0; k < 3; ++k) {
        cell[k] = static_cast<int64_t>(std::floor(p[k] / tolerance));
      }
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -1; dz <= 1; ++dz) {
            auto it = cells.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
            if (it == cells.end()) continue;
            for (uint32_t r : it->second) {
              if (r >= found) break;  // Lists are sorted: no lower id here.
              const auto& q = kept[r];
              const double d0 = p[0] - q[0], d1 = p[1] - q[1], d2 = p[2] - q[2];
              if (d0 * d0 + d1 * d1 + d2 * d2 <= tolerance2) found = r;
            }
          }
        }
      }
    }
    if (found == kNone) {
      found = static_cast<uint32_t>(kept.size());
      kept.push_back(p);
      if (finite) cells[cell].push_back(found);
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
