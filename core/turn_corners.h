#ifndef RIDGELINE_CORE_TURN_CORNERS_H_
#define RIDGELINE_CORE_TURN_CORNERS_H_

#include <vector>

#include "core/curve_breaking.h"

namespace ridgeline {

// Which ends of a grown curve's pieces are corners on the curve's own
// evidence: Ridgeline's turn-corner rule (docs/DETECTOR.md, "Filtration and
// breaking"; DetectOptions::Rules::turn_corners), which the paper does not
// have (its short-falseness asks the angle defect alone).
//
// BreakAtStrongVertices marks an end where the grown curve turns by theta_u
// or more (Subcurve::corner_front / corner_back). Such a sharp turn vouches
// for a corner only with some angle defect behind it,
// kTurnCornerDefectFactor times theta_l of the angle-defect group: a noisy
// organic surface zig-zags through sharp turns at vertices of small defect,
// while a box corner with noise still has 70-odd degrees and a CAD saddle
// 60-odd. `angle_defect` is MeshMeasures::angle_defect. O(pieces).
inline constexpr double kTurnCornerDefectFactor = 2.0;
void KeepTurnCornersWithDefect(const std::vector<double>& angle_defect,
                               double angle_defect_lower_rad,
                               std::vector<Subcurve>& pieces);

// The rule off: no end is a corner on the curve's evidence, as in the
// paper. O(pieces).
void ClearTurnCorners(std::vector<Subcurve>& pieces);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_TURN_CORNERS_H_
