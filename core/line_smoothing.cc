#include "core/line_smoothing.h"

#include <cmath>

namespace ridgeline {
namespace {

constexpr size_t kCheckEvery = 1 << 14;

// The outgoing halfedge at the to-vertex of `arriving` that continues it
// most nearly straight on, if it turns by at most `max_turn_cos`'s angle;
// invalid otherwise. Ties go to the last in circulation order, which is
// fixed by the mesh (deterministic).
TriMesh::HalfedgeHandle StraightOn(const TriMesh& mesh,
                                   TriMesh::HalfedgeHandle arriving,
                                   double min_cos) {
  const auto v = mesh.to_vertex_handle(arriving);
  const auto back = mesh.opposite_halfedge_handle(arriving);
  const auto& pu = mesh.point(mesh.from_vertex_handle(arriving));
  const auto& pv = mesh.point(v);
  TriMesh::HalfedgeHandle best;
  double best_cos = min_cos;
  for (auto g : mesh.voh_range(v)) {
    if (g == back) continue;
    const double c =
        TurningCosine(pu, pv, mesh.point(mesh.to_vertex_handle(g)));
    if (c >= best_cos) {
      best_cos = c;
      best = g;
    }
  }
  return best;
}

}  // namespace

absl::StatusOr<LineAverage> AverageAlongLines(const TriMesh& mesh,
                                              const MeshMeasures& m,
                                              double upper_rad,
                                              const StopToken* stop) {
  const size_t n = mesh.n_edges();
  LineAverage out;
  out.convexity.resize(n);
  std::vector<double> signed_angle(n);
  for (size_t e = 0; e < n; ++e) {
    out.convexity[e] =
        static_cast<int8_t>(EdgeConvexity(mesh, m, static_cast<int>(e)));
    signed_angle[e] = out.convexity[e] * m.face_angle[e];
  }
  out.crease_angle = m.face_angle;
  const double min_cos = std::cos(kLineStraightMaxDeg * M_PI / 180.0);
  constexpr double kWindow = 2 * kLineSteps + 1;
  for (size_t e = 0; e < n; ++e) {
    if (e % kCheckEvery == 0 && stop != nullptr) {
      if (absl::Status s = stop->Check(); !s.ok()) return s;
    }
    if (m.face_angle[e] >= upper_rad) continue;
    const auto h0 = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    double sum = signed_angle[e];
    for (auto h : {h0, mesh.opposite_halfedge_handle(h0)}) {
      for (int k = 0; k < kLineSteps; ++k) {
        h = StraightOn(mesh, h, min_cos);
        if (!h.is_valid()) break;
        const int g = mesh.edge_handle(h).idx();
        if (m.face_angle[g] >= upper_rad) break;
        sum += signed_angle[g];
      }
    }
    const double mean = sum / kWindow;
    out.crease_angle[e] = std::fabs(mean);
    out.convexity[e] = mean > 0 ? 1 : (mean < 0 ? -1 : 0);
    ++out.averaged_edges;
  }
  return out;
}

}  // namespace ridgeline
