#ifndef RIDGELINE_CORE_GEOMETRIC_ORDER_H_
#define RIDGELINE_CORE_GEOMETRIC_ORDER_H_

#include <array>
#include <tuple>

#include "core/tri_mesh.h"

namespace ridgeline {

// Ties between equally strong edges broken by geometry, not by index, so
// that the vertex and face order of the input decides nothing (a seed's
// turn, a continuation's pick): the longer edge first, then the one whose
// midpoint comes first by x, y, z (intake's coordinates, which are the
// input's minus its bounding box's centre: the same in any order), then
// the smaller index (copies of one input edge where a non-manifold edge
// was split lie in the same place). Length first because a rotation keeps
// it to the last bits while it reorders the coordinates. O(1).
bool EdgeBeforeByGeometry(const TriMesh& mesh, int a, int b);

// EdgeBeforeByGeometry's order as a key: Of(mesh, a) < Of(mesh, b) exactly
// when EdgeBeforeByGeometry(mesh, a, b), which is defined by it. A sort of
// many edges makes each edge's key once instead of reading both edges' ends
// at every comparison.
struct EdgeGeometryKey {
  double length2 = 0;           // Squared length.
  std::array<double, 3> mid{};  // The sum of the two ends.
  int edge = -1;

  static EdgeGeometryKey Of(const TriMesh& mesh, int e);
  bool operator<(const EdgeGeometryKey& o) const {
    if (length2 != o.length2) return length2 > o.length2;
    return std::tie(mid[0], mid[1], mid[2], edge) <
           std::tie(o.mid[0], o.mid[1], o.mid[2], o.edge);
  }
};

// The same for vertices, by what a rotation keeps: fewer edges first, then
// the longer longest edge, the shorter shortest edge, then position by x,
// y, z, then index. O(the smaller valence) unless the valences are equal.
bool VertexBeforeByGeometry(const TriMesh& mesh, int a, int b);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_GEOMETRIC_ORDER_H_
