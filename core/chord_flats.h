#ifndef RIDGELINE_CORE_CHORD_FLATS_H_
#define RIDGELINE_CORE_CHORD_FLATS_H_

#include <cstdint>
#include <vector>

#include "core/measures.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Chord flats (docs/DETECTOR.md, "Edge contrast"; DetectOptions::Rules::
// chord_flats): the two lines where a flat milled on a cylinder (a wrench
// flat, a D flat) meets it are creases, though each is a like line of the
// other across the flat and no single-edge contrast (edge_contrast.h) can
// take either.
//
// Such a flat is a chord of the cylinder: every vertex of it lies on the
// cylinder, so locally it reads as a cylinder with one huge facet, and a
// flat whose lines fold below theta_u seeds nothing (26 degrees on a
// dead centre's r10 body, 30 on a shaft's r8). What tells it from a facet
// is the cylinder's own facets beside it. One face is cut by one
// tessellator under one tolerance, so the facets of one cylinder are cut
// alike: their lines fold alike (a facet line of a cylinder folds by the
// mean of its two bands' angular widths). A line between a plane band and
// a cylinder folds by half the band's angular width plus half a facet's;
// when it folds kChordFlatFoldRatio times the cylinder's next facet line,
// the band is at least 2 kChordFlatFoldRatio - 1 = 4 times as wide round
// the axis as the facets beside it, and its chord stands 16 times as far
// off the arc: no tessellation of that cylinder cut it. The test, on both
// lines of the band (each seen from its own cylinder side):
//  - the band between the two lines is one plane: the walk across it
//    (edge_across.h, Across, as on noisy ground: it stops at the first edge
//    of kFlatBandMaxDeg) meets no edge of a degree before the other line;
//  - the two lines are alike (face angles within kSimilarRatio, the same
//    convexity) and parallel within kChordFlatParallelDeg;
//  - beyond each line, away from the band, the first two lines met are a
//    cylinder's facet lines parallel to it: in the across cone
//    (kAcrossMaxDeg), their faces within kChordFlatTiltDeg of parallel to
//    the line (a cylinder about an axis along it, whether its facets are
//    strips or gmsh's irregular triangles, whose edges stray 25 degrees
//    from the axis), bending the same way as the line, alike; the
//    first folds kChordFlatFoldRatio times less than the line, and its band
//    is kChordFlatFoldRatio times narrower than the flat.
// A coarse cylinder's facet lines fold alike (ratio 1) and stay facet
// lines; a plane tangent to a cylinder folds half a facet, less than the
// next facet line; a fillet's facet lines fold alike.
//
// Holed flats (DetectOptions::Rules::holed_flats): a hole or pocket cut
// into the flat (tests/data/cad_holdout13's hex standoff, a cross hole
// through two flats) stops the walk across it at the hole's rim, an edge
// of theta_u or more, before the other line. Then the line is judged on
// its own side alone: the plane band reaching to the rim must still be
// kChordFlatFoldRatio times as wide as the first facet band beyond the
// line, which must fold kChordFlatFoldRatio times less than the line. A
// tangent plane folds half a facet, less than the next facet line, so
// only a plane cutting the cylinder at a crease passes; the other line's
// likeness is the evidence the hole takes away, not the depth.
//
// Only clean ground (a noisy edge's neighbours are noise) and shallow
// edges (kCrispMinDeg <= A < theta_u) that are not crisp already; the
// flats' lines of theta_u or more seed by the paper's rule (a clevis pin's
// 50-degree wrench flats).
inline constexpr double kChordFlatFoldRatio = 2.5;
inline constexpr double kChordFlatParallelDeg = 5.0;
inline constexpr double kChordFlatTiltDeg = 3.0;

// The edges on chord flats' lines (header), ascending. `angle` is the
// crease angle judged (by edge index), `face_angle` the true one (line
// points, straight_lines.h), `upper_rad` theta_u; `noisy_edge` (by edge
// index; null: none) is LocalNoise::noisy_edge; `crisp` (ascending) the
// crisp edges already found, not asked again; `holed`: holed_flats. `among`
// (ascending; null: every edge) are the edges asked: it must hold every edge
// of `angle` in [kCrispMinDeg, upper_rad), as EdgeContrast::judged does when
// theta_l is at most kCrispMinDeg. Cost: an O(n) scan without `among`; per
// shallow clean edge, at most six bounded walks (kMaxBandFaces faces each).
std::vector<int> ChordFlatEdges(const TriMesh& mesh, const MeshMeasures& m,
                                const std::vector<double>& angle,
                                double upper_rad,
                                const std::vector<uint8_t>* noisy_edge,
                                const std::vector<int>& crisp, bool holed,
                                const std::vector<int>* among = nullptr);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CHORD_FLATS_H_
