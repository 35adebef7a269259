#ifndef RIDGELINE_CORE_TANGENT_ENDS_H_
#define RIDGELINE_CORE_TANGENT_ENDS_H_

#include <cstdint>
#include <vector>

#include "core/broad_flats.h"
#include "core/measures.h"
#include "core/overfolded_runs.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Tangent ends (docs/DETECTOR.md, "Edge contrast"; DetectOptions::Rules::
// tangent_ends), with smooth_turning. A coarse round ends where it meets a
// face tangent to it, and its last facet line folds half a step: the normal
// turns by the last chord's angle across the chord, by half of it at each of
// the chord's lines, and by nothing across the tangent plane. One circle's
// chords subtend angles in proportion to their widths, so a run's middle g,
// folding a(g) between bands w and w' (its like neighbours' distances),
// gives the band of width w an angle of 2 a(g) w / (w + w'); a neighbour e
// across that band with nothing of the round beyond it (a broad flat there,
// a plane of the part, broad_flats.h; or no like line across its other face,
// a band b wide read as one more chord of the round when at most
// kBandWidthRatio times w, the run rules' factor, as a plane when wider)
// is the round's line there only if it folds about a(g) (w + b) / (w + w')
// (b = 0: a tangent line, half a step). One folding kTangentEndRatio times
// that is no facet line but a crease where
// the round, or what looks like one, meets a face at an angle: a wrench
// flat milled on a coarse shaft (the flat is a chord of the shaft's circle,
// its line the flat's 37 degrees plus half the shaft's facet step), or the
// corner cuts of an upright's top (60 and 30 degrees over bands of 13.9 and
// 36 mm: a round of the 30-degree lines' curvature would end at 8 degrees).
// Such an e is not smooth-turning, and g has no like neighbour on that
// side: a run of two is kept, as a chamfer is. Why it is safe: a tangent
// end folds half a step whatever the chord widths (the share is by width);
// where a round meets a second curved face tangent to it, the line between
// folds less than the steeper face's facet lines (which then are no like
// lines beside it only if they fold less than half of it: then the ratio
// stays under 2); a line with like lines across both faces and no broad
// flat is never asked. kTangentEndRatio = 3 leaves that factor 1.5 for the
// share's small-angle estimate and graded chords. Noise makes one line's
// fold a chance reading, so noisy edges (LocalNoise) are not judged.
inline constexpr double kTangentEndRatio = 3.0;
// The broad flat beyond an end is read over up to this many faces: a
// milled flat split 1-to-4 is four times the faces it was, and a patch cut
// short by broad flats' own cap (kMaxFlatFaces) shows no corners past the
// cut. Asked only of ends that fold 3 times their share, a few a mesh.
inline constexpr int kTangentFlatFaces = 4 * kMaxFlatFaces;

// Of `candidates` (edge contrast's, ascending by edge), the edges of
// `min_angle_rad` (theta_u) or more that are no tangent end of the run
// beside them (header), ascending: once not flattened they seed curves by
// the paper's own rule. `runs`: the candidates with those ends cut off
// (-1) from the middles beside them, and those middles from their sides,
// for the run rules to read. `angle`: the crease angle by edge index
// (radians), as edge contrast reads it; `noisy_edge` (by edge index; null:
// none). Cost: a scan of the candidates and a copy; a broad-flat patch
// (broad_flats.h) only for an end that folds kTangentEndRatio times its
// share even as a tangent line.
std::vector<int> CutUntangentEnds(const TriMesh& mesh,
                                  const MeshMeasures& measures,
                                  const std::vector<double>& angle,
                                  double min_angle_rad,
                                  const std::vector<uint8_t>* noisy_edge,
                                  const std::vector<RunCandidate>& candidates,
                                  std::vector<RunCandidate>& runs);

// Takes `edges` (ascending) out of `from` (ascending).
void DropEdges(const std::vector<int>& edges, std::vector<int>& from);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_TANGENT_ENDS_H_
