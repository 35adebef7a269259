#ifndef RIDGELINE_CORE_STRIP_LINES_H_
#define RIDGELINE_CORE_STRIP_LINES_H_

#include <cstdint>
#include <vector>

#include "core/measures.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Strip lines (docs/DETECTOR.md, "Strip lines"; DetectOptions::Rules::
// strip_lines), which the paper does not have. Edge by edge a shallow crease
// in strong noise lies inside the noise (a 10-degree chamfer in 5% noise:
// its edges' line averages have the flat edges' 99th percentile for median),
// but as a line it does not: the noise of a strip's mean normal falls with
// the square root of its faces, the crease's angle does not. A strip line is
// a chain of noisy edges below theta_u that goes straight on at every inner
// vertex (each edge the other's straightest continuation, turning by at
// most kStripStraightDeg) and is straight as a whole (its length at most
// kStripMaxBow times its ends' distance), of kStripMinEdges edges or more,
// with a face per edge or more on each side, whose two sides
// read, over the whole chain:
// - a fold: the area-weighted mean normals of the faces at the chain's
//   vertices on each side (row 1) meet at kStripMinDeg or more, and at
//   kStripSigmas times the spread those means have by their faces' own
//   scatter (the noise averaged over the same count) or more;
// - steadily: each half of the chain reads the same sign and at least
//   kStripHalfShare of the whole;
// - between flat sides: on each side, the mean normal of the next row of
//   faces out (faces at the row-1 vertices' neighbours, none at the chain)
//   turns from row 1's by at most kStripFlatShare of the fold, and the two
//   turns taken in the fold's sense sum to at most kStripTurnShare of it.
//   Where a side has a third row (faces at the next vertices out, within
//   kStripFarMaxDeg of row 2: not past a sharp crease), its mean must also
//   lie within kStripFlatShare of the fold from row 1's. A noisy
//   cylinder's facet line folds steadily too, but its sides go on turning
//   its way, twice as far by row 3; a flat side's turn is noise, either way.
// Only faces whose centroid lies along the chain (between its ends) count.
inline constexpr double kStripStraightDeg = 15.0;
inline constexpr int kStripMinEdges = 6;
// The chain's length over its ends' distance: at most this.
inline constexpr double kStripMaxBow = 1.015;
inline constexpr double kStripMinDeg = 6.0;
inline constexpr double kStripSigmas = 4.0;
inline constexpr double kStripHalfShare = 0.5;
inline constexpr double kStripFlatShare = 0.4;
inline constexpr double kStripTurnShare = 0.25;
// Row 3's faces more than this from row 2's mean are past a sharp crease.
inline constexpr double kStripFarMaxDeg = 30.0;
// A chain is read only where its edges' signed crease angles (line
// averages) have a mean of this or more: flat noise averages to about 0
// along a line, so most chains on noisy ground cost one walk.
inline constexpr double kStripMeanDeg = 4.0;

struct StripLine {
  std::vector<int> halfedges;  // In walk order, each going on from the last.
  double fold_rad = 0;         // The unsigned fold of the whole chain.
};

// The strip lines of `mesh`. `crease` and `convexity` are the line
// averages (LineAverage), `noisy_edge` LocalNoise's flags, `upper_rad`
// theta_u. Deterministic and independent of the input's order: chains are
// found from each edge's mutual straightest continuations, and listed by
// their least edge index. Cost: O(n * valence) for the continuations of
// noisy edges, then O(faces near the chain) for each chain read.
std::vector<StripLine> FindStripLines(const TriMesh& mesh,
                                      const MeshMeasures& measures,
                                      const std::vector<double>& crease,
                                      const std::vector<int8_t>& convexity,
                                      const std::vector<uint8_t>& noisy_edge,
                                      double upper_rad);

// Strip lines join the pipeline as a ring fold does (core/ring_folds.h):
// each edge's crease angle is raised to its line's fold and flagged in
// `raised` (sized to the mesh if empty), so that a piece of them is
// short-false only below kRingFoldShortEdges; the edges join the crisp
// seeds `crisp` (ascending); and each line joins `arcs`, so a curve along
// it goes on to its ends (core/uniform_circles.h, CircleSteps) however low
// its edges read at the vertices it reaches. Returns the edges added.
int64_t AddStripLines(const TriMesh& mesh, const std::vector<StripLine>& lines,
                      std::vector<double>& crease, std::vector<uint8_t>& raised,
                      std::vector<int>& crisp,
                      std::vector<std::vector<int>>& arcs);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_STRIP_LINES_H_
