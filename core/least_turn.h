#ifndef RIDGELINE_CORE_LEAST_TURN_H_
#define RIDGELINE_CORE_LEAST_TURN_H_

#include "core/measures.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// The halfedge leaving h's end, other than h's own edge, whose edge
// `accept`s and which turns least from h, by at most `max_turn_rad`
// (TurningAngle; of equal turns, the last in the vertex's star); invalid if
// none. The step of a walk along a curve of like edges: a rim (disk_rims.h)
// or a circle (uniform_circles.h).
template <typename Accept>
TriMesh::HalfedgeHandle LeastTurningNext(const TriMesh& mesh,
                                         TriMesh::HalfedgeHandle h,
                                         double max_turn_rad, Accept accept) {
  const auto v = mesh.to_vertex_handle(h);
  const auto from = mesh.point(mesh.from_vertex_handle(h));
  const int came = mesh.edge_handle(h).idx();
  TriMesh::HalfedgeHandle best;
  double best_turn = max_turn_rad;
  for (auto out : mesh.voh_range(v)) {
    const int g = mesh.edge_handle(out).idx();
    if (g == came || !accept(g)) continue;
    const double turn = TurningAngle(from, mesh.point(v),
                                     mesh.point(mesh.to_vertex_handle(out)));
    if (turn <= best_turn) best = out, best_turn = turn;
  }
  return best;
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_LEAST_TURN_H_
