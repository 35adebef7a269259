#ifndef RIDGELINE_CORE_TURNING_SIDES_H_
#define RIDGELINE_CORE_TURNING_SIDES_H_

#include <cstdint>
#include <vector>

#include "core/edge_across.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Turning sides (DetectOptions::Rules::turning_sides; docs/DETECTOR.md,
// "Turning sides"): on noisy ground, is crisp contender e a facet line of
// a surface that turns through it rather than a crease?
//
// Noise moves a coarse cylinder's turning from line to line: one facet line
// of cylinder_48 (7.5 degrees) reads 14 as a line average with 3.6 on each
// neighbour, and so stands out as a crease would. The surface still turns
// beside it: the two parallel lines next to it on each side (the across
// neighbour, and the one across that) bend its way by about as much again
// as it does. A crease between faces has flats beside it, whose lines sum to
// about 0 either way. So e is a turning surface's line when on both sides
// those two lines together bend e's way by at least kTurningSideShare of
// e's angle `a`, and neither is a theta_u-strong crease (a chamfer's other
// line is a feature, not a turning surface).
//
// `angle` the crease angles judged (line averages on noisy ground),
// `face_angle` the true ones, `convexity` by edge (+1, -1, 0), `side` e's
// across neighbours (edge_across::Across), `min_cos` the across cone.
// Cost: two more across searches (bounded as Across is) per asked edge.
inline constexpr double kTurningSideShare = 0.4;

bool TurnsOnBothSides(const TriMesh& mesh, const std::vector<double>& angle,
                      const std::vector<double>& face_angle,
                      const std::vector<int8_t>& convexity, double upper_rad,
                      double min_cos, bool along_faces, int e, double a,
                      const edge_across::Neighbour (&side)[2]);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_TURNING_SIDES_H_
