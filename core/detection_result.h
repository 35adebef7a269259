#ifndef RIDGELINE_CORE_DETECTION_RESULT_H_
#define RIDGELINE_CORE_DETECTION_RESULT_H_

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/detect_options.h"
#include "core/intake_report.h"

namespace ridgeline {

// Kinds of 0-feature (corner), by rank (docs/DETECTOR.md, "Definitions").
enum class CornerKind {
  kTip,       // rank 0: strong in angle defect, no incident feature edge.
  kTerminus,  // rank 1: a curve end that is strong in angle defect.
  kTurn,      // rank 2: two curves meet, or a loop turns sharply.
  kJunction,  // rank >= 3.
  kOpenEnd,   // rank -1: a curve end that is not strong in angle defect.
};

// "tip", "terminus", "turn", "junction", "open_end": the names the JSON and
// the wire use.
const char* CornerKindName(CornerKind kind);

// One feature edge, in input vertex ids, v0 < v1.
struct FeatureEdge {
  uint32_t v0 = 0;
  uint32_t v1 = 0;
  double face_angle_deg = 0;  // A(e); 180 on boundary and non-manifold edges.
};

// One 0-feature, at an input vertex.
struct Corner {
  uint32_t vertex = 0;
  int rank = 0;  // -1 (open end), 0, 1, 2 or the number of incident curves.
  CornerKind kind = CornerKind::kTip;
};

// One 1-feature: an ordered chain of input vertex ids. A loop (closed) lists
// each vertex once; its closing edge is back() -> front(). A link has its two
// end 0-features as indices into DetectionResult::corners.
struct FeatureCurve {
  std::vector<uint32_t> vertices;
  bool closed = false;
  std::optional<uint32_t> front_corner;  // Index into corners; links only.
  std::optional<uint32_t> back_corner;
};

// One patch of the segmentation (core/patch_segmentation.h).
struct Patch {
  int64_t faces = 0;              // Input faces with this patch id.
  double area = 0;                // Their total area, length units squared.
  std::vector<uint32_t> curves;   // Indices into curves bounding it, sorted.
  std::vector<uint32_t> corners;  // Indices into corners on it, sorted.
};

// The surface split by the feature curves, and who touches whom.
struct PatchGraph {
  // Per input face, in input face order: its patch, or -1 for a face that
  // intake does not represent (a repeated index).
  std::vector<int32_t> face_patch;
  std::vector<Patch> patches;
  // Per curve (parallel to DetectionResult::curves): the distinct patches
  // on its sides, sorted; one entry when both sides are one patch (a curve
  // with a free end) or for a boundary curve, three or more where the
  // curve is non-manifold.
  std::vector<std::vector<uint32_t>> curve_patches;
};

// How a curve bends the surface, judged by its length-weighted edges
// (core/feature_geometry.h).
enum class CurveSign {
  kNone,     // No dihedral to judge: boundary or non-manifold edges.
  kConvex,   // A ridge: the surface turns away from its outward normal.
  kConcave,  // A valley.
};

// "none", "convex", "concave": the names the JSON and the wire use.
const char* CurveSignName(CurveSign sign);

// Where a curve lies, from the input positions.
struct CurveGeometry {
  double length = 0;  // Sum of its edges' lengths, length units.
  CurveSign sign = CurveSign::kNone;
};

// Why the result is what it is: counts from each stage.
struct DetectStats {
  int64_t strong_edges = 0;  // theta_u-strong edges (the seeds' pool).
  int64_t seeds = 0;         // Seeds that started a new curve.
  int64_t curves_grown = 0;
  int64_t relaxed_steps = 0;  // Edges added by the gap-filling step.
  int64_t subcurves = 0;      // After breaking at strong vertices.
  int64_t dropped_short = 0;  // Subcurves rejected by short-falseness.
  int64_t dropped_long = 0;   // Subcurves rejected by long-falseness.
  int64_t asserted_subcurves = 0;
  int64_t merges = 0;  // Rank-2 merges in the final step.
  // Edges judged by their angle averaged along a line (line_smoothing.h):
  // 0 on a clean mesh, where that stage does not run.
  int64_t line_averaged_edges = 0;
};

// Wall time of one stage, for the summary a user or a benchmark reads.
struct StageTiming {
  std::string stage;
  double seconds = 0;
};

// Everything one detection returns. Ordering is deterministic: edges sorted
// by (v0, v1), corners by vertex, curves by their first vertex.
struct DetectionResult {
  int64_t vertices = 0;  // Of the input arrays.
  int64_t faces = 0;
  DetectOptions options;  // The effective parameters.
  std::vector<FeatureEdge> edges;
  std::vector<Corner> corners;
  std::vector<FeatureCurve> curves;
  IntakeReport intake;
  // Described from the input positions after detection
  // (core/feature_geometry.h): parallel to corners, curves and edges.
  std::vector<std::array<double, 3>> corner_positions;
  std::vector<CurveGeometry> curve_geometry;
  std::vector<int32_t> feature_edge_curves;  // Curve index; -1 if none.
  PatchGraph patches;
  DetectStats stats;
  std::vector<StageTiming> timings;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_DETECTION_RESULT_H_
