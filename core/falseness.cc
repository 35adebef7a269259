#include "core/falseness.h"

namespace ridgeline {

bool IsShortFalse(const Subcurve& s, const std::vector<uint8_t>& known,
                  AngleDefectStrength& defect_strength,
                  int short_length_edges) {
  if (s.closed) return false;
  const int p = s.vertices.front();
  const int q = s.vertices.back();
  if (known[p] && known[q]) return false;
  const int64_t weak_ends = (defect_strength.IsStrong(p) ? 0 : 1) +
                            (defect_strength.IsStrong(q) ? 0 : 1);
  return static_cast<int64_t>(s.edges.size()) < weak_ends * short_length_edges;
}

bool IsLongFalse(const TriMesh& mesh, const Subcurve& s,
                 const std::vector<uint8_t>& known,
                 AngleDefectStrength& defect_strength) {
  if (!s.closed) {
    for (int end : {s.vertices.front(), s.vertices.back()}) {
      if (known[end] || defect_strength.IsStrong(end)) return false;
    }
  }
  for (int v : s.vertices) {
    if (known[v]) continue;
    bool near_known = false;
    for (auto u : mesh.vv_range(TriMesh::VertexHandle(v))) {
      if (known[u.idx()]) {
        near_known = true;
        break;
      }
    }
    if (!near_known) return false;
  }
  return true;
}

}  // namespace ridgeline
