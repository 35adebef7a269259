#ifndef RIDGELINE_CORE_FEATURE_MATCHING_H_
#define RIDGELINE_CORE_FEATURE_MATCHING_H_

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/detect.h"
#include "core/detection_result.h"
#include "core/mesh_arrays.h"
#include "core/prepared_mesh.h"

namespace ridgeline {

// Feature matching between two meshes of one surface (the paper's "Application"
// section): a coarse and a fine mesh, two mesh
// generators' output, a mesh before and after remeshing. Positions of both
// meshes are in one frame and one length unit (scale one first if they are
// not); nothing here is rotation- or scale-dependent otherwise.

struct MatchOptions {
  // Two 0-features match when their infinity-norm distance is at most this
  // fraction of the smaller of their local edge lengths (each vertex's
  // shortest incident mesh edge). 0.5 keeps the tolerance under half the
  // spacing of either mesh's vertices, so at most one candidate is close.
  double corner_tolerance_rel = 0.5;
  // A curve's test point p (midpoint of its strongest edge) matches the
  // nearest point q on the other mesh's nearest curve when |p - q|_inf is at
  // most this fraction of the longer of the two edges involved (p's edge and
  // q's). Chords of a curved ridge sit off the true curve by up to
  // tan(phi/4)/2 of their length for a chord turning by phi: 0.13 at 60
  // degrees, 0.21 at 90; 0.25 accepts every tessellation a detector can
  // still see as one curve and rejects curves a quarter edge apart.
  double curve_tolerance_rel = 0.25;

  friend bool operator==(const MatchOptions& a, const MatchOptions& b) {
    return a.corner_tolerance_rel == b.corner_tolerance_rel &&
           a.curve_tolerance_rel == b.curve_tolerance_rel;
  }
};

// OK, or InvalidArgument naming the bad field: both tolerances must be
// finite and > 0.
absl::Status ValidateMatchOptions(const MatchOptions& options);

// Why a feature has no partner.
enum class UnmatchedReason {
  // 0-feature: no 0-feature of the other mesh within the tolerance.
  kNoCornerWithinTolerance,
  // 1-feature: its test point is farther than the tolerance from every
  // curve of the other mesh (or the other mesh has none).
  kNoCurveWithinTolerance,
  // 1-feature: the point found on the other mesh's curve is closer to
  // another curve of this mesh (the paper's mutual test failed).
  kCloserCurveInOwnMesh,
  // 1-feature: close and mutual, but the partner had already been matched
  // to a stronger curve of this mesh (the two meshes break the curve
  // differently). Not removed: it is real, only its correspondence is
  // missing.
  kPartnerTaken,
  // 0-feature: it was a corner of the detection, but curves removed as
  // false took it away (its rank changed).
  kCurveRemoved,
};

// "no_corner_within_tolerance", "no_curve_within_tolerance",
// "closer_curve_in_own_mesh", "partner_taken", "curve_removed": the names
// the JSON and the wire use.
const char* UnmatchedReasonName(UnmatchedReason reason);

// A pair of matched 0-features, in input vertex ids of each mesh.
struct MatchedCorner {
  uint32_t vertex_a = 0;
  uint32_t vertex_b = 0;
  double distance = 0;  // |p_a - p_b|_inf, mesh length units.
};

// Where a vertex of one curve lands on its partner curve: on the partner's
// chain edge from `edge_from` to `edge_to` (consecutive vertices of the
// partner curve, input ids of the partner's mesh) at parameter t in [0, 1]
// from edge_from (the point is (1-t) p(edge_from) + t p(edge_to)).
struct CurvePoint {
  uint32_t vertex = 0;  // A vertex of this curve (this mesh's input ids).
  uint32_t edge_from = 0;
  uint32_t edge_to = 0;
  double t = 0;
  double distance = 0;  // Euclidean, vertex to the point, length units.
};

// A pair of matched 1-features with their correspondence: by arc length
// between matched ends (a link's ends, or for a loop the projection of
// curve a's first vertex onto curve b; a link from a corner back to itself
// counts as a loop), the direction taken from the curves' shape. Where one
// curve runs past the other's end (an open end detected
// farther along in one mesh), its extra vertices map to the other's end.
struct MatchedCurve {
  uint32_t curve_a = 0;   // Index into MatchResult::a.curves.
  uint32_t curve_b = 0;   // Index into MatchResult::b.curves.
  bool reversed = false;  // b runs against a.
  double distance = 0;    // |p - q|_inf of the matching test, length units.
  double length_a = 0;    // Arc lengths of the two chains, length units.
  double length_b = 0;
  std::vector<CurvePoint> a_on_b;  // One per vertex of curve a, in order.
  std::vector<CurvePoint> b_on_a;  // One per vertex of curve b, in order.
};

struct UnmatchedCorner {
  uint32_t vertex = 0;
  int rank = 0;  // When it was judged (see Corner).
  CornerKind kind = CornerKind::kTip;
  UnmatchedReason reason = UnmatchedReason::kNoCornerWithinTolerance;
  // True when it is no longer a 0-feature of the side (a tip or turn
  // removed as false, or taken away with removed curves); false when it
  // stays one (a junction, terminus or open end: curves still end there).
  bool removed = false;
};

struct UnmatchedCurve {
  FeatureCurve curve;  // Its chain when judged (end corners not set).
  UnmatchedReason reason = UnmatchedReason::kNoCurveWithinTolerance;
  bool removed = false;            // Removed as a false feature.
  std::optional<uint32_t> index;   // Into the side's curves if kept.
  std::optional<double> distance;  // |p - q|_inf, when a curve was found.
};

// One mesh's features after matching.
struct MatchSide {
  // The features left after false ones were removed and the topology
  // redone, in DetectionResult's canonical form and order.
  std::vector<Corner> corners;
  std::vector<FeatureCurve> curves;
  std::vector<UnmatchedCorner> unmatched_corners;  // By vertex.
  std::vector<UnmatchedCurve> unmatched_curves;    // In the order judged.
  int64_t removed_edges = 0;  // Feature edges of removed curves.
};

struct MatchStats {
  int64_t corner_rounds = 0;  // Merges redone after removing 0-features.
  int64_t curve_rounds = 0;   // Matching passes (one per removed curve + 1).
};

struct MatchResult {
  MatchOptions options;
  MatchSide a;
  MatchSide b;
  std::vector<MatchedCorner> corners;  // By vertex_a.
  std::vector<MatchedCurve> curves;    // By curve_a.
  MatchStats stats;
  std::vector<StageTiming> timings;
};

// Matches the features of mesh A (`mesh_a`, detected as `detection_a` by
// DetectFeatures on exactly those arrays) with those of mesh B:
//  1. 0-features: each corner's partner is the other mesh's corner nearest in
//     infinity norm within the tolerance (MatchOptions), found through a
//     BoxTree; a pair needs both to choose each other. Unmatched tips and
//     turns are false: they are removed and the rank-2 merge of Figure 7
//     redone (BuildFeatureTopology, with the detection's own parameters),
//     until no more are removed.
//  2. 1-features, strongest first over both meshes (largest face angle,
//     then longer): gamma's test point p is the midpoint of its strongest
//     edge (among edges within 1 degree of the strongest, the one nearest
//     the chain's middle, so a corner does not decide); tau is the other
//     mesh's curve nearest to p and q the nearest point on it (exact ties,
//     as between the overlapping curves of a split non-manifold edge, go to
//     a curve not yet matched, then to the one closest in length to
//     gamma, then to the smaller index). Accepted when
//     |p - q|_inf is within the tolerance and gamma is the curve of its own
//     mesh nearest to q. A curve that fails is false: its edges are removed,
//     the breaking and merging redone, and matching starts over (paper:
//     "before processing the next strongest feature").
//  3. The final 0-feature pairs and the curve correspondences.
//
// Errors: InvalidArgument for bad options, or a detection that does not
// belong to its mesh (vertex or face counts differ, an id out of range, a
// feature edge that is no mesh edge), and intake's errors for the meshes;
// Cancelled / DeadlineExceeded from `control.stop`, checked between stages
// and passes. Deterministic.
// Cost: O(n) to prepare each mesh (PrepareMesh: intake and measures), plus O(k
// log k) per pass for k feature elements, with one pass per false curve and an
// O(n) topology redo after each (usually few).
absl::StatusOr<MatchResult> MatchFeatures(const MeshArrays& mesh_a,
                                          const DetectionResult& detection_a,
                                          const MeshArrays& mesh_b,
                                          const DetectionResult& detection_b,
                                          const MatchOptions& options,
                                          const RunControl& control = {});

// The same on meshes already prepared (core/prepared_mesh.h), the ones the
// detections were made from: no intake or measures again. Errors: as above
// but for intake's. Cost: as above without the preparation.
absl::StatusOr<MatchResult> MatchFeatures(const PreparedMesh& mesh_a,
                                          const DetectionResult& detection_a,
                                          const PreparedMesh& mesh_b,
                                          const DetectionResult& detection_b,
                                          const MatchOptions& options,
                                          const RunControl& control = {});

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_FEATURE_MATCHING_H_
