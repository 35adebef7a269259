#include "proto/draco_codec.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"
#include "core/vertex_weld.h"
#include "draco/attributes/geometry_attribute.h"
#include "draco/attributes/point_attribute.h"
#include "draco/compression/decode.h"
#include "draco/compression/encode.h"
#include "draco/core/decoder_buffer.h"
#include "draco/core/draco_types.h"
#include "draco/core/encoder_buffer.h"
#include "draco/mesh/mesh.h"
#include "draco/metadata/geometry_metadata.h"
#include "proto/draco_header.h"

namespace ridgeline {
namespace {

constexpr char kVertexIdName[] = "ridgeline_vertex_id";
constexpr char kVertexCountKey[] = "ridgeline_vertex_count";
// Vertices in no face: their ids and xyz triples, in id order.
constexpr char kLooseIdsKey[] = "ridgeline_unreferenced_ids";
constexpr char kLoosePositionsKey[] = "ridgeline_unreferenced_positions";
// Entry k: 8 * (input face of decoded face k) + (index into kCornerOrders).
// Absent when Draco kept every face in order.
constexpr char kFaceOrderKey[] = "ridgeline_face_order";
// Faces Draco did not encode (it drops degenerate ones): (input face, a, b,
// c) quadruples.
constexpr char kExtraFacesKey[] = "ridgeline_extra_faces";

absl::Status FromDraco(const draco::Status& status, absl::string_view what) {
  if (status.ok()) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat(what, ": ", status.error_msg_string()));
}

// True if `attribute` can be read at every value index below size() with
// `components` components without leaving its buffer.
bool AttributeStorageIsSound(const draco::PointAttribute& attribute,
                             int components) {
  const draco::DataBuffer* buffer = attribute.buffer();
  if (buffer == nullptr) return false;
  if (attribute.num_components() != components) return false;
  const int64_t value_bytes = static_cast<int64_t>(components) *
                              draco::DataTypeLength(attribute.data_type());
  if (value_bytes <= 0 || attribute.byte_stride() < value_bytes) return false;
  const int64_t needed =
      attribute.byte_offset() +
      static_cast<int64_t>(attribute.size()) * attribute.byte_stride();
  return attribute.byte_offset() >= 0 &&
         needed <= static_cast<int64_t>(buffer->data_size());
}

// Checks that every point of `mesh` maps to a stored value of `attribute`.
absl::Status CheckMapping(const draco::Mesh& mesh,
                          const draco::PointAttribute& attribute,
                          absl::string_view name) {
  const uint32_t points = mesh.num_points();
  if (!attribute.is_mapping_identity() &&
      attribute.indices_map_size() < points) {
    return absl::InvalidArgumentError(
        absl::StrCat("corrupted Draco mesh: the ", name, " attribute maps ",
                     attribute.indices_map_size(), " of ", points, " points"));
  }
  for (uint32_t p = 0; p < points; ++p) {
    const uint32_t value = attribute.mapped_index(draco::PointIndex(p)).value();
    if (value >= attribute.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat("corrupted Draco mesh: point ", p, " maps to ", name,
                       " value ", value, " of ", attribute.size()));
    }
  }
  return absl::OkStatus();
}

using PositionBits = std::array<uint64_t, 3>;

PositionBits BitsOf(const std::array<double, 3>& p) {
  PositionBits bits;
  std::memcpy(bits.data(), p.data(), sizeof(bits));
  return bits;
}

// The six ways to order a triangle's corners: input corner i is decoded
// corner kCornerOrders[p][i].
constexpr int kCornerOrders[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1},
                                     {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};

// Puts faces back in the caller's order and corner rotation, and restores
// faces Draco did not encode (see FaceOrderFor).
absl::Status RestoreFaceOrder(const draco::GeometryMetadata& metadata,
                              MeshArrays* arrays) {
  std::vector<int32_t> order;
  std::vector<int32_t> extra;
  const bool has_order = metadata.GetEntryIntArray(kFaceOrderKey, &order);
  metadata.GetEntryIntArray(kExtraFacesKey, &extra);
  if (!has_order && extra.empty()) return absl::OkStatus();
  const size_t decoded = arrays->triangles.size();
  if (!has_order && decoded > 0) {
    return absl::InvalidArgumentError(
        "the Draco mesh lists extra faces but no face order");
  }
  if (order.size() != decoded || extra.size() % 4 != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("the Draco mesh's face order covers ", order.size(),
                     " of ", decoded, " faces"));
  }
  const size_t total = decoded + extra.size() / 4;
  const uint32_t vertices = static_cast<uint32_t>(arrays->positions.size());
  std::vector<std::array<uint32_t, 3>> faces(total);
  std::vector<bool> filled(total, false);
  for (size_t k = 0; k < decoded; ++k) {
    const uint32_t code = static_cast<uint32_t>(order[k]);
    const uint32_t f = code >> 3;
    const uint32_t p = code & 7;
    if (order[k] < 0 || f >= total || p >= 6 || filled[f]) {
      return absl::InvalidArgumentError(
          absl::StrCat("the Draco mesh's face order entry ", k, " is invalid"));
    }
    for (int i = 0; i < 3; ++i) {
      faces[f][i] = arrays->triangles[k][kCornerOrders[p][i]];
    }
    filled[f] = true;
  }
  for (size_t e = 0; e < extra.size(); e += 4) {
    const int32_t f = extra[e];
    if (f < 0 || static_cast<size_t>(f) >= total || filled[f]) {
      return absl::InvalidArgumentError(
          absl::StrCat("the Draco mesh's extra face ", f, " is invalid"));
    }
    for (int i = 0; i < 3; ++i) {
      if (extra[e + 1 + i] < 0 ||
          static_cast<uint32_t>(extra[e + 1 + i]) >= vertices) {
        return absl::InvalidArgumentError(absl::StrCat(
            "the Draco mesh's extra face ", f, " uses an unknown vertex"));
      }
      faces[f][i] = static_cast<uint32_t>(extra[e + 1 + i]);
    }
    filled[f] = true;
  }
  for (size_t f = 0; f < total; ++f) {
    if (!filled[f]) {
      return absl::InvalidArgumentError(
          absl::StrCat("the Draco mesh's face order misses face ", f));
    }
  }
  arrays->triangles = std::move(faces);
  return absl::OkStatus();
}

absl::StatusOr<MeshArrays> DecodeChecked(absl::string_view buffer) {
  // Draco sizes its arrays from these counts before reading any data: a
  // short buffer must not make it allocate gigabytes.
  RIDGELINE_RETURN_IF_ERROR(ReadDracoDeclaredCounts(buffer).status());

  draco::DecoderBuffer mesh_buffer;
  mesh_buffer.Init(buffer.data(), buffer.size());
  draco::Decoder decoder;
  auto mesh_or = decoder.DecodeMeshFromBuffer(&mesh_buffer);
  if (!mesh_or.ok()) {
    return FromDraco(mesh_or.status(), "malformed Draco mesh");
  }
  const draco::Mesh& mesh = *mesh_or.value();
  const uint32_t points = mesh.num_points();

  const draco::PointAttribute* position =
      mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (position == nullptr) {
    return absl::InvalidArgumentError("the Draco mesh has no positions");
  }
  if (!AttributeStorageIsSound(*position, 3)) {
    return absl::InvalidArgumentError(
        "corrupted Draco mesh: positions are not three components per value "
        "within their buffer");
  }
  if (absl::Status s = CheckMapping(mesh, *position, "position"); !s.ok()) {
    return s;
  }
  for (uint32_t f = 0; f < mesh.num_faces(); ++f) {
    const draco::Mesh::Face& face = mesh.face(draco::FaceIndex(f));
    for (int c = 0; c < 3; ++c) {
      if (face[c].value() >= points) {
        return absl::InvalidArgumentError(
            absl::StrCat("corrupted Draco mesh: face ", f, " uses point ",
                         face[c].value(), " of ", points));
      }
    }
  }

  std::vector<std::array<double, 3>> point_xyz(points);
  for (uint32_t p = 0; p < points; ++p) {
    if (!position->ConvertValue<double>(
            position->mapped_index(draco::PointIndex(p)), 3,
            point_xyz[p].data())) {
      return absl::InvalidArgumentError(absl::StrCat(
          "the Draco mesh's positions have an unusable type at point ", p));
    }
  }

  MeshArrays arrays;
  std::vector<uint32_t> vertex_of_point(points);
  const int id_attribute_id =
      mesh.GetAttributeIdByMetadataEntry("name", kVertexIdName);
  if (id_attribute_id >= 0) {
    const draco::PointAttribute* ids = mesh.attribute(id_attribute_id);
    int32_t count = -1;
    if (mesh.GetMetadata() == nullptr ||
        !mesh.GetMetadata()->GetEntryInt(kVertexCountKey, &count) ||
        count < 0) {
      return absl::InvalidArgumentError(absl::StrCat(
          "the Draco mesh has a ", kVertexIdName, " attribute but no valid ",
          kVertexCountKey, " metadata"));
    }
    if (ids == nullptr || ids->data_type() != draco::DT_UINT32 ||
        !AttributeStorageIsSound(*ids, 1)) {
      return absl::InvalidArgumentError(
          absl::StrCat("the Draco mesh's ", kVertexIdName,
                       " attribute is not one uint32 per value"));
    }
    if (absl::Status s = CheckMapping(mesh, *ids, kVertexIdName); !s.ok()) {
      return s;
    }
    std::vector<int32_t> loose_ids;
    std::vector<double> loose_xyz;
    mesh.GetMetadata()->GetEntryIntArray(kLooseIdsKey, &loose_ids);
    mesh.GetMetadata()->GetEntryDoubleArray(kLoosePositionsKey, &loose_xyz);
    // Every vertex is a point or an unreferenced entry: a larger count is
    // corruption, and must not size an allocation.
    if (static_cast<uint64_t>(count) > points + loose_ids.size()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "the Draco mesh declares ", count, " vertices but carries only ",
          points + loose_ids.size()));
    }
    arrays.positions.resize(count);
    std::vector<bool> placed(count, false);
    for (uint32_t p = 0; p < points; ++p) {
      uint32_t id = 0;
      ids->GetValue(ids->mapped_index(draco::PointIndex(p)), &id);
      if (id >= static_cast<uint32_t>(count)) {
        return absl::InvalidArgumentError(
            absl::StrCat("Draco point ", p, " has vertex id ", id,
                         " but the mesh declares ", count, " vertices"));
      }
      if (placed[id] && BitsOf(arrays.positions[id]) != BitsOf(point_xyz[p])) {
        return absl::InvalidArgumentError(
            absl::StrCat("vertex id ", id,
                         " is carried by Draco points with different "
                         "positions"));
      }
      arrays.positions[id] = point_xyz[p];
      placed[id] = true;
      vertex_of_point[p] = id;
    }
    if (loose_xyz.size() != 3 * loose_ids.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat("the Draco mesh's ", kLooseIdsKey, " and ",
                       kLoosePositionsKey, " metadata disagree in length"));
    }
    for (size_t i = 0; i < loose_ids.size(); ++i) {
      const int32_t id = loose_ids[i];
      const std::array<double, 3> xyz = {loose_xyz[3 * i], loose_xyz[3 * i + 1],
                                         loose_xyz[3 * i + 2]};
      if (id < 0 || id >= count) {
        return absl::InvalidArgumentError(
            absl::StrCat("the Draco mesh's unreferenced vertex id ", id,
                         " is out of range"));
      }
      // Sequential coding keeps unreferenced points, so both may be present.
      if (placed[id] && BitsOf(arrays.positions[id]) != BitsOf(xyz)) {
        return absl::InvalidArgumentError(
            absl::StrCat("the Draco mesh gives two positions for vertex ", id));
      }
      arrays.positions[id] = xyz;
      placed[id] = true;
    }
    for (int32_t id = 0; id < count; ++id) {
      if (!placed[id]) {
        return absl::InvalidArgumentError(
            absl::StrCat("the Draco mesh gives no position for vertex ", id));
      }
    }
  } else {
    // A foreign encoder: Draco splits a vertex into several points at
    // attribute seams (normals, texture coordinates); identical positions
    // are one vertex again.
    // A sort, not a hash: no choice of positions makes it slow.
    arrays.positions = std::move(point_xyz);
    vertex_of_point = WeldVertices(arrays, 0);
  }

  arrays.triangles.resize(mesh.num_faces());
  for (uint32_t f = 0; f < mesh.num_faces(); ++f) {
    const draco::Mesh::Face& face = mesh.face(draco::FaceIndex(f));
    for (int c = 0; c < 3; ++c) {
      arrays.triangles[f][c] = vertex_of_point[face[c].value()];
    }
  }
  if (id_attribute_id >= 0) {
    if (absl::Status s = RestoreFaceOrder(*mesh.GetMetadata(), &arrays);
        !s.ok()) {
      return s;
    }
  }
  return arrays;
}

// One Draco encoding of `mesh`, with `face_order` / `extra_faces` metadata
// when non-empty. Inputs are already checked.
absl::StatusOr<std::string> EncodeOnce(
    const MeshArrays& mesh, const DracoEncodeOptions& options,
    const std::vector<int32_t>& face_order,
    const std::vector<int32_t>& extra_faces) {
  const size_t n = mesh.positions.size();
  // Only vertices some face uses become points: Draco refuses a
  // sequential mesh with more points than corners, and edgebreaker would
  // drop them anyway. The others travel in the metadata.
  constexpr uint32_t kNoPoint = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> point_of(n, kNoPoint);
  for (const auto& t : mesh.triangles) {
    for (uint32_t v : t) point_of[v] = 0;
  }
  uint32_t points = 0;
  for (uint32_t& p : point_of) {
    if (p != kNoPoint) p = points++;
  }

  draco::Mesh out;
  out.set_num_points(points);
  const bool lossless = !options.quantization_bits.has_value();
  draco::GeometryAttribute position_spec;
  position_spec.Init(draco::GeometryAttribute::POSITION, nullptr, 3,
                     lossless ? draco::DT_FLOAT64 : draco::DT_FLOAT32, false,
                     lossless ? sizeof(double) * 3 : sizeof(float) * 3, 0);
  const int position_id = out.AddAttribute(position_spec, true, points);
  draco::GeometryAttribute id_spec;
  id_spec.Init(draco::GeometryAttribute::GENERIC, nullptr, 1, draco::DT_UINT32,
               false, sizeof(uint32_t), 0);
  const int id_id = out.AddAttribute(id_spec, true, points);
  if (position_id < 0 || id_id < 0) {
    return absl::InternalError("Draco refused the mesh's attributes");
  }
  draco::PointAttribute* position = out.attribute(position_id);
  draco::PointAttribute* ids = out.attribute(id_id);
  std::vector<int32_t> loose_ids;
  std::vector<double> loose_xyz;
  for (uint32_t i = 0; i < n; ++i) {
    const std::array<double, 3>& p = mesh.positions[i];
    if (point_of[i] == kNoPoint) {
      loose_ids.push_back(static_cast<int32_t>(i));
      loose_xyz.insert(loose_xyz.end(), p.begin(), p.end());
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
  auto id_metadata = std::make_unique<draco::AttributeMetadata>();
  id_metadata->AddEntryString("name", kVertexIdName);
  out.AddAttributeMetadata(id_id, std::move(id_metadata));
  out.metadata()->AddEntryInt(kVertexCountKey, static_cast<int32_t>(n));
  if (!face_order.empty()) {
    out.metadata()->AddEntryIntArray(kFaceOrderKey, face_order);
  }
  if (!extra_faces.empty()) {
    out.metadata()->AddEntryIntArray(kExtraFacesKey, extra_faces);
  }
  if (!loose_ids.empty()) {
    out.metadata()->AddEntryIntArray(kLooseIdsKey, loose_ids);
    out.metadata()->AddEntryDoubleArray(kLoosePositionsKey, loose_xyz);
  }

  out.SetNumFaces(mesh.triangles.size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const std::array<uint32_t, 3>& t = mesh.triangles[f];
    out.SetFace(
        draco::FaceIndex(static_cast<uint32_t>(f)),
        {draco::PointIndex(point_of[t[0]]), draco::PointIndex(point_of[t[1]]),
         draco::PointIndex(point_of[t[2]])});
  }

  draco::Encoder encoder;
  encoder.SetEncodingMethod(options.method == DracoMethod::kEdgebreaker
                                ? draco::MESH_EDGEBREAKER_ENCODING
                                : draco::MESH_SEQUENTIAL_ENCODING);
  encoder.SetSpeedOptions(options.speed, options.speed);
  if (!lossless) {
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
  std::vector<bool> referenced(n, false);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (uint32_t v : mesh.triangles[f]) {
      if (v >= n) {
        return absl::InvalidArgumentError(
            absl::StrCat("face ", f, " has vertex index ", v, " but there are ",
                         n, " vertices"));
      }
      referenced[v] = true;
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

absl::StatusOr<MeshArrays> DecodeDracoMesh(absl::string_view buffer) {
  // A corrupted header can make Draco size a vector from garbage.
  try {
    return DecodeChecked(buffer);
  } catch (const std::bad_alloc&) {
    return absl::InvalidArgumentError(
        "malformed Draco mesh: its header asks for more memory than exists");
  } catch (const std::length_error&) {
    return absl::InvalidArgumentError(
        "malformed Draco mesh: its header declares impossible sizes");
  }
}

}  // namespace ridgeline
