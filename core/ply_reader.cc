// Stanford PLY bodies, ASCII and binary (either endianness), after
// ReadPlyHeader: the vertex element's x/y/z and the face element's index
// list; every other property and element is read past.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "core/mesh_format_readers.h"
#include "core/ply_header.h"
#include "core/status_macros.h"
#include "core/text_cursor.h"

namespace ridgeline {
namespace {

// For each property of a vertex element, the coordinate it holds (0..2) or
// -1.
std::vector<int> CoordinateSlots(const PlyElement& e) {
  std::vector<int> slots(e.properties.size(), -1);
  if (e.role != PlyRole::kVertex) return slots;
  for (int k = 0; k < 3; ++k) slots[static_cast<size_t>(e.xyz[k])] = k;
  return slots;
}

// Receives what the bodies find, checked the same way for both encodings.
class PlySink {
 public:
  PlySink(int64_t vertices, MeshArrays& out, MeshFileInfo& info)
      : vertices_(vertices), out_(out), info_(info) {}
  // Empty string when the corner list is a face; else the problem.
  std::string CheckFace(const std::vector<int64_t>& corners) const {
    if (corners.size() < 3) {
      return absl::StrCat("a face needs at least 3 vertices, this one has ",
                          corners.size());
    }
    for (int64_t index : corners) {
      if (index < 0 || index >= vertices_) {
        return absl::StrCat("vertex index ", index,
                            " is out of range (the file has ", vertices_,
                            " vertices)");
      }
    }
    return "";
  }
  void AddFace(const std::vector<int64_t>& corners) {
    fan_.assign(corners.begin(), corners.end());
    AppendFan(fan_.data(), fan_.size(), out_);
    ++info_.reader_polygons;
    info_.fanned_polygons += corners.size() > 3;
  }

 private:
  int64_t vertices_;
  MeshArrays& out_;
  MeshFileInfo& info_;
  std::vector<uint32_t> fan_;
};

absl::Status ReadAsciiRecord(TextCursor& cursor, const PlyElement& e,
                             const std::vector<int>& slots, MeshArrays& out,
                             PlySink& sink, std::vector<int64_t>& corners) {
  std::array<double, 3> p = {0, 0, 0};
  for (size_t i = 0; i < e.properties.size(); ++i) {
    const PlyProperty& property = e.properties[i];
    if (!property.list) {
      double value;
      RIDGELINE_RETURN_IF_ERROR(cursor.Double(property.name, value));
      if (slots[i] >= 0) p[static_cast<size_t>(slots[i])] = value;
      continue;
    }
    int64_t count;
    RIDGELINE_RETURN_IF_ERROR(
        cursor.Integer(absl::StrCat(property.name, " count"), count));
    if (count < 0) return cursor.Error("negative list count");
    const bool indices =
        static_cast<int>(i) == e.indices && e.role == PlyRole::kFace;
    corners.clear();
    for (int64_t k = 0; k < count; ++k) {
      if (indices) {
        int64_t index;
        RIDGELINE_RETURN_IF_ERROR(cursor.Integer("vertex index", index));
        corners.push_back(index);
      } else {
        double ignored;
        RIDGELINE_RETURN_IF_ERROR(cursor.Double(property.name, ignored));
      }
    }
    if (indices) {
      const std::string problem = sink.CheckFace(corners);
      if (!problem.empty()) return cursor.Error(problem);
      sink.AddFace(corners);
    }
  }
  if (!cursor.LineDone())
    return cursor.TokenError("is more than the header's properties");
  if (e.role == PlyRole::kVertex) out.positions.push_back(p);
  return absl::OkStatus();
}

absl::Status ReadAsciiBody(absl::string_view name, absl::string_view bytes,
                           const PlyHeader& header, MeshArrays& out,
                           PlySink& sink) {
  RIDGELINE_RETURN_IF_ERROR(RejectBinary(name, bytes, "ASCII PLY"));
  TextCursor cursor(name, bytes, '\0');
  cursor.StartAt(header.body_offset);
  std::vector<int64_t> corners;
  for (const PlyElement& e : header.elements) {
    const std::vector<int> slots = CoordinateSlots(e);
    for (int64_t r = 0; r < e.count; ++r) {
      if (!cursor.NextLine()) {
        return cursor.Error(absl::StrCat("file ends after ", r, " of the ",
                                         e.count, " '", e.name,
                                         "' records the header declares"));
      }
      RIDGELINE_RETURN_IF_ERROR(
          ReadAsciiRecord(cursor, e, slots, out, sink, corners));
    }
  }
  if (cursor.NextLine())
    return cursor.Error("data after the last element the header declares");
  return absl::OkStatus();
}

// Binary values at a byte offset, bounds-checked.
class ByteReader {
 public:
  ByteReader(absl::string_view name, absl::string_view bytes, size_t pos,
             bool big)
      : name_(name), bytes_(bytes), pos_(pos), big_(big) {}
  size_t pos() const { return pos_; }
  // False when fewer than TypeSize(type) bytes remain.
  bool Read(PlyType type, double& value) {
    const size_t size = PlyTypeSize(type);
    if (bytes_.size() - pos_ < size) return false;
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + pos_, size);
    if (big_) std::reverse(b, b + size);
    pos_ += size;
    value = Decode(type, b);
    return true;
  }
  absl::Status Error(absl::string_view problem) const {
    return absl::InvalidArgumentError(
        absl::StrCat(name_, ": byte ", pos_, ": ", problem));
  }

 private:
  static double Decode(PlyType type, const unsigned char* b) {
    switch (type) {
      case PlyType::kInt8:
        return static_cast<int8_t>(b[0]);
      case PlyType::kUint8:
        return b[0];
      case PlyType::kInt16:
        return Get<int16_t>(b);
      case PlyType::kUint16:
        return Get<uint16_t>(b);
      case PlyType::kInt32:
        return Get<int32_t>(b);
      case PlyType::kUint32:
        return Get<uint32_t>(b);
      case PlyType::kFloat32:
        return Get<float>(b);
      case PlyType::kFloat64:
        return Get<double>(b);
    }
    return 0;
  }
  template <typename T>
  static double Get(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return static_cast<double>(v);
  }
  absl::string_view name_;
  absl::string_view bytes_;
  size_t pos_;
  bool big_;
};

absl::Status ReadBinaryRecord(ByteReader& reader, const PlyElement& e,
                              const std::vector<int>& slots, int64_t r,
                              MeshArrays& out, PlySink& sink,
                              std::vector<int64_t>& corners) {
  auto truncated = [&] {
    return reader.Error(absl::StrCat("file ends inside '", e.name, "' record ",
                                     r, " of ", e.count));
  };
  std::array<double, 3> p = {0, 0, 0};
  for (size_t i = 0; i < e.properties.size(); ++i) {
    const PlyProperty& property = e.properties[i];
    double value;
    if (!property.list) {
      if (!reader.Read(property.type, value)) return truncated();
      if (slots[i] >= 0) {
        if (!std::isfinite(value)) {
          return reader.Error(
              absl::StrCat("vertex ", r, " has a non-finite ", property.name));
        }
        p[static_cast<size_t>(slots[i])] = value;
      }
      continue;
    }
    if (!reader.Read(property.count_type, value)) return truncated();
    if (value < 0) return reader.Error("negative list count");
    const int64_t count = static_cast<int64_t>(value);
    const bool indices =
        static_cast<int>(i) == e.indices && e.role == PlyRole::kFace;
    corners.clear();
    for (int64_t k = 0; k < count; ++k) {
      if (!reader.Read(property.type, value)) return truncated();
      if (indices) corners.push_back(static_cast<int64_t>(value));
    }
    if (indices) {
      const std::string problem = sink.CheckFace(corners);
      if (!problem.empty())
        return reader.Error(absl::StrCat("face ", r, ": ", problem));
      sink.AddFace(corners);
    }
  }
  if (e.role == PlyRole::kVertex) out.positions.push_back(p);
  return absl::OkStatus();
}

absl::Status ReadBinaryBody(absl::string_view name, absl::string_view bytes,
                            const PlyHeader& header, MeshArrays& out,
                            PlySink& sink) {
  ByteReader reader(name, bytes, header.body_offset,
                    header.format == PlyFormat::kBig);
  std::vector<int64_t> corners;
  for (const PlyElement& e : header.elements) {
    const std::vector<int> slots = CoordinateSlots(e);
    for (int64_t r = 0; r < e.count; ++r) {
      RIDGELINE_RETURN_IF_ERROR(
          ReadBinaryRecord(reader, e, slots, r, out, sink, corners));
    }
  }
  if (reader.pos() != bytes.size()) {
    return reader.Error(
        absl::StrCat(bytes.size() - reader.pos(),
                     " bytes after the last element the header declares"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ReadPly(absl::string_view name, absl::string_view bytes,
                     MeshArrays& out, MeshFileInfo& info) {
  PlyHeader header;
  RIDGELINE_RETURN_IF_ERROR(ReadPlyHeader(name, bytes, header));
  int64_t faces = 0;
  for (const PlyElement& e : header.elements) {
    if (e.role == PlyRole::kFace) faces += e.count;
  }
  // CheckCounts made these plausible for the file size.
  ReserveArrays(static_cast<size_t>(header.vertices),
                static_cast<size_t>(faces), out);
  PlySink sink(header.vertices, out, info);
  info.binary = header.format != PlyFormat::kAscii;
  RIDGELINE_RETURN_IF_ERROR(
      info.binary ? ReadBinaryBody(name, bytes, header, out, sink)
                  : ReadAsciiBody(name, bytes, header, out, sink));
  info.declared_faces = faces;
  return absl::OkStatus();
}

}  // namespace ridgeline
