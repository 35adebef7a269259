#ifndef RIDGELINE_CORE_CURVE_INDEX_H_
#define RIDGELINE_CORE_CURVE_INDEX_H_

#include <memory>
#include <optional>
#include <vector>

#include "absl/functional/function_ref.h"
#include "core/box_tree.h"
#include "core/detection_result.h"
#include "core/vec3.h"

namespace ridgeline {

// The chain edges of one mesh's feature curves in a BoxTree, for
// nearest-curve queries. Built in O(k log k) for k chain edges; `positions`
// and `curves` must outlive it and stay unchanged. Thread-compatible.
class CurveIndex {
 public:
  CurveIndex(const std::vector<Vec3>& positions,
             const std::vector<FeatureCurve>& curves);

  struct Nearest {
    int curve = -1;          // Index into `curves`.
    Vec3 point{};            // The nearest point on it.
    double distance = 0;     // Euclidean, from the query point.
    double edge_length = 0;  // Of the chain edge holding `point`.
  };
  // The curve nearest to p; nullopt when there are no curves. Exact ties
  // (curves that overlap, as the copies of a split non-manifold edge do) go
  // to a curve `taken` says is free, then to the one whose length is
  // closest to `length`, then to the smaller index. O(log k) expected.
  std::optional<Nearest> Find(const Vec3& p, double length,
                              absl::FunctionRef<bool(int curve)> taken) const;

 private:
  struct Segment {
    int curve;
    uint32_t u, v;
  };
  double DistanceToSegment(const Vec3& p, int segment) const;

  const std::vector<Vec3>& positions_;
  std::vector<Segment> segments_;
  std::vector<double> lengths_;  // By curve.
  std::unique_ptr<BoxTree> tree_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CURVE_INDEX_H_
