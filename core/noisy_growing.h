#ifndef RIDGELINE_CORE_NOISY_GROWING_H_
#define RIDGELINE_CORE_NOISY_GROWING_H_

#include <cstdint>
#include <vector>

#include "core/tri_mesh.h"
#include "core/url_thresholds.h"

namespace ridgeline {

// The face-angle thresholds a curve grows by at the vertex it arrives at:
// Ridgeline's noisy growing rules (docs/DETECTOR.md, "Line averaging";
// DetectOptions::Rules::noisy_growing), which the paper does not have (its
// thresholds are the same everywhere). At a noisy vertex (LocalNoise,
// local_noise.h) the ratio is at most kNoisyGrowRatio, theta_l at least
// kNoisyGrowLowerFactor times LocalNoiseLevel there, and a turn of up to
// kLineStraightMaxDeg counts as straight on (line_smoothing.h says why);
// elsewhere the thresholds are `face` unchanged.
//
// `crease_angle` is the angle the curves see (by edge index), `noisy_vertex`
// LocalNoise::noisy_vertex, or null for clean ground everywhere (the rule
// off). All three must outlive it. At() is O(1) on clean ground and
// O(kLevelNeighbours * valence) at a noisy vertex.
class GrowingThresholds {
 public:
  GrowingThresholds(const TriMesh& mesh,
                    const std::vector<double>& crease_angle,
                    const UrlThresholds& face,
                    const std::vector<uint8_t>* noisy_vertex);

  UrlThresholds At(int vertex) const;

  // True when `vertex` is noisy (the noisy rules apply there).
  bool Noisy(int vertex) const {
    return noisy_vertex_ != nullptr && (*noisy_vertex_)[vertex] != 0;
  }

 private:
  const TriMesh& mesh_;
  const std::vector<double>& crease_angle_;
  UrlThresholds face_;
  const std::vector<uint8_t>* noisy_vertex_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_NOISY_GROWING_H_
