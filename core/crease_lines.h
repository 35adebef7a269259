#ifndef RIDGELINE_CORE_CREASE_LINES_H_
#define RIDGELINE_CORE_CREASE_LINES_H_

#include <cstdint>
#include <vector>

#include "core/edge_across.h"
#include "core/measures.h"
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
// Ended lines (DetectOptions::Rules::ended_lines): a shorter line counts
// too when it is straight (every join within kCreaseLineStraightDeg, crisp's
// straight on), both its ends lie on theta_u-strong creases (a chamfer runs
// from one face of the part to another) and each of its edges lies beside a
// flat that a theta_u-strong crease apart from it bounds (that side counts
// 0: a feature explains none of the edge's turning), its other side turning
// kEndedLineFoldRatio times less than it (uniform_circles' like-fold
// factor). A coarse cylinder's facet lines are like folds of one another;
// a chamfer's line between a face and a coarse curved surface is sharper
// than the surface's first facet line (saddle_block's cradle chamfer: 29
// degrees beside 17-21), and the face beyond it ends at the part's outline.
//
// Flanked edges (DetectOptions::Rules::flanked_edges): an edge of such a
// line whose sides are both flats up to theta_u-strong creases apart from
// it (a slot or hole cut into the face beside the line there, the part's
// outline on the other side) has its turning explained by nothing, yet
// shows no shallower side to compare with: it neither speaks for the line
// nor against it. A line of flanked edges and edges beside a flat is
// ended when at least one edge lies beside a flat. All flanked, it is
// not: a coarse cylinder's shallow facet line between two of its sharp
// ones is flanked along its whole length (cad_holdout5's coarse manifold:
// 8 degrees between two of 45).
//
// Sheet bends (DetectOptions::Rules::sheet_bends): an ended line's edges
// both of whose sides explain none of their turning (each side a flat up to
// a theta_u-strong crease apart from the edge, or with unlike_sides a bend
// going back by a like amount) are reported apart (CreaseLineEdges'
// `unexplained`): such an edge is where two planar faces of the part meet,
// no facet of a smooth surface, whose facet lines lean on like folds
// beside them. The rung rule (falseness.h, IsRung) spares a piece of them.
//
// Sheet corners (DetectOptions::Rules::sheet_corners; CreaseLineEdges'
// `sheet_corners`): a sheet bend is not asked to be sharper than another
// sheet bend meeting its end, and its ends are scanned up to
// kSheetCornerMaxValence edges though they are hubs. Two sheet bends
// meeting at a vertex are two bends of one sheet turning a corner (a sunk
// pocket's rim lines, tests/data/cad_holdout14's con_rod: each rim one
// 30-degree edge meeting the next, as sharp, at the pocket's corner), no
// facet line crossing a crease; a smooth surface's facet lines are no
// sheet bends (like folds beside them explain their turning). A chordal
// export fans a planar face from its corners, so a pocket's corner is a
// hub of 18-28 edges.
//
// Only clean ground: a noisy edge's neighbours are noise, and noisy crisp
// has its own floor.
inline constexpr double kCreaseLineSumRatio = 1.1;
// Sheet corners: the valence up to which a sheet bend's end is scanned
// though it is a hub (a planar face's fan meets a pocket's corner).
inline constexpr int kSheetCornerMaxValence = 64;
inline constexpr double kCreaseLineTurnMaxDeg = 45.0;
inline constexpr double kTransverseRatio = 2.0;
// Twice the paper's l = 6: as long as a piece between two weak ends must be
// to survive short-falseness.
inline constexpr int kCreaseLineMinEdges = 12;
inline constexpr double kCreaseLineStraightDeg = 20.0;
inline constexpr double kEndedLineFoldRatio = 1.25;

// An edge crisp might have taken (kCrispMinDeg <= A < theta_u, clean
// ground) with the face angles of its across neighbours (0: none).
struct CreaseLineContender {
  int edge;
  double side_angle[2];
  // With ended lines: a side beside a flat up to a theta_u-strong crease,
  // the other side kEndedLineFoldRatio times shallower (that side's
  // side_angle then 0).
  bool beside_flat = false;
  // With flanked edges: both sides flats up to theta_u-strong creases
  // apart from the edge (both side_angle then 0).
  bool flanked = false;
  // Both sides flats up to such creases or unlike (sheet bends, header).
  bool unexplained = false;
  // With chamfer bands: a chamfer band's line (chamfer_bands.h), its
  // flanks read already, so the edges meeting it are not asked to be
  // shallower (a graded cylinder's facet edges meet a shallow crease at
  // any angle, folding as its facets do).
  bool band = false;
};

// With ended lines: the contender of `edge` (face angle `angle`, across
// neighbours `side`), a side whose neighbour is a theta_u-strong crease
// apart from the edge (SharesVertex, edge_contrast.h) taken as a flat up to
// another feature, which explains none of the edge's turning (0). It lies
// beside such a flat when its other side turns kEndedLineFoldRatio times
// less than it, by that side's own face angle: two strong creases either
// side are a coarse cylinder's facet lines as often as a face's outline
// (cad_holdout5's coarse manifold has an 8-degree facet line between two
// of 45).
//
// Unlike sides (DetectOptions::Rules::unlike_sides; `bends` non-null): a
// side whose neighbour bends the other way than the edge, by a like amount
// (within kSimilarRatio, under theta_u), explains none of the edge's
// turning either and counts 0, as a flat up to a feature does. A smooth
// surface's facet line is explained by the like folds of the bands beside
// it; a band whose two lines bend opposite ways by about as much turns the
// normal back, which no convex or concave surface's facet does. So an edge
// lies beside a flat also when one side is unlike and the other is a flat
// up to a feature, unlike, or turns kEndedLineFoldRatio times less than
// it: a sheet's bend between a face and a joggle's ramp, whose far bend
// goes back.
struct SideBends {
  int edge = 0;          // EdgeConvexity of the edge.
  int side[2] = {0, 0};  // Of each side's neighbour; 0: none.
};
CreaseLineContender EndedLineContender(const TriMesh& mesh,
                                       const std::vector<double>& face_angle,
                                       double angle, double upper_rad, int edge,
                                       const edge_across::Neighbour (&side)[2],
                                       const SideBends* bends = nullptr);
// The same, the bends read from the geometry (EdgeConvexity; on a noisy
// mesh `convexity`, LineAverage::convexity, when non-null) when `unlike`;
// `flanked` false clears CreaseLineContender::flanked (the rule off).
// With `bands` (DetectOptions::Rules::chamfer_bands), an edge on a chamfer
// band (chamfer_bands.h) lies beside a flat with both sides counting 0, and
// is unexplained: the band's far line is a crease too, no facet line.
// With `beads` too, a bead band's line (chamfer_bands.h, bead bands) is one.
CreaseLineContender EndedLineContender(const TriMesh& mesh,
                                       const MeshMeasures& m,
                                       const std::vector<int8_t>* convexity,
                                       bool unlike, bool flanked, bool bands,
                                       double angle, double upper_rad, int edge,
                                       const edge_across::Neighbour (&side)[2],
                                       bool beads = false);

// The contenders that lie on crease lines (header), ascending by edge.
// `angle` is the crease angle judged (by edge index), `face_angle` the true
// one (MeshMeasures::face_angle, for line points), `upper_rad` theta_u: a
// theta_u-strong edge meeting the line is a feature, not a facet line.
// With `ended_only`, the ended lines (header) and no others: the contenders
// are then EndedLineContender's, whose flat sides count 0, and closed or
// long lines are judged by the true sides alone (a separate call); the
// returned edges whose contenders are `unexplained` are also appended to
// `unexplained` when non-null (sheet bends, header).
// Cost: O(valence) per contender, a sort of the qualifying edges' ends.
std::vector<int> CreaseLineEdges(
    const TriMesh& mesh, const std::vector<double>& angle,
    const std::vector<double>& face_angle, double upper_rad,
    const std::vector<CreaseLineContender>& contenders, bool ended_only,
    std::vector<int>* unexplained = nullptr, bool sheet_corners = false);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CREASE_LINES_H_
