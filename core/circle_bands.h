#ifndef RIDGELINE_CORE_CIRCLE_BANDS_H_
#define RIDGELINE_CORE_CIRCLE_BANDS_H_

#include <vector>

#include "core/tri_mesh.h"

namespace ridgeline {

// Circle bands (docs/DETECTOR.md, "Circle bands"; DetectOptions::Rules::
// circle_bands): an edge inside the band of faces between two coaxial
// circles the detector has found as creases is a facet line of that band,
// not a crease.
//
// A coarse export cuts a narrow 45-degree chamfer between two rims into
// one row of long triangles: each quad of the band, a rim chord on either
// side, split by a diagonal from one rim to the other. When the two rims
// are cut into different numbers of chords (13 and 14 on cad_holdout's
// coarse pulley), the diagonals fold 44-61 degrees, as sharp as any
// crease, and once the rims are found (steep profile circles,
// profile_circles.h) they join the two rims as a ladder of short curves
// with a junction at every rung. Every vertex of such a band lies on one
// of the two circles, and two coaxial circles bound one frustum (or a
// cylinder, or an annulus normal to the axis): a face whose three vertices
// lie on them is a facet of that one surface, so an edge between two such
// faces lies inside one face of the part. A B-rep edge across the band (a
// flat, a slot cutting the chamfer) would cut the rims too, and the rims
// would close as no circle.
//
// `loops`: the circles found, each as halfedge indices in walk order
// (UniformCircles', ProfileCircles'); a loop whose vertices do not lie on
// one circle (within kBandOnCircle of its radius; its chords' midpoints
// looked past) is not used. Returns the edges, ascending, whose ends lie
// on two different coaxial circles (normals and axes within
// kBandOnCircle) and whose two faces' third vertices each lie on one of
// the two. Split-invariant: on a 1-to-4 split, a vertex that is the
// midpoint of an edge from one circle to the other counts as on the band
// (valence 6, within kBandOnCircle of the edge's length), so both halves
// of every such edge are taken. Cost: O(loop vertices * valence^2),
// nothing when no circle was found.
std::vector<int> CircleBandEdges(const TriMesh& mesh,
                                 const std::vector<std::vector<int>>& loops);

inline constexpr double kBandOnCircle = 1e-3;

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CIRCLE_BANDS_H_
