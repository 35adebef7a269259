#ifndef RIDGELINE_CORE_CREASE_GAPS_H_
#define RIDGELINE_CORE_CREASE_GAPS_H_

#include <cstddef>
#include <vector>

#include "core/tri_mesh.h"
#include "core/vertex_strength.h"

namespace ridgeline {

// Closing gaps in uniform creases: Ridgeline's addition to the paper
// (docs/DETECTOR.md, "Crease gaps"). A CAD crease (a rim, a chamfer line)
// does not stop in its middle, but the detector's curves can: a few of its
// edges may be judged facet lines of a smooth band (edge_contrast.h) or
// lose the growing's ratio test where the export's fan triangles meet the
// crease, and the curve then has two open ends facing each other.
//
// A gap is a path of at most kMaxGapEdges non-feature edges between two
// open ends (rank 1 in `feature_edges`, weak in angle defect) whose inner
// vertices carry no feature edge, where every edge is about as sharp as
// the curve edges at both ends (face angle within kGapSimilarRatio of each,
// and at least kGapMinDeg), and the path goes on from each curve, and
// between its own edges, turning by at most kGapMaxTurnDeg; no vertex on it
// has more than kMaxGapStarEdges non-feature edges of kGapMinDeg or more (a
// crease's vertex has two; a hub of sharp spokes is no crease). The facet
// lines of a cylinder or fillet end on rims, not at open ends, and noise
// rarely lines up two open ends with a sharp straight path between them.
// Open ends are taken in ascending vertex order, each joined by the path
// of fewest edges (ties: the smaller far end, then the smaller edge ids);
// a vertex ends at most one gap.
//
// `face_normal` is MeshMeasures::face_normal: the face angles are taken
// from the geometry, not from the crease angles that edge contrast may have
// zeroed. Boundary edges are never part of a gap. Returns the edges to add,
// ascending, no repeats. Cost: O(m) for m feature edges plus, per open end, a
// search of paths of up to kMaxGapEdges edges among the sharp edges around
// it; each vertex's star is scanned once (so a hub costs O(valence) once,
// not once per open end near it), and at most kMaxGapStarEdges steps leave
// a vertex.
inline constexpr int kMaxGapEdges = 4;
inline constexpr double kGapSimilarRatio = 1.5;
inline constexpr double kGapMinDeg = 20.0;
inline constexpr double kGapMaxTurnDeg = 45.0;
inline constexpr size_t kMaxGapStarEdges = 16;
std::vector<int> CreaseGapEdges(const TriMesh& mesh,
                                const std::vector<OpenMesh::Vec3d>& face_normal,
                                const std::vector<int>& feature_edges,
                                AngleDefectStrength& defect_strength);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CREASE_GAPS_H_
