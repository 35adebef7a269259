#include "core/url_thresholds.h"

#include "core/angles.h"

namespace ridgeline {
namespace {

// One group; `reach` scales both thresholds (UrlThresholds::reach).
UrlThresholds Group(double upper_deg, double lower_deg, double ratio,
                    double reach) {
  UrlThresholds t{DegToRad(upper_deg) * reach, DegToRad(lower_deg) * reach,
                  ratio};
  t.reach = reach;
  return t;
}

}  // namespace

DetectorThresholds ToDetectorThresholds(const DetectOptions& options) {
  DetectorThresholds t;
  t.rules = options.adaptive_rules ? options.rules : DetectOptions::RulesOff();
  const double reach =
      t.rules.designed_angles ? 1 - kDesignedAngleTolerance : 1.0;
  t.face_angle =
      Group(options.face_angle_upper_deg, options.face_angle_lower_deg,
            options.face_angle_ratio, reach);
  t.angle_defect =
      Group(options.angle_defect_upper_deg, options.angle_defect_lower_deg,
            options.angle_defect_ratio, reach);
  t.edge_angle =
      Group(options.edge_angle_upper_deg, options.edge_angle_lower_deg,
            options.edge_angle_ratio, reach);
  t.short_length_edges = options.short_length_edges;
  t.adaptive_rules = options.adaptive_rules;
  t.hub_index = options.hub_index;
  return t;
}

}  // namespace ridgeline
