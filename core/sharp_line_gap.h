#ifndef RIDGELINE_CORE_SHARP_LINE_GAP_H_
#define RIDGELINE_CORE_SHARP_LINE_GAP_H_

#include <vector>

#include "core/tri_mesh.h"

namespace ridgeline {

// Ridgeline's sharp-line-gap rule (docs/DETECTOR.md, "Line averaging";
// DetectOptions::Rules::sharp_line_gaps): does edge e, below theta_u, join
// two sharp edges of one crease as its one-edge gap? It does when it bends
// by kGapMinDeg or more, and at each of its ends exactly one other edge is
// at or above `upper_rad`, bends the same way as e and goes on from e
// turning by at most kGapMaxTurnDeg, and beyond it one more such edge goes
// on so: the crease is sharp for two edges either side. Such an edge keeps
// its face angle in line averaging (line_smoothing.h) instead of its mean.
//
// Why. A chamfer run round a small round (tests/data/cad_holdout6, the
// sprocket's 0.6 mm chain chamfer round the r0.8 tooth-tip rounds) crosses
// the round in one chord: that edge folds 36 degrees between 45-degree
// chamfer edges, and the crease turns by about 20 degrees at each end, past
// the 15 a straight walk allows. Where local noise reads the round's facets
// as noise, the line average found no straight continuation and damped the
// chord to a fifth (7 degrees); the chamfer's tip arc (three edges) was
// then cut off at both ends and dropped as short. Noise never bends an edge
// by kGapMinDeg (line_smoothing.h, kLineRoundMinDeg), and a facet line
// leaving a crease meets the crease's own two edges at its end, not one: a
// crease's edge bypassing a vertex of it (a shortcut in a sliver) is
// refused the same way. Two sharp edges each side, not one: on a scanned
// smooth part (rocker-arm.off, plane_holes.obj) single 40-50 degree edges
// stand among 20-35 degree ones, and with one sharp edge asked of each end
// their paths grew into open-ended fragments (6 and 5 edges).
//
// O(valence) at each end; a hub (more than kLineMaxValence edges) is no
// point of a line (line_smoothing.h) and refuses.
inline constexpr double kGapMinDeg = 20.0;
inline constexpr double kGapMaxTurnDeg = 45.0;

// `face_angle` and `signed_angle` (EdgeConvexity times the face angle) by
// edge index.
bool IsSharpLineGap(const TriMesh& mesh, const std::vector<double>& face_angle,
                    const std::vector<double>& signed_angle, double upper_rad,
                    int e);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_SHARP_LINE_GAP_H_
