#ifndef RIDGELINE_CORE_FITTED_CREASES_H_
#define RIDGELINE_CORE_FITTED_CREASES_H_

#include <vector>

#include "core/measures.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Fitted creases (docs/DETECTOR.md, "Fitted creases"; DetectOptions::Rules::
// fitted_creases): a shallow crease beside a curved surface whose own facets
// fold as much as the crease does.
//
// A tessellation puts its vertices on the surface, however badly shaped its
// triangles are: a sliver on a sphere folds its two neighbours by 40
// degrees, yet its corners still lie on the sphere. So the surface, not the
// facets, says whether an edge bends. Each side of an edge is fitted on its
// own: the points are the edge's line going on at both ends (the neighbour
// at each end that continues the edge most nearly straight, on both sides)
// and the other neighbours of its ends on that side of the plane through
// the edge and the mean of its faces' normals. In the frame at the edge's
// midpoint (tau along the edge, s across it, h along that mean normal) a
// side's heights are fitted by least squares with h = alpha s + beta s^2 +
// gamma (tau^2 - L^2 / 4) + delta s tau, which holds the edge's ends on the
// surface (kFitRidge damps the curvature terms a side's points leave free).
// The fitted fold is the angle between the two sides' tangents at the edge,
// atan(alpha) on each side. Where the surface goes on smoothly, both sides'
// tangents are its own and the fold is near 0 whatever the facets do; at a
// crease they are the two surfaces' and the fold is the crease's.
//
// An edge fits as a crease when A(e) >= kFitMinDeg and its fitted fold is
// at least kFitMinDeg and within [kFitLowRatio, kFitHighRatio] of A(e) (a
// fold the fit invents or loses is no evidence), and both sides' fits
// leave residuals of at most kFitMaxResidual edge lengths (two surfaces
// the points do lie on). One edge is weak evidence: a coarse fillet's
// facet line, one row of points each side, fits as two planes meeting at
// the facets' fold. So the rule judges curves, not edges: a grown curve
// that long-falseness would drop (core/falseness.h: every vertex beside a
// known feature, here the facet edges of a sphere meeting the bores'
// rims) is kept when at least kFitCurveShare of its edges fit as a crease
// or fold by kUniformCreaseDeg or more: a crease between two curved
// surfaces, where a boundary layer's facet lines continue the surface
// beside them and fit as no crease. Ends of valence above kFitMaxValence
// are not fitted, which keeps the cost linear.
inline constexpr double kFitMinDeg = 15.0;
inline constexpr double kFitLowRatio = 0.75;
inline constexpr double kFitHighRatio = 1.5;
inline constexpr double kFitMaxResidual = 0.01;
inline constexpr double kFitCurveShare = 0.75;
inline constexpr double kFitRidge = 1e-4;
inline constexpr int kFitMaxValence = 16;

// One edge's two-sided fit. valid: both sides had four points or more and
// the edge's ends kFitMaxValence edges or fewer.
struct SidesFit {
  bool valid = false;
  double fold = 0;      // Radians, >= 0.
  double residual = 0;  // The larger side's RMS residual, in edge lengths.
  int points = 0;       // The fewer points of a side.
  // Radians: the gentler of the two going-on points' slopes out of the
  // plane through the edge whose normal is its faces' mean normal (where
  // the edge's line leaves the surface at an end; core/smooth_folds.h).
  double end_dip = 0;
  // At each end (the edge's halfedge 0's from-vertex first): the going-on
  // point's slope out of that plane (radians) and the going-on edge (-1
  // when not fitted).
  double dip[2] = {0, 0};
  int on_edge[2] = {-1, -1};
};

// Cost: O(valence of the edge's ends).
SidesFit FitSides(const TriMesh& mesh, const MeshMeasures& m, int edge);

// Does `edge` fit as a crease? By m.face_angle, which the smooth-turning
// rule may have flattened to 0 (such a facet line fits as no crease).
// O(valence).
bool FitsAsCrease(const TriMesh& mesh, const MeshMeasures& m, int edge);

// Do at least kFitCurveShare of `edges` fit as a crease or fold by
// kUniformCreaseDeg or more? O(edges * valence).
bool FittedAlong(const TriMesh& mesh, const MeshMeasures& m,
                 const std::vector<int>& edges);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_FITTED_CREASES_H_
