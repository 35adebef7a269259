#include "core/turn_corners.h"

#include <cmath>

namespace ridgeline {

void KeepTurnCornersWithDefect(const std::vector<double>& angle_defect,
                               double angle_defect_lower_rad,
                               std::vector<Subcurve>& pieces) {
  const double min_defect = kTurnCornerDefectFactor * angle_defect_lower_rad;
  for (Subcurve& s : pieces) {
    if (std::fabs(angle_defect[s.vertices.front()]) < min_defect) {
      s.corner_front = false;
    }
    if (std::fabs(angle_defect[s.vertices.back()]) < min_defect) {
      s.corner_back = false;
    }
  }
}

void ClearTurnCorners(std::vector<Subcurve>& pieces) {
  for (Subcurve& s : pieces) {
    s.corner_front = false;
    s.corner_back = false;
  }
}

}  // namespace ridgeline
