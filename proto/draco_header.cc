#include "proto/draco_header.h"

#include <cstring>

#include "absl/strings/str_cat.h"
#include "draco/compression/config/compression_shared.h"
#include "draco/core/decoder_buffer.h"
#include "draco/core/varint_decoding.h"
#include "draco/metadata/geometry_metadata.h"
#include "draco/metadata/metadata_decoder.h"

namespace ridgeline {
namespace {

constexpr char kTruncated[] =
    "malformed Draco mesh: truncated before its element counts";

// Draco wrote counts as fixed uint32 before bitstream 2.0, varints since.
bool ReadCount(draco::DecoderBuffer* in, uint16_t version, uint32_t* out) {
  if (version < DRACO_BITSTREAM_VERSION(2, 0)) return in->Decode(out);
  return draco::DecodeVarint(out, in);
}

absl::Status ReadEdgebreakerCounts(draco::DecoderBuffer* in, uint16_t version,
                                   DracoDeclaredCounts* counts) {
  uint8_t traversal = 0;  // Which traversal decoder; its data comes later.
  if (!in->Decode(&traversal)) return absl::InvalidArgumentError(kTruncated);
  uint32_t unused = 0;
  if (version < DRACO_BITSTREAM_VERSION(2, 2) &&
      !ReadCount(in, version, &unused)) {  // "New vertices", long unused.
    return absl::InvalidArgumentError(kTruncated);
  }
  uint32_t vertices = 0;
  uint32_t faces = 0;
  uint8_t attribute_data = 0;
  uint32_t symbols = 0;
  uint32_t split_symbols = 0;
  if (!ReadCount(in, version, &vertices) || !ReadCount(in, version, &faces) ||
      !in->Decode(&attribute_data) || !ReadCount(in, version, &symbols) ||
      !ReadCount(in, version, &split_symbols)) {
    return absl::InvalidArgumentError(kTruncated);
  }
  counts->faces = faces;
  // Draco sizes its vertex arrays by both.
  counts->points = uint64_t{vertices} + split_symbols;
  return absl::OkStatus();
}

absl::Status ReadSequentialCounts(draco::DecoderBuffer* in, uint16_t version,
                                  DracoDeclaredCounts* counts) {
  uint32_t faces = 0;
  uint32_t points = 0;
  // Sequential used fixed uint32 counts up to bitstream 2.1.
  const bool fixed = version < DRACO_BITSTREAM_VERSION(2, 2);
  if (fixed ? !(in->Decode(&faces) && in->Decode(&points))
            : !(draco::DecodeVarint(&faces, in) &&
                draco::DecodeVarint(&points, in))) {
    return absl::InvalidArgumentError(kTruncated);
  }
  counts->faces = faces;
  counts->points = points;
  return absl::OkStatus();
}

absl::Status CheckPlausible(const DracoDeclaredCounts& counts,
                            uint64_t buffer_bytes) {
  const uint64_t most = kElementAllowance + kMaxElementsPerByte * buffer_bytes;
  if (counts.faces <= most && counts.points <= most) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat(
      "malformed Draco mesh: its header declares ", counts.faces, " faces and ",
      counts.points, " points, more than ", buffer_bytes, " bytes can encode"));
}

}  // namespace

absl::StatusOr<DracoDeclaredCounts> ReadDracoDeclaredCounts(
    absl::string_view buffer) {
  draco::DecoderBuffer in;
  in.Init(buffer.data(), buffer.size());
  draco::DracoHeader header;
  if (!in.Decode(header.draco_string, 5) ||
      std::memcmp(header.draco_string, "DRACO", 5) != 0) {
    return absl::InvalidArgumentError("not a Draco buffer");
  }
  if (!in.Decode(&header.version_major) || !in.Decode(&header.version_minor) ||
      !in.Decode(&header.encoder_type) || !in.Decode(&header.encoder_method) ||
      !in.Decode(&header.flags)) {
    return absl::InvalidArgumentError("malformed Draco mesh: truncated header");
  }
  if (header.encoder_type != draco::TRIANGULAR_MESH) {
    return absl::InvalidArgumentError(
        header.encoder_type == draco::POINT_CLOUD
            ? "the Draco buffer holds a point cloud; a triangle mesh is "
              "required"
            : "the Draco buffer holds no triangle mesh");
  }
  const uint16_t version =
      DRACO_BITSTREAM_VERSION(header.version_major, header.version_minor);
  in.set_bitstream_version(version);
  if (version >= DRACO_BITSTREAM_VERSION(1, 3) &&
      (header.flags & METADATA_FLAG_MASK)) {
    draco::GeometryMetadata metadata;
    draco::MetadataDecoder decoder;
    if (!decoder.DecodeGeometryMetadata(&in, &metadata)) {
      return absl::InvalidArgumentError(
          "malformed Draco mesh: unreadable metadata");
    }
  }
  DracoDeclaredCounts counts;
  absl::Status read;
  switch (header.encoder_method) {
    case draco::MESH_SEQUENTIAL_ENCODING:
      read = ReadSequentialCounts(&in, version, &counts);
      break;
    case draco::MESH_EDGEBREAKER_ENCODING:
      read = ReadEdgebreakerCounts(&in, version, &counts);
      break;
    default:
      return absl::InvalidArgumentError(
          absl::StrCat("malformed Draco mesh: unknown connectivity coding ",
                       header.encoder_method));
  }
  if (!read.ok()) return read;
  if (absl::Status s = CheckPlausible(counts, buffer.size()); !s.ok()) {
    return s;
  }
  return counts;
}

}  // namespace ridgeline
