#ifndef RIDGELINE_CORE_FEATURE_GEOMETRY_H_
#define RIDGELINE_CORE_FEATURE_GEOMETRY_H_

#include "core/detection_result.h"
#include "core/mesh_arrays.h"

namespace ridgeline {

struct IntakeMesh;  // core/mesh_intake.h
class EarlyPatchFaces;

// Fills the parts of `result` that describe its features in space, from
// the input positions: corner_positions, curve_geometry (length; convex or
// concave), feature_edge_curves and the patch segmentation
// (core/patch_segmentation.h). `result` must come from detecting `mesh`,
// and `intake` be BuildIntakeMesh(mesh)'s.
//
// Sign: an edge between two faces is convex when the second face's far
// vertex lies behind the first face's plane (by the first face's input
// orientation; on a closed mesh whose signed volume is negative, i.e.
// oriented inwards, the verdict is turned round). A curve takes the sign
// of the length-weighted majority of its edges; kNone when none of its
// edges has exactly two faces.
// Cost: O(F) for F faces, plus sorts of the features and as
// SegmentPatches.
// `early`, when given, joins the patch faces (core/patch_segmentation.h
// EarlyPatchFaces, begun on the same meshes).
void DescribeFeatures(const IntakeMesh& intake, const MeshArrays& mesh,
                      DetectionResult& result,
                      EarlyPatchFaces* early = nullptr);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_FEATURE_GEOMETRY_H_
