#ifndef RIDGELINE_CORE_OVERFOLDED_RUNS_H_
#define RIDGELINE_CORE_OVERFOLDED_RUNS_H_

#include <cstdint>
#include <vector>

namespace ridgeline {

// Overfolded runs (docs/DETECTOR.md, "Edge contrast"; DetectOptions::Rules::
// overfolded_runs): a smooth-turning edge that folds far more, and stands
// far farther off its chord, than the mesh's own facet lines do is a
// prism's corner line, not a facet line of a coarse cylinder.
//
// Smooth-turning (edge_contrast.h) reads a run of like parallel lines as
// the facets of a curved surface, and a hexagonal socket or bar taller
// than its faces are wide is, edge for edge, a cylinder cut into six
// facets. One export is one tessellation: every curved face of it was cut
// under the same tolerances, an angle (no two facets of a smooth face
// fold by more than it) and a chord (no facet stands farther than it
// from the surface). A facet line of fold a between bands of width w
// approximates an arc whose chord lies (w / 2) tan(a / 4) off it, its
// sagitta. The mesh's typical facet line (the median over its clean
// smooth-turning edges) shows what its tessellator allowed; an edge that
// folds kOverfoldRatio times that median angle and whose sagitta is
// kOverfoldRatio times the median sagitta breaks both tolerances at once,
// so it was no smooth face's facet line. A small pin cut into six facets
// by a chord tolerance alone stands off its chord no farther than the
// large faces' facets do (a chord tolerance bounds them all alike), and a
// coarse angle setting folds every cylinder alike, so neither is taken.
// gmsh folds the socket screw's shank (r 5) by about 25 degrees, 0.12 mm
// off its chord; its hex socket (4.6 mm flats) folds 60 degrees, 0.62 mm
// off (tests/data/cad_holdout8, socket_screw).
//
// A run is taken whole or not at all: an edge stays taken only while every
// like line across it (`side`, -1: none) is taken too. A prism's corner
// lines are all alike; a lone facet edge of a small coarse ball among
// finer ones (cycloidal.ply) stands off its chord as far by chance, while
// its neighbours do not.
//
// Only edges of theta_u or more are taken (`min_angle_rad`): they seed
// curves by the paper's own rule once not flattened. A mesh needs
// kMinOverfoldSample smooth-turning edges for its medians to speak for its
// tessellation; below that, nothing is taken.
inline constexpr double kOverfoldRatio = 2.0;
inline constexpr int kMinOverfoldSample = 24;

// A smooth-turning candidate of edge contrast (edge_contrast.cc): an edge
// with a like parallel line across one or both of its faces (`side`, -1:
// none there), the width of the wider of its two bands, and each side's
// width (its across neighbour's distance, or as far as it was seen flat)
// and across neighbour's face angle (like or not; -1: none, flat as far as
// it was seen).
struct RunCandidate {
  int edge;
  int side[2];
  double width;
  double side_width[2];
  double side_angle[2];
};

// Whole runs only: drops from `taken` (ascending edge indices) every line of
// `lines` with a like line across it (`side`) not taken, until none is left
// so; edges not in `lines` go too. O(rounds * lines * log).
void KeepWholeRuns(const std::vector<const RunCandidate*>& lines,
                   std::vector<int>& taken);

// The sagitta of a facet line of fold `angle` between bands of `width`.
double FacetSagitta(double angle, double width);

// Of `candidates` (any order; their folds `angle` by edge index, radians),
// the overfolded ones (header), ascending. Noisy edges (`noisy_edge` by
// edge index; null: none) neither count nor are taken. O(n log n) in the
// size of `candidates` (two medians, the runs pruned edge by edge).
std::vector<int> OverfoldedEdges(const std::vector<RunCandidate>& candidates,
                                 const std::vector<double>& angle,
                                 const std::vector<uint8_t>* noisy_edge,
                                 double min_angle_rad);

// Takes the overfolded ones among the smooth-turning candidates out of
// `smooth_turning` (edge indices, ascending; `candidates` ascending by
// edge): they are prism corner lines, no facet lines.
void DropOverfolded(const std::vector<RunCandidate>& candidates,
                    const std::vector<double>& angle,
                    const std::vector<uint8_t>* noisy_edge,
                    double min_angle_rad, std::vector<int>& smooth_turning);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_OVERFOLDED_RUNS_H_
