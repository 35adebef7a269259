#include "core/trough_middles.h"

namespace ridgeline {

bool IsTroughMiddle(const std::vector<double>& angle,
                    const std::vector<uint8_t>* noisy_edge, int e,
                    const int (&side)[2]) {
  if (noisy_edge != nullptr && (*noisy_edge)[e]) return false;
  return angle[side[0]] >= kTroughRatio * angle[e] &&
         angle[side[1]] >= kTroughRatio * angle[e];
}

}  // namespace ridgeline
