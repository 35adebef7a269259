#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"
#include "core/vertex_weld.h"
#include "draco/attributes/geometry_attribute.h"
#include "draco/attributes/point_attribute.h"
#include "draco/compression/decode.h"
#include "draco/core/decoder_buffer.h"
#include "draco/core/draco_types.h"
#include "draco/mesh/mesh.h"
#include "draco/metadata/geometry_metadata.h"
#include "proto/draco_codec.h"
#include "proto/draco_header.h"
#include "proto/draco_layout.h"

namespace ridgeline {
namespace draco_layout {
namespace {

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

// The positions of every Draco point, after checking that the mesh has a
// sound position attribute and that every face uses existing points.
absl::StatusOr<std::vector<std::array<double, 3>>> CheckedPointPositions(
    const draco::Mesh& mesh) {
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
  RIDGELINE_RETURN_IF_ERROR(CheckMapping(mesh, *position, "position"));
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
  return point_xyz;
}

// The vertex count EncodeDracoMesh declared, after checking that its
// vertex-id attribute `ids` is one sound uint32 per point.
absl::StatusOr<int32_t> CheckedVertexCount(const draco::Mesh& mesh,
                                           const draco::PointAttribute* ids) {
  int32_t count = -1;
  if (mesh.GetMetadata() == nullptr ||
      !mesh.GetMetadata()->GetEntryInt(kVertexCountKey, &count) || count < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("the Draco mesh has a ", kVertexIdName,
                     " attribute but no valid ", kVertexCountKey, " metadata"));
  }
  if (ids == nullptr || ids->data_type() != draco::DT_UINT32 ||
      !AttributeStorageIsSound(*ids, 1)) {
    return absl::InvalidArgumentError(
        absl::StrCat("the Draco mesh's ", kVertexIdName,
                     " attribute is not one uint32 per value"));
  }
  RIDGELINE_RETURN_IF_ERROR(CheckMapping(mesh, *ids, kVertexIdName));
  return count;
}

// Vertex positions by id as they are filled in, each id once or again with
// the very same bits.
struct VertexTable {
  explicit VertexTable(int32_t count) : positions(count), placed(count) {}

  // False if `id` already holds a different position.
  bool Place(int32_t id, const std::array<double, 3>& xyz) {
    if (placed[id] && BitsOf(positions[id]) != BitsOf(xyz)) return false;
    positions[id] = xyz;
    placed[id] = true;
    return true;
  }

  std::vector<std::array<double, 3>> positions;
  std::vector<bool> placed;
};

// Places each Draco point at its vertex id (from `ids`) and records the id
// in `vertex_of_point`.
absl::Status PlacePoints(const draco::Mesh& mesh,
                         const draco::PointAttribute& ids,
                         const std::vector<std::array<double, 3>>& point_xyz,
                         VertexTable& table,
                         std::vector<uint32_t>& vertex_of_point) {
  const uint32_t count = static_cast<uint32_t>(table.positions.size());
  for (uint32_t p = 0; p < mesh.num_points(); ++p) {
    uint32_t id = 0;
    ids.GetValue(ids.mapped_index(draco::PointIndex(p)), &id);
    if (id >= count) {
      return absl::InvalidArgumentError(
          absl::StrCat("Draco point ", p, " has vertex id ", id,
                       " but the mesh declares ", count, " vertices"));
    }
    if (!table.Place(static_cast<int32_t>(id), point_xyz[p])) {
      return absl::InvalidArgumentError(
          absl::StrCat("vertex id ", id,
                       " is carried by Draco points with different positions"));
    }
    vertex_of_point[p] = id;
  }
  return absl::OkStatus();
}

// Places the vertices in no face (sequential coding keeps unreferenced
// points too, so a vertex may come both ways, with one position).
absl::Status PlaceLooseVertices(const LooseVertices& loose,
                                VertexTable& table) {
  if (loose.xyz.size() != 3 * loose.ids.size()) {
    return absl::InvalidArgumentError(
        absl::StrCat("the Draco mesh's ", kLooseIdsKey, " and ",
                     kLoosePositionsKey, " metadata disagree in length"));
  }
  const int32_t count = static_cast<int32_t>(table.positions.size());
  for (size_t i = 0; i < loose.ids.size(); ++i) {
    const int32_t id = loose.ids[i];
    const std::array<double, 3> xyz = {loose.xyz[3 * i], loose.xyz[3 * i + 1],
                                       loose.xyz[3 * i + 2]};
    if (id < 0 || id >= count) {
      return absl::InvalidArgumentError(absl::StrCat(
          "the Draco mesh's unreferenced vertex id ", id, " is out of range"));
    }
    if (!table.Place(id, xyz)) {
      return absl::InvalidArgumentError(
          absl::StrCat("the Draco mesh gives two positions for vertex ", id));
    }
  }
  return absl::OkStatus();
}

// Ridgeline's own numbering (EncodeDracoMesh): every vertex keeps the id it
// had before encoding, through the vertex-id attribute for points and the
// metadata for vertices in no face. Fills `arrays->positions` and
// `vertex_of_point`.
absl::Status NumberByVertexIds(
    const draco::Mesh& mesh, const draco::PointAttribute* ids,
    const std::vector<std::array<double, 3>>& point_xyz, MeshArrays* arrays,
    std::vector<uint32_t>& vertex_of_point) {
  RIDGELINE_ASSIGN_OR_RETURN(const int32_t count,
                             CheckedVertexCount(mesh, ids));
  LooseVertices loose;
  mesh.GetMetadata()->GetEntryIntArray(kLooseIdsKey, &loose.ids);
  mesh.GetMetadata()->GetEntryDoubleArray(kLoosePositionsKey, &loose.xyz);
  // Every vertex is a point or an unreferenced entry: a larger count is
  // corruption, and must not size an allocation.
  const uint64_t carried = mesh.num_points() + loose.ids.size();
  if (static_cast<uint64_t>(count) > carried) {
    return absl::InvalidArgumentError(
        absl::StrCat("the Draco mesh declares ", count,
                     " vertices but carries only ", carried));
  }
  VertexTable table(count);
  RIDGELINE_RETURN_IF_ERROR(
      PlacePoints(mesh, *ids, point_xyz, table, vertex_of_point));
  RIDGELINE_RETURN_IF_ERROR(PlaceLooseVertices(loose, table));
  for (int32_t id = 0; id < count; ++id) {
    if (!table.placed[id]) {
      return absl::InvalidArgumentError(
          absl::StrCat("the Draco mesh gives no position for vertex ", id));
    }
  }
  arrays->positions = std::move(table.positions);
  return absl::OkStatus();
}

}  // namespace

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
  // A vertex position per Draco point.
  using Positions = std::vector<std::array<double, 3>>;
  RIDGELINE_ASSIGN_OR_RETURN(Positions point_xyz, CheckedPointPositions(mesh));

  MeshArrays arrays;
  std::vector<uint32_t> vertex_of_point(mesh.num_points());
  const int id_attribute_id =
      mesh.GetAttributeIdByMetadataEntry("name", kVertexIdName);
  if (id_attribute_id >= 0) {
    RIDGELINE_RETURN_IF_ERROR(
        NumberByVertexIds(mesh, mesh.attribute(id_attribute_id), point_xyz,
                          &arrays, vertex_of_point));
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
    RIDGELINE_RETURN_IF_ERROR(RestoreFaceOrder(*mesh.GetMetadata(), &arrays));
  }
  return arrays;
}

}  // namespace draco_layout

absl::StatusOr<MeshArrays> DecodeDracoMesh(absl::string_view buffer) {
  // A corrupted header can make Draco size a vector from garbage.
  try {
    return draco_layout::DecodeChecked(buffer);
  } catch (const std::bad_alloc&) {
    return absl::InvalidArgumentError(
        "malformed Draco mesh: its header asks for more memory than exists");
  } catch (const std::length_error&) {
    return absl::InvalidArgumentError(
        "malformed Draco mesh: its header declares impossible sizes");
  }
}

}  // namespace ridgeline
