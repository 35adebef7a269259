#ifndef RIDGELINE_CORE_DISK_RIMS_H_
#define RIDGELINE_CORE_DISK_RIMS_H_

#include <vector>

#include "core/edge_across.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Ridgeline's disk-rim rule (docs/DETECTOR.md, "Edge contrast";
// DetectOptions::Rules::disk_rims): is the like edge `far`, found across
// edge e on one side (edge_across.h), e's own rim going round a disk (flat
// or shallow) rather than the next facet line of a smooth surface? It is when
// the band between is at least kFarRimAspect times as wide as e's straight line
// is long (StraightLineLength, by `face_angle`) and a walk along e's curve
// reaches far: from each end of e, on to the edge at that vertex whose face
// angle is within kSimilarRatio of e's and which turns least, by at most
// kRimMaxTurnDeg, for at most kRimMaxSteps edges each way.
//
// Why. The smooth-turning rule (edge_contrast.h) reads an edge with a like
// parallel edge across each face as a facet line of a coarse cylinder,
// cone or fillet. A small flat disk between two sharp creases has that
// shape too: a drill point ground flat at its tip (tests/data/cad_holdout5,
// manifold) puts a 31-degree circle 1.6 mm across, whose chords see their
// own circle's far side across the disk, and the 59-degree circle of the
// cone's other end across the cone, similar by a factor 1.9 and within the
// bands' factor 3: the disk's circle was a run's middle, and both circles
// were flattened as facet lines. A smooth surface's facet lines are
// distinct lines: the next one is reached from e across a facet, never
// along e's own curve turning gently (a cylinder's rulings meet their
// neighbours only through the rims, at a right angle; a cone's meet at the
// apex, where e goes on straight to the far side). And a facet is no wider
// than its line is long unless the surface is developable, whose rulings
// are long lines: the aspect test asks the walk only for short chords
// across wide bands. O(kRimMaxSteps * valence) when asked.
bool OnOwnRim(const TriMesh& mesh, const std::vector<double>& face_angle, int e,
              const edge_across::Neighbour& far);

// A disk's rim in as few as eight chords turns 45 degrees at each vertex.
inline constexpr double kRimMaxTurnDeg = 45.0;
// Each way along the rim: a circle of up to 128 chords is walked round.
inline constexpr int kRimMaxSteps = 64;

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_DISK_RIMS_H_
