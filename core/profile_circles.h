#ifndef RIDGELINE_CORE_PROFILE_CIRCLES_H_
#define RIDGELINE_CORE_PROFILE_CIRCLES_H_

#include <cstdint>
#include <vector>

#include "core/measures.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Profile circles (docs/DETECTOR.md, "Profile circles"; DetectOptions::
// Rules::profile_circles): a closed circle of mesh edges where two surfaces
// of revolution with straight profiles (cones, cylinders, planes normal to
// the axis) meet at an angle is a crease, whatever its chords read.
//
// Uniform circles (uniform_circles.h) walk by the chords' face angles: each
// within a factor 1.25 of the first, at least 9 degrees. A CAD mesher's
// triangles beside a shallow circle are often long and cut across the
// surface they approximate, so the chords of one circle read far apart or
// far under the crease (a 20-degree pilot chamfer read 4-9 degrees on a
// gmsh mesh, a 10-degree taper 7.8-8.6 on a loose BRepMesh one, a
// 15-degree chamfer 6-8). Their vertices, though, lie on the exact
// surfaces. Seen in the plane of the circle's axis (the profile: a point's
// height along the axis and its distance from it), every vertex of a cone,
// a cylinder or a plane normal to the axis lies on one straight line, and
// the vertices of the faces on either side of the circle lie on two lines
// through the circle's profile point; the angle they meet at is the crease
// angle of the B-rep, exact to float precision, however the triangles are
// cut.
//
// The walk: from a chord of at least kProfileStartDeg (under theta_u, not
// on a circle already found), the first step turns least (by
// at most kCircleMaxTurnDeg) on to an edge of at least kProfileChordDeg
// with the same convexity; each step after goes on to the edge whose far
// end lies on the circle through the first three vertices (within
// kProfileOnCircle of its radius), turning the same way. It must close
// after kCircleMinEdges to kCircleMaxEdges edges with every vertex on the
// circle through three of them a third of the way round each other.
//
// The profile: the faces at the circle's vertices on each side (its fan,
// split by the circle's two chords at each vertex) give that side's
// points, all within kProfileStraightDeg of one line through the circle's
// profile point; the two lines meet at the profile fold, at least
// kProfileMinDeg and under theta_u. A facet ring of a coarse fillet, torus
// or sphere passes all that (each facet strip is a cone), so one more ring
// is looked at: the vertices next to a side's points (not on the circle)
// either lie on the side's line too (a wide surface) or, off it, turn from
// its far end; a turn the same way as the circle's fold and within
// kCircleRoundShare to kCircleFacetMaxRatio times it is a round's next
// facet ring (a fillet's tangent ring has its first full ring, folding
// twice as much, one strip across; a middle ring rings folding alike or
// half as much), and the circle is none. A chamfer's foot turns more (a
// 15-degree lead chamfer's foot, 75), a wide face not at all.
//
// Noisy and smooth-turning chords may be chords, and start a walk: the
// profile's lines hold to float precision on a CAD mesh, and no noisy or
// smoothly curved ground has them (local noise read all 21 chords of
// taper_arbor_loose's 10-degree circle noisy). Every circle found is a
// halfedge loop in walk order, as UniformCircles'. `face_angle`: the true
// face angles; `taken`: chords of circles already found, by edge index, or
// empty; `max_rad`: theta_u.
//
// Split-invariant: the midpoints a 1-to-4 split adds are looked past (the
// walk goes straight on through a line point inside a chord, the side test
// reads its rings past line points and flat points), so a split mesh gives
// both halves of every chord of the circles the unsplit one has. Cost: per
// start a step or two (the circle through three vertices goes on only
// along a circle), each O(valence^2); per closed loop O(edges * valence^3),
// no vertex of more than 130 edges asked.
//
// Steep profile circles (`steep`, DetectOptions::Rules::
// steep_profile_circles; docs/DETECTOR.md, "Steep profile circles"): a
// coarse mesh reads a 45-degree chamfer's rims far under their crease
// (28 degrees on a gmsh spindle, 18-40 on a gmsh boss), so neither the
// paper nor the shallow rules above see them. With `steep`, chords of
// theta_u or more may be walked (a walk still starts under theta_u) and a
// profile fold of theta_u or more is a crease too, unless its rings turn
// as a round's do: a side's next ring turning kSteepTangentRatio times the
// fold or more (a tangent ring beside the round's first full ring, which
// folds twice as much), or rings turning beyond both sides (a ring inside
// a round). A like ring beyond one side only, with a wide face on the
// other, is a chamfer's other rim; under theta_u that is also a round cut
// into one chord, and is left alone as before.
// `starts`, when given: every edge of kProfileStartDeg or more under
// max_rad at least, ascending (WalkStarts, core/circle_walk.h); only those
// are tried as starts.
std::vector<std::vector<int>> ProfileCircles(
    const TriMesh& mesh, const MeshMeasures& measures,
    const std::vector<double>& face_angle, const std::vector<uint8_t>& taken,
    double max_rad, bool steep, const std::vector<int>* starts = nullptr);

// Profile arcs (docs/DETECTOR.md, "Profile arcs"; DetectOptions::Rules::
// profile_arcs): the same circle cut open by a slot, a flat or a keyway (a
// split collar's chamfer, a flatted shaft's rim) never closes, so the walk
// above fails it. The arc walk goes both ways from a start on the circle
// through its first three vertices until no chord goes on; an arc of at
// least kArcMinEdges chords whose two ends are each met by an edge of
// theta_u or more (the feature line that cuts the circle off) is judged as
// a closed circle is (its corners on one circle, through its ends and its
// middle; the faces along it on two straight profile lines; its rings not
// a round's), its ends' stars left out of the sides. Every edge is walked
// once; arguments and output as ProfileCircles', each arc's halfedges in
// walk order, the first one's start and the last one's end its ends.
std::vector<std::vector<int>> ProfileArcs(
    const TriMesh& mesh, const MeshMeasures& measures,
    const std::vector<double>& face_angle, const std::vector<uint8_t>& taken,
    double max_rad, bool steep, const std::vector<int>* starts = nullptr);

inline constexpr int kArcMinEdges = 4;

inline constexpr double kProfileStartDeg = 4.0;
inline constexpr double kProfileChordDeg = 0.5;
inline constexpr double kProfileOnCircle = 1e-3;
inline constexpr double kProfileStraightDeg = 0.5;
inline constexpr double kProfileMinDeg = 5.0;
// A groove rim's wide side against its flank (profile_circles.cc,
// RoundRing): a round's strips are alike, within a factor 2 of each other.
inline constexpr double kGrooveRimWidthRatio = 2.0;
// Halfway, in ratio, between a chamfer's other rim (folding alike, 1) and a
// round's first full ring beyond its tangent ring (twice, 2): sqrt(2).
inline constexpr double kSteepTangentRatio = 1.4142135623730951;

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_PROFILE_CIRCLES_H_
