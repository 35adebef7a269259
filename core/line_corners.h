#ifndef RIDGELINE_CORE_LINE_CORNERS_H_
#define RIDGELINE_CORE_LINE_CORNERS_H_

#include <cstdint>
#include <vector>

#include "core/tri_mesh.h"

namespace ridgeline {

// Lines of edges ended at both ends by corners, for line averaging
// (DetectOptions::Rules::corner_lines; line_smoothing.h; docs/DETECTOR.md,
// "Line averaging").
//
// Why. A line average divides by the full window of 2 * kLineSteps + 1
// edges, what the walk found or not: that damps noise. But a chamfer
// ring's mitre is a line of two edges between two corners (the top's
// corner and the box's), and its window held the two mitre edges and
// nothing or flat edges beyond the corners: 2/5 of its 25-33 degrees,
// 8-13, below the noisy crisp floor. With the mitres missing, each side's
// curve ended in open ends by the corners and was dropped or left a gap:
// at 2% noise the 18-degree ring lost 266 of its 320 edges over the eight
// seeds, at 1% 34 (the sides themselves read 15-20 degrees there).
//
// A walk arriving at vertex v along one edge, to go on along `next` (or
// nowhere), is at a corner when kLineCornerCreases other edges there
// (neither of the two) have a face angle of kLineCornerMinDeg (the noisy
// crisp floor) or more, boundaries included, and end at v: no other such
// edge goes on from them straight through v (within kLineStraightMaxDeg).
// So at least three creases meet at v, and not two lines cross: the grid
// of a coarse cone's facet lines and rings (tapered_spindle_coarse, whose
// rings fold by 34 degrees) crosses at every vertex, and its ring edges,
// each between two such crossings, were kept as a line of their own. When both
// ends of an edge's line are such corners within kLineSteps, the line has two
// edges or more and every one of them bends the same way by kLineRoundMinDeg or
// more, the edge takes the mean of that line alone. Noise at 5% bends hardly
// any edge so far (flat edges' 99th percentile about 19 degrees), let alone a
// line of them between two vertices where two more edges each pass 14. With one
// such edge needed at a corner instead of two, or 14 degrees instead of 20
// along the line, the 5% fixtures lost: shallow chamfers by the dozen and false
// edges on noisy cylinders (each of those made more flat edges read high, and
// with them the noise level that the crisp floor scales with).
//
// Tried and not kept: ending a window's side at a corner and walking the
// other side on by the steps it lacked (so the last edge of a side is
// averaged with its own line only): at 1-2% noise it recovered nothing
// (the sides' last edges were not what was lost) and at 4-5% added false
// edges on noisy cones, cylinders and spheres.
//
// Only on noisy ground. A clean mesh is averaged where local_noise reads it
// noisy, and coarse exports are (tapered_spindle_coarse, whose facet rings
// fold by 34 degrees inside a smooth cone, and thin_chamfer_cover_gmsh): a
// line between two corners there kept its own fold and was a false crease.
// What noise has and a coarse facet grid has not is small bends both ways:
// over a vertex's two-ring, the edges from kAmplitudeFlatDeg up to below
// kLineCornerMinDeg (so no crease of its own) bend concave and convex by
// like amounts, while a coarse curved face bends them mostly one way and a
// planar one leaves them flat. So every vertex of such a line, its corners
// included, needs a bend balance (the lesser of the summed convex and
// concave angles over their sum) of kCornerNoiseMinBalance or more. On the
// 18-degree chamfered box under 1%, 2% and 5% noise 96% of vertices read
// 0.25 or more; on tapered_spindle_coarse 29%, on thin_chamfer_cover_gmsh
// 17%, most of them 0. Asking it of the corners alone was not enough: the
// spindle's false ring (two-edge lines on the taper's end) has corners of
// 0.27-0.45, where the cone's facet lines meet the end face, but the
// vertex between each two of them reads 0.20-0.22.
inline constexpr double kLineCornerMinDeg = 14.0;
inline constexpr int kLineCornerCreases = 2;
inline constexpr double kCornerNoiseMinBalance = 0.25;

// The vertices a walk may stop at, for one mesh and its face angles.
// Cost: O(edges) once, and with signed angles a sort of the two-ring's
// edges for each vertex of an edge bent by kLineRoundMinDeg; StopsAt and
// OnNoise are O(1). `mesh` and `face_angle` must outlive it.
class LineCorners {
 public:
  // Off (`on` false): StopsAt is always false. With `signed_angle` (by
  // edge, face angle times convexity) the corners' bend balance is worked
  // out for OnNoise; without it (empty) OnNoise is always true. `at` (by
  // vertex; empty: every vertex) limits the work to the vertices walks
  // may ask about (line_smoothing.cc's WalkVertices); others read false.
  LineCorners(const TriMesh& mesh, const std::vector<double>& face_angle,
              bool on, const std::vector<double>& signed_angle = {},
              const std::vector<uint8_t>& at = {});

  // Does a walk arriving at `vertex` along edge `in`, to go on along edge
  // `next` (-1: no edge goes on), stop there?
  bool StopsAt(int vertex, int in, int next) const;

  // Is `vertex` on noisy ground (a bend balance of kCornerNoiseMinBalance
  // or more, above)? Worked out for the vertices of edges that bend by
  // kLineRoundMinDeg or more; false for the others.
  bool OnNoise(int vertex) const;

 private:
  bool Strong(int edge) const;
  // Is `edge` strong and not continued straight on through `vertex` by
  // another strong edge (a crease that ends or turns there)?
  bool Ends(int vertex, int edge) const;
  // The bend balance over the two-ring of edges of `vertex` (above).
  double BendBalance(int vertex, const std::vector<double>& signed_angle) const;

  const TriMesh& mesh_;
  const std::vector<double>& face_angle_;
  // By vertex: its strong edges that end there (Ends), up to 4.
  std::vector<uint8_t> ending_;
  // By vertex: on noisy ground (OnNoise).
  std::vector<uint8_t> on_noise_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_LINE_CORNERS_H_
