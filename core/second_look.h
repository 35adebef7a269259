#ifndef RIDGELINE_CORE_SECOND_LOOK_H_
#define RIDGELINE_CORE_SECOND_LOOK_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/asserted_features.h"
#include "core/curve_breaking.h"
#include "core/stop_token.h"
#include "core/tri_mesh.h"
#include "core/vertex_strength.h"

namespace ridgeline {

// Ridgeline's second look at the pieces dropped as short-false
// (docs/DETECTOR.md, "Filtration and breaking";
// DetectOptions::Rules::second_look); the paper judges each piece once.
//
// Why. Processing in decreasing strength judges a short piece before the
// weaker curves that will end at it are known: a shallow chamfer's corner
// edge comes before the chamfer's sides, and the corner where they meet has
// almost no angle defect. Once every seed is grown, an end where pieces of
// kCurveEndsForCorner or more grown curves end is a corner on the curves'
// own evidence (pieces of one curve meet at every break, so one curve
// counts once), and ends may have become known; the dropped pieces are
// judged again until nothing changes. A piece of fewer than l / 2 edges
// with no known end is too little evidence (noise makes such pieces,
// several to a vertex) and stays dropped.
//
// Use: CountCurveEnds for every grown curve and Keep for every piece
// dropped as short, while the curves are detected; then Run once.
class SecondLook {
 public:
  static constexpr int kCurveEndsForCorner = 3;

  explicit SecondLook(int vertices);

  // Counts the grown curve whose `pieces` these are once at each vertex
  // where one of its open pieces ends. O(pieces log pieces).
  void CountCurveEnds(const std::vector<Subcurve>& pieces);

  // Keeps a piece dropped as short-false for the second look.
  void Keep(const Subcurve& s) { dropped_short_.push_back(s); }

  // Judges the kept pieces again (short- and long-falseness against
  // `features`, `parallel_curves`, `rungs` and `crisp` (IsLongFalse) as
  // DetectOptions::Rules says)
  // until nothing changes, asserting each that passes into `features`. Returns
  // how many were asserted. `crease_angle` is the angle the curves see.
  // Errors: Cancelled / DeadlineExceeded from `stop`. Cost: O(kept pieces
  // * their length * valence^2) per round; rounds are few.
  absl::StatusOr<int64_t> Run(const TriMesh& mesh,
                              const std::vector<double>& crease_angle,
                              int short_length_edges, bool parallel_curves,
                              bool rungs, const std::vector<uint8_t>& crisp,
                              AngleDefectStrength& defect_strength,
                              AssertedFeatures& features,
                              const StopToken* stop);

  // By vertex: how many grown curves end there (saturates at 255).
  const std::vector<uint8_t>& curve_ends() const { return curve_ends_; }

 private:
  bool Passes(const TriMesh& mesh, const std::vector<double>& crease_angle,
              int short_length_edges, bool parallel_curves, bool rungs,
              const std::vector<uint8_t>& crisp,
              AngleDefectStrength& defect_strength,
              const AssertedFeatures& features, Subcurve& s) const;

  std::vector<Subcurve> dropped_short_;
  std::vector<uint8_t> curve_ends_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_SECOND_LOOK_H_
