#ifndef RIDGELINE_CORE_PLY_HEADER_H_
#define RIDGELINE_CORE_PLY_HEADER_H_

// A PLY file's header: its format, elements and properties, as the PLY
// reader (core/ply_reader.cc) needs them. Internal to the core.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace ridgeline {

enum class PlyType {
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kFloat32,
  kFloat64
};

// Bytes of one value of `type` in a binary body.
size_t PlyTypeSize(PlyType type);
inline bool IsFloat(PlyType type) {
  return type == PlyType::kFloat32 || type == PlyType::kFloat64;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;  // Of the values (a list's entries).
  bool list = false;
  PlyType count_type = PlyType::kUint8;
};

enum class PlyRole { kOther, kVertex, kFace };

struct PlyElement {
  std::string name;
  int64_t count = 0;
  std::vector<PlyProperty> properties;
  PlyRole role = PlyRole::kOther;
  int xyz[3] = {-1, -1, -1};  // Vertex: property index of x, y, z.
  int indices = -1;           // Face: property index of the index list.
};

enum class PlyFormat { kAscii, kLittle, kBig };

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  size_t body_offset = 0;  // First byte after "end_header\n".
  int64_t vertices = 0;    // The vertex element's count.
};

// Parses the header of `bytes`. Errors (InvalidArgument "NAME:LINE: ..."):
// not PLY, unknown format/type/line, no vertex element or one without
// x/y/z, a face element without a vertex_indices list, counts that the
// bytes after the header cannot hold even at the smallest records.
absl::Status ReadPlyHeader(absl::string_view name, absl::string_view bytes,
                           PlyHeader& header);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_PLY_HEADER_H_
