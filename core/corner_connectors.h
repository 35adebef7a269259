#ifndef RIDGELINE_CORE_CORNER_CONNECTORS_H_
#define RIDGELINE_CORE_CORNER_CONNECTORS_H_

#include <cstdint>
#include <vector>

#include "core/tri_mesh.h"
#include "core/url_thresholds.h"

namespace ridgeline {

// Corner connectors: Ridgeline's rule that a shallow crease one straight
// line long between two corners of kept curves is a feature
// (docs/DETECTOR.md, "Corner connectors";
// DetectOptions::Rules::corner_connectors).
//
// Why. A CAD export puts one mesh edge on a straight crease however long it
// is. A gable roof's 22-degree ridge is one edge from one gable apex to the
// other: below theta_u, so only crisp could seed it, and a single edge that
// meets nothing of its own angle at its ends goes on as no line (crisp's
// IsLine); seeded, the rung rule drops it, since it joins the two gable
// outlines where they turn by only 22 degrees, and is under half as sharp.
// Yet each end is a corner of the model by its geometry alone: exactly three
// creases meet there as three flat sectors, and the angle defect is the
// spherical excess of the three face angles (Gauss-Bonnet; see
// trihedral_corners.h). The kept curve turns at that end by as much as the
// line bends, because the line bends there. A facet edge crossing a straight
// crease makes no such corner (the crease does not turn, the defect is 0).
//
// A connector is a straight line of non-feature edges (through line points,
// straight_lines.h, so whole and split 1-to-4 alike) between two vertices
// where exactly two feature edges meet (rank 2 in `feature_edges`), every
// edge with a crease angle (`crease_angle`, the angle the curves judged:
// smooth-turning facet lines read 0) of kCrispMinDeg up to theta_u, where:
// - at both ends, the edges other than the line's and the two feature edges
//   turn together by at most 1 / kTrihedralSectorRatio of the line's angle
//   (true face angles, from `face_normal`: flat sectors), |d| is at least
//   kCrispMinDeg and within kTrihedralDefectTolerance (relatively) of the
//   spherical excess of the line's and the two feature edges' face angles;
// - the line stands out across (crisp's contrast, edge_contrast.h, by the
//   true face angles): on each side the across neighbour (edge_across.h) is
//   absent, turns by at most A / r, is theta_u-strong (the line's own faces
//   end at other creases: a roof's eaves) or lies more than kBandWidthRatio
//   times as far as the other side reaches;
// - neither end is noisy (`noisy_vertex`, by vertex index; null: none) nor
//   a hub (edge_across::IsHub).
// Noise and smooth surfaces bend in their sectors, so the defect is no
// excess of three creases there; a cylinder's or fillet's facet line has a
// like line across it (it is smooth-turning, or fails the contrast).
// `angle_defect` is MeshMeasures::angle_defect, `face` the face-angle
// thresholds.
//
// With `junctions` (DetectOptions::Rules::junction_connectors), two more
// kinds of end: a vertex where three feature edges meet whose |d| (at least
// kCrispMinDeg) is not the excess of their three face angles, the line's
// edge the only other bent edge, so four flat sectors meet there and the
// line is the fourth crease; and a rank-2 end whose |d| is the excess but
// under kCrispMinDeg, where the two feature edges turn by
// kTrihedralMinTurnDeg or more (two creases between flat sectors lie on
// one line: a turn needs a third crease). An octagonal flange whose top
// edges are chamfered at 20 degrees has a 15-degree line down each corner
// where two chamfers meet (tests/data/cad_holdout4, polygon_flange): from
// the turn of the two 20-degree chamfer tops (|d| = E = 2.5) to the
// junction of the corner's 45-degree vertical and the two 70-degree
// chamfer feet (|d| 42.5, E of those three 30.7). With `junctions` a hub
// may end a line too (CAD exports fan a chamfer's top from its corner);
// each end's star is summed once.
//
// With `pairs` (DetectOptions::Rules::paired_connectors), a rank-2 end may
// also be bent by one more shallow edge beside the line's, its partner: the
// two kept edges, the line's and the partner meet as four flat sectors (the
// other edges turn together by at most 1 / kTrihedralSectorRatio of the
// lesser of line and partner), |d| is at least kCrispMinDeg and is not the
// excess of the line's and the two kept edges' face angles (three creases
// would leave the fourth sector bent). Such a line is kept only if its
// partner begins or ends a kept connector too, and so on until every
// partner is kept: the pair stands together or not at all. A plate whose
// top edges are chamfered steeply (the chamfer 15 degrees off the walls,
// tests/data/cad_holdout5, hole_sizes) has its chamfer feet as four
// 15-degree lines, one mesh edge each, from one wall corner to the next; at
// each corner the kept vertical and chamfer corner line meet two of them
// (|d| 29.0, E of the line and the kept two 14.0). Not at a hub (its star
// would be scanned per line).
//
// With `far_rims` (DetectOptions::Rules::far_connectors), the contrast
// excuses a rival across a plane as crisp's does (far_rims.h,
// FarAcrossPlane): a like crease beyond a band at least kFarRimAspect times
// as wide as the line is long, with a theta_u-strong crease apart from the
// line on the other side. A plate cut to a polygon (tests/data/cad_holdout6,
// slotted_angle parallel: an upright whose top is chamfered off at both
// ends, 30 degrees then 60) has its two 30-degree bends, one mesh edge
// across the 6 mm plate each, either side of the 36 mm top face: each saw
// the other as its rival (36 against the 13.9 mm chamfer, a factor 2.6,
// under kBandWidthRatio), so neither was kept, though each joins two clean
// corners of the plate's 90-degree outlines (|d| = E = 30).
//
// With `open_ends` and `pairs` (DetectOptions::Rules::open_connectors), a
// line may also end at an open end of the kept curves (one feature edge)
// where the kept edge, the line's and one more shallow edge, its partner,
// meet as three flat sectors: the other edges turn together by at most
// 1 / kTrihedralSectorRatio of the lesser of line and partner, |d| is at
// least kCrispMinDeg and within kTrihedralDefectTolerance of the excess of
// the three face angles. The pair is kept together or not at all, as
// above. A block whose bottom edges are chamfered (tests/data/cad_holdout7,
// saddle_block loose: 1.5 mm at 30/60 degrees) keeps only the chamfers'
// 41-degree mitre at a bottom corner; the two 30-degree feet, one mesh edge
// each, end at the mitre's open end, where bottom and chamfers are three
// planes.
//
// With `planar_ends` (DetectOptions::Rules::planar_connector_ends), an end
// of two kept curves whose other edges turn by at most kFlatBandMaxDeg
// together (three planar sectors, |d| their excess) is a corner whatever
// its defect: a 14-degree chamfer mitre between two 30-degree chamfer lines
// that turn a little (tests/data/cad_holdout14, spanner) has 3.7 degrees.
// With `round_rivals`, a rival across the line that is a round's facet line
// (a like line beyond it, within kSimilarRatio in fold and kBandWidthRatio
// in band) counts for nothing where the line folds kTangentEndRatio times
// what that round would make of its tangent line (tangent_ends.h): the
// spanner's handle side meeting the end ring's cylinder at 26 degrees,
// beside its 9-degree facet lines.
// Returns the edges to add, ascending, no repeats. Cost:
// O(m + feature vertices * valence * line length), m feature edges.
std::vector<int> CornerConnectorEdges(
    const TriMesh& mesh, const std::vector<double>& crease_angle,
    const std::vector<OpenMesh::Vec3d>& face_normal,
    const std::vector<double>& angle_defect, const UrlThresholds& face,
    const std::vector<int>& feature_edges,
    const std::vector<uint8_t>* noisy_vertex, bool junctions = false,
    bool pairs = false, bool far_rims = false, bool open_ends = false,
    bool planar_ends = false, bool round_rivals = false);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CORNER_CONNECTORS_H_
