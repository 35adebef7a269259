#ifndef RIDGELINE_CORE_URL_THRESHOLDS_H_
#define RIDGELINE_CORE_URL_THRESHOLDS_H_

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
};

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
