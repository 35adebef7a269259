#ifndef RIDGELINE_CORE_CORNER_BRIDGES_H_
#define RIDGELINE_CORE_CORNER_BRIDGES_H_

#include <cstdint>
#include <vector>

#include "core/tri_mesh.h"

namespace ridgeline {

// Corner bridges: Ridgeline's addition to the paper (docs/DETECTOR.md,
// "Corner bridges"; DetectOptions::Rules::corner_bridges). Short-falseness
// and the growing's strength tests are there to drop dangling noise: a
// stray line that starts nowhere. An edge that runs from one corner of the
// kept curves to another is no stray line; it closes a face of the model.
// Where three small chamfers meet, the corner patch is bounded by edges of
// one mesh edge each, reading 35 degrees between 45- and 90-degree lines:
// never theta_u-strong, never the best continuation of the lines through
// their ends, so no curve grows along them, and the faces on both sides
// merge into one.
//
// A bridge is a path of one or two edges, none yet a feature nor on the
// boundary, each of whose crease angle (the angle the curves see: facet lines
// judged smooth read 0) is kBridgeMinDeg or more and at least
// kBridgeStrengthRatio of every feature edge at the path's end it leaves, and
// whose two ends are both corners of the kept curves: rank 3 or more, or rank 2
// where the two feature edges turn by kBridgeCornerTurnDeg or more. It leaves
// every feature edge at its ends turning by kBridgeMinTurnDeg or more (it
// continues no kept curve). A path of two edges goes through a vertex that
// carries no feature edge and no edge of kBridgeMinDeg or more but the
// path's two, nor is a hub (edge_across::IsHub), bending by at most
// kBridgeMaxBendDeg there: gmsh halves the cover's 0.7 mm corner edges. Neither
// end is noisy (`noisy_vertex`, LocalNoise::noisy_vertex; null: clean
// everywhere): on noisy ground a kept curve's kinks are noise. The facet line
// of a cylinder one triangle tall joins its two rims where they go on nearly
// straight (no corner); where a rim turns by kBridgeCornerTurnDeg a vertex, the
// cylinder's facet lines were judged smooth by edge contrast (crease angle 0)
// or were theta_u-strong curves already. Bridges are judged against the
// features as they are when the rule runs, all at once, so the order of edges
// does not matter. `feature` by edge index (AssertedFeatures::feature). Returns
// the bridges' edges, ascending, no repeats. O(n + m), a hub's star scanned
// once.
inline constexpr double kBridgeMinDeg = 30.0;
inline constexpr double kBridgeStrengthRatio = 0.5;
inline constexpr double kBridgeCornerTurnDeg = 45.0;
inline constexpr double kBridgeMinTurnDeg = 30.0;
inline constexpr double kBridgeMaxBendDeg = 30.0;
std::vector<int> CornerBridgeEdges(const TriMesh& mesh,
                                   const std::vector<double>& crease_angle,
                                   const std::vector<uint8_t>& feature,
                                   const std::vector<uint8_t>* noisy_vertex);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CORNER_BRIDGES_H_
