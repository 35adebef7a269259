#ifndef RIDGELINE_CORE_DETECTION_RESULT_H_
#define RIDGELINE_CORE_DETECTION_RESULT_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/detect_options.h"
#include "core/intake_report.h"

namespace ridgeline {

// Kinds of 0-feature (corner), by rank (ALGORITHM.md, "Outputs").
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

// Why the result is what it is: counts from each stage.
struct DetectStats {
  int64_t strong_edges = 0;        // theta_u-strong edges (the seeds' pool).
  int64_t seeds = 0;               // Seeds that started a new curve.
  int64_t curves_grown = 0;
  int64_t relaxed_steps = 0;       // Edges added by the gap-filling step.
  int64_t subcurves = 0;           // After breaking at strong vertices.
  int64_t dropped_short = 0;       // Subcurves rejected by short-falseness.
  int64_t dropped_long = 0;        // Subcurves rejected by long-falseness.
  int64_t asserted_subcurves = 0;
  int64_t merges = 0;              // Rank-2 merges in the final step.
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
  DetectStats stats;
  std::vector<StageTiming> timings;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_DETECTION_RESULT_H_
