#ifndef RIDGELINE_CORE_STAGGERED_RUNS_H_
#define RIDGELINE_CORE_STAGGERED_RUNS_H_

#include <vector>

#include "core/tri_mesh.h"

namespace ridgeline {

// Staggered runs (docs/DETECTOR.md, "Edge contrast"; DetectOptions::Rules::
// staggered_runs). Smooth-turning (edge_contrast.h) reads an edge as a
// run's middle when a similar parallel edge lies across each of its faces.
// A coarse cylinder's facet lines, the one smooth surface that folds
// steeper than kOpenRunMaxDeg (a pin in six facets), lie side by side: each
// pair bounds a facet strip that spans both along their length. The
// diagonals of a narrow chamfer band meshed between two circles of unlike
// vertex counts (a 0.8 mm chamfer with 13 and 14 vertices, whose diagonals
// fold 44-61 degrees) are staggered: each diagonal's similar neighbour in
// the band lies beyond one end of it, along the circle. Such middles make
// no run: the rim beside them (71 degrees, where a belt groove meets the
// rim's top) is no run's end to flatten. They stay flat themselves: they
// are no edges of the part, only folds of a band too narrow for its two
// circles' vertices (a threshold keeps them as features). So a steep
// middle's neighbours are run ends only when both of its similar
// neighbours lie beside it: the straight lines (through line points,
// straight_lines.h, so that a 1-to-4 split changes nothing) of e and of g,
// projected on e's line, overlap by at least kBesideMinFraction of the
// shorter projection. On clean ground only (edge_contrast.cc,
// MarkStaggeredMiddles): noise's edges are staggered by chance.
inline constexpr double kBesideMinFraction = 0.5;

// The overlap fraction above of edges `e` and `g` (edge indices;
// `face_angle` is MeshMeasures::face_angle, which decides line points): 0
// for disjoint projections, 1 when one lies within the other. O(line
// length in edges).
double BesideFraction(const TriMesh& mesh,
                      const std::vector<double>& face_angle, int e, int g);

// Does `g` lie beside `e` (BesideFraction at least kBesideMinFraction)?
bool LiesBeside(const TriMesh& mesh, const std::vector<double>& face_angle,
                int e, int g);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_STAGGERED_RUNS_H_
