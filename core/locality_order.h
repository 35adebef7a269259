#ifndef RIDGELINE_CORE_LOCALITY_ORDER_H_
#define RIDGELINE_CORE_LOCALITY_ORDER_H_

#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh_arrays.h"

namespace ridgeline {

// A renumbering of a mesh's vertices and faces that puts what is near in
// space near in memory, for intake to work on when the caller's order is
// scattered (a shuffled file, an exporter that numbers by entity): every
// stage after it walks neighbours, and on scattered ids each step is a cache
// miss, 3-5x the time per triangle of a well-ordered mesh.
//
// Vertices are sorted (stably) by the Morton code of their cell in a
// 1024^3 grid of cubic cells over the bounding box; faces (stably) by
// their smallest new vertex id. Stable sorts keep input order among equals,
// so of duplicate faces the first in input order stays first.
struct LocalityOrder {
  std::vector<uint32_t> vertex_of;   // New vertex id -> input vertex id.
  std::vector<uint32_t> new_vertex;  // Input vertex id -> new vertex id.
  std::vector<uint32_t> face_of;     // New face id -> input face id.
};

// Faces whose corners span more ids than this, or whose smallest id jumps
// this far from the previous face's, count as scattered.
inline constexpr uint32_t kLocalityWindow = uint32_t{1} << 14;

// True when more than one face in eight is scattered and the mesh has more
// vertices than one window (below that, everything stays in cache). Cost: one
// pass over the faces.
bool NeedsLocalityOrder(const MeshArrays& arrays);

// The order for `arrays` (finite positions, indices in range: intake checks
// first). Cost: O(n), counting sorts.
LocalityOrder ComputeLocalityOrder(const MeshArrays& arrays);

// `arrays` renumbered by `order`, every position minus `origin`.
MeshArrays Renumber(const MeshArrays& arrays, const LocalityOrder& order,
                    const std::array<double, 3>& origin);

// The centre of the positions' bounding box ({0,0,0} when empty).
std::array<double, 3> BoundingBoxCentre(const MeshArrays& arrays);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_LOCALITY_ORDER_H_
