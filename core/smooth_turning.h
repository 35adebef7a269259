#ifndef RIDGELINE_CORE_SMOOTH_TURNING_H_
#define RIDGELINE_CORE_SMOOTH_TURNING_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/measures.h"
#include "core/stop_token.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Facet edges of a coarsely tessellated smooth surface: Ridgeline's
// addition to the paper (ALGORITHM.md has no such rule; see issue 3, "coarse
// cylinders whose facets meet at 30-60 degrees are NOT features").
//
// A crease concentrates the turning of the normal in one edge: the edges
// beside it, across its two faces and parallel to it, are nearly flat. A
// cylinder, cone or fillet cut into a few facets turns its normal in equal
// steps: each facet edge has, across each of its faces, a parallel edge of
// about the same face angle, bending the same way (convex or concave). So
// an edge e is a *smooth-turning* edge when it belongs to a run of at least
// three such edges: e has a similar parallel neighbour on both sides (a
// run's middle), or is the similar parallel neighbour of such a middle edge
// (a run's end). Runs of two are kept: a chamfer between two planes is two
// parallel edges and is real.
//
// Across neighbours of e on the side of face f: the edges of f other than e,
// and the edges at f's vertex opposite e not in f, that are within
// kAcrossMaxDeg of parallel to e; the one of largest face angle speaks for
// that side. Similar: face angles within a factor kSimilarRatio, both below
// kSmoothMaxDeg (a box's 90-degree edges are never taken for a 4-sided
// cylinder), same convexity.
//
// Returns by edge index 1 for smooth-turning edges. Only edges with face
// angle >= `min_angle_rad` are examined (the others cannot matter).
// Errors: Cancelled / DeadlineExceeded from `stop`. Cost: O(n) scan plus
// O(valence) per examined edge.
inline constexpr double kAcrossMaxDeg = 40.0;
inline constexpr double kSimilarRatio = 2.0;
inline constexpr double kSmoothMaxDeg = 72.0;

absl::StatusOr<std::vector<uint8_t>> SmoothTurningEdges(
    const TriMesh& mesh, const MeshMeasures& measures, double min_angle_rad,
    const StopToken* stop = nullptr);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_SMOOTH_TURNING_H_
