#ifndef RIDGELINE_CORE_URL_THRESHOLDS_H_
#define RIDGELINE_CORE_URL_THRESHOLDS_H_

#include "core/angles.h"
#include "core/detect_options.h"

namespace ridgeline {

// One group of Jiao & Heath's url-thresholds (docs/DETECTOR.md, "Definitions"),
// in radians: the detector's own units. DetectOptions carries degrees for
// callers; ToDetectorThresholds converts once per detection.
struct UrlThresholds {
  double upper_rad = 0;  // theta_u: strong on its own.
  double lower_rad = 0;  // theta_l: strong relative to rivals.
  double ratio = 1;      // r: signal/noise among rivals, >= 1.
  // Face angle only: a curve turning by at most this much counts as going
  // straight on, exempt from A(g) >= B(g, e) (edge_strength.h). 0 is the
  // paper's rule; a noisy mesh's creases zig-zag by 10-odd degrees
  // (line_smoothing.h, kLineStraightMaxDeg).
  double straight_rad = 0;
  // What an angle must reach, as a share of a threshold: 1 is the paper's
  // rule; with DetectOptions::Rules::designed_angles, 1 -
  // kDesignedAngleTolerance (below). upper_rad and lower_rad are already
  // scaled by it; Floor scales Ridgeline's own floors the same way.
  double reach = 1;

  // A floor of Ridgeline's own, in degrees (kCrispMinDeg), as the radians an
  // angle must reach.
  double Floor(double deg) const { return DegToRad(deg) * reach; }
};

// Designed angles (docs/DETECTOR.md, "Designed angles";
// DetectOptions::Rules::designed_angles). CAD parts are designed in whole
// and half degrees, and a crease drawn at exactly a threshold's angle (an
// 8-degree taper against the crisp floor) reads a hair either side of it:
// STL vertices are float32, off by about 6e-8 of their distance from the
// origin, which turns a facet's normal by that times the distance over the
// facet's size (the taper gib's edge reads 1.9e-7 under, relatively). The
// paper's `A >= theta` then decides by round-off whether a designed crease
// is strong. With the rule, an angle within this share under a threshold
// reaches it. 1e-4 is 0.004 degrees at theta_u = 40: far above the
// round-off of facets down to a hundredth of their distance from the
// origin, far below half a degree, so no two designed angles come
// together. Relative, so it scales with the threshold; angles do not
// change under rotation, translation or scale, so the invariances hold.
inline constexpr double kDesignedAngleTolerance = 1e-4;

// All ten parameters in the detector's units.
struct DetectorThresholds {
  UrlThresholds face_angle;    // Edges, by face angle A(e).
  UrlThresholds angle_defect;  // Vertices, by |d(v)|.
  UrlThresholds edge_angle;    // Vertices inside a curve, by turning angle.
  int short_length_edges = 6;  // l of the short-falseness rule.
  bool adaptive_rules = true;  // DetectOptions::adaptive_rules.
  // The rules that run: DetectOptions::rules, all off without
  // adaptive_rules.
  DetectOptions::Rules rules;
  bool hub_index = true;  // DetectOptions::hub_index.
};

// Converts validated options (see ValidateDetectOptions) to radians.
DetectorThresholds ToDetectorThresholds(const DetectOptions& options);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_URL_THRESHOLDS_H_
