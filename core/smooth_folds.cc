#include "core/smooth_folds.h"

#include <algorithm>

#include "core/fitted_creases.h"

namespace ridgeline {

namespace {

// Does the line through `edge` end at a corner at end `i` of `fit`: its
// going-on point leaves the edge's plane more steeply than the edge folds
// (`a`), and the going-on edge is no edge of `line` (the line does not go
// on there, as along a ring of facet folds round a turned part)?
bool CorneredEnd(const SidesFit& fit, int i, double a,
                 const std::vector<int>* line) {
  if (!(fit.dip[i] > a)) return false;
  return line == nullptr ||
         std::find(line->begin(), line->end(), fit.on_edge[i]) == line->end();
}

}  // namespace

bool FoldsSmoothly(const TriMesh& mesh, const MeshMeasures& m, int edge,
                   double max_rad, bool cornered,
                   const std::vector<int>* line) {
  const double a = m.face_angle[edge];
  if (!(a > 0) || a >= max_rad) return false;
  const SidesFit fit = FitSides(mesh, m, edge);
  if (cornered && CorneredEnd(fit, 0, a, line) && CorneredEnd(fit, 1, a, line))
    return false;
  return fit.valid && fit.points >= kFoldMinPoints &&
         fit.residual <= kFoldMaxResidual && fit.fold <= kFoldMaxShare * a;
}

bool SmoothFoldAlong(const TriMesh& mesh, const MeshMeasures& m,
                     const std::vector<int>& edges, double max_rad,
                     bool cornered) {
  if (edges.empty()) return false;
  size_t smooth = 0;
  for (int e : edges) {
    smooth += FoldsSmoothly(mesh, m, e, max_rad, cornered, &edges);
  }
  return smooth >= kFoldCurveShare * edges.size();
}

}  // namespace ridgeline
