#include "proto/draco_codec.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"
#include "draco/attributes/geometry_attribute.h"
#include "draco/attributes/point_attribute.h"
#include "draco/compression/encode.h"
#include "draco/core/encoder_buffer.h"
#include "draco/mesh/mesh.h"
#include "proto/draco_header.h"
#include "proto/draco_layout.h"

namespace ridgeline {
namespace {

using draco_layout::DecodeChecked;
using draco_layout::kCornerOrders;
using draco_layout::kExtraFacesKey;
using draco_layout::kFaceOrderKey;
using draco_layout::kLooseIdsKey;
using draco_layout::kLoosePositionsKey;
using draco_layout::kVertexCountKey;
using draco_layout::kVertexIdName;
using draco_layout::LooseVertices;

constexpr uint32_t kNoPoint = std::numeric_limits<uint32_t>::max();

// Only vertices some face uses become Draco points (Draco refuses a
// sequential mesh with more points than corners, and edgebreaker would drop
// them anyway): each used vertex's point, in vertex order, kNoPoint for
// the others. `points` receives how many.
std::vector<uint32_t> PointOfVertex(const MeshArrays& mesh, uint32_t* points) {
  std::vector<uint32_t> point_of(mesh.positions.size(), kNoPoint);
  for (const auto& triangle : mesh.triangles) {
    for (uint32_t v : triangle) point_of[v] = 0;
  }
  *points = 0;
  for (uint32_t& p : point_of) {
    if (p != kNoPoint) p = (*points)++;
  }
  return point_of;
}

// Adds the position attribute (float64 when lossless, else float32 for
// Draco to quantize) and the vertex-id attribute to `out`, and fills both
// for every vertex that is a point; the others go to `loose`. Returns the
// vertex-id attribute's id.
absl::StatusOr<int> AddPointAttributes(const MeshArrays& mesh,
                                       const std::vector<uint32_t>& point_of,
                                       bool lossless, draco::Mesh* out,
                                       LooseVertices* loose) {
  const uint32_t points = out->num_points();
  draco::GeometryAttribute position_spec;
  position_spec.Init(draco::GeometryAttribute::POSITION, nullptr, 3,
                     lossless ? draco::DT_FLOAT64 : draco::DT_FLOAT32, false,
                     lossless ? sizeof(double) * 3 : sizeof(float) * 3, 0);
  const int position_id = out->AddAttribute(position_spec, true, points);
  draco::GeometryAttribute id_spec;
  id_spec.Init(draco::GeometryAttribute::GENERIC, nullptr, 1, draco::DT_UINT32,
               false, sizeof(uint32_t), 0);
  const int id_id = out->AddAttribute(id_spec, true, points);
  if (position_id < 0 || id_id < 0) {
    return absl::InternalError("Draco refused the mesh's attributes");
  }
  draco::PointAttribute* position = out->attribute(position_id);
  draco::PointAttribute* ids = out->attribute(id_id);
  for (uint32_t i = 0; i < mesh.positions.size(); ++i) {
    const std::array<double, 3>& p = mesh.positions[i];
    if (point_of[i] == kNoPoint) {
      loose->ids.push_back(static_cast<int32_t>(i));
      loose->xyz.insert(loose->xyz.end(), p.begin(), p.end());
      continue;
    }
    const draco::AttributeValueIndex value(point_of[i]);
    if (lossless) {
      position->SetAttributeValue(value, p.data());
    } else {
      const std::array<float, 3> pf = {static_cast<float>(p[0]),
                                       static_cast<float>(p[1]),
                                       static_cast<float>(p[2])};
      position->SetAttributeValue(value, pf.data());
    }
    ids->SetAttributeValue(value, &i);
  }
  return id_id;
}

// The metadata DecodeChecked numbers vertices and faces by: the vertex-id
// attribute's name, the vertex count, the face order and extra faces (when
// non-empty) and the vertices in no face.
void AddNumberingMetadata(int id_attribute, size_t vertices,
                          const std::vector<int32_t>& face_order,
                          const std::vector<int32_t>& extra_faces,
                          const LooseVertices& loose, draco::Mesh* out) {
  auto id_metadata = std::make_unique<draco::AttributeMetadata>();
  id_metadata->AddEntryString("name", kVertexIdName);
  out->AddAttributeMetadata(id_attribute, std::move(id_metadata));
  out->metadata()->AddEntryInt(kVertexCountKey, static_cast<int32_t>(vertices));
  if (!face_order.empty()) {
    out->metadata()->AddEntryIntArray(kFaceOrderKey, face_order);
  }
  if (!extra_faces.empty()) {
    out->metadata()->AddEntryIntArray(kExtraFacesKey, extra_faces);
  }
  if (!loose.ids.empty()) {
    out->metadata()->AddEntryIntArray(kLooseIdsKey, loose.ids);
    out->metadata()->AddEntryDoubleArray(kLoosePositionsKey, loose.xyz);
  }
}

// Draco's encoding of `out` with the method, speed and quantization of
// `options`.
absl::StatusOr<std::string> EncodeWithDraco(const draco::Mesh& out,
                                            const DracoEncodeOptions& options) {
  draco::Encoder encoder;
  encoder.SetEncodingMethod(options.method == DracoMethod::kEdgebreaker
                                ? draco::MESH_EDGEBREAKER_ENCODING
                                : draco::MESH_SEQUENTIAL_ENCODING);
  encoder.SetSpeedOptions(options.speed, options.speed);
  if (options.quantization_bits.has_value()) {
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION,
                                     *options.quantization_bits);
  }
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(out, &buffer);
  if (!status.ok()) {
    return absl::InternalError(
        absl::StrCat("Draco encoding failed: ", status.error_msg_string()));
  }
  return std::string(buffer.data(), buffer.size());
}

// One Draco encoding of `mesh`, with `face_order` / `extra_faces` metadata
// when non-empty. Inputs are already checked.
absl::StatusOr<std::string> EncodeOnce(
    const MeshArrays& mesh, const DracoEncodeOptions& options,
    const std::vector<int32_t>& face_order,
    const std::vector<int32_t>& extra_faces) {
  uint32_t points = 0;
  const std::vector<uint32_t> point_of = PointOfVertex(mesh, &points);
  draco::Mesh out;
  out.set_num_points(points);
  LooseVertices loose;
  RIDGELINE_ASSIGN_OR_RETURN(
      const int id_attribute,
      AddPointAttributes(mesh, point_of, !options.quantization_bits.has_value(),
                         &out, &loose));
  AddNumberingMetadata(id_attribute, mesh.positions.size(), face_order,
                       extra_faces, loose, &out);
  out.SetNumFaces(mesh.triangles.size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const std::array<uint32_t, 3>& t = mesh.triangles[f];
    out.SetFace(
        draco::FaceIndex(static_cast<uint32_t>(f)),
        {draco::PointIndex(point_of[t[0]]), draco::PointIndex(point_of[t[1]]),
         draco::PointIndex(point_of[t[2]])});
  }
  return EncodeWithDraco(out, options);
}

// Draco may reorder faces, rotate their corners and drop degenerate ones.
// Matching the decoded faces back to the input (by vertex set, in order for
// duplicates) gives the metadata that undoes all three. Empty outputs when
// nothing needs undoing.
absl::Status FaceOrderFor(const MeshArrays& input, const MeshArrays& decoded,
                          std::vector<int32_t>* face_order,
                          std::vector<int32_t>* extra_faces) {
  std::map<std::array<uint32_t, 3>, std::deque<uint32_t>> by_vertex_set;
  for (uint32_t f = 0; f < input.triangles.size(); ++f) {
    std::array<uint32_t, 3> key = input.triangles[f];
    std::sort(key.begin(), key.end());
    by_vertex_set[key].push_back(f);
  }
  std::vector<bool> matched(input.triangles.size(), false);
  bool identity = decoded.triangles.size() == input.triangles.size();
  face_order->clear();
  extra_faces->clear();
  for (size_t k = 0; k < decoded.triangles.size(); ++k) {
    std::array<uint32_t, 3> key = decoded.triangles[k];
    std::sort(key.begin(), key.end());
    auto it = by_vertex_set.find(key);
    if (it == by_vertex_set.end() || it->second.empty()) {
      return absl::InternalError(absl::StrCat("Draco produced face ", k,
                                              ", which is not in the input"));
    }
    const uint32_t f = it->second.front();
    it->second.pop_front();
    matched[f] = true;
    int order = -1;
    for (int p = 0; p < 6 && order < 0; ++p) {
      bool same = true;
      for (int i = 0; i < 3; ++i) {
        same = same && input.triangles[f][i] ==
                           decoded.triangles[k][kCornerOrders[p][i]];
      }
      if (same) order = p;
    }
    identity = identity && f == k && order == 0;
    face_order->push_back(static_cast<int32_t>(8 * f + order));
  }
  for (uint32_t f = 0; f < input.triangles.size(); ++f) {
    if (matched[f]) continue;
    extra_faces->push_back(static_cast<int32_t>(f));
    for (uint32_t v : input.triangles[f]) {
      extra_faces->push_back(static_cast<int32_t>(v));
    }
  }
  if (identity) face_order->clear();
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::string> EncodeDracoMesh(const MeshArrays& mesh,
                                            const DracoEncodeOptions& options) {
  const size_t n = mesh.positions.size();
  if (n > static_cast<size_t>(std::numeric_limits<int32_t>::max())) {
    return absl::InvalidArgumentError(
        absl::StrCat("a Draco mesh holds at most 2^31-1 vertices, got ", n));
  }
  if (options.quantization_bits.has_value() &&
      (*options.quantization_bits < 1 || *options.quantization_bits > 30)) {
    return absl::InvalidArgumentError(
        absl::StrCat("quantization bits must be in [1, 30], got ",
                     *options.quantization_bits));
  }
  if (options.speed < 0 || options.speed > 10) {
    return absl::InvalidArgumentError(
        absl::StrCat("Draco speed must be in [0, 10], got ", options.speed));
  }
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (uint32_t v : mesh.triangles[f]) {
      if (v >= n) {
        return absl::InvalidArgumentError(
            absl::StrCat("face ", f, " has vertex index ", v, " but there are ",
                         n, " vertices"));
      }
    }
  }

  if (mesh.triangles.empty()) {
    return absl::InvalidArgumentError("the mesh has no faces");
  }
  if (mesh.triangles.size() >
      static_cast<size_t>(std::numeric_limits<int32_t>::max() / 8)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "a Draco mesh holds at most 2^28 faces, got ", mesh.triangles.size()));
  }
  RIDGELINE_ASSIGN_OR_RETURN(std::string first,
                             EncodeOnce(mesh, options, {}, {}));
  RIDGELINE_ASSIGN_OR_RETURN(MeshArrays decoded, DecodeChecked(first));
  std::vector<int32_t> face_order;
  std::vector<int32_t> extra_faces;
  RIDGELINE_RETURN_IF_ERROR(
      FaceOrderFor(mesh, decoded, &face_order, &extra_faces));
  if (face_order.empty() && extra_faces.empty()) return first;
  RIDGELINE_ASSIGN_OR_RETURN(
      std::string second, EncodeOnce(mesh, options, face_order, extra_faces));
  // The metadata must not have changed how Draco coded the connectivity.
  RIDGELINE_ASSIGN_OR_RETURN(MeshArrays check, DecodeChecked(second));
  if (check.triangles != mesh.triangles) {
    return absl::InternalError(
        "Draco's face order changed between two encodings of one mesh");
  }
  return second;
}

}  // namespace ridgeline
