#ifndef RIDGELINE_CORE_REVOLVED_FOLDS_H_
#define RIDGELINE_CORE_REVOLVED_FOLDS_H_

#include <vector>

#include "core/measures.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Revolved folds (docs/DETECTOR.md, "Edge contrast"; DetectOptions::Rules::
// revolved_folds): a crisp edge inside one surface of revolution of a line
// (a cone or a cylinder) is a fold of its facets, not a shallow crease.
//
// A small chamfered bore meshed coarsely and irregularly (gmsh's
// Frontal-Delaunay with sizes grown from the boundary: a 0.8 mm chamfer
// cone of radius 5 cut into a dozen chords a rim, with a row of vertices
// between) has facet edges of 10-20 degrees running from one rim crease to
// the other, straight on through the row between. They stand out from the
// flat bands beside them and go on as lines, so edge contrast reads them
// as crisp, and they grow into a net of curves with a junction at almost
// every vertex of the band. The run rules (smooth-turning) need parallel
// facet lines of like angle across each edge, which a zig-zag of wide short
// triangles does not have; the inscribed cylinder rule
// (inscribed_cylinder.h) looks only at edges of theta_u or more, and its
// neighbourhood (the faces at the edge's ends) takes in the planes beyond
// the rims.
//
// What tells such a fold from a crease is the band it lies in: the faces
// reached from the edge's two faces across edges below theta_u (the rims
// bound it), at most kRevolvedRings faces away. Every vertex of a fold's
// band lies on one cone or cylinder: its distance from an axis is a linear
// function of its height along it. A crease lies between two surfaces, and
// its band takes in both: two coaxial cones meeting at 10 degrees put the
// profile's points on two lines, off any one line by about an eighth of
// the fold (in radians) of the band's size: kRevolvedResidual of it is a
// fold well under a degree, far below the crisp floor (kCrispMinDeg). Planes
// beside a crease give no circle at all, and a prism's lines or a strip-faceted
// cylinder give too few positions round the axis (kRevolvedMinPositions; the
// run rules' case, as in inscribed_cylinder.h). The band must turn round the
// axis: at least kRevolvedMinSpanDeg of it, at kRevolvedMinPositions angles
// kRevolvedSameDeg apart, and with kRevolvedMinNormals distinct normals.
//
// With `wide_bands`, a band whose points fit one such surface but turn too
// little round it (a short cylinder cut into chord facets far wider than it
// is tall: kRevolvedRings rings reach 54 degrees round) is built again with
// kRevolvedWideRings rings and judged by the same tests; only a band that
// already lies on one surface is widened, which a crease's never does.
//
// Returns (ascending) the edges of `crisp` (ascending edge indices) whose
// band is so revolved; `crease` is the crease angle by edge index, `max_rad`
// theta_u. The fit is translation-invariant (points relative to the band's
// first). Cost: per crisp edge a bounded band (kRevolvedMaxFaces faces) and
// a fit refined in at most kAxisMaxSteps steps (axis_frame.h) of 5 x 5
// least squares.
std::vector<int> RevolvedFoldEdges(const TriMesh& mesh,
                                   const MeshMeasures& measures,
                                   const std::vector<double>& crease,
                                   double max_rad,
                                   const std::vector<int>& crisp,
                                   bool wide_bands = true);

inline constexpr int kRevolvedRings = 3;
inline constexpr int kRevolvedWideRings = 6;
inline constexpr int kRevolvedMaxFaces = 64;
inline constexpr int kRevolvedMinNormals = 5;
inline constexpr int kRevolvedMinPositions = 5;
inline constexpr double kRevolvedSameDeg = 2;
inline constexpr double kRevolvedMinSpanDeg = 60;
inline constexpr double kRevolvedResidual = 0.0005;

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_REVOLVED_FOLDS_H_
