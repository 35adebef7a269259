#ifndef RIDGELINE_CORE_STRAIGHT_LINES_H_
#define RIDGELINE_CORE_STRAIGHT_LINES_H_

#include <array>
#include <cstdint>
#include <vector>

#include "core/tri_mesh.h"

namespace ridgeline {

// Vertices that are no vertices of the surface's geometry (docs/DETECTOR.md,
// "Local noise"): a *line point* lies inside a straight bend line, with
// exactly two edges that are not flat (face angle kLineFlatRad or more),
// collinear to within kLineStraightRad, and every other edge flat. Its star
// is two planes meeting along a line, so removing it would leave the same
// surface. The midpoints that 1-to-4 subdivision adds on the original
// edges are such points, and so are the inner vertices of a CAD export's
// straight creases between planar fans. A stage that judges a vertex from
// its neighbours looks past line points to the vertices that end their
// line, so that the same surface gives the same neighbourhoods however
// often its edges were split.
inline constexpr double kLineFlatRad = 1e-4;
inline constexpr double kLineStraightRad = 1e-4;

struct StraightLines {
  // By vertex index: 1 for a line point.
  std::vector<uint8_t> line_point;
  // By vertex index, for line points: the two vertices that end the line
  // (no line points; boundary or closed lines never qualify), and the two
  // edges of the line at the point.
  std::vector<std::array<int, 2>> ends;
  std::vector<std::array<int, 2>> line_edges;

  // The neighbour of from_vertex(h) across h, looking past line points: the
  // far end of the line when h's edge runs along one, else to_vertex(h).
  // from_vertex(h) must be no line point. O(1).
  int NeighbourAcross(const TriMesh& mesh, TriMesh::HalfedgeHandle h) const;
};

// `face_angle` is MeshMeasures::face_angle. Cost: O(n) (each line is walked
// once). Deterministic.
StraightLines FindStraightLines(const TriMesh& mesh,
                                const std::vector<double>& face_angle);

// Stages that look past line points take a vertex of more edges for no line
// point without reading its star: LineEdgesAt scans the whole star of a flat
// fan's apex, and asked from each of the apex's neighbours that would cost
// its valence squared.
inline constexpr int kLinePointMaxValence = 256;

// The same, one vertex at a time, for stages that ask about a few: the two
// line edges of `v` when it is a line point by `angle` (by edge index), else
// {-1, -1}. O(valence).
std::array<int, 2> LineEdgesAt(const TriMesh& mesh,
                               const std::vector<double>& angle, int v);

// The vertex reached from `from` along `edge`, walking on through line points
// along their line, at most kMaxLineSteps of them (then the line point
// reached). O(steps * valence).
inline constexpr int kMaxLineSteps = 16;
int AlongLine(const TriMesh& mesh, const std::vector<double>& angle, int from,
              int edge);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_STRAIGHT_LINES_H_
