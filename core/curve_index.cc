#include "core/curve_index.h"

#include <cmath>
#include <tuple>

#include "core/polyline.h"

namespace ridgeline {

CurveIndex::CurveIndex(const std::vector<Vec3>& positions,
                       const std::vector<FeatureCurve>& curves)
    : positions_(positions) {
  std::vector<Box3> boxes;
  for (size_t c = 0; c < curves.size(); ++c) {
    ForEachChainEdge(curves[c], [&](uint32_t u, uint32_t v) {
      segments_.push_back(Segment{static_cast<int>(c), u, v});
      boxes.push_back(Box3::Segment(positions[u], positions[v]));
    });
    lengths_.push_back(MakePolyline(curves[c], positions).length());
  }
  tree_ = std::make_unique<BoxTree>(std::move(boxes));
}

std::optional<CurveIndex::Nearest> CurveIndex::Find(
    const Vec3& p, double length,
    absl::FunctionRef<bool(int curve)> taken) const {
  const auto hit =
      tree_->Nearest(p, [&](int s) { return DistanceToSegment(p, s); });
  if (!hit) return std::nullopt;
  int best = hit->item;
  auto rank = [&](int s) {
    const int c = segments_[s].curve;
    return std::make_tuple(taken(c), std::fabs(lengths_[c] - length), c);
  };
  tree_->ForEachOverlapping(Box3::Around(p, hit->distance), [&](int s) {
    if (DistanceToSegment(p, s) <= hit->distance && rank(s) < rank(best)) {
      best = s;
    }
  });
  const Segment& g = segments_[best];
  const Vec3& u = positions_[g.u];
  const Vec3& v = positions_[g.v];
  Nearest n;
  n.curve = g.curve;
  n.point = ClosestSegmentPoint(p, u, v);
  n.distance = hit->distance;
  n.edge_length = Distance(u, v);
  return n;
}

double CurveIndex::DistanceToSegment(const Vec3& p, int segment) const {
  const Segment& g = segments_[segment];
  return Distance(p, ClosestSegmentPoint(p, positions_[g.u], positions_[g.v]));
}

}  // namespace ridgeline
