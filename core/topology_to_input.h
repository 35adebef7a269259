#ifndef RIDGELINE_CORE_TOPOLOGY_TO_INPUT_H_
#define RIDGELINE_CORE_TOPOLOGY_TO_INPUT_H_

#include <vector>

#include "core/detection_result.h"
#include "core/feature_topology.h"
#include "core/mesh_intake.h"

namespace ridgeline {

// Maps the mesh-side 0- and 1-features of `topology` to the caller's input
// vertex ids (through intake.input_vertex), removing the copies that vertex
// splitting made, in DetectionResult's canonical form and order: corners by
// vertex (copies of one input vertex keep the highest rank), curves by their
// canonical chain (a link runs from its smaller end; a loop starts at its
// smallest vertex towards its smaller neighbour), each link with its end
// corners as indices into `corners`. Replaces the contents of both outputs.
// Used by the detector and by feature matching, which redoes the topology.
// Cost: O(m log m) for m feature vertices.
void TopologyToInput(const IntakeMesh& intake, const FeatureTopology& topology,
                     std::vector<Corner>& corners,
                     std::vector<FeatureCurve>& curves);

// The canonical form of one chain of input ids (see TopologyToInput).
void CanonicalizeCurve(FeatureCurve& curve);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_TOPOLOGY_TO_INPUT_H_
