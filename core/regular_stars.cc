#include "core/regular_stars.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/bounded_valence.h"
#include "core/star_fit.h"

namespace ridgeline {
namespace {

struct Folds {
  double fold[kStarFitMaxValence];
  int edge[kStarFitMaxValence];
  int count = 0;
};

// The bent edges at `v` and their face angles, sorted; false past
// kStarFitMaxValence.
bool BentFolds(const TriMesh& mesh, const MeshMeasures& m, int v, Folds& out) {
  const TriMesh::VertexHandle vh(v);
  if (ValenceAbove(mesh, vh, kStarFitMaxValence)) return false;
  constexpr double kFlat = DegToRad(kRegularFlatDeg);
  out.count = 0;
  for (auto h : mesh.voh_range(vh)) {
    const int e = mesh.edge_handle(h).idx();
    if (m.face_angle[e] < kFlat) continue;
    out.edge[out.count++] = e;
  }
  std::sort(out.edge, out.edge + out.count,
            [&](int a, int b) { return m.face_angle[a] < m.face_angle[b]; });
  for (int i = 0; i < out.count; ++i) out.fold[i] = m.face_angle[out.edge[i]];
  return true;
}

bool Same(const Folds& a, const Folds& b) {
  constexpr double kTol = DegToRad(kRegularStarTolDeg);
  if (a.count != b.count) return false;
  for (int i = 0; i < a.count; ++i) {
    if (std::fabs(a.fold[i] - b.fold[i]) > kTol) return false;
  }
  return true;
}

// The folds signed by EdgeConvexity, sorted. Asked only once the face
// angles match: on noise almost never, so the convexities are not worked
// out for every neighbour.
Folds Signed(const TriMesh& mesh, const MeshMeasures& m, const Folds& f) {
  Folds out = f;
  for (int i = 0; i < f.count; ++i) {
    if (EdgeConvexity(mesh, m, f.edge[i]) < 0) out.fold[i] = -f.fold[i];
  }
  std::sort(out.fold, out.fold + out.count);
  return out;
}

}  // namespace

bool IsRegularStar(const TriMesh& mesh, const MeshMeasures& measures,
                   const StraightLines& lines, int vertex) {
  Folds own, other, own_signed;
  if (!BentFolds(mesh, measures, vertex, own) || own.count == 0) return false;
  bool signed_known = false;
  int matches = 0;
  for (auto h : mesh.voh_range(TriMesh::VertexHandle(vertex))) {
    const int w = lines.NeighbourAcross(mesh, h);
    if (w == vertex || lines.line_point[w]) continue;
    if (!BentFolds(mesh, measures, w, other)) continue;
    if (!Same(own, other)) continue;
    if (!signed_known) {
      own_signed = Signed(mesh, measures, own);
      signed_known = true;
    }
    if (!Same(own_signed, Signed(mesh, measures, other))) continue;
    if (++matches >= kRegularStarMatches) return true;
  }
  return false;
}

}  // namespace ridgeline
