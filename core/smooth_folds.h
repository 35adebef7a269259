#ifndef RIDGELINE_CORE_SMOOTH_FOLDS_H_
#define RIDGELINE_CORE_SMOOTH_FOLDS_H_

#include <vector>

#include "core/measures.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Smooth folds (docs/DETECTOR.md, "Smooth folds"; DetectOptions::Rules::
// smooth_folds): a curve of facet folds on one smooth surface is no crease.
//
// An unstructured mesher (gmsh's Delaunay, Frontal, MeshAdapt) cuts a
// curved surface into triangles of any shape, and neighbouring facets of a
// coarse torus or cylinder fold by 20-38 degrees where the surface has no
// crease at all; the vertices still lie on the surface. The fitted_creases
// fit (core/fitted_creases.h, FitSides) fits each side of an edge as a
// smooth surface of its own and measures the angle between the two sides'
// tangents at the edge. At a crease the two surfaces meet at the crease's
// angle; on one smooth surface both sides fit its tangent and the fitted
// fold is a small share of the facets' fold.
//
// An edge folds smoothly when its face angle is above 0 and under
// `max_rad` (theta_u: an edge strong on its own is left to the paper's
// rules, whatever the surface beside it does; a real mesh's fine fillet
// holds 65-degree edges whose sides fit one surface), each side has
// kFoldMinPoints points or more, both sides fit closely (residual at most
// kFoldMaxResidual edge lengths: the points do lie on two smooth surfaces)
// and the fitted fold is at most kFoldMaxShare of the face angle. The
// residual may be twice fitted_creases' kFitMaxResidual: that rule keeps a
// curve on its fit's word, this one drops a piece only when the fit also
// finds almost no fold, and a quadric over a side of a small hole's
// 12-chord wall misses its points by 1.0-1.1% (the fifth set's hole plate,
// 14 facet edges of 10.7-12.7 degrees fitted at 1.1-1.4). Four
// points fit the side's four terms exactly whatever they are: a narrow
// chamfer one triangle wide leaves that side its far rim's points alone,
// which the fit bends through with no residual (the clevis's 45-degree
// pin-hole chamfer in tests/data/cad_holdout5, 46 degrees in the Delaunay
// mesh, fits at 8-11 from four points a side), so the residual says
// something only from five. One edge is weak evidence (an edge at a
// chamfer's corner fits its far side's points poorly), so the rule judges
// the pieces the detector grew: a piece is a smooth fold when at least
// kFoldCurveShare of its edges fold smoothly. A true crease whose sides
// fit well fits at 0.7-1.2 of its face angle on every kernel set; the
// folds of the fifth set's Delaunay meshes fit at 0.05-0.2.
inline constexpr double kFoldMaxShare = 0.35;
inline constexpr double kFoldCurveShare = 0.75;
inline constexpr int kFoldMinPoints = 5;
inline constexpr double kFoldMaxResidual = 0.02;

// Cornered folds (docs/DETECTOR.md, "Cornered folds"; DetectOptions::
// Rules::cornered_folds): the fit reads the surface beyond an edge's ends
// too, through the edge's line going on (core/fitted_creases.h). Where the
// edge ends at a corner of the part, that point lies on another face: a
// flat's boundary on a hex bar with turned corners (tests/data/
// cad_holdout13's hex standoff, 24.6 degrees, one mesh edge 18.6 long from
// chamfer to chamfer) goes on down the chamfer, 50 degrees out of the
// edge's plane, and bends both sides' fits until they meet at 7-9 degrees;
// a drill bushing's lock-screw flat (29 degrees, one 5.1-long edge) fits
// at 3.3. On one smooth surface the line going on stays on the surface,
// leaving the edge's plane by about the facets' own fold or less. So with
// the rule an edge whose line going on leaves the plane through it (normal
// the mean of its faces' normals) more steeply than its face angle at
// both ends (the edge is the whole line, corner to corner) is not judged:
// its fit is no evidence of a smooth fold. One end is not enough: a facet
// line of a bore ends at the bore's rim too. An end whose going-on edge is
// an edge of the piece judged is no corner either: the line goes on
// through it on the same surface, as the chords of a ring of facet folds
// round the Delaunay grooved sleeve of cad_holdout5 do, each turning 22.5
// degrees out of the last one's plane (more than its 8-degree fold).

// Does `edge` fold smoothly, by m.face_angle (the true face angles) under
// `max_rad`? With `cornered`, not where its line leaves it at a corner at
// both ends; an end whose going-on edge is an edge of `line` (the grown
// piece the edge is judged in; null: the edge alone) is no corner.
// O(valence of its ends + the length of `line` at a cornered end).
bool FoldsSmoothly(const TriMesh& mesh, const MeshMeasures& m, int edge,
                   double max_rad, bool cornered,
                   const std::vector<int>* line = nullptr);

// Do at least kFoldCurveShare of `edges` (not empty) fold smoothly?
// O(edges * valence).
bool SmoothFoldAlong(const TriMesh& mesh, const MeshMeasures& m,
                     const std::vector<int>& edges, double max_rad,
                     bool cornered);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_SMOOTH_FOLDS_H_
