#ifndef RIDGELINE_CORE_INTAKE_TABLES_H_
#define RIDGELINE_CORE_INTAKE_TABLES_H_

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace ridgeline {

// What the intake steps (core/intake_*.h) share. Corner c = 3f+k is vertex
// k of input face f, and stands for the edge from vertex k to k+1.
namespace intake {

// No corner, no face: the partner of a corner on a boundary or non-manifold
// edge; a face whose normal source is not found yet.
inline constexpr uint32_t kNoIndex = std::numeric_limits<uint32_t>::max();

// Offsets of a compressed bucket table: offsets[k]..offsets[k+1] are bucket
// k's slots, given each bucket's size in `counts`.
inline std::vector<uint32_t> PrefixOffsets(
    const std::vector<uint32_t>& counts) {
  std::vector<uint32_t> offsets(counts.size() + 1, 0);
  for (size_t k = 0; k < counts.size(); ++k) {
    offsets[k + 1] = offsets[k] + counts[k];
  }
  return offsets;
}

// Position (0..2) of vertex v in triangle t; t must contain v.
inline int CornerOf(const std::array<uint32_t, 3>& t, uint32_t v) {
  return t[0] == v ? 0 : (t[1] == v ? 1 : 2);
}

}  // namespace intake

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_INTAKE_TABLES_H_
