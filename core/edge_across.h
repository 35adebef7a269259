#ifndef RIDGELINE_CORE_EDGE_ACROSS_H_
#define RIDGELINE_CORE_EDGE_ACROSS_H_

#include <vector>

#include "core/tri_mesh.h"

namespace ridgeline {
namespace edge_across {

// What lies across an edge e on one side: the search that edge contrast
// (edge_contrast.h, whose header describes it) judges e by, kept apart from
// the judging. By edge index throughout.

// How far from e's direction a face's other edge may turn and still be
// e's line going on (along_faces): a circle of 15 or more edges turns by at
// most 24 degrees a vertex; a narrow chamfer's diagonals between circles
// of 13 and 14 vertices turn farther (measured: at 40 degrees the coarse
// holdout pulley's diagonals, 32 edges, became crisp).
inline constexpr double kAlongMaxDeg = 25.0;

// The across neighbour found on one side of e.
struct Neighbour {
  int edge = -1;
  double angle = 0;
  // Distance from e's line to the neighbour: the width of the band between
  // them. Without a neighbour, how far the side was seen to stay flat.
  double width = 0;
};

// Has `v` more than kMaxScanValence edges? Counts no further, so that
// asking at every spoke of a hub costs O(1) a spoke, not O(valence).
bool IsHub(const TriMesh& mesh, TriMesh::VertexHandle v);

// The halfedge that arrives where the straight line of `arriving` ends:
// walking on through line points (straight_lines.h, by `face_angle`), at
// most kMaxLineSteps of them. A hub (IsHub) ends the walk unscanned, so that
// the spokes arriving at it cost O(1) each.
TriMesh::HalfedgeHandle LineEndArriving(const TriMesh& mesh,
                                        const std::vector<double>& face_angle,
                                        TriMesh::HalfedgeHandle arriving);

// The distance between the two ends of the straight line through the edge
// of `h` (LineEndArriving both ways, through line points): a 1-to-4 split
// leaves it as it was.
double StraightLineLength(const TriMesh& mesh,
                          const std::vector<double>& face_angle,
                          TriMesh::HalfedgeHandle h);

// Distance from the line through edge e to the midpoint of edge g.
double LineDistance(const TriMesh& mesh, int e, int g);

// The side of e (face angle `a`, unit direction `dir`) on the face of
// `inside`, a halfedge of e: the stronger of what that face shows and what
// lies beyond the flat band across it, among edges within the across cone
// (cosine `min_cos`) of parallel to e. `angle` is the crease angle judged,
// `face_angle` the true one (for line points); `noisy`: e is on noisy
// ground, where the walk across the band crosses less. With `along_faces`,
// a face whose other edge goes on along e's line past its end (within
// kAlongMaxDeg) shows no neighbour: it lies along e, not across it.
Neighbour Across(const TriMesh& mesh, const std::vector<double>& angle,
                 const std::vector<double>& face_angle,
                 TriMesh::HalfedgeHandle inside, const OpenMesh::Vec3d& dir,
                 double min_cos, double a, bool noisy,
                 bool along_faces = false);

}  // namespace edge_across
}  // namespace ridgeline

#endif  // RIDGELINE_CORE_EDGE_ACROSS_H_
