#ifndef RIDGELINE_CORE_STEP_FLOORS_H_
#define RIDGELINE_CORE_STEP_FLOORS_H_

#include <cstdint>
#include <vector>

#include "core/edge_across.h"
#include "core/measures.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// An edge that may be crisp, with what lies across it on each side
// (edge_contrast.h's contenders).
struct StepContender {
  int edge;
  edge_across::Neighbour side[2];
};

// Step floors (docs/DETECTOR.md, "Edge contrast"; DetectOptions::Rules::
// step_floors, with sheet_bends): the floor line of a drafted wall one band
// wide, where the wall leaves a rim that is a sheet bend.
//
// Why. A pocket sunk 1 mm into a forged face with 30-degree walls
// (tests/data/cad_holdout14's con_rod) has each wall one facet band wide
// between two 30-degree lines of opposite bend: the rim (face into wall,
// convex) and the floor line (wall into floor, concave). The rim is a
// sheet bend: beyond it the face is flat up to the part's outline, and
// across the wall the floor line bends back by a like amount. The floor
// line has the rim across the wall, close, and across the floor the
// opposite wall's floor line, alike: crisp's contrast fails on the rim
// (a like fold one band away), the sum rule on the two, and the far floor
// line is no flat up to a crease, so ended lines do not take it either.
//
// What no smooth surface does: a facet line e whose near neighbour n
// bends back by a like amount (within kSimilarRatio; the wall turns the
// normal back, as no facet of a convex or concave surface does), with n a
// sheet bend beyond it (a flat up to a theta_u-strong crease apart from
// n, or flat as far as the search saw), each the other's across
// neighbour, the two apart (SharesVertex: a wall has a width; the real
// crank.off has small triangles of three 39-degree edges at corners, each
// edge bending against the next); and beyond e nothing that explains its
// turning in a wave or a round: no neighbour, a theta_u-strong crease apart
// from e, or a like line bending as e does more than kBandWidthRatio wall
// widths away (a floor, broad against the wall, ending in the opposite wall's
// floor line). A wave's next line bends back again (crank.off's ring); an
// S-shaped blend's facets go on in like lines of about equal width, and
// its convex end has a like facet line beyond it, no flat up to a crease,
// so it is no sheet bend.
// Clean ground only (`noisy` non-null: noisy edges are not asked);
// `convexity` as for EndedLineContender (null: from the geometry). `crisp`
// ascending: those are not asked again. Returns the floor lines found,
// ascending. Cost: one lookup of n's contender per contender with an
// unlike near side.
std::vector<int> StepFloorEdges(const TriMesh& mesh, const MeshMeasures& m,
                                const std::vector<double>& angle,
                                const std::vector<int8_t>* convexity,
                                const std::vector<uint8_t>* noisy,
                                double upper_rad,
                                const std::vector<StepContender>& contenders,
                                const std::vector<int>& crisp);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_STEP_FLOORS_H_
