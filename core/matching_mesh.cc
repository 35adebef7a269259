#include "core/matching_mesh.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "core/detect_options.h"
#include "core/feature_topology.h"
#include "core/inscribed_cylinder.h"
#include "core/polyline.h"
#include "core/status_macros.h"
#include "core/topology_to_input.h"

namespace ridgeline {
namespace {

// One key for the unordered input vertex pair {u, v}.
uint64_t PairKey(uint32_t u, uint32_t v) {
  if (u > v) std::swap(u, v);
  return (static_cast<uint64_t>(u) << 32) | v;
}

}  // namespace

MatchingMesh::MatchingMesh(const PreparedMesh& mesh,
                           const DetectionResult& detection, const char* name)
    : arrays_(*mesh.arrays),
      detection_(detection),
      name_(name),
      intake_(*mesh.intake),
      measures_(mesh.measures) {}

absl::StatusOr<std::unique_ptr<MatchingMesh>> MatchingMesh::Create(
    const PreparedMesh& mesh, const DetectionResult& detection,
    const char* name) {
  std::unique_ptr<MatchingMesh> matching(
      new MatchingMesh(mesh, detection, name));
  RIDGELINE_RETURN_IF_ERROR(matching->Prepare());
  return matching;
}

absl::Status MatchingMesh::Prepare() {
  RIDGELINE_RETURN_IF_ERROR(CheckDetectionCounts());
  if (absl::Status s = ValidateDetectOptions(detection_.options); !s.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("detection ", name_, ": ", s.message()));
  }
  thresholds_ = ToDetectorThresholds(detection_.options);
  const TriMesh& mesh = intake_.mesh;
  defect_strength_ = std::make_unique<AngleDefectStrength>(
      mesh, measures_.angle_defect, thresholds_.angle_defect);
  IndexMeshEdges();
  RIDGELINE_RETURN_IF_ERROR(LoadFeatureEdges());
  false_corner_.assign(mesh.n_vertices(), 0);
  if (thresholds_.rules.cylinder_rims) {
    // As detection's topology had them (cylinder_rims): rim points of an
    // inscribed cylinder are no turns.
    RIDGELINE_ASSIGN_OR_RETURN(
        const std::vector<int> inscribed,
        InscribedCylinderEdges(mesh, measures_, measures_.face_angle,
                               thresholds_.face_angle.upper_rad));
    const std::vector<uint8_t> rim = InscribedCylinderPoints(mesh, inscribed);
    for (size_t v = 0; v < rim.size(); ++v) false_corner_[v] = rim[v];
  }
  RebuildTopology();
  return absl::OkStatus();
}

absl::Status MatchingMesh::CheckDetectionCounts() const {
  if (detection_.vertices == static_cast<int64_t>(arrays_.positions.size()) &&
      detection_.faces == static_cast<int64_t>(arrays_.triangles.size())) {
    return absl::OkStatus();
  }
  return absl::InvalidArgumentError(absl::StrCat(
      "detection ", name_, " is of a mesh with ", detection_.vertices,
      " vertices and ", detection_.faces, " faces, mesh ", name_, " has ",
      arrays_.positions.size(), " and ", arrays_.triangles.size()));
}

void MatchingMesh::IndexMeshEdges() {
  const TriMesh& mesh = intake_.mesh;
  const std::vector<uint32_t>& id = intake_.input_vertex;
  local_length_.assign(arrays_.positions.size(), kInfiniteDistance);
  pair_edges_.reserve(mesh.n_edges());
  for (const auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    const uint32_t u = id[mesh.from_vertex_handle(h).idx()];
    const uint32_t v = id[mesh.to_vertex_handle(h).idx()];
    if (u == v) continue;
    pair_edges_.emplace_back(PairKey(u, v), e.idx());
    const double length = Distance(arrays_.positions[u], arrays_.positions[v]);
    if (length > 0) {
      local_length_[u] = std::min(local_length_[u], length);
      local_length_[v] = std::min(local_length_[v], length);
    }
  }
  std::sort(pair_edges_.begin(), pair_edges_.end());
}

absl::Status MatchingMesh::LoadFeatureEdges() {
  feature_.assign(intake_.mesh.n_edges(), 0);
  for (const FeatureEdge& fe : detection_.edges) {
    if (fe.v0 >= arrays_.positions.size() ||
        fe.v1 >= arrays_.positions.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat("detection ", name_, ": feature edge (", fe.v0, ", ",
                       fe.v1, ") names a vertex out of range"));
    }
    const std::vector<int> copies = MeshEdges(fe.v0, fe.v1);
    if (copies.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat("detection ", name_, ": feature edge (", fe.v0, ", ",
                       fe.v1, ") is not an edge of mesh ", name_));
    }
    for (int e : copies) feature_[e] = 1;
  }
  return absl::OkStatus();
}

void MatchingMesh::RebuildTopology() {
  std::vector<int> edges;
  for (size_t e = 0; e < feature_.size(); ++e) {
    if (feature_[e]) edges.push_back(static_cast<int>(e));
  }
  const FeatureTopology topology = BuildFeatureTopology(
      intake_.mesh, edges, measures_.angle_defect, *defect_strength_,
      thresholds_.angle_defect, thresholds_.edge_angle, {},
      thresholds_.rules.topology_rules, false_corner_);
  TopologyToInput(intake_, topology, corners_, curves_);
}

void MatchingMesh::MarkFalseCorners(const std::vector<uint32_t>& vertices) {
  std::vector<uint8_t> flag(arrays_.positions.size(), 0);
  for (uint32_t v : vertices) flag[v] = 1;
  const std::vector<uint32_t>& id = intake_.input_vertex;
  for (size_t v = 0; v < id.size(); ++v) {
    if (flag[id[v]]) false_corner_[v] = 1;
  }
}

int64_t MatchingMesh::RemoveCurve(const FeatureCurve& curve) {
  int64_t removed = 0;
  ForEachChainEdge(curve, [&](uint32_t u, uint32_t v) {
    for (int e : MeshEdges(u, v)) {
      removed += feature_[e];
      feature_[e] = 0;
    }
  });
  return removed;
}

double MatchingMesh::FaceAngle(uint32_t u, uint32_t v) const {
  double angle = 0;
  for (int e : MeshEdges(u, v)) {
    if (feature_[e]) angle = std::max(angle, measures_.face_angle[e]);
  }
  return angle;
}

std::vector<int> MatchingMesh::MeshEdges(uint32_t u, uint32_t v) const {
  const uint64_t key = PairKey(u, v);
  auto it = std::lower_bound(pair_edges_.begin(), pair_edges_.end(),
                             std::make_pair(key, -1));
  std::vector<int> out;
  for (; it != pair_edges_.end() && it->first == key; ++it) {
    out.push_back(it->second);
  }
  return out;
}

}  // namespace ridgeline
