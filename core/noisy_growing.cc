#include "core/noisy_growing.h"

#include <algorithm>

#include "core/angles.h"
#include "core/line_smoothing.h"
#include "core/local_noise.h"

namespace ridgeline {

GrowingThresholds::GrowingThresholds(const TriMesh& mesh,
                                     const std::vector<double>& crease_angle,
                                     const UrlThresholds& face,
                                     const std::vector<uint8_t>* noisy_vertex)
    : mesh_(mesh),
      crease_angle_(crease_angle),
      face_(face),
      noisy_vertex_(noisy_vertex),
      levels_(mesh, crease_angle) {}

UrlThresholds GrowingThresholds::At(int vertex) const {
  UrlThresholds g = face_;
  if (noisy_vertex_ == nullptr || !(*noisy_vertex_)[vertex]) return g;
  g.ratio = std::min(g.ratio, kNoisyGrowRatio);
  g.lower_rad =
      std::max(g.lower_rad, kNoisyGrowLowerFactor * levels_.Level(vertex));
  g.straight_rad = DegToRad(kLineStraightMaxDeg);
  return g;
}

}  // namespace ridgeline
