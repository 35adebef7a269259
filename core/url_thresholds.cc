#include "core/url_thresholds.h"

#include "core/angles.h"

namespace ridgeline {
namespace {

UrlThresholds Group(double upper_deg, double lower_deg, double ratio) {
  return UrlThresholds{DegToRad(upper_deg), DegToRad(lower_deg), ratio};
}

}  // namespace

DetectorThresholds ToDetectorThresholds(const DetectOptions& options) {
  DetectorThresholds t;
  t.face_angle = Group(options.face_angle_upper_deg,
                       options.face_angle_lower_deg, options.face_angle_ratio);
  t.angle_defect =
      Group(options.angle_defect_upper_deg, options.angle_defect_lower_deg,
            options.angle_defect_ratio);
  t.edge_angle = Group(options.edge_angle_upper_deg,
                       options.edge_angle_lower_deg, options.edge_angle_ratio);
  t.short_length_edges = options.short_length_edges;
  t.adaptive_rules = options.adaptive_rules;
  t.rules = options.adaptive_rules ? options.rules : DetectOptions::RulesOff();
  t.hub_index = options.hub_index;
  return t;
}

}  // namespace ridgeline
