#include "core/asserted_features.h"

namespace ridgeline {

AssertedFeatures::AssertedFeatures(const TriMesh& mesh,
                                   const std::vector<bool>& non_manifold_edge)
    : mesh_(mesh),
      non_manifold_edge_(non_manifold_edge),
      known_(mesh.n_vertices(), 0),
      feature_(mesh.n_edges(), 0),
      subcurve_end_(mesh.n_vertices(), 0) {}

bool AssertedFeatures::IsFeatureByDefinition(int edge) const {
  const TriMesh::EdgeHandle e(edge);
  return !mesh_.face_handle(mesh_.halfedge_handle(e, 0)).is_valid() ||
         !mesh_.face_handle(mesh_.halfedge_handle(e, 1)).is_valid() ||
         (!non_manifold_edge_.empty() && non_manifold_edge_[edge]);
}

void AssertedFeatures::AssertEdge(int edge) {
  if (feature_[edge]) return;
  feature_[edge] = 1;
  edges_.push_back(edge);
  const auto h = mesh_.halfedge_handle(TriMesh::EdgeHandle(edge), 0);
  known_[mesh_.from_vertex_handle(h).idx()] = 1;
  known_[mesh_.to_vertex_handle(h).idx()] = 1;
}

void AssertedFeatures::AssertSubcurve(const Subcurve& s) {
  ++asserted_subcurves_;
  for (int e : s.edges) AssertEdge(e);
  if (!s.closed) {
    subcurve_end_[s.vertices.front()] = 1;
    subcurve_end_[s.vertices.back()] = 1;
  }
}

}  // namespace ridgeline
