#ifndef RIDGELINE_CORE_SMOOTH_TURNING_H_
#define RIDGELINE_CORE_SMOOTH_TURNING_H_

#include <vector>

#include "core/edge_contrast.h"

namespace ridgeline {

// Ridgeline's smooth-turning rule (docs/DETECTOR.md, "Edge contrast";
// DetectOptions::Rules::smooth_turning), which the paper does not have: the
// facet lines of a coarsely tessellated cylinder, cone or fillet
// (EdgeContrast::smooth_turning, edge_contrast.h) are not features, so
// every later stage sees them as flat. Sets their `crease_angle` (by edge
// index) to 0 in place: such an edge is never output, so no true angle is
// lost; the output keeps the true face angle. O(smooth-turning edges).
void FlattenSmoothTurning(const EdgeContrast& contrast,
                          std::vector<double>& crease_angle);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_SMOOTH_TURNING_H_
