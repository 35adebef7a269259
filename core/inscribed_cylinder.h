#ifndef RIDGELINE_CORE_INSCRIBED_CYLINDER_H_
#define RIDGELINE_CORE_INSCRIBED_CYLINDER_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/measures.h"
#include "core/stop_token.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Ridgeline's inscribed-cylinder rule, part of smooth-turning
// (docs/DETECTOR.md, "Edge contrast"; DetectOptions::Rules::smooth_turning),
// which the paper does not have. A thin cylinder meshed irregularly and very
// coarsely (abc_00007974_5's pins of radius 0.5: every vertex on the CAD
// cylinder, but at scattered angles and heights, so the facets are slanted
// chords bending 40-110 degrees at edges that run neither along the axis
// nor round it) has facet edges as sharp as any crease. What tells them
// apart is the neighbourhood: every vertex of the faces around the edge's
// two ends lies on one circular cylinder, at many angles round it, and no
// face there faces along the axis. Such an edge lies inside one smooth
// surface, so it is no crease.
//
// Returns (ascending edge indices) the edges with crease angle in
// [min_angle_rad, pi) (`crease`, by edge index) whose neighbourhood (the
// vertices of the faces at either end, each end of valence at most
// kInscribedMaxValence) is inscribed in a cylinder:
// - at least kInscribedMinPoints points and kInscribedMinNormals faces of
//   distinct normals (a crease between planes has two);
// - the best cylinder (axis: the best of the edge directions at e's ends
//   and the direction least tilted from the faces' normals, then refined)
//   leaves no point farther than
//   kInscribedResidual of its radius off it;
// - the points cover at least kInscribedMinSpanDeg round the axis, with no
//   gap inside that cover above kInscribedMaxGapDeg and at least
//   kInscribedMinPositions angular positions kInscribedSameDeg apart: a
//   prism's lines or a regular strip-faceted cylinder gives only three
//   positions round an edge (its line and the two next lines), and that
//   case is the smooth-turning run rules' (edge_contrast.h), as is a
//   hexagonal bar, which no geometry tells from a 6-facet cylinder;
// - no face turns its normal more than kInscribedMaxTiltDeg off the plane
//   normal to the axis: a cap or a flat beside a cylinder's rim faces along
//   the axis, so rims stay.
// `among` (ascending; null: every edge) are the edges examined: it must hold
// every edge of `crease` in [min_angle_rad, pi), as EdgeContrast::judged
// does when theta_l is at most min_angle_rad and no crease angle was raised
// since. Errors: Cancelled / DeadlineExceeded from `stop`. Cost: an O(n)
// scan without `among`; per edge examined a bounded fit
// (kInscribedMaxValence faces an end), run only where the faces there have
// kInscribedMinNormals distinct normals.
absl::StatusOr<std::vector<int>> InscribedCylinderEdges(
    const TriMesh& mesh, const MeshMeasures& measures,
    const std::vector<double>& crease, double min_angle_rad,
    const StopToken* stop = nullptr, const std::vector<int>* among = nullptr);

// The points the fits of `inscribed` (InscribedCylinderEdges' result) put
// on their cylinders, by vertex index (1: on one): every vertex of the
// faces at either end of each edge. A rank-2 curve vertex there is no turn
// (DetectOptions::Rules::cylinder_rims, docs/DETECTOR.md "Inscribed
// cylinders"): a curve that runs through points on one cylinder the
// detector has read as smooth is its rim, a section of it, and turns only
// as the rim's chords do (abc_00007974_5's pins: 4-point rims turning 90
// degrees at every vertex, one circle each in the CAD model). Cost:
// O(|inscribed| * kInscribedMaxValence).
std::vector<uint8_t> InscribedCylinderPoints(const TriMesh& mesh,
                                             const std::vector<int>& inscribed);

inline constexpr int kInscribedMaxValence = 16;
inline constexpr int kInscribedMinPoints = 7;
inline constexpr int kInscribedMinNormals = 5;
inline constexpr double kInscribedResidual = 0.005;
inline constexpr double kInscribedMinSpanDeg = 180;
inline constexpr double kInscribedMaxGapDeg = 100;
inline constexpr int kInscribedMinPositions = 5;
inline constexpr double kInscribedSameDeg = 2;
inline constexpr double kInscribedMaxTiltDeg = 30;

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_INSCRIBED_CYLINDER_H_
