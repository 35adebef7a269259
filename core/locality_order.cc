#include "core/locality_order.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace ridgeline {
namespace {

// Spreads the low 10 bits of x to every third bit.
uint32_t SpreadBits(uint32_t x) {
  x &= 0x3ff;
  x = (x | (x << 16)) & 0x030000ff;
  x = (x | (x << 8)) & 0x0300f00f;
  x = (x | (x << 4)) & 0x030c30c3;
  x = (x | (x << 2)) & 0x09249249;
  return x;
}

struct Box {
  std::array<double, 3> lo, hi;
};

Box Bounds(const MeshArrays& arrays) {
  Box box{{0, 0, 0}, {0, 0, 0}};
  if (arrays.positions.empty()) return box;
  box.lo = box.hi = arrays.positions[0];
  for (const auto& p : arrays.positions) {
    for (int k = 0; k < 3; ++k) {
      box.lo[k] = std::min(box.lo[k], p[k]);
      box.hi[k] = std::max(box.hi[k], p[k]);
    }
  }
  return box;
}

// Stable counting sort of ids 0..keys.size()-1 by keys[i] < buckets.
std::vector<uint32_t> SortByKey(const std::vector<uint32_t>& keys,
                                size_t buckets) {
  std::vector<uint32_t> start(buckets + 1, 0);
  for (uint32_t k : keys) ++start[k + 1];
  for (size_t b = 0; b < buckets; ++b) start[b + 1] += start[b];
  std::vector<uint32_t> order(keys.size());
  for (size_t i = 0; i < keys.size(); ++i)
    order[start[keys[i]]++] = static_cast<uint32_t>(i);
  return order;
}

// Stable LSD radix sort of ids by 30-bit keys: three passes of 10 bits.
std::vector<uint32_t> RadixSortByKey(const std::vector<uint32_t>& keys) {
  std::vector<uint32_t> order(keys.size()), next(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) order[i] = static_cast<uint32_t>(i);
  for (int shift = 0; shift < 30; shift += 10) {
    std::vector<uint32_t> start(1025, 0);
    for (uint32_t k : keys) ++start[((k >> shift) & 1023) + 1];
    for (size_t b = 0; b < 1024; ++b) start[b + 1] += start[b];
    for (uint32_t id : order) next[start[(keys[id] >> shift) & 1023]++] = id;
    order.swap(next);
  }
  return order;
}

}  // namespace

bool NeedsLocalityOrder(const MeshArrays& arrays) {
  if (arrays.positions.size() <= kLocalityWindow) return false;
  size_t scattered = 0;
  uint32_t previous = 0;
  for (const auto& t : arrays.triangles) {
    const uint32_t lo = std::min({t[0], t[1], t[2]});
    const uint32_t hi = std::max({t[0], t[1], t[2]});
    const uint32_t jump = lo > previous ? lo - previous : previous - lo;
    scattered += hi - lo > kLocalityWindow || jump > kLocalityWindow;
    previous = lo;
  }
  return scattered > arrays.triangles.size() / 8;
}

LocalityOrder ComputeLocalityOrder(const MeshArrays& arrays) {
  const size_t nv = arrays.positions.size();
  // 10 bits per axis of cubic cells: with a scale per axis, a thin (or flat
  // but noisy) axis would be cut as finely as the long ones and its noise
  // would scramble the order at every level.
  constexpr int kBits = 10;
  const Box box = Bounds(arrays);
  const double extent = std::max(
      {box.hi[0] - box.lo[0], box.hi[1] - box.lo[1], box.hi[2] - box.lo[2]});
  const double scale = extent > 0 ? ((1 << kBits) - 0.5) / extent : 0;
  std::vector<uint32_t> cell(nv);
  for (size_t v = 0; v < nv; ++v) {
    const auto& p = arrays.positions[v];
    uint32_t code = 0;
    for (int k = 0; k < 3; ++k) {
      code |= SpreadBits(static_cast<uint32_t>((p[k] - box.lo[k]) * scale))
              << k;
    }
    cell[v] = code;
  }
  LocalityOrder order;
  order.vertex_of = RadixSortByKey(cell);
  order.new_vertex.resize(nv);
  for (size_t i = 0; i < nv; ++i)
    order.new_vertex[order.vertex_of[i]] = static_cast<uint32_t>(i);
  std::vector<uint32_t>& lowest = cell;  // Reused: one key per face now.
  lowest.resize(arrays.triangles.size());
  for (size_t f = 0; f < arrays.triangles.size(); ++f) {
    const auto& t = arrays.triangles[f];
    lowest[f] = std::min({order.new_vertex[t[0]], order.new_vertex[t[1]],
                          order.new_vertex[t[2]]});
  }
  order.face_of = SortByKey(lowest, nv);
  return order;
}

MeshArrays Renumber(const MeshArrays& arrays, const LocalityOrder& order,
                    const std::array<double, 3>& origin) {
  MeshArrays out;
  out.positions.resize(order.vertex_of.size());
  for (size_t i = 0; i < order.vertex_of.size(); ++i) {
    const auto& p = arrays.positions[order.vertex_of[i]];
    out.positions[i] = {p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]};
  }
  out.triangles.resize(order.face_of.size());
  for (size_t j = 0; j < order.face_of.size(); ++j) {
    const auto& t = arrays.triangles[order.face_of[j]];
    out.triangles[j] = {order.new_vertex[t[0]], order.new_vertex[t[1]],
                        order.new_vertex[t[2]]};
  }
  return out;
}

std::array<double, 3> BoundingBoxCentre(const MeshArrays& arrays) {
  const Box box = Bounds(arrays);
  return {0.5 * (box.lo[0] + box.hi[0]), 0.5 * (box.lo[1] + box.hi[1]),
          0.5 * (box.lo[2] + box.hi[2])};
}

}  // namespace ridgeline
