#ifndef RIDGELINE_CORE_MATCHING_MESH_H_
#define RIDGELINE_CORE_MATCHING_MESH_H_

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "core/detection_result.h"
#include "core/measures.h"
#include "core/mesh_arrays.h"
#include "core/mesh_intake.h"
#include "core/prepared_mesh.h"
#include "core/url_thresholds.h"
#include "core/vec3.h"
#include "core/vertex_strength.h"

namespace ridgeline {

// One mesh's working state while its features are matched against another
// mesh's: its prepared mesh (the one detection read), the feature edges of
// its detection, and the corners and curves that matching redoes each time
// it finds features false. Everything it hands out is in input vertex ids.
// Not copyable or movable (the corner strength refers into the mesh).
class MatchingMesh {
 public:
  // The first topology of `mesh` from `detection`'s feature edges and
  // parameters. `name` ("a", "b") prefixes error messages. Both references
  // must outlive the result.
  // Errors: InvalidArgument for a detection that is not of this mesh (other
  // vertex or face counts, bad options, a feature edge out of range or not
  // an edge of the mesh). Cost: O(n log n) to index the edges, plus one
  // topology build.
  static absl::StatusOr<std::unique_ptr<MatchingMesh>> Create(
      const PreparedMesh& mesh, const DetectionResult& detection,
      const char* name);

  MatchingMesh(const MatchingMesh&) = delete;
  MatchingMesh& operator=(const MatchingMesh&) = delete;

  // Redoes ranks, breaking and merging over the current feature edges,
  // honouring the 0-features marked false. O(n).
  void RebuildTopology();

  // Marks input vertices as false 0-features (all their mesh copies), for
  // the next RebuildTopology.
  void MarkFalseCorners(const std::vector<uint32_t>& vertices);

  // Drops the feature edges of `curve` (copies of a split edge included),
  // for the next RebuildTopology; returns how many were feature edges.
  int64_t RemoveCurve(const FeatureCurve& curve);

  // The face angle of chain edge u-v (its strongest feature copy), radians;
  // 0 if none of its copies is a feature edge.
  double FaceAngle(uint32_t u, uint32_t v) const;

  // Input positions, by input vertex id.
  const std::vector<Vec3>& positions() const { return arrays_.positions; }
  const std::vector<Corner>& corners() const { return corners_; }
  const std::vector<FeatureCurve>& curves() const { return curves_; }
  // The shortest mesh edge at input vertex v (length units); inf if it has
  // none of positive length.
  double local_length(uint32_t v) const { return local_length_[v]; }

 private:
  MatchingMesh(const PreparedMesh& mesh, const DetectionResult& detection,
               const char* name);

  absl::Status Prepare();
  absl::Status CheckDetectionCounts() const;
  void IndexMeshEdges();
  absl::Status LoadFeatureEdges();
  // The mesh edges between input vertices u and v: one, or several where a
  // non-manifold edge was split; none if u-v is no edge.
  std::vector<int> MeshEdges(uint32_t u, uint32_t v) const;

  const MeshArrays& arrays_;
  const DetectionResult& detection_;
  const char* name_;
  const IntakeMesh& intake_;
  const MeshMeasures& measures_;
  DetectorThresholds thresholds_;
  std::unique_ptr<AngleDefectStrength> defect_strength_;
  // (input vertex pair key, mesh edge), sorted: the way from input ids to
  // mesh edges, copies of a split edge included.
  std::vector<std::pair<uint64_t, int>> pair_edges_;
  std::vector<double> local_length_;   // By input vertex.
  std::vector<uint8_t> feature_;       // By mesh edge.
  std::vector<uint8_t> false_corner_;  // By mesh vertex.
  std::vector<Corner> corners_;
  std::vector<FeatureCurve> curves_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_MATCHING_MESH_H_
