#ifndef RIDGELINE_CORE_BENT_RUNS_H_
#define RIDGELINE_CORE_BENT_RUNS_H_

#include <cstdint>
#include <vector>

#include "core/overfolded_runs.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Bent runs (docs/DETECTOR.md, "Edge contrast"; DetectOptions::Rules::
// bent_runs): a smooth-turning edge on a curved line whose fold across is
// far coarser, by angle and by chord, than the tessellator's steps along
// that same line is a bent prism's corner, not a facet line.
//
// A bar of hexagonal section bent round an arc (a hex key) is, edge for
// edge, a torus cut into six facets round its tube: its corner circles
// have a like parallel line across each face, and smooth-turning flattens
// them. One tessellator cut the surface both ways, though. Along the
// corner line the mesh steps by the line's own turning d at each vertex,
// its chord (length L) standing (L / 2) tan(d / 4) off the arc; across it
// folds a over the band w, standing (w / 2) tan(a / 4) off (FacetSagitta).
// A tessellator steps each way as far as its two tolerances let it, an
// angle (the fold between facets) and a chord (the sagitta): where the
// angle limits both ways a and d are about equal, where the chord does
// both sagittas are, and where one limits across and the other along, the
// fold ratio a / d or the sagitta ratio is below 1 (the one that limits
// across is at its bound, the one along at most there). So a facet line
// never folds kBentRunRatio times the line's steps along AND stands off
// kBentRunRatio times as far: an edge that does was no smooth face's facet
// line. The bent hex key's fine mesh (tests/data/cad_holdout14,
// hex_key_fine10) steps 5 degrees along its 60-degree corner circles, 0.002
// mm off the arc against 0.39 across. The line must turn: a straight line
// (a cylinder's facet line, or a hexagonal bar's) is cut along wherever its
// ends fall, at no tolerance, and kMinBentDeg keeps such lines out.
//
// The line's steps are read past line points (straight_lines.h): split
// 1-to-4, a corner edge's halves still step as the edge did. Its turning is
// the larger of its two ends' (the line's first edge where a bend meets a
// straight leg turns at one end only), each the least turning, within
// kAlongMaxDeg of straight, into an edge folding within kSimilarRatio of
// it. A run is taken whole or not at all (KeepWholeRuns), as overfolded
// runs are. Only clean edges of theta_u or more are taken: they seed
// curves by the paper's own rule once not flattened.
inline constexpr double kBentRunRatio = 3.0;
inline constexpr double kMinBentDeg = 2.0;

// Of `candidates` (smooth-turning ones, any order; folds `angle` by edge
// index, radians; `face_angle` MeshMeasures::face_angle for the line
// points), the bent runs' edges (header), ascending. Noisy edges
// (`noisy_edge`; null: none) are never taken. O(candidates * valence *
// kMaxLineSteps).
std::vector<int> BentRunEdges(const TriMesh& mesh,
                              const std::vector<RunCandidate>& candidates,
                              const std::vector<double>& angle,
                              const std::vector<double>& face_angle,
                              const std::vector<uint8_t>* noisy_edge,
                              double min_angle_rad);

// Takes the bent runs' edges among the smooth-turning candidates out of
// `smooth_turning` (edge indices, ascending; `candidates` ascending by
// edge): they are bent prisms' corner lines, no facet lines.
void DropBentRuns(const TriMesh& mesh,
                  const std::vector<RunCandidate>& candidates,
                  const std::vector<double>& angle,
                  const std::vector<double>& face_angle,
                  const std::vector<uint8_t>* noisy_edge, double min_angle_rad,
                  std::vector<int>& smooth_turning);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_BENT_RUNS_H_
