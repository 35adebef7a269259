#include "core/feature_matching.h"

#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/corner_matching.h"
#include "core/curve_correspondence.h"
#include "core/curve_matching.h"
#include "core/matching_mesh.h"
#include "core/polyline.h"
#include "core/prepared_mesh.h"
#include "core/stage_clock.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace {

// Step 3's curve half: the correspondence of each matched pair.
absl::StatusOr<std::vector<MatchedCurve>> CorrespondPairs(
    const std::vector<CurvePair>& pairs, const MatchingMesh& a,
    const MatchingMesh& b, const StopToken* stop) {
  // Checked every few pairs: each one is O(length log length).
  constexpr size_t kPairsPerCheck = 64;
  std::vector<MatchedCurve> out;
  for (size_t k = 0; k < pairs.size(); ++k) {
    if (k % kPairsPerCheck == 0) RIDGELINE_RETURN_IF_ERROR(CheckStop(stop));
    const CurvePair& pair = pairs[k];
    MatchedCurve m =
        Correspond(MakePolyline(a.curves()[pair.curve_a], a.positions()),
                   MakePolyline(b.curves()[pair.curve_b], b.positions()));
    m.curve_a = pair.curve_a;
    m.curve_b = pair.curve_b;
    m.distance = pair.distance;
    out.push_back(std::move(m));
  }
  return out;
}

// Step 3's corner half, and each side's final features.
void FinishSides(const std::array<MatchingMesh*, 2>& meshes,
                 const std::array<std::vector<Corner>, 2>& corners_before,
                 double tolerance_rel, MatchResult& result) {
  CornerPairs pairs = MatchCorners(*meshes[0], *meshes[1], tolerance_rel);
  const std::array<MatchSide*, 2> sides = {&result.a, &result.b};
  for (int s = 0; s < 2; ++s) {
    MatchSide& side = *sides[s];
    side.unmatched_corners = FinalUnmatchedCorners(
        std::move(side.unmatched_corners), corners_before[s],
        meshes[s]->corners(), s == 0 ? pairs.matched_a : pairs.matched_b);
    side.corners = meshes[s]->corners();
    side.curves = meshes[s]->curves();
  }
  result.corners = std::move(pairs.pairs);
}

}  // namespace

const char* UnmatchedReasonName(UnmatchedReason reason) {
  switch (reason) {
    case UnmatchedReason::kNoCornerWithinTolerance:
      return "no_corner_within_tolerance";
    case UnmatchedReason::kNoCurveWithinTolerance:
      return "no_curve_within_tolerance";
    case UnmatchedReason::kCloserCurveInOwnMesh:
      return "closer_curve_in_own_mesh";
    case UnmatchedReason::kPartnerTaken:
      return "partner_taken";
    case UnmatchedReason::kCurveRemoved:
      return "curve_removed";
  }
  return "unknown";
}

absl::Status ValidateMatchOptions(const MatchOptions& options) {
  auto positive = [](const char* field, double v) {
    if (std::isfinite(v) && v > 0) return absl::OkStatus();
    return absl::InvalidArgumentError(
        absl::StrCat(field, " must be finite and > 0, got ", v));
  };
  RIDGELINE_RETURN_IF_ERROR(
      positive("corner_tolerance_rel", options.corner_tolerance_rel));
  return positive("curve_tolerance_rel", options.curve_tolerance_rel);
}

namespace {

// Side s's (0 = a, 1 = b) matching state, made in the "prepare" stage.
using MakeMatchingMesh =
    std::function<absl::StatusOr<std::unique_ptr<MatchingMesh>>(int side)>;

// MatchFeatures on the sides that `make` gives.
absl::StatusOr<MatchResult> Match(const MatchOptions& options,
                                  const RunControl& control,
                                  const MakeMatchingMesh& make) {
  RIDGELINE_RETURN_IF_ERROR(ValidateMatchOptions(options));
  MatchResult result;
  result.options = options;
  StageClock clock(control, result.timings);

  RIDGELINE_RETURN_IF_ERROR(clock.Start("prepare", 0.0));
  RIDGELINE_ASSIGN_OR_RETURN(std::unique_ptr<MatchingMesh> a, make(0));
  RIDGELINE_RETURN_IF_ERROR(clock.Check());
  RIDGELINE_ASSIGN_OR_RETURN(std::unique_ptr<MatchingMesh> b, make(1));
  const std::array<MatchingMesh*, 2> meshes = {a.get(), b.get()};
  const std::array<MatchSide*, 2> sides = {&result.a, &result.b};

  // Step 1: 0-features.
  RIDGELINE_RETURN_IF_ERROR(clock.Start("corners", 0.3));
  RIDGELINE_ASSIGN_OR_RETURN(
      result.stats.corner_rounds,
      RemoveFalseCorners(meshes, sides, options.corner_tolerance_rel,
                         control.stop));
  // The corners as step 2 found them, to tell which ones it took away.
  const std::array<std::vector<Corner>, 2> corners_before = {a->corners(),
                                                             b->corners()};

  // Step 2: 1-features.
  RIDGELINE_RETURN_IF_ERROR(clock.Start("curves", 0.5));
  RIDGELINE_ASSIGN_OR_RETURN(
      CurveMatching curves,
      MatchCurves(meshes, sides, options.curve_tolerance_rel, control.stop));
  result.stats.curve_rounds = curves.rounds;

  // Step 3: the final pairs and correspondences.
  RIDGELINE_RETURN_IF_ERROR(clock.Start("correspondence", 0.8));
  FinishSides(meshes, corners_before, options.corner_tolerance_rel, result);
  RIDGELINE_ASSIGN_OR_RETURN(
      result.curves, CorrespondPairs(curves.pairs, *a, *b, control.stop));
  clock.Close();
  if (control.progress) control.progress("done", 1.0);
  return result;
}

}  // namespace

absl::StatusOr<MatchResult> MatchFeatures(const PreparedMesh& mesh_a,
                                          const DetectionResult& detection_a,
                                          const PreparedMesh& mesh_b,
                                          const DetectionResult& detection_b,
                                          const MatchOptions& options,
                                          const RunControl& control) {
  return Match(options, control, [&](int side) {
    return side == 0 ? MatchingMesh::Create(mesh_a, detection_a, "a")
                     : MatchingMesh::Create(mesh_b, detection_b, "b");
  });
}

absl::StatusOr<MatchResult> MatchFeatures(const MeshArrays& mesh_a,
                                          const DetectionResult& detection_a,
                                          const MeshArrays& mesh_b,
                                          const DetectionResult& detection_b,
                                          const MatchOptions& options,
                                          const RunControl& control) {
  const std::array<const MeshArrays*, 2> arrays = {&mesh_a, &mesh_b};
  const std::array<const DetectionResult*, 2> detections = {&detection_a,
                                                            &detection_b};
  // Each mesh is prepared in the "prepare" stage, just before its side is
  // made, and outlives the matching.
  std::array<std::optional<PreparedMesh>, 2> prepared;
  RunControl stop_only;
  stop_only.stop = control.stop;
  return Match(options, control,
               [&](int side) -> absl::StatusOr<std::unique_ptr<MatchingMesh>> {
                 const char* name = side == 0 ? "a" : "b";
                 absl::StatusOr<PreparedMesh> mesh =
                     PrepareMesh(*arrays[side], stop_only);
                 if (!mesh.ok()) return NameMesh(name, mesh.status());
                 prepared[side] = *std::move(mesh);
                 return MatchingMesh::Create(*prepared[side], *detections[side],
                                             name);
               });
}

}  // namespace ridgeline
