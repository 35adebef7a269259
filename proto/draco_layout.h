#ifndef RIDGELINE_PROTO_DRACO_LAYOUT_H_
#define RIDGELINE_PROTO_DRACO_LAYOUT_H_

// How EncodeDracoMesh lays a mesh out in Draco so that DecodeDracoMesh
// gives back the very same arrays (proto/draco_codec.h): the names of the
// vertex-id attribute and of the metadata entries, and the face-order code.
// Internal to proto/draco_codec.cc and proto/draco_decode.cc.

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "core/mesh_arrays.h"

namespace ridgeline {
namespace draco_layout {

inline constexpr char kVertexIdName[] = "ridgeline_vertex_id";
inline constexpr char kVertexCountKey[] = "ridgeline_vertex_count";
// Vertices in no face: their ids and xyz triples, in id order.
inline constexpr char kLooseIdsKey[] = "ridgeline_unreferenced_ids";
inline constexpr char kLoosePositionsKey[] = "ridgeline_unreferenced_positions";
// Entry k: 8 * (input face of decoded face k) + (index into kCornerOrders).
// Absent when Draco kept every face in order.
inline constexpr char kFaceOrderKey[] = "ridgeline_face_order";
// Faces Draco did not encode (it drops degenerate ones): (input face, a, b,
// c) quadruples.
inline constexpr char kExtraFacesKey[] = "ridgeline_extra_faces";

// The six ways to order a triangle's corners: input corner i is decoded
// corner kCornerOrders[p][i].
inline constexpr int kCornerOrders[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1},
                                            {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};

// The vertices in no face, as the metadata carries them.
struct LooseVertices {
  std::vector<int32_t> ids;
  std::vector<double> xyz;  // Three per id.
};

// DecodeDracoMesh without its guard against Draco's allocation failures:
// for the encoder's own check of what Draco made of a mesh.
absl::StatusOr<MeshArrays> DecodeChecked(absl::string_view buffer);

}  // namespace draco_layout
}  // namespace ridgeline

#endif  // RIDGELINE_PROTO_DRACO_LAYOUT_H_
