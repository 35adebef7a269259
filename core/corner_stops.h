#ifndef RIDGELINE_CORE_CORNER_STOPS_H_
#define RIDGELINE_CORE_CORNER_STOPS_H_

#include <vector>

#include "core/tri_mesh.h"

namespace ridgeline {

// Corner stops (docs/DETECTOR.md, "Corner stops"; DetectOptions::Rules::
// corner_stops): a curve that reaches a corner of the part ends there.
//
// The paper grows a curve by the url-strongest edge at its end, and its
// r-theta test weighs each candidate by |cos| of its turn: at a corner
// where the curve's crease meets two others at right angles, those creases
// weigh nothing, and a facet line of the smooth face beyond the corner,
// straight on, is r-theta strong at a few degrees. A coarse slotted nut
// (FreeCAD's dialog mesher, 0.1 mm / 30 degrees) so grows each slot's
// 77-100 degree wall line past the slot floor's corner into the bore's or
// the outer cylinder's 6-9 degree facet line, down to the bottom rim's
// chamfer line: a false line between two known features, which the
// filtration keeps. A crease of the part ends at a corner where it meets
// other creases; what goes on beyond lies between other faces and is a
// crease on its own evidence (a seed, crisp or theta_u-strong, which grows
// by itself), not on the sharp line's.
//
// At vertex v, reached along `arriving` (its to-vertex is v), the step to
// `leaving` (an outgoing halfedge of v) is refused when the arriving edge
// is theta_u-strong (`crease[e]` >= `upper_rad`), `leaving`'s edge is not,
// and another edge of v (neither of the two) is theta_u-strong: v is a
// corner of at least three creases and the step is none of them. `crease`
// is the crease angle growing reads (MeshMeasures::face_angle after the
// edge judgement). O(valence of v).
bool StopsAtCorner(const TriMesh& mesh, const std::vector<double>& crease,
                   double upper_rad, TriMesh::HalfedgeHandle arriving,
                   TriMesh::HalfedgeHandle leaving);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CORNER_STOPS_H_
