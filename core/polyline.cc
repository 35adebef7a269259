#include "core/polyline.h"

#include <algorithm>

namespace ridgeline {
void Polyline::Append(uint32_t id, const Vec3& point) {
  arc.push_back(points.empty() ? 0
                               : arc.back() + Distance(point, points.back()));
  ids.push_back(id);
  points.push_back(point);
}

Polyline MakePolyline(const FeatureCurve& curve,
                      const std::vector<Vec3>& positions) {
  Polyline line;
  for (uint32_t v : curve.vertices) line.Append(v, positions[v]);
  if (curve.closed && !curve.vertices.empty()) {
    line.Append(curve.vertices.front(), positions[curve.vertices.front()]);
  }
  line.closed = curve.closed;
  return line;
}

PolylineProjection Project(const Polyline& line, const Vec3& p) {
  PolylineProjection best{0, kInfiniteDistance};
  for (size_t k = 0; k + 1 < line.points.size(); ++k) {
    const Vec3& from = line.points[k];
    const Vec3& to = line.points[k + 1];
    const double t = ClosestSegmentParameter(p, from, to);
    const double d = Distance(p, Lerp(from, to, t));
    if (d < best.distance) {
      best.distance = d;
      best.arc_length = line.arc[k] + t * (line.arc[k + 1] - line.arc[k]);
    }
  }
  if (line.points.size() == 1) best.distance = Distance(p, line.points[0]);
  return best;
}

PolylinePoint PointAt(const Polyline& line, double s, const Vec3& from) {
  PolylinePoint out;
  if (line.points.size() < 2) {
    out.edge_from = out.edge_to = line.ids.empty() ? 0 : line.ids[0];
    out.distance = line.points.empty() ? 0 : Distance(from, line.points[0]);
    return out;
  }
  s = std::clamp(s, 0.0, line.length());
  // The segment k holding s: the last whose start is at or before s.
  size_t k =
      std::upper_bound(line.arc.begin(), line.arc.end(), s) - line.arc.begin();
  k = std::clamp<size_t>(k, 1, line.points.size() - 1) - 1;
  const double segment_length = line.arc[k + 1] - line.arc[k];
  out.edge_from = line.ids[k];
  out.edge_to = line.ids[k + 1];
  out.t = segment_length > 0
              ? std::clamp((s - line.arc[k]) / segment_length, 0.0, 1.0)
              : 0.0;
  out.distance =
      Distance(from, Lerp(line.points[k], line.points[k + 1], out.t));
  return out;
}

Polyline CutLoopAt(const Polyline& loop, const Vec3& p) {
  const size_t n = loop.ids.size() - 1;  // Distinct vertices.
  size_t at = 0;
  double best = kInfiniteDistance;
  for (size_t i = 0; i < n; ++i) {
    const double d = Distance(loop.points[i], p);
    if (d < best) {
      best = d;
      at = i;
    }
  }
  Polyline open;
  for (size_t i = 0; i <= n; ++i) {
    open.Append(loop.ids[(at + i) % n], loop.points[(at + i) % n]);
  }
  return open;
}

}  // namespace ridgeline
