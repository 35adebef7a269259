#ifndef RIDGELINE_CORE_TROUGH_MIDDLES_H_
#define RIDGELINE_CORE_TROUGH_MIDDLES_H_

#include <cstdint>
#include <vector>

namespace ridgeline {

// Trough middles (docs/DETECTOR.md, "Edge contrast"; DetectOptions::Rules::
// trough_middles), with smooth_turning. A smooth face cut by one
// tessellator under one tolerance turns its normal in about equal steps, so
// a facet line in a run's middle folds about as much as the lines on either
// side of it (a fillet's first line, half a step against its tangent plane,
// is a run's end, flatter than one neighbour only). A turned part's chamfer
// is no such run: its shallow line (30 degrees between an end face and a
// 30-degree rim chamfer) lies between the chamfer's other line (60, where
// the chamfer meets the cylinder) and, across the narrow end face, the bore
// chamfer's line (45 or 60): two bands bounded by lines of unlike fold, the
// edge the flattest of the three. Such a middle, folding at most
// 1 / kTroughRatio of each of its two like neighbours, is no smooth-turning
// middle. kTroughRatio is the square root of kSimilarRatio (edge_contrast.h):
// like neighbours fold within a factor 2 of the edge, and a trough's both
// lie in the steeper half of that range (in ratio). Closer to 1, a coarse
// ball's irregular facets read as troughs (at 1.25 one 46-degree facet line
// of the real cycloidal.ply is found, a false edge); a chamfer at a right
// corner has its other line at 58 degrees or more against at most 32 (a
// ratio of 1.8). Noise makes one facet line's fold a chance reading, so a
// noisy edge (LocalNoise) is not judged so.
inline constexpr double kTroughRatio = 1.41421356;

// Is the middle e, with like neighbours side[0] and side[1] across its two
// faces, a trough (above)? `angle`: the crease angle by edge index, as
// edge contrast reads it; `noisy_edge` (by edge index; null: none):
// LocalNoise::noisy_edge.
bool IsTroughMiddle(const std::vector<double>& angle,
                    const std::vector<uint8_t>* noisy_edge, int e,
                    const int (&side)[2]);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_TROUGH_MIDDLES_H_
