#ifndef RIDGELINE_CORE_INTAKE_EDGES_H_
#define RIDGELINE_CORE_INTAKE_EDGES_H_

#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "core/mesh_arrays.h"
#include "core/mesh_intake.h"
#include "core/stop_token.h"

namespace ridgeline {

// Intake's edge steps (core/mesh_intake.h): which input faces are joined
// across which edges, and which edges are non-manifold.
namespace intake {

// Per-corner edge adjacency: corner c = 3f+k stands for the edge from
// triangle[f][k] to triangle[f][(k+1)%3].
struct EdgeTable {
  // The other face's corner on the same undirected edge when exactly two
  // live faces share it; kNoIndex on boundary and non-manifold edges.
  std::vector<uint32_t> partner;
  // True where three or more live faces share the corner's edge.
  std::vector<uint8_t> non_manifold;
  int64_t non_manifold_edges = 0;  // Input edges with 3+ live faces.
};

// The table of the live faces (live[f] != 0). Cancelled / DeadlineExceeded
// from `stop`. O(n) plus sorts of each vertex's few edges, on two threads
// for large meshes.
absl::Status BuildEdgeTable(const MeshArrays& arrays,
                            const std::vector<uint8_t>& live,
                            const StopToken* stop, EdgeTable& table);

// out.non_manifold_edge on the built mesh: every mesh edge that is a copy of
// an input edge with 3+ faces (detached copies included). O(n).
void MarkNonManifoldEdges(const MeshArrays& arrays, const EdgeTable& edges,
                          IntakeMesh& out);

}  // namespace intake

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_INTAKE_EDGES_H_
