#ifndef RIDGELINE_CORE_PROFILE_POINTS_H_
#define RIDGELINE_CORE_PROFILE_POINTS_H_

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/bounded_valence.h"
#include "core/profile_circles.h"
#include "core/straight_lines.h"
#include "core/tri_mesh.h"

namespace ridgeline {
namespace profile {

// The points of a profile walk (profile_circles.h): the vertices it asks
// about and the vertices it looks past (a 1-to-4 split's midpoints), shared
// by closed profile circles and open profile arcs. The circle through three
// of them is core/space_circle.h's.

using Vec3 = OpenMesh::Vec3d;

// The side test (SideProfiles::Fan) rejects a loop vertex whose fan on
// either side spans more than 64 faces, so a loop through a vertex of more
// than 130 edges always fails it. The walk stops at such a hub before
// scanning its star: otherwise every spoke's walk would scan the whole star,
// a cost quadratic in the hub's valence.
inline constexpr int kWalkMaxValence = 130;

// What the walk and the side test ask of a vertex, each asked once
// (LineEdgesAt, its valence above kWalkMaxValence, boundary, every edge
// flat): on noisy ground nearly every edge starts a walk, and each walk and
// each side test looks past the far ends of a star's edges (Beyond), so
// the same vertices would be asked again and again. Sized at the first
// question: a mesh the rule asks nothing of pays nothing.
class VertexLines {
 public:
  VertexLines(const TriMesh& mesh, const std::vector<double>& face_angle)
      : mesh_(mesh), face_angle_(face_angle) {}

  // LineEdgesAt(v).
  const std::array<int, 2>& Line(int v) { return At(v).line; }
  // ValenceAbove(v, kWalkMaxValence).
  bool Hub(int v) { return At(v).flags & kHub; }
  bool Boundary(int v) { return At(v).flags & kBoundary; }
  // Every edge at v under kLineFlatRad (asked only when wanted).
  bool Flat(int v) {
    Vertex& x = At(v);
    if (!(x.flags & kFlatAsked)) {
      x.flags |= kFlatAsked;
      bool flat = true;
      for (auto out : mesh_.voh_range(TriMesh::VertexHandle(v))) {
        if (face_angle_[mesh_.edge_handle(out).idx()] >= kLineFlatRad) {
          flat = false;
          break;
        }
      }
      if (flat) x.flags |= kFlat;
    }
    return x.flags & kFlat;
  }

 private:
  static constexpr uint8_t kAsked = 1, kHub = 2, kBoundary = 4, kFlatAsked = 8,
                           kFlat = 16;
  struct Vertex {
    std::array<int, 2> line = {-1, -1};
    uint8_t flags = 0;
  };

  Vertex& At(int v) {
    if (vertex_.empty()) vertex_.resize(mesh_.n_vertices());
    Vertex& x = vertex_[v];
    if (x.flags & kAsked) return x;
    const TriMesh::VertexHandle vh(v);
    x.flags = kAsked;
    if (mesh_.is_boundary(vh)) x.flags |= kBoundary;
    if (ValenceAbove(mesh_, vh, kWalkMaxValence)) x.flags |= kHub;
    x.line = LineEdgesAt(mesh_, face_angle_, v);
    return x;
  }

  const TriMesh& mesh_;
  const std::vector<double>& face_angle_;
  std::vector<Vertex> vertex_;
};

// The edge straight on from `edge` (arriving at `at` from `from`) through a
// vertex that is none of the surface's: a line point (straight_lines.h)
// along its line, or a flat point, every edge flat (under kLineFlatRad),
// with an edge straight on (within kLineStraightRad). A 1-to-4 split adds
// such midpoints on every edge: line points on the folded ones, flat points
// on the flat ones (a cylinder strip's diagonal). -1 if none; a hub or a
// boundary vertex is none (unasked).
int StraightOn(const TriMesh& mesh, VertexLines& lines, int from, int at,
               int edge);

// The vertex reached from `from` along `edge`, on straight through the
// vertices that are none of the surface's (StraightOn), at most
// kMaxLineSteps of them, so that a split mesh shows the walk and the side
// test the vertices the unsplit one does.
int Beyond(const TriMesh& mesh, VertexLines& lines, int from, int edge);

// Is v a line point whose line runs along edge e? A hub is none (unasked).
inline bool OnLineAt(VertexLines& lines, TriMesh::VertexHandle v, int e) {
  if (lines.Hub(v.idx())) return false;
  const std::array<int, 2>& line = lines.Line(v.idx());
  return line[0] == e || line[1] == e;
}

// The signed angle from 2-vector a to b, in (-pi, pi].
inline double SignedAngle(const std::array<double, 2>& a,
                          const std::array<double, 2>& b) {
  return std::atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]);
}

}  // namespace profile
}  // namespace ridgeline

#endif  // RIDGELINE_CORE_PROFILE_POINTS_H_
