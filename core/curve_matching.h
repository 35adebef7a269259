#ifndef RIDGELINE_CORE_CURVE_MATCHING_H_
#define RIDGELINE_CORE_CURVE_MATCHING_H_

#include <array>
#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/feature_matching.h"
#include "core/matching_mesh.h"
#include "core/stop_token.h"

namespace ridgeline {

// The 1-feature pass of MatchFeatures (step 2 there, which states the
// rules).

// Two curves that matched, as indices into each mesh's curves.
struct CurvePair {
  uint32_t curve_a = 0;
  uint32_t curve_b = 0;
  double distance = 0;  // |p - q|_inf of the matching test, length units.
};

struct CurveMatching {
  std::vector<CurvePair> pairs;  // By curve_a.
  int64_t rounds = 0;  // Passes: one per curve found false, plus the last.
};

// Judges the curves of both meshes, strongest first, removing each false
// one from its mesh (and redoing its topology) before starting over, until
// a pass finds none false. Appends the false curves and, from the last
// pass, the kept curves whose partner was taken to sides[s]->
// unmatched_curves, and counts removed edges in sides[s]->removed_edges.
// Cancelled / DeadlineExceeded from `stop`, checked each pass.
// Cost: O(k log k) per pass for k chain edges, plus a topology rebuild per
// false curve.
absl::StatusOr<CurveMatching> MatchCurves(
    const std::array<MatchingMesh*, 2>& meshes,
    const std::array<MatchSide*, 2>& sides, double tolerance_rel,
    const StopToken* stop);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CURVE_MATCHING_H_
