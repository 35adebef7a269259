#include "core/vertex_strength.h"

#include <cmath>

#include "core/bounded_valence.h"
#include "core/measures.h"
#include "core/straight_lines.h"

namespace ridgeline {
AngleDefectStrength::AngleDefectStrength(const TriMesh& mesh,
                                         const std::vector<double>& defect,
                                         const UrlThresholds& thresholds,
                                         const std::vector<double>* line_angle)
    : mesh_(mesh),
      defect_(defect),
      thresholds_(thresholds),
      line_angle_(line_angle),
      memo_(defect.size(), -1) {}

bool AngleDefectStrength::IsStrong(int vertex) {
  int8_t& m = memo_[vertex];
  if (m < 0) m = Compute(vertex) ? 1 : 0;
  return m == 1;
}

bool AngleDefectStrength::Compute(int vertex) const {
  const double d = std::fabs(defect_[vertex]);
  if (d >= thresholds_.upper_rad) return true;
  if (d < thresholds_.lower_rad) return false;
  for (auto h : mesh_.voh_range(TriMesh::VertexHandle(vertex))) {
    const int u = mesh_.to_vertex_handle(h).idx();
    if (d < thresholds_.ratio * std::fabs(defect_[u])) return false;
    if (line_angle_ != nullptr && d < thresholds_.ratio * PastLine(h)) {
      return false;
    }
  }
  return true;
}

// |defect| of the vertex that ends the line through to_vertex(h) when that
// is a line point along h's edge, else 0 (nothing more to compare).
double AngleDefectStrength::PastLine(TriMesh::HalfedgeHandle h) const {
  const int from = mesh_.from_vertex_handle(h).idx();
  const int u = mesh_.to_vertex_handle(h).idx();
  if (ValenceAbove(mesh_, TriMesh::VertexHandle(u), kLinePointMaxValence)) {
    return 0;
  }
  const int e = mesh_.edge_handle(h).idx();
  const std::array<int, 2> line = LineEdgesAt(mesh_, *line_angle_, u);
  if (line[0] != e && line[1] != e) return 0;
  const int end = AlongLine(mesh_, *line_angle_, from, e);
  return end == u || end == from ? 0 : std::fabs(defect_[end]);
}

std::vector<double> ChainEdgeAngles(const TriMesh& mesh,
                                    const std::vector<int>& vertices,
                                    bool closed) {
  const size_t n = vertices.size();
  std::vector<double> angles(n, M_PI);
  if (n < 3 && !closed) return angles;
  for (size_t i = 0; i < n; ++i) {
    if (!closed && (i == 0 || i + 1 == n)) continue;
    const int prev = vertices[(i + n - 1) % n];
    const int next = vertices[(i + 1) % n];
    angles[i] = TurningAngle(mesh.point(TriMesh::VertexHandle(prev)),
                             mesh.point(TriMesh::VertexHandle(vertices[i])),
                             mesh.point(TriMesh::VertexHandle(next)));
  }
  return angles;
}

bool IsStrongInCurve(const std::vector<double>& edge_angles, size_t i,
                     bool closed, const UrlThresholds& thresholds,
                     int neighbourhood) {
  const size_t n = edge_angles.size();
  const double a = edge_angles[i];
  if (a >= thresholds.upper_rad) return true;
  if (a < thresholds.lower_rad) return false;
  if (!closed && (i == 0 || i + 1 == n)) return true;
  for (int k = 1; k <= neighbourhood; ++k) {
    for (long j : {static_cast<long>(i) - k, static_cast<long>(i) + k}) {
      if (closed) {
        j = ((j % static_cast<long>(n)) + static_cast<long>(n)) %
            static_cast<long>(n);
        if (static_cast<size_t>(j) == i) continue;
      } else if (j < 0 || j >= static_cast<long>(n)) {
        continue;  // Past an end: the end itself (pi) already counted.
      }
      if (a < thresholds.ratio * edge_angles[j]) return false;
    }
  }
  return true;
}

}  // namespace ridgeline
