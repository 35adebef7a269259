#include "core/smooth_folds.h"

#include "core/fitted_creases.h"

namespace ridgeline {

bool FoldsSmoothly(const TriMesh& mesh, const MeshMeasures& m, int edge,
                   double max_rad, bool cornered) {
  const double a = m.face_angle[edge];
  if (!(a > 0) || a >= max_rad) return false;
  const SidesFit fit = FitSides(mesh, m, edge);
  if (cornered && fit.end_dip > a) return false;
  return fit.valid && fit.points >= kFoldMinPoints &&
         fit.residual <= kFoldMaxResidual && fit.fold <= kFoldMaxShare * a;
}

bool SmoothFoldAlong(const TriMesh& mesh, const MeshMeasures& m,
                     const std::vector<int>& edges, double max_rad,
                     bool cornered) {
  if (edges.empty()) return false;
  size_t smooth = 0;
  for (int e : edges) smooth += FoldsSmoothly(mesh, m, e, max_rad, cornered);
  return smooth >= kFoldCurveShare * edges.size();
}

}  // namespace ridgeline
