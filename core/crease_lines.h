#ifndef RIDGELINE_CORE_CREASE_LINES_H_
#define RIDGELINE_CORE_CREASE_LINES_H_

#include <vector>

#include "core/tri_mesh.h"

namespace ridgeline {

// Crease lines (docs/DETECTOR.md, "Edge contrast"; DetectOptions::Rules::
// crease_lines): shallow creases between two curved surfaces, which crisp's
// single-edge contrast (edge_contrast.h) cannot tell from facet lines. A
// 25-degree rim where a spherical cap meets a cylinder is meshed at 29-33
// degrees with the cap's own facet lines at 9-16 degrees one band away, so
// no ratio of 4 holds; a threshold per mesh finds it at 20-30 degrees.
//
// A facet line of a smooth surface carries part of the turning of the bands
// on each side of it: with bands of widths w and w' either side of its
// neighbour n, n turns by about k (w + w') / 2 and the band between e and n
// gives e about k w / 2: half of A(n) when the bands are even, all of it
// when n is the last facet line before a flat (a fillet's tangent line, whose
// outer band is flat). So a facet line turns by at most its two across
// neighbours together, and by exactly that on a fillet of two facets; an
// edge sharper than kCreaseLineSumRatio times both together (edge_across.h,
// the same search crisp uses) is not explained by the surfaces beside it.
// And the edges that meet it at its
// ends and do not continue it (the other surface's facet lines, a sphere's
// meridians beside its rings) turn by at most half as much: a crease is
// sharp across and along, where a doubly curved surface's ring is as sharp
// as its meridians.
//
// One such edge can be chance on an irregular mesh; a line of them is not.
// Qualifying edges are joined where exactly two meet and continue each
// other (turning by at most kCreaseLineTurnMaxDeg, a coarse octagon's 45,
// face angles within kSimilarRatio); a line counts when it is closed or has
// kCreaseLineMinEdges edges, line points (straight_lines.h) not counted as
// ends of edges, so that a 1-to-4 split does not double its length.
//
// Only clean ground: a noisy edge's neighbours are noise, and noisy crisp
// has its own floor.
inline constexpr double kCreaseLineSumRatio = 1.1;
inline constexpr double kCreaseLineTurnMaxDeg = 45.0;
inline constexpr double kTransverseRatio = 2.0;
// Twice the paper's l = 6: as long as a piece between two weak ends must be
// to survive short-falseness.
inline constexpr int kCreaseLineMinEdges = 12;

// An edge crisp might have taken (kCrispMinDeg <= A < theta_u, clean
// ground) with the face angles of its across neighbours (0: none).
struct CreaseLineContender {
  int edge;
  double side_angle[2];
};

// The contenders that lie on crease lines (header), ascending by edge.
// `angle` is the crease angle judged (by edge index), `face_angle` the true
// one (MeshMeasures::face_angle, for line points), `upper_rad` theta_u: a
// theta_u-strong edge meeting the line is a feature, not a facet line.
// Cost: O(valence) per contender, a sort of the qualifying edges' ends.
std::vector<int> CreaseLineEdges(
    const TriMesh& mesh, const std::vector<double>& angle,
    const std::vector<double>& face_angle, double upper_rad,
    const std::vector<CreaseLineContender>& contenders);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CREASE_LINES_H_
