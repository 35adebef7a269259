#ifndef RIDGELINE_CORE_LINE_SMOOTHING_H_
#define RIDGELINE_CORE_LINE_SMOOTHING_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/measures.h"
#include "core/stop_token.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Crease angles averaged along straight lines of edges, for noisy meshes:
// Ridgeline's addition to the paper (DetectOptions::adaptive_rules), which
// judges every edge by its own face angle alone.
//
// Why. Vertex noise of 5% of the edge length tilts each facet by a few
// degrees, so the face angles of flat edges spread over 0-20 degrees (median
// about 6) and a 10-25 degree chamfer's edges over 0-30: edge by edge the
// two cannot be told apart, and no threshold and no ratio among rivals
// finds the chamfer. Along the crease, though, the bend has one sign
// (convex or concave) and about one size, while the noise's sign is a coin
// toss from edge to edge. So each edge below theta_u takes the mean of the
// *signed* face angles (EdgeConvexity * A) of itself and of up to
// kLineSteps edges continuing it straight on at each end (turning by at
// most kLineStraightMaxDeg; an edge at or above theta_u, a boundary, or a
// vertex of more than kLineMaxValence edges stops the walk: a line of a
// crease does not run straight through the apex of a fan), divided by the full
// window 2 * kLineSteps + 1 whether or not the walk got that far: an edge with
// no straight continuation is damped rather than trusted on its own evidence.
// On the fixtures with 5% noise this takes the flat edges' 99th percentile from
// about 19 degrees to about 9, while a 25-degree chamfer keeps a median of 20.
//
// Edges at or above theta_u keep their face angle: a real sharp edge needs
// no help, and averaging it with its flat continuation past a corner would
// only blur it. So does an edge whose walk meets such an edge continuing
// its line (within kLineSteps): it lies on a sharp line (a coarse
// cylinder's 45-degree facet line, a chamfer's 72-degree crease) that the
// noise pushed below theta_u here and there, not on a shallow crease;
// averaged, its window stops at the sharp edge and counts 0 for the rest,
// so a 35-degree edge read 7 and one line mixed 45 and 7 degrees: the
// smooth-turning rule found no similar neighbour on it (the noisy 8-sided
// cylinder's facet line became a feature) and a curve along it met a gap.
// Flat noise at 5% reaches about 20 degrees, never theta_u, so a sharp
// edge straight on is the line's own evidence. Boundary and non-manifold
// edges keep pi.
//
// Where. Only on noisy edges (LocalNoise::noisy_edge, local_noise.h): on
// clean ground (a clean CAD mesh has none) the averaging would only shorten
// shallow creases at their ends, and a mesh without noisy edges runs as
// without this stage, bit for bit. On noisy ground the detector also
// - grows curves arriving at a noisy vertex with face-angle ratio
//   kNoisyGrowRatio instead of r: the averaged angles of the rivals at a
//   crease's vertex are smaller than on a clean mesh, but not 0;
// - with theta_l at least kNoisyGrowLowerFactor times the noise level there
//   (LocalNoiseLevel): the smaller ratio alone lets curves wander along
//   the lines of a noisy sphere or torus, whose averages keep the
//   curvature's sign;
// - takes a turn of up to kLineStraightMaxDeg as going straight on
//   (UrlThresholds::straight_rad): noise moves a crease's vertices off its
//   line, and the paper's A(g) >= B(g, e) stopped an 18-degree crease at
//   the first vertex where it zig-zags by 13;
// - takes noisy crisp edges (edge_contrast.h) only from kNoisyCrispMinDeg
//   (less where the noise is small: noise_amplitude.h):
//   the line averages of a finely faceted hole's walls reach 8-13 degrees,
//   and one such seed between the two rims is a false curve, while a
//   shallow chamfer needs only one seed on its line and growing does the
//   rest.
// A 10-degree chamfer under 5% noise is still lost.
//
// Round a coarse curve (`round_lines`). A circle cut into n edges turns by
// 360/n degrees at each vertex: 30 on a 12-edge chamfer circle, beyond
// kLineStraightMaxDeg, so its edges had no straight continuation and were
// damped to a fifth (a 35-degree chamfer edge read 7), or their line went
// straight on into the flat faces beside them. Noise never bends an edge
// by kLineRoundMinDeg (its flat edges' 99th percentile at 5% is about 19
// degrees, above), so an edge bending so far is crease, not noise: where
// the straight continuation of such an edge does not bend the same way by
// kLineRoundMinDeg too, the walk goes on by the straightest edge that does,
// turning by at most kLineRoundMaxDeg, when the crease turns steadily
// through it (TurnsSteadily, curve_continuation.h: a CAD curve is cut into
// equal chords; without this a coarse smooth model, spot.obj, had 12 false
// edges and a noisy 48-gon cylinder 7). Its window then holds the crease
// going on round the curve (and meets it at theta_u and above, as a sharp
// line), not the surfaces beside it. On unstructured gmsh meshes of clean
// parts, whose coarse cylinders read as noise (their diagonals bend both
// ways), this lost whole 45-degree chamfer circles reading 33-46 degrees.
inline constexpr int kLineSteps = 2;
inline constexpr size_t kLineMaxValence = 64;
inline constexpr double kLineStraightMaxDeg = 15.0;
inline constexpr double kLineRoundMinDeg = 20.0;
inline constexpr double kLineRoundMaxDeg = 45.0;
inline constexpr double kNoisyGrowRatio = 2.0;
inline constexpr double kNoisyGrowLowerFactor = 3.0;
inline constexpr double kNoisyCrispMinDeg = 14.0;

struct LineAverage {
  // The crease angle in [0, pi] by edge index: |mean signed face angle| for
  // edges below theta_u, MeshMeasures::face_angle for the others.
  std::vector<double> crease_angle;
  // The sign of the mean by edge index (+1 convex, -1 concave, 0 flat);
  // EdgeConvexity for edges at or above theta_u.
  std::vector<int8_t> convexity;
  // Edges whose angle is a line mean (not those on a sharp line).
  int64_t averaged_edges = 0;
};

// Cost: O(n * min(valence, kLineMaxValence)^2) once, for a table of each
// halfedge's straight continuation (unit edge directions compared pairwise
// at each vertex but a hub, so a hub of valence k costs O(k), not O(k^2)),
// then O(1) per walk step; each pass runs in two fixed halves on two
// threads for large meshes (RunInHalves: deterministic). About 2x the
// measures pass. Errors: Cancelled / DeadlineExceeded from `stop`.
// `only` (by edge index; empty: every edge) limits the averaging to the
// edges it marks (LocalNoise::noisy_edge); the others keep their face angle
// and EdgeConvexity, and the table covers only the vertices their walks
// pass. `round_lines` lets walks go on round coarse curves (above).
// `sharp_line_gaps` keeps the face angle of an edge that is a sharp
// crease's one-edge gap (IsSharpLineGap, sharp_line_gap.h): a chamfer
// crossing a small round in one chord turns past a straight walk.
// `corner_lines` averages a short line between two corners over itself
// (line_corners.h).
absl::StatusOr<LineAverage> AverageAlongLines(
    const TriMesh& mesh, const MeshMeasures& measures, double upper_rad,
    const StopToken* stop = nullptr, const std::vector<uint8_t>& only = {},
    bool round_lines = false, bool sharp_line_gaps = false,
    bool corner_lines = false);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_LINE_SMOOTHING_H_
