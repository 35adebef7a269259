#ifndef RIDGELINE_CORE_DETECT_OPTIONS_H_
#define RIDGELINE_CORE_DETECT_OPTIONS_H_

#include "absl/status/status.h"

namespace ridgeline {

// The ten parameters of Jiao & Heath's url-thresholding (docs/DETECTOR.md,
// "Definitions"). Angles are in degrees here because callers and the paper
// think in degrees; the detector converts once. The defaults below are the
// ones every request gets unless it sets a field; this struct is the one
// place they live.
//
// Where Ridgeline's defaults depart from the paper's (Paper() keeps the
// paper's exactly): edge_angle_lower_deg is 30, not 15 (noise, see the
// field), and adaptive_rules (not one of the paper's ten) is on, which
// switches on the rules for coarse and noisy CAD tessellations listed at
// the field. The other nine values are the paper's. docs/DETECTOR.md,
// "Departures from the paper", says what each rule does and why.
struct DetectOptions {
  // Face angle A(e) between the two facet normals of an edge.
  double face_angle_upper_deg = 40.0;  // theta_u: strong on its own.
  double face_angle_lower_deg = 5.0;   // theta_l: strong relative to rivals.
  double face_angle_ratio = 4.0;       // r: signal/noise among rivals, >= 1.

  // Angle defect d(v) = b*pi - sum of facet angles at v.
  double angle_defect_upper_deg = 80.0;
  double angle_defect_lower_deg = 20.0;
  double angle_defect_ratio = 3.0;

  // Edge (turning) angle at a vertex inside a curve.
  double edge_angle_upper_deg = 80.0;
  // 30, not the paper's 15: moving vertices by 5% of the edge length (the
  // noisy fixtures) makes a smooth circle's turning angles reach
  // 20-25 degrees, and the relative rule then calls those vertices turns;
  // Paper() keeps 15.
  double edge_angle_lower_deg = 30.0;
  double edge_angle_ratio = 2.0;

  // l: a subcurve with fewer than b*l edges may be short-false.
  int short_length_edges = 6;

  // Ridgeline's departures from the paper for real CAD meshes (each is
  // described where it is made; false switches them all off, and Paper()
  // is that with the paper's edge_angle_lower_deg as well):
  // on a noisy mesh edges are judged by their angle averaged along straight
  // lines (core/line_smoothing.h); facet edges of coarsely tessellated
  // smooth surfaces are not features, and crisp shallow creases (10-25
  // degree chamfers, never theta_u-strong) seed curves too
  // (core/edge_contrast.h); an end where the curve turns sharply is a
  // corner for short-falseness, equally sharp parallel curves are both kept
  // (core/falseness.h); strong-in-curve looks two vertices either side
  // (core/vertex_strength.h); rank-2 turns are decided by edge angle alone
  // (core/feature_topology.h). Not in the paper's table of ten.
  bool adaptive_rules = true;

  // The paper's values exactly, as a named preset.
  static DetectOptions Paper();

  friend bool operator==(const DetectOptions& a, const DetectOptions& b);
};

// OK, or InvalidArgument naming the first bad field and its value. Requires
// 0 < lower <= upper < 180 in every group, ratio >= 1 (finite), length >= 0.
absl::Status ValidateDetectOptions(const DetectOptions& options);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_DETECT_OPTIONS_H_
