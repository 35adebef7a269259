#ifndef RIDGELINE_CORE_CORNER_MATCHING_H_
#define RIDGELINE_CORE_CORNER_MATCHING_H_

#include <array>
#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/feature_matching.h"
#include "core/matching_mesh.h"
#include "core/stop_token.h"

namespace ridgeline {

// The 0-feature passes of MatchFeatures (see there for the rules).

// Corners of two meshes that chose each other: each one's nearest corner
// of the other mesh in infinity norm within tolerance_rel times the
// smaller of the two local edge lengths (ties: smaller index).
struct CornerPairs {
  std::vector<MatchedCorner> pairs;  // By corner index of a.
  std::vector<uint8_t> matched_a;    // By corner index of a.
  std::vector<uint8_t> matched_b;    // By corner index of b.
};
// O(k log k) for k corners.
CornerPairs MatchCorners(const MatchingMesh& a, const MatchingMesh& b,
                         double tolerance_rel);

// The tips and turns (ranks 0 and 2) of `corners` that `matched` (by
// corner index) leaves without a partner: the 0-features found false.
std::vector<UnmatchedCorner> FalseCorners(const std::vector<Corner>& corners,
                                          const std::vector<uint8_t>& matched);

// Step 1: matches corners, removes the false ones from their mesh and
// redoes its topology, until no more are found false. Appends the removed
// to sides[s]->unmatched_corners; returns the number of rounds.
// Cancelled / DeadlineExceeded from `stop`, checked each round.
absl::StatusOr<int64_t> RemoveFalseCorners(
    const std::array<MatchingMesh*, 2>& meshes,
    const std::array<MatchSide*, 2>& sides, double tolerance_rel,
    const StopToken* stop);

// The unmatched corners a side ends with, sorted by vertex, one each: the
// ones still corners but unmatched (`now`, `matched` by its index; kept),
// the ones of `before` that no longer are (taken away with removed curves),
// and those already in `judged`. A vertex judged twice keeps its standing
// verdict: kept wins over removed, else the first judgement.
std::vector<UnmatchedCorner> FinalUnmatchedCorners(
    std::vector<UnmatchedCorner> judged, const std::vector<Corner>& before,
    const std::vector<Corner>& now, const std::vector<uint8_t>& matched);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CORNER_MATCHING_H_
