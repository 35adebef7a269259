#ifndef RIDGELINE_CORE_EDGE_CONTRAST_H_
#define RIDGELINE_CORE_EDGE_CONTRAST_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/measures.h"
#include "core/stop_token.h"
#include "core/tri_mesh.h"
#include "core/url_thresholds.h"

namespace ridgeline {

// How an edge's face angle compares with the edges *across* it: Ridgeline's
// addition to the paper, used with DetectOptions::adaptive_rules (the paper
// and ALGORITHM.md judge an edge only against the edges continuing a curve
// through its ends, never against its parallel neighbours).
//
// Across neighbours of e on the side of face f: the edges of f other than
// e, and the edges at f's vertex opposite e that are not in f, within
// kAcrossMaxDeg of parallel to e; the one of largest face angle speaks for
// that side (none: that side is flat).
//
// Smooth-turning (issue 3: "coarse cylinders whose facets meet at 30-60
// degrees are NOT features"). A crease concentrates the turning of the
// normal in one edge; a cylinder, cone or fillet cut into a few facets
// turns it in equal steps, so each facet edge has across it, on each side,
// a parallel edge of about the same face angle bending the same way. An
// edge is smooth-turning when it is in a run of at least three: it has a
// similar neighbour on both sides (a run's middle), or is the similar
// neighbour of a middle (a run's end). Similar: face angles within a factor
// kSimilarRatio, both below kSmoothMaxDeg (a box's 90-degree edges are never
// taken for a 4-sided cylinder), same convexity. Runs of two are kept: a
// chamfer between two planes is two parallel edges and is real.
//
// Crisp (shallow creases: a 10-25 degree chamfer is never theta_u-strong,
// so the paper never seeds it). An edge with m <= A(e) < theta_u is crisp
// when neither side turns more than A(e) / r (r = the face-angle ratio)
// unless that side's neighbour is theta_u-strong itself (the other edge of
// a one-facet chamfer). Noise and the irregular facets of a smooth curved
// surface have neighbours of comparable angle and are mostly not crisp; the
// floor m = max(kCrispMinDeg, kCrispNoiseFactor * median interior face
// angle) rises with the mesh's own noise (a clean CAD mesh has a median of
// about 0; 5% vertex noise gives about 5 degrees), so that a noisy mesh's
// chance crisp edges are not taken for creases. The median is taken over
// every k-th edge, k fixed by the edge count (deterministic).
struct EdgeContrast {
  std::vector<uint8_t> smooth_turning;  // By edge index, 1 = smooth-turning.
  std::vector<int> crisp;               // Crisp edge indices, ascending.
};

inline constexpr double kAcrossMaxDeg = 40.0;
inline constexpr double kSimilarRatio = 2.0;
inline constexpr double kSmoothMaxDeg = 72.0;
inline constexpr double kCrispMinDeg = 8.0;
inline constexpr double kCrispNoiseFactor = 2.5;
inline constexpr size_t kNoiseSamples = 1 << 16;

// Only edges with theta_l <= A(e) are examined; boundary edges never are.
// Errors: Cancelled / DeadlineExceeded from `stop`. Cost: an O(n) scan plus
// O(valence) per examined edge.
absl::StatusOr<EdgeContrast> ClassifyEdgeContrast(
    const TriMesh& mesh, const MeshMeasures& measures,
    const UrlThresholds& face, const StopToken* stop = nullptr);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_EDGE_CONTRAST_H_
