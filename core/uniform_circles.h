#ifndef RIDGELINE_CORE_UNIFORM_CIRCLES_H_
#define RIDGELINE_CORE_UNIFORM_CIRCLES_H_

#include <cstdint>
#include <utility>
#include <vector>

#include "core/circle_walk.h"
#include "core/measures.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Uniform circles (docs/DETECTOR.md, "Uniform circles"; DetectOptions::
// Rules::uniform_circles): a shallow crease that goes round a revolved part
// is one closed circle of chords, each folding by the same angle.
//
// A 10-30 degree circle (a lead chamfer's rim, an emboss's rim, a taper's
// start) is never theta_u-strong, and the crisp rule (edge_contrast.h) does
// not seed it when a like circle lies one band across (the chamfer's or the
// emboss wall's other rim: each rim is the other's rival). Yet such a
// circle says what it is along itself: walked edge by edge, each step on to
// the edge that folds alike (within kCircleFoldRatio of the first edge's
// face angle, the same convexity) and turns least (by at most
// kCircleMaxTurnDeg), it closes on itself after kCircleMinEdges to
// kCircleMaxEdges edges, in one plane (every vertex within
// kCirclePlaneShare of the mean radius of it), at one radius (within
// kCircleRadiusShare) and turning the same way at every vertex round the
// plane's normal. A coarse revolved fillet, torus or sphere has such rings
// too (its facet lines round the axis), so no chord may be a `skip` edge
// (the detector passes the noisy and the smooth-turning ones: a fillet's
// middle rings and their run's ends), and on kCircleStandShare of its
// chords neither side's across neighbour (edge_across.h, faces along the
// edge showing none) may be a `skip` edge folding more than
// kCircleAcrossRatio and at most kCircleFacetMaxRatio times the chord: a
// fillet's tangent ring has the fillet's first facet ring beside it, twice
// as steep, while a lead chamfer's shallow rim has the chamfer's steep
// foot, a crease. A skip edge folding more than that is no facet ring of a
// round the chord begins (a fillet's rings fold twice its tangent rings):
// grooved_sleeve_relative's 10-degree taper circle has, 2.8 chords
// across, a 105-degree edge the detector skips. Nor may a
// chord have, one strip narrower than the chord is long across, a like ring
// (within kCircleFoldRatio: a round in two chords) or on both sides a fold
// of kCircleRoundShare of its own or more (the middle ring of a round in
// three chords, between tangent rings folding half as much). Each edge
// is walked round once, a failed walk from each start for at most
// kCircleMaxEdges steps; a circle's checks cost O(edges * valence).
inline constexpr double kCircleMinDeg = 9.0;
inline constexpr double kCircleFoldRatio = 1.25;
inline constexpr double kCircleMaxTurnDeg = 45.0;
inline constexpr int kCircleMinEdges = 8;
inline constexpr double kCirclePlaneShare = 0.02;
inline constexpr double kCircleRadiusShare = 0.05;
inline constexpr double kCircleAcrossRatio = 1.25;
inline constexpr double kCircleFacetMaxRatio = 3.0;
inline constexpr double kCircleStandShare = 0.75;
inline constexpr double kCircleRoundShare = 0.25;
// `skip` values: no crease (never a chord), noisy (a chord of at most
// kCircleNoisyShare of a circle, never its walk's start). A coarse cone's
// or a loose BRepMesh's circle of long thin triangles reads noisy on some of
// its chords (taper_arbor_loose's 20-degree circle: 10 of 21, the hex
// bolt's and the tapered spindle's top circles on the third set's fine and
// typical meshes); a fillet's rings are smooth-turning, never chords.
inline constexpr uint8_t kCircleNoCrease = 1;
inline constexpr uint8_t kCircleNoisy = 2;
inline constexpr double kCircleNoisyShare = 0.5;

// Every uniform circle, each as its halfedges (by index) in walk order, so
// halfedge i + 1 leaves the vertex halfedge i arrives at and the last
// arrives at the first's start. Arguments as UniformCircleEdges';
// `starts`, when given, every edge of kCircleMinDeg or more under max_rad
// at least, ascending (WalkStarts, core/circle_walk.h): only those are
// tried as starts.
std::vector<std::vector<int>> UniformCircles(
    const TriMesh& mesh, const MeshMeasures& measures,
    const std::vector<double>& face_angle, const std::vector<uint8_t>& skip,
    double max_rad, bool next_rings = true,
    const std::vector<int>* starts = nullptr);

// The edges of every uniform circle, ascending. `face_angle`: the true face
// angles; `skip`: by edge index, kCircleNoCrease (smooth-turning),
// kCircleNoisy (LocalNoise's noisy edges) or 0, or empty; `max_rad`: theta_u
// (circles at least this strong are the paper's); `next_rings`: a chord is
// also no crease when its like neighbour is a round's next facet ring
// beside it (DetectOptions::Rules::next_facet_rings): a `skip` edge bending
// the same way, one strip of facets from the circle, however wide.
std::vector<int> UniformCircleEdges(const TriMesh& mesh,
                                    const MeshMeasures& measures,
                                    const std::vector<double>& face_angle,
                                    const std::vector<uint8_t>& skip,
                                    double max_rad, bool next_rings = true);

// The edges of `loops` (UniformCircles'), ascending.
std::vector<int> CircleEdges(const TriMesh& mesh,
                             const std::vector<std::vector<int>>& loops);

// The chords of `loops` (UniformCircles'), as flags by edge index.
std::vector<uint8_t> CircleChords(const TriMesh& mesh,
                                  const std::vector<std::vector<int>>& loops);

// The steps round uniform circles (UniformCircles' loops), for curve
// growing (curve_continuation.h): a curve that arrives at a vertex by a
// circle's chord goes on by the circle's next chord. A circle of n chords
// turns 360/n degrees at every vertex, more than its face angle when the
// circle folds less than that (a 12-gon's 30-degree circle reads 28-31
// degrees on a Delaunay mesh), so the paper's A(g) >= B(g, e) stops it in
// pieces that are short-false; the walk that found it has already judged
// every step. Both ways round: a curve may grow either way from its seed.
class CircleSteps {
 public:
  // `arcs`: open arcs (profile arcs, profile_circles.h) in the same form,
  // whose last halfedge does not go on to the first.
  CircleSteps(const TriMesh& mesh, const std::vector<std::vector<int>>& loops,
              const std::vector<std::vector<int>>& arcs = {});
  bool empty() const { return next_.empty(); }
  // The halfedge (by index) that goes on round a circle from `arriving`
  // (a halfedge into a circle's vertex along one of its chords), or -1.
  // O(log chords).
  int Next(int arriving) const;

 private:
  std::vector<std::pair<int, int>> next_;  // Sorted by arriving halfedge.
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_UNIFORM_CIRCLES_H_
