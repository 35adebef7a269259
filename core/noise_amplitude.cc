#include "core/noise_amplitude.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "core/line_smoothing.h"
#include "core/local_noise.h"
#include "core/straight_lines.h"

namespace ridgeline {

double NoiseScaledCrispFloor(double a, double b) {
  const double floor = kAmplitudeFloorFactor * std::max(a, b);
  return std::clamp(floor, kCrispMinDeg * kRadPerDeg,
                    kNoisyCrispMinDeg * kRadPerDeg);
}

double NoiseAmplitudes::At(int vertex) {
  if (auto it = amplitude_.find(vertex); it != amplitude_.end()) {
    return it->second;
  }
  // A line point is no vertex of the surface (straight_lines.h): it has the
  // amplitude of its line's ends, as it has their noise level.
  const std::array<int, 2> line = LineEdgesAt(mesh_, face_angle_, vertex);
  double amplitude = 0;
  if (line[0] >= 0) {
    for (int edge : line) {
      const int end = AlongLine(mesh_, face_angle_, vertex, edge);
      if (LineEdgesAt(mesh_, face_angle_, end)[0] < 0) {
        amplitude = std::max(amplitude, OffLines(end));
      }
    }
  } else {
    amplitude = OffLines(vertex);
  }
  amplitude_.emplace(vertex, amplitude);
  return amplitude;
}

// The quantile over the stars of `vertex` and of its neighbours, taken past
// line points: split 1-to-4, a neighbour is the vertex that ends the split
// edge's line, whose star holds the halves of the edges it held whole.
double NoiseAmplitudes::OffLines(int vertex) {
  const TriMesh::VertexHandle v(vertex);
  edges_.clear();
  auto add_star = [&](TriMesh::VertexHandle w) {
    for (auto h : mesh_.voh_range(w)) {
      edges_.push_back(mesh_.edge_handle(h).idx());
    }
  };
  add_star(v);
  for (auto h : mesh_.voh_range(v)) {
    add_star(TriMesh::VertexHandle(
        AlongLine(mesh_, face_angle_, vertex, mesh_.edge_handle(h).idx())));
  }
  std::sort(edges_.begin(), edges_.end());
  edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
  angles_.clear();
  for (int e : edges_) {
    const double a = face_angle_[e];
    if (a >= kAmplitudeFlatDeg * kRadPerDeg && a < kNoiseMaxDeg * kRadPerDeg) {
      angles_.push_back(a);
    }
  }
  if (angles_.empty()) return 0;
  const auto at =
      angles_.begin() +
      static_cast<std::ptrdiff_t>(kAmplitudeQuantile *
                                  static_cast<double>(angles_.size() - 1));
  std::nth_element(angles_.begin(), at, angles_.end());
  return *at;
}

}  // namespace ridgeline
