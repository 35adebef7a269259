#ifndef RIDGELINE_CORE_SECOND_LOOK_H_
#define RIDGELINE_CORE_SECOND_LOOK_H_

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "core/asserted_features.h"
#include "core/curve_breaking.h"
#include "core/detect_options.h"
#include "core/noisy_growing.h"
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
// On noisy ground a crease's piece often stops one edge short of what it
// meets: noise pushed that edge below its rivals (a 25-degree chamfer's edge
// next to the corner read 8.7 against a 5.6 noise edge, short of the noisy
// ratio 2), and the paper's relaxed step, which takes such an edge with
// r = 1 when its far end is a known feature, came before the far end was
// known. So at an end that is noisy (GrowingThresholds::Noisy) and not
// known, the second look takes the relaxed step again (a *gap step*): the
// best weighted edge there, below theta_u (a sharper edge was the
// growing's to take), passing with r = 1 at the end's thresholds, and not
// yet a feature, when its far end is
// - the open end of a known curve (rank 1 among the features so far): the
//   piece is judged with that edge only when both its ends are then known
//   (the step closes a gap between two features; it never makes a piece
//   long enough by itself). A step into the middle of a known curve is
//   not taken: that is how a noisy facet line of a cylinder, one edge
//   short of a rim, would join the two rims;
// - or an end of another dropped piece, sharing no other vertex, while this
//   piece's other end is known and both pieces have at least l edges: the
//   two are judged as one piece (one crease that noise cut at a corner or
//   in its middle). Shorter pieces are what noise makes by the hundred on
//   a noisy part (crank.off with 5% noise: +196 false edges with l / 2).
// Clean ground takes no gap step: a clean mesh gives the same result with
// or without it. Nor does a hub (HubIndex::IsHub) at either end of the
// step: every piece ending at a hub would scan its star again.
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

  // Counts pieces in spans past line points by `face_angle` (which must
  // outlive the look) rather than in edges, as the first judgement does
  // with the piece_spans rule (core/piece_spans.h).
  void CountSpansBy(const std::vector<double>& face_angle) {
    span_angle_ = &face_angle;
  }

  // Judges the kept pieces again (short- and long-falseness against
  // `features`, `parallel_curves`, `rungs` and `crisp` (IsLongFalse) as
  // DetectOptions::Rules says), with gap steps at noisy ends (above) when
  // `growing` is not null, until nothing changes, asserting each that passes
  // into `features`. Returns how many were asserted. `crease_angle` is the
  // angle the curves see, `growing` the thresholds they grew by (its noisy
  // vertices are where gap steps are taken; null: none). Errors: Cancelled /
  // DeadlineExceeded from `stop`. Cost: O(kept pieces * their length *
  // valence^2) per round; rounds are few.
  absl::StatusOr<int64_t> Run(const TriMesh& mesh,
                              const std::vector<double>& crease_angle,
                              int short_length_edges, bool parallel_curves,
                              bool rungs, const std::vector<uint8_t>& crisp,
                              AngleDefectStrength& defect_strength,
                              AssertedFeatures& features, const StopToken* stop,
                              const GrowingThresholds* growing = nullptr);

  // Also passes, as not short, a piece that is a lone head by `growing`
  // (which must outlive the look): DetectOptions::Rules::lone_heads,
  // core/lone_crease.h (IsLoneHead). Judged here only, once every seed is
  // grown, because a lone head asks for a known end, and which features
  // are known when a piece is first judged depends on the seeds' order
  // (ties of equal angles, which a rotation reorders).
  void KeepLoneHeadsBy(const GrowingThresholds& growing) {
    lone_growing_ = &growing;
  }

  // Also takes as corners the turned ends of the dropped pieces
  // (core/turned_ends.h; DetectOptions::Rules::turned_ends), read at the
  // start of Run on the noisy vertices of its `growing` (with `clean`, on
  // every vertex: DetectOptions::Rules::clean_turned_ends).
  void CornersAtTurnedEnds(bool clean = false) {
    turned_ends_ = true;
    clean_turned_ends_ = clean;
  }
  // The same, clean ground by `rules`' clean_turned_ends.
  void CornersAtTurnedEnds(const DetectOptions::Rules& rules) {
    CornersAtTurnedEnds(rules.clean_turned_ends);
  }

  // By vertex: how many grown curves end there (saturates at 255).
  const std::vector<uint8_t>& curve_ends() const { return curve_ends_; }

 private:
  bool Passes(const TriMesh& mesh, const std::vector<double>& crease_angle,
              int short_length_edges, bool parallel_curves, bool rungs,
              const std::vector<uint8_t>& crisp,
              AngleDefectStrength& defect_strength,
              const AssertedFeatures& features, Subcurve& s) const;

  // A gap step at one end of `s` (header), into `w` by `edge`; false when
  // there is none. `join` gets the dropped piece ending at w, if any.
  bool GapStep(const TriMesh& mesh, const std::vector<double>& crease_angle,
               const GrowingThresholds& growing,
               const AssertedFeatures& features, const Subcurve& s, bool back,
               int short_length_edges, int& edge, int& w,
               const Subcurve*& join) const;
  // `s` with its gap steps taken (and pieces joined), or none.
  std::optional<Subcurve> WithGapSteps(const TriMesh& mesh,
                                       const std::vector<double>& crease_angle,
                                       const GrowingThresholds& growing,
                                       const AssertedFeatures& features,
                                       const Subcurve& s,
                                       int short_length_edges) const;

  std::vector<Subcurve> dropped_short_;
  // (end vertex, index in dropped_short_) for every open kept piece, sorted.
  std::vector<std::pair<int, int>> ends_;
  std::vector<uint8_t> curve_ends_;
  bool turned_ends_ = false;
  bool clean_turned_ends_ = false;
  std::vector<uint8_t> turned_;  // FindTurnedEnds by vertex; empty: none.
  const std::vector<double>* span_angle_ = nullptr;  // Null: count edges.
  const GrowingThresholds* lone_growing_ = nullptr;  // Null: no lone heads.
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_SECOND_LOOK_H_
