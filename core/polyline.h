#ifndef RIDGELINE_CORE_POLYLINE_H_
#define RIDGELINE_CORE_POLYLINE_H_

#include <cstdint>
#include <vector>

#include "core/detection_result.h"
#include "core/vec3.h"

namespace ridgeline {

// A feature curve as a polyline through its vertices' positions, and the
// geometry feature matching asks of it. Lengths are in the mesh's length
// unit; arc length runs from the first point.

// Calls f(u, v) for each edge of `curve`'s chain, in order, a loop's
// closing edge last. Ids are the curve's (input vertex ids).
template <typename F>
void ForEachChainEdge(const FeatureCurve& curve, F f) {
  const std::vector<uint32_t>& v = curve.vertices;
  for (size_t i = 0; i + 1 < v.size(); ++i) f(v[i], v[i + 1]);
  if (curve.closed && v.size() > 2) f(v.back(), v.front());
}

struct Polyline {
  // Input vertex ids in chain order. A loop repeats its first vertex at
  // the end, so its closing edge is a segment like any other.
  std::vector<uint32_t> ids;
  std::vector<Vec3> points;  // points[i]: the position of ids[i].
  std::vector<double> arc;   // arc[i]: arc length from points[0] to points[i].
  bool closed = false;       // Made from a loop (and not cut open since).

  double length() const { return arc.empty() ? 0 : arc.back(); }
  // Distinct vertices: ids.size(), less the repeated first one of a loop.
  size_t vertex_count() const {
    return closed && !ids.empty() ? ids.size() - 1 : ids.size();
  }
  // Appends a point, extending the arc length. O(1).
  void Append(uint32_t id, const Vec3& point);
};

// The polyline of `curve`, whose vertices index `positions`. O(length).
Polyline MakePolyline(const FeatureCurve& curve,
                      const std::vector<Vec3>& positions);

// The point of a polyline nearest to a query point.
struct PolylineProjection {
  double arc_length = 0;  // Where it is along the polyline.
  double distance = 0;    // Euclidean, from the query point; inf if empty.
};
// The nearest point of `line` to p (the first one on ties). A polyline of
// one point projects onto that point. O(segments).
PolylineProjection Project(const Polyline& line, const Vec3& p);

// A point on a polyline's segment.
struct PolylinePoint {
  uint32_t edge_from = 0;  // The segment's ends (ids of the polyline).
  uint32_t edge_to = 0;
  double t = 0;         // (1 - t) p(edge_from) + t p(edge_to), t in [0, 1].
  double distance = 0;  // Euclidean, from the point asked about.
};
// The point of `line` at arc length s (clamped to the line), with its
// distance to `from`. A polyline of one point gives that point (edge_from
// = edge_to); an empty one gives ids 0 and distance 0. O(log segments).
PolylinePoint PointAt(const Polyline& line, double s, const Vec3& from);

// A loop cut open at its vertex nearest to p (the first on ties): the
// result starts and ends there and is not closed. `loop` must be closed and
// hold at least one vertex. O(length).
Polyline CutLoopAt(const Polyline& loop, const Vec3& p);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_POLYLINE_H_
