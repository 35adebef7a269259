#include "core/topology_to_input.h"

#include <algorithm>
#include <optional>
#include <tuple>
#include <utility>

namespace ridgeline {

void CanonicalizeCurve(FeatureCurve& curve) {
  std::vector<uint32_t>& v = curve.vertices;
  if (v.size() < 2) return;
  if (curve.closed) {
    std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
    if (v.size() > 2 && v.back() < v[1]) std::reverse(v.begin() + 1, v.end());
    return;
  }
  if (v.back() < v.front() ||
      (v.back() == v.front() && v.size() > 2 && v[v.size() - 2] < v[1])) {
    std::reverse(v.begin(), v.end());
  }
}

void TopologyToInput(const IntakeMesh& intake, const FeatureTopology& topology,
                     std::vector<Corner>& corners,
                     std::vector<FeatureCurve>& curves) {
  const std::vector<uint32_t>& id = intake.input_vertex;
  corners.clear();
  curves.clear();
  for (const MeshCorner& c : topology.corners) {
    corners.push_back(Corner{id[c.vertex], c.rank, c.kind});
  }
  // Copies of one input vertex keep the highest rank (an open end, -1,
  // loses to everything).
  std::sort(corners.begin(), corners.end(),
            [](const Corner& x, const Corner& y) {
              return std::tie(x.vertex, y.rank) < std::tie(y.vertex, x.rank);
            });
  corners.erase(std::unique(corners.begin(), corners.end(),
                            [](const Corner& x, const Corner& y) {
                              return x.vertex == y.vertex;
                            }),
                corners.end());

  for (const MeshCurve& mc : topology.curves) {
    FeatureCurve curve;
    curve.closed = mc.closed;
    for (int v : mc.vertices) curve.vertices.push_back(id[v]);
    CanonicalizeCurve(curve);
    curves.push_back(std::move(curve));
  }
  std::sort(curves.begin(), curves.end(),
            [](const FeatureCurve& x, const FeatureCurve& y) {
              return std::tie(x.vertices, x.closed) <
                     std::tie(y.vertices, y.closed);
            });
  curves.erase(std::unique(curves.begin(), curves.end(),
                           [](const FeatureCurve& x, const FeatureCurve& y) {
                             return x.vertices == y.vertices &&
                                    x.closed == y.closed;
                           }),
               curves.end());
  auto corner_index = [&](uint32_t v) -> std::optional<uint32_t> {
    auto it = std::lower_bound(
        corners.begin(), corners.end(), v,
        [](const Corner& c, uint32_t x) { return c.vertex < x; });
    if (it == corners.end() || it->vertex != v) return std::nullopt;
    return static_cast<uint32_t>(it - corners.begin());
  };
  for (FeatureCurve& curve : curves) {
    if (curve.closed || curve.vertices.empty()) continue;
    curve.front_corner = corner_index(curve.vertices.front());
    curve.back_corner = corner_index(curve.vertices.back());
  }
}

}  // namespace ridgeline
