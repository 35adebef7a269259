#ifndef RIDGELINE_CORE_CURVE_DETECTION_H_
#define RIDGELINE_CORE_CURVE_DETECTION_H_

#include <vector>

#include "absl/status/status.h"
#include "core/asserted_features.h"
#include "core/curve_continuation.h"
#include "core/detection_result.h"
#include "core/falseness.h"
#include "core/hub_index.h"
#include "core/measures.h"
#include "core/noisy_growing.h"
#include "core/second_look.h"
#include "core/stage_clock.h"
#include "core/tri_mesh.h"
#include "core/url_thresholds.h"
#include "core/vertex_strength.h"

namespace ridgeline {

// What every curve of one detection is grown, broken and judged with. All
// references must outlive the detection of curves.
struct CurveInputs {
  const TriMesh& mesh;
  // The angle the curves see, by edge index (docs/DETECTOR.md, "The
  // algorithm": the face angle, or its line average on noisy edges, 0 on
  // smooth-turning facet lines).
  const std::vector<double>& crease_angle;
  const std::vector<double>& face_angle;    // MeshMeasures::face_angle.
  const std::vector<double>& angle_defect;  // MeshMeasures::angle_defect.
  // Crisp edges (EdgeContrast::crisp) as flags by edge index; empty: the
  // crisp_curves rule off (core/falseness.h, IsLongFalse).
  const std::vector<uint8_t>& crisp;
  // Thresholds and the rules that run (DetectorThresholds::rules).
  const DetectorThresholds& thresholds;
  const GrowingThresholds& growing;  // Face-angle thresholds by vertex.
  AngleDefectStrength& defect_strength;
  HubIndex* hubs;  // Null: scan every star (DetectOptions::hub_index).
  // Null: the curve_continuation rule off (core/curve_continuation.h).
  const CurveContinuation* continuation = nullptr;
  // The mesh's median edge length (MedianEdgeLength, asked only for a
  // piece whose verdict needs it) when the short_by_length rule runs, else
  // null (core/falseness.h, IsShortFalse).
  MedianEdgeLengthOnce* edge_length_unit = nullptr;
  // Edges between two planes of the part as flags by edge index: between
  // two broad flats (EdgeContrast::between_flats), sheet bends
  // (EdgeContrast::sheet_bends) or a chord flat's lines (core/chord_flats.h);
  // null: none. A piece of them is no rung (core/falseness.h, IsRung).
  const std::vector<uint8_t>* between_planes = nullptr;
  // The measures (true face angles, face normals) when the fitted_creases
  // or the smooth_folds rule runs, else null: a long-false curve most of
  // whose edges fit as a crease is kept (core/fitted_creases.h), a piece
  // most of whose edges fit one smooth surface dropped (core/smooth_folds.h).
  const MeshMeasures* fitted = nullptr;
  // The chords of uniform circles (core/uniform_circles.h) as flags by edge
  // index; null: none. A piece of them is no smooth fold: the circle's walk
  // has judged it a crease all round, against fillet, torus and sphere
  // rings, which is what the local fits of smooth_folds look for.
  const std::vector<uint8_t>* circle = nullptr;
  // Face normals (MeshMeasures::face_normal) when the sector_corners or the
  // turned_sectors rule runs, else null (core/sector_corners.h,
  // core/turned_sectors.h).
  const std::vector<OpenMesh::Vec3d>* face_normal = nullptr;
  // Edges raised to their ring fold (core/ring_folds.h) as flags by edge
  // index; null: none. A piece of them is short-false only below
  // kRingFoldShortEdges.
  const std::vector<uint8_t>* ring_folded = nullptr;
};

// The paper's Figure 7, lines 1-12 (docs/DETECTOR.md, "The algorithm"):
// for each seed in `seeds` (SortedSeeds: decreasing strength) not yet
// visited, grow a curve at both ends by url-strongest edges, break it at the
// vertices strong in it, and assert into `features` each piece that is
// neither short- nor long-false, judged against the features known before
// the curve. Boundary and non-manifold edges of dropped pieces are asserted
// all the same (features by definition). Ridgeline's rules among these
// steps run as `in.thresholds.rules` says (wide_curve_strength,
// turn_corners, trihedral_corners, sector_corners, turned_sectors,
// lone_creases, parallel_curves, curve_continuation); `second_look` (null:
// that rule off) collects what the second look needs. Counts go to `stats`;
// progress and stop checks go through `clock` every kSeedsPerCheck seeds,
// within the running stage. Errors: Cancelled / DeadlineExceeded. Cost: O(m log
// m) for the sort done by the caller, then O(curve length * valence) per curve.
inline constexpr size_t kSeedsPerCheck = 1024;
absl::Status DetectCurves(const CurveInputs& in, const std::vector<int>& seeds,
                          const StageClock& clock, AssertedFeatures& features,
                          SecondLook* second_look, DetectStats& stats);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CURVE_DETECTION_H_
