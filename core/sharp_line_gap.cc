#include "core/sharp_line_gap.h"

#include <cmath>

#include "core/angles.h"
#include "core/bend_sign.h"
#include "core/line_smoothing.h"
#include "core/measures.h"

namespace ridgeline {
namespace {

const double kGapMinCos = std::cos(DegToRad(kGapMaxTurnDeg));

// An edge at or above `upper_rad` at `at`, other than the one back to
// `from`, with bend `sign`, going on from from -> at by at most
// kGapMaxTurnDeg: its far vertex, or an invalid handle. `unique`: there
// must be no other edge at or above `upper_rad` there.
TriMesh::VertexHandle SharpGoingOn(const TriMesh& mesh,
                                   const std::vector<double>& face_angle,
                                   const std::vector<double>& signed_angle,
                                   double upper_rad, TriMesh::VertexHandle from,
                                   TriMesh::VertexHandle at, int sign,
                                   bool unique) {
  size_t seen = 0;
  int strong = 0;
  TriMesh::VertexHandle found;
  for (auto g : mesh.voh_range(at)) {
    if (++seen > kLineMaxValence) return TriMesh::VertexHandle();
    const auto to = mesh.to_vertex_handle(g);
    if (to == from) continue;
    const int edge = mesh.edge_handle(g).idx();
    if (face_angle[edge] < upper_rad) continue;
    ++strong;
    if (BendSign(signed_angle[edge]) == sign &&
        TurningCosine(mesh.point(from), mesh.point(at), mesh.point(to)) >=
            kGapMinCos) {
      found = to;
    }
  }
  return unique && strong > 1 ? TriMesh::VertexHandle() : found;
}

// Beyond `at`, the crease goes on sharp for two edges: one strong edge
// there (the only one) and another after it.
bool GoesOnSharp(const TriMesh& mesh, const std::vector<double>& face_angle,
                 const std::vector<double>& signed_angle, double upper_rad,
                 TriMesh::VertexHandle from, TriMesh::VertexHandle at,
                 int sign) {
  const auto next = SharpGoingOn(mesh, face_angle, signed_angle, upper_rad,
                                 from, at, sign, /*unique=*/true);
  return next.is_valid() &&
         SharpGoingOn(mesh, face_angle, signed_angle, upper_rad, at, next, sign,
                      /*unique=*/false)
             .is_valid();
}

}  // namespace

bool IsSharpLineGap(const TriMesh& mesh, const std::vector<double>& face_angle,
                    const std::vector<double>& signed_angle, double upper_rad,
                    int e) {
  if (face_angle[e] < DegToRad(kGapMinDeg) || face_angle[e] >= upper_rad) {
    return false;
  }
  const int sign = BendSign(signed_angle[e]);
  if (sign == 0) return false;
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  const auto a = mesh.from_vertex_handle(h);
  const auto b = mesh.to_vertex_handle(h);
  return GoesOnSharp(mesh, face_angle, signed_angle, upper_rad, a, b, sign) &&
         GoesOnSharp(mesh, face_angle, signed_angle, upper_rad, b, a, sign);
}

}  // namespace ridgeline
