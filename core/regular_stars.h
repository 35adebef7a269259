#ifndef RIDGELINE_CORE_REGULAR_STARS_H_
#define RIDGELINE_CORE_REGULAR_STARS_H_

#include "core/measures.h"
#include "core/straight_lines.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Whether a vertex's star repeats along the surface (docs/DETECTOR.md,
// "Local noise", regular stars; DetectOptions::Rules::regular_stars).
//
// A CAD tessellator cuts a surface of revolution or a swept surface into
// rings of equal chords, so every vertex of a ring has the same star turned
// about the axis: the same folds, to float precision. A coarse round's
// quads cut by diagonals that bend against the surface balance both ways,
// as noise does, and a round that is no quadric over two rings (a torus
// between a plane and a cylinder) misses the star fit (core/star_fit.h) by
// as much as 1% noise does. Noise moves each vertex by its own amount, so
// no two neighbouring stars fold alike. A star is regular when at least
// kRegularStarMatches of its neighbours (past line points, so that a 1-to-4
// split, which keeps every bent edge's fold on its halves and adds flat
// edges, reads as the whole mesh) have its bent folds: the same count of
// edges folding kRegularFlatDeg or more, and, sorted by signed fold
// (EdgeConvexity times the face angle), each within kRegularStarTolDeg of
// its match. Two matches, not one: the suite's noise moves each vertex by
// a fixed fraction of its edges either way, so on an evenly meshed plate a
// neighbour's star is the same when the seven signs of the two stars agree
// (about one neighbour in a hundred); two neighbours so are some 1e-4.
//
// Cost: O(valence^2) per vertex asked, the neighbours' signs worked out
// only for those whose face angles match (local noise asks only where two
// neighbours' fold sums match too); a vertex or neighbour of more than
// kStarFitMaxValence edges (core/star_fit.h) is not regular.
inline constexpr int kRegularStarMatches = 2;
inline constexpr double kRegularStarTolDeg = 0.01;
inline constexpr double kRegularFlatDeg = 0.5;
bool IsRegularStar(const TriMesh& mesh, const MeshMeasures& measures,
                   const StraightLines& lines, int vertex);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_REGULAR_STARS_H_
