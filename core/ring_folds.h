#ifndef RIDGELINE_CORE_RING_FOLDS_H_
#define RIDGELINE_CORE_RING_FOLDS_H_

#include <cstdint>
#include <vector>

#include "core/measures.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Ring folds (docs/DETECTOR.md, "Ring folds"; DetectOptions::Rules::
// ring_folds): a shallow noisy crease read over two rings of faces.
//
// On noisy ground a crease's own edges can read far below its fold: noise
// that sinks a whole row of a chamfer's crease vertices spreads 18 degrees
// over three parallel lines (about 3 + 10 + 5), so neither the face angle
// nor its line average reaches the noisy crisp floor (kNoisyCrispMinDeg).
// The area-weighted normals of the faces within two rings on either side
// still meet at the fold. Read so, a coarse round's facets, a fillet next
// to a plane and a clean unstructured mesh's soft folds look alike; so an
// edge's crease angle is raised to its ring fold only where
//  - the line average is kRingFoldLowDeg or more (the 5% flat noise's p99
//    is about 9) and the ring fold kRingFoldMinDeg or more, bending the
//    line's way;
//  - one side is flat beyond the crease: its faces one ring out and three
//    rings out, and those 1-2 and 2-4 edge lengths across, each meet within
//    kRingFoldFlatDeg (a round keeps bending);
//  - the ground really is noisy on both sides: the lower-quartile star-fit
//    residual (core/star_fit.h) of each side's vertices two and three rings
//    out is kRingFoldMinResidual or more. A mesher puts every vertex on the
//    surface (a plane, cylinder or cone fits to float precision), noise
//    moves it off (5% noise reads 0.03-0.05): the clean graded and Delaunay
//    exports that local noise reads noisy, whose fillets fold like this,
//    read 0-0.01 on their flat side;
//  - the raised edge runs on: one of its straight continuations (within
//    kRingFoldRunTurnDeg) is raised too, or crisp already.
inline constexpr double kRingFoldLowDeg = 8.0;
inline constexpr double kRingFoldMinDeg = 14.0;
inline constexpr double kRingFoldFlatDeg = 5.0;
inline constexpr double kRingFoldMinResidual = 0.02;
inline constexpr double kRingFoldRunTurnDeg = 20.0;
// A piece of raised or crisp edges, half of them raised, is short-false
// below this many edges instead of DetectOptions::short_length_edges: a
// raised side's ends are weak (the noise that sank it reaches its corners).
inline constexpr int kRingFoldShortEdges = 3;

// What one edge reads (radians; residual in mean edge lengths).
struct RingFoldReading {
  double fold = 0;      // Signed, convex positive; 0: none read.
  double flat = 1e9;    // The flatter side's bend beyond the crease.
  double residual = 0;  // The less noisy side's lower-quartile star fit.
};

// Reads edge `e`, stopping (fold 0) at a boundary or a vertex of more than
// kLineMaxValence edges within the rings. Faces turned by upper_rad or more
// from the edge's own face on their side (past a sharp crease) are left out.
// `full` false stops after the fold (flat and residual unread).
RingFoldReading ReadRingFold(const TriMesh& mesh, const MeshMeasures& measures,
                             double upper_rad, int e, bool full = true);

// Raises `crease` (the line averages, by edge index) to the ring fold on
// the `noisy` edges below upper_rad that pass the tests above; `convexity`
// is the line's sign (LineAverage::convexity). Returns the raised edges as
// flags by edge index, empty when none is. Cost: the fold over two rings
// for each noisy edge whose line average lies in [kRingFoldLowDeg,
// kNoisyCrispMinDeg), four rings and a few star fits for those that fold.
std::vector<uint8_t> RaiseByRingFolds(const TriMesh& mesh,
                                      const MeshMeasures& measures,
                                      double upper_rad,
                                      const std::vector<uint8_t>& noisy,
                                      const std::vector<int8_t>& convexity,
                                      std::vector<double>& crease);

// Is the piece of `edges` one whose every edge is raised or crisp
// (kNoisyCrispMinDeg), half of them raised?
bool RingFoldedPiece(const std::vector<int>& edges,
                     const std::vector<uint8_t>& raised,
                     const std::vector<double>& crease);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_RING_FOLDS_H_
