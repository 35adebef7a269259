#ifndef RIDGELINE_CORE_INTAKE_FANS_H_
#define RIDGELINE_CORE_INTAKE_FANS_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "core/disjoint_sets.h"
#include "core/intake_edges.h"
#include "core/intake_orientation.h"
#include "core/intake_report.h"
#include "core/mesh_arrays.h"
#include "core/stop_token.h"

namespace ridgeline {

// Intake's vertex steps (core/mesh_intake.h): each input vertex becomes
// one mesh vertex per fan, a fan being its faces linked across joined edges
// at that vertex; and the count of non-manifold input vertices.
namespace intake {

// The mesh vertices of the fans.
struct FanVertices {
  // corner_vertex[3f+k]: the mesh vertex of corner k of live face f.
  std::vector<uint32_t> corner_vertex;
  // first_copy[v] .. first_copy[v+1]-1: the mesh vertices of input vertex v.
  std::vector<uint32_t> first_copy;
  // Whether some two-face edge was left unjoined by an orientation cut.
  bool any_cut = false;
};

// Links the corners of each fan: across every two-face edge that the
// orientation did not cut. Cancelled / DeadlineExceeded from `stop`. O(n).
absl::Status JoinFans(const MeshArrays& arrays, const EdgeTable& edges,
                      const Orientation& orientation, const StopToken* stop,
                      DisjointSets& fans, bool& any_cut);

// One mesh vertex per fan of `fans` (consumed), numbered in input vertex
// order and, within a vertex, in order of the fans' first faces;
// `input_vertex` maps them back. Counts report.split_vertex_copies and,
// without cuts, report.non_manifold_vertices (vertices with several fans).
// Cancelled / DeadlineExceeded from `stop`. O(n).
absl::Status NumberFanVertices(const MeshArrays& arrays,
                               const std::vector<uint8_t>& live,
                               DisjointSets fans, const StopToken* stop,
                               FanVertices& vertices,
                               std::vector<uint32_t>& input_vertex,
                               IntakeReport& report);

// With orientation cuts (vertices.any_cut), report.non_manifold_vertices is
// judged on the input's own adjacency: the copies that only a cut separated
// count as one. O(n).
void CountCutNonManifoldVertices(const MeshArrays& arrays,
                                 const EdgeTable& edges,
                                 const Orientation& orientation,
                                 const FanVertices& vertices,
                                 size_t mesh_vertices, IntakeReport& report);

}  // namespace intake

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_INTAKE_FANS_H_
