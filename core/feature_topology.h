#ifndef RIDGELINE_CORE_FEATURE_TOPOLOGY_H_
#define RIDGELINE_CORE_FEATURE_TOPOLOGY_H_

#include <cstdint>
#include <vector>

#include "core/detection_result.h"
#include "core/tri_mesh.h"
#include "core/url_thresholds.h"
#include "core/vertex_strength.h"

namespace ridgeline {

// A 0-feature at a mesh vertex.
struct MeshCorner {
  int vertex = 0;
  int rank = 0;  // -1 for an open end, else the number of feature edges.
  CornerKind kind = CornerKind::kTip;
};

// A 1-feature as a chain of mesh vertices. A loop lists each vertex once
// (closing edge back() -> front()); a link runs from one corner to another
// (the same corner twice for a loop with a single turn on it).
struct MeshCurve {
  std::vector<int> vertices;
  bool closed = false;
};

struct FeatureTopology {
  std::vector<MeshCorner> corners;  // By vertex index, ascending.
  std::vector<MeshCurve> curves;    // In tracing order (deterministic).
  int64_t merges = 0;  // Subcurve ends joined at a weak rank-2 vertex.
};

// The paper's outputs (docs/DETECTOR.md, "Definitions", "Topology"): ranks from
// the asserted feature edges, curves broken at rank >= 3 and merged at rank-2
// vertices unless the vertex is strong in the merged curve (IsStrongInCurve
// with `edge_angle`, neighbours that end the merged curve counting pi; with
// `adaptive_rules` false, over one neighbour either side and also breaking
// where the vertex is strong in angle defect, as the paper
// reads); then corners by kind: tip (rank 0 and strong in angle defect;
// with `adaptive_rules`, |d| >= theta_u itself, see the source), terminus (rank
// 1, strong), open end (rank 1, weak; rank -1), turn (a rank-2 vertex where the
// curve breaks), junction (rank >= 3).
//
// `feature_edges` are edge indices (any order, no repeats); `subcurve_end`
// (by vertex; may be empty) marks ends of asserted subcurves, to count the
// merges. `angle_defect` is MeshMeasures::angle_defect, scanned for tips.
// `false_corner` (by vertex; may be empty) marks vertices that feature
// matching found to be false 0-features (no partner in the other mesh): a
// rank-2 one is merged whatever its turn, a rank-0 one is no tip. Ranks 1
// and >= 3 end curves whatever it says.
// Cost: O(n) for the tip scan (one compare per vertex) plus O(m) for m
// feature edges.
FeatureTopology BuildFeatureTopology(
    const TriMesh& mesh, const std::vector<int>& feature_edges,
    const std::vector<double>& angle_defect,
    AngleDefectStrength& defect_strength,
    const UrlThresholds& angle_defect_group, const UrlThresholds& edge_angle,
    const std::vector<uint8_t>& subcurve_end, bool adaptive_rules = true,
    const std::vector<uint8_t>& false_corner = {});

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_FEATURE_TOPOLOGY_H_
