#ifndef RIDGELINE_CORE_VERTEX_WELD_H_
#define RIDGELINE_CORE_VERTEX_WELD_H_

#include <cstdint>
#include <vector>

#include "core/mesh_arrays.h"

namespace ridgeline {

// The work one WeldVertices call did, for proving its cost on adversarial
// inputs without timing it.
struct WeldCost {
  int64_t key_comparisons = 0;  // Cell-key comparisons (sort and lookups).
  int64_t distance_tests = 0;   // Candidate representatives measured.
};

// Merges vertices that lie within a tolerance of each other, for triangle
// soups (STL) whose shared corners were written with float noise: without it
// every crack between them would be a boundary, hence a feature
// (tests/data/README.md: featuretype.stl needs 1e-9 x its bounding box).
//
// tolerance = tolerance_rel * (largest bounding-box extent of the positions);
// tolerance_rel = 0 merges bit-identical coordinates only. Vertices are taken
// in input order; each joins the lowest-numbered earlier *representative*
// within the tolerance (Euclidean), else becomes one. Representatives keep
// their own position, so chains of near points never drift. Surviving
// vertices are renumbered in order of first appearance and the triangles
// rewritten; faces that become degenerate are kept (intake counts them).
//
// Returns old vertex id -> new vertex id (size = old vertex count).
// Precondition: finite coordinates (intake rejects the others later; a
// non-finite vertex here is never merged). Cost: O(n log n) whatever the
// coordinates (a sorted grid with cells one tolerance wide: no hash an
// input could flood); `cost`, if set, counts the work done.
std::vector<uint32_t> WeldVertices(MeshArrays& mesh, double tolerance_rel,
                                   WeldCost* cost = nullptr);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_VERTEX_WELD_H_
