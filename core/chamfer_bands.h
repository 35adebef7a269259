#ifndef RIDGELINE_CORE_CHAMFER_BANDS_H_
#define RIDGELINE_CORE_CHAMFER_BANDS_H_

#include <cstdint>
#include <vector>

#include "core/edge_across.h"
#include "core/measures.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Chamfer bands (docs/DETECTOR.md, "Edge contrast"; DetectOptions::Rules::
// chamfer_bands, with ended_lines): the two lines of a chamfer one facet
// wide between a face of the part and a curved surface that turns the
// other way.
//
// Why. Ended lines (crease_lines.h) take a chamfer's line when it lies
// beside a flat up to a sharp crease and its other side folds less than it:
// the other side is then the curved surface's first facet line, a like
// fold that explains part of the line's turning. A chamfer cut as one plane
// band (tests/data/cad_holdout7's saddle block: its r14 cradle chamfered 1
// where it meets the top) has its two lines as each other's across
// neighbour, alike and bending the same way (29 and 19 degrees, 1.75
// apart), so each explains the other by the sum and fold rules, and neither
// is taken; on the loose mesh each is one edge between the end outlines,
// and the rung rule drops the one ended lines did take.
//
// What no smooth surface does is fold one band between two flanks that
// explain none of its turning. Beyond the top line lies the top face, flat
// up to the block's 90-degree outline; beyond the lower line the cradle's
// first facet line folds the other way (a concave trough beside a convex
// chamfer) by a like amount (unlike_sides' reading: a band whose lines bend
// opposite ways turns the normal back, which no facet of a convex or
// concave surface does). A coarse round's facet line has a like facet line
// beyond its neighbour too (a run), or a tangent plane whose far side is no
// sharp crease; a round cut into one facet between such flanks is a
// chamfer to every local test, and is read as one, as smooth-turning
// reads it.
//
// So an edge e (face angle `a`) with across neighbours `side` lies on a
// chamfer band when, for one side k:
// - side k is a flank that explains none of e's turning: a theta_u-strong
//   crease apart from e (SharesVertex) whose straight line is at least
//   kChamferFlankLength of e's (the crease runs beside e: the saddle's
//   holes drilled through the cradle put 78-degree rims across its concave
//   facet lines, which with the cradle's next line looked like a band), or
//   a bend the other way, any amount (a graded cradle's facet lines fold
//   7-18 degrees beside a 21-degree chamfer line);
// - across the other side lies n, alike (the same bend, within
//   kSimilarRatio, under theta_u) and a crisp contender itself (at least
//   kCrispMinDeg: both lines of a band are creases; the real idler_riser
//   has a 9-degree facet line 0.04 from a 4.5-degree one whose far side is
//   a crease), with an alike neighbour on one side
//   (the search of edge_across.h by the true face angles, faces along the
//   edge read as along_faces does) and on the other a flank that explains
//   none of n's turning;
// - of the two flanks (beyond e and beyond n), one is a flat up to a
//   crease and the other bends back: the chamfer of a face of the part
//   into a surface turning the other way. Both flats up to creases is also
//   one face cut into three facets between two creases (cad_holdout's
//   gear: each involute flank in three facets 1.73 wide between its root
//   and tip creases, 64 false edges a mesh); both bending back, a wavy
//   surface's facets (crank.off's ring of 0.0006-wide bands).
// Both lines of a band so pass. Clean ground only (crease lines' contenders
// are clean); `convexity` as for EndedLineContender (null: from the
// geometry). Cost: up to two across searches for a contender with a flank.
//
// Bead bands (DetectOptions::Rules::bead_bands; `beads`): both flanks
// bending back pass too when each goes back to quiet ground: beyond the
// line bending back (the band's foot), away from the band, the surface is
// flat as far as the across search sees, or a flat up to a theta_u-strong
// crease apart from the foot. That is a raised or sunk band, a stamped
// bead (tests/data/cad_holdout13's saddle clamp: a top 4.6 wide between
// two 25-degree lines, 25-degree flanks 1.9 wide, and beyond the concave
// feet the strap's face, flat up to its 90-degree outline) or a flat-
// bottomed groove seen from inside. The feet are creases of the part by
// the sheet-bend reading (each side explains none of their turning), and
// the band between them folds where no facet of a smooth surface does: a
// coarse round crown between two fillets has a like facet line beyond
// each fillet's first line, or a tangent plane. A wavy surface's next line
// beyond the foot bends like the foot again (crank.off's ring of
// 0.0006-wide bands), and is not quiet.
inline constexpr double kChamferFlankLength = 0.5;
bool OnChamferBand(const TriMesh& mesh, const MeshMeasures& m,
                   const std::vector<int8_t>* convexity, double upper_rad,
                   int e, double a, const edge_across::Neighbour (&side)[2],
                   bool beads = false);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CHAMFER_BANDS_H_
