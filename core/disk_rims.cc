#include "core/disk_rims.h"

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "core/least_turn.h"
#include "core/measures.h"

namespace ridgeline {
namespace {

using HalfedgeHandle = TriMesh::HalfedgeHandle;

// The halfedge leaving h's end that goes on along the rim: a face angle
// within kSimilarRatio of `angle`, turning least from h and by at most
// kRimMaxTurnDeg; invalid if none.
HalfedgeHandle NextOnRim(const TriMesh& mesh,
                         const std::vector<double>& face_angle, double angle,
                         HalfedgeHandle h) {
  return LeastTurningNext(mesh, h, kRimMaxTurnDeg * kRadPerDeg, [&](int g) {
    const double b = face_angle[g];
    return b * kSimilarRatio >= angle && angle * kSimilarRatio >= b;
  });
}

}  // namespace

bool OnOwnRim(const TriMesh& mesh, const std::vector<double>& face_angle, int e,
              const edge_across::Neighbour& far) {
  if (far.edge < 0) return false;
  const auto h0 = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  if (far.width <
      kFarRimAspect * edge_across::StraightLineLength(mesh, face_angle, h0)) {
    return false;
  }
  const double angle = face_angle[e];
  for (HalfedgeHandle h : {h0, mesh.opposite_halfedge_handle(h0)}) {
    for (int step = 0; step < kRimMaxSteps; ++step) {
      h = NextOnRim(mesh, face_angle, angle, h);
      if (!h.is_valid()) break;
      const int g = mesh.edge_handle(h).idx();
      if (g == far.edge) return true;
      if (g == e) return false;  // Round the whole curve: far is not on it.
    }
  }
  return false;
}

}  // namespace ridgeline
