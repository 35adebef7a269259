#ifndef RIDGELINE_CORE_ASSERTED_FEATURES_H_
#define RIDGELINE_CORE_ASSERTED_FEATURES_H_

#include <cstdint>
#include <vector>

#include "core/curve_breaking.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// The features asserted so far (the paper's Figure 7, line 10: "assert s_i
// to be feature"), by edge and by vertex: the "known features" that the
// filtration rules judge every later subcurve against (docs/DETECTOR.md,
// "Definitions"). `mesh` and `non_manifold_edge` must outlive it.
class AssertedFeatures {
 public:
  // `non_manifold_edge` is by edge index, or empty for none
  // (IntakeMesh::non_manifold_edge). O(n) to allocate.
  AssertedFeatures(const TriMesh& mesh,
                   const std::vector<bool>& non_manifold_edge);

  // Boundary and non-manifold edges are features by definition: the
  // filtration rules may not drop them, though they still take part in
  // growing and breaking. O(1).
  bool IsFeatureByDefinition(int edge) const;

  // Marks `edge` a feature and its two ends known; a second call is a
  // no-op. O(1).
  void AssertEdge(int edge);

  // Asserts every edge of `s` and, when it is open, marks its ends as
  // subcurve ends (FeatureTopology's breaking needs them). O(length).
  void AssertSubcurve(const Subcurve& s);

  // By vertex: 1 for a vertex on an asserted edge.
  const std::vector<uint8_t>& known() const { return known_; }
  // By edge: 1 for an asserted edge.
  const std::vector<uint8_t>& feature() const { return feature_; }
  // The asserted edges in the order they were asserted.
  const std::vector<int>& edges() const { return edges_; }
  // By vertex: 1 where an asserted open subcurve ends.
  const std::vector<uint8_t>& subcurve_end() const { return subcurve_end_; }
  int64_t asserted_subcurves() const { return asserted_subcurves_; }

 private:
  const TriMesh& mesh_;
  const std::vector<bool>& non_manifold_edge_;
  std::vector<uint8_t> known_;
  std::vector<uint8_t> feature_;
  std::vector<int> edges_;
  std::vector<uint8_t> subcurve_end_;
  int64_t asserted_subcurves_ = 0;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_ASSERTED_FEATURES_H_
