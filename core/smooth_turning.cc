#include "core/smooth_turning.h"

namespace ridgeline {

void FlattenSmoothTurning(const EdgeContrast& contrast,
                          std::vector<double>& crease_angle) {
  for (int e : contrast.smooth_turning) crease_angle[e] = 0;
}

}  // namespace ridgeline
