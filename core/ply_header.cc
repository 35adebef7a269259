#include "core/ply_header.h"

#include <cstdint>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "core/status_macros.h"
#include "core/text_cursor.h"

namespace ridgeline {
namespace {

bool ParsePlyType(absl::string_view word, PlyType& type) {
  struct Name {
    const char* a;
    const char* b;
    PlyType type;
  };
  static constexpr Name kNames[] = {{"char", "int8", PlyType::kInt8},
                                    {"uchar", "uint8", PlyType::kUint8},
                                    {"short", "int16", PlyType::kInt16},
                                    {"ushort", "uint16", PlyType::kUint16},
                                    {"int", "int32", PlyType::kInt32},
                                    {"uint", "uint32", PlyType::kUint32},
                                    {"float", "float32", PlyType::kFloat32},
                                    {"double", "float64", PlyType::kFloat64}};
  for (const Name& n : kNames) {
    if (word == n.a || word == n.b) {
      type = n.type;
      return true;
    }
  }
  return false;
}

}  // namespace

size_t PlyTypeSize(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 8;
}

namespace {

absl::Status ReadProperty(TextCursor& cursor, PlyElement& element) {
  PlyProperty property;
  absl::string_view type = cursor.Word();
  if (type == "list") {
    property.list = true;
    if (!ParsePlyType(cursor.Word(), property.count_type) ||
        IsFloat(property.count_type)) {
      return cursor.Error("a list's count must have an integer type");
    }
    type = cursor.Word();
  }
  if (!ParsePlyType(type, property.type)) {
    return cursor.Error(
        absl::StrCat("unknown property type '", type.substr(0, 24), "'"));
  }
  property.name = std::string(cursor.Word());
  const int index = static_cast<int>(element.properties.size());
  if (element.name == "vertex" && !property.list) {
    for (int k = 0; k < 3; ++k) {
      if (property.name == std::string(1, static_cast<char>('x' + k)))
        element.xyz[k] = index;
    }
  }
  if (element.name == "face" && property.list &&
      (property.name == "vertex_indices" || property.name == "vertex_index")) {
    if (IsFloat(property.type))
      return cursor.Error("vertex indices must be integers");
    element.indices = index;
  }
  element.properties.push_back(std::move(property));
  return absl::OkStatus();
}

absl::Status ReadElement(TextCursor& cursor, PlyHeader& header) {
  PlyElement element;
  element.name = std::string(cursor.Word());
  RIDGELINE_RETURN_IF_ERROR(cursor.Integer("element count", element.count));
  if (element.count < 0) return cursor.Error("negative element count");
  header.elements.push_back(std::move(element));
  return absl::OkStatus();
}

// Every element must fit in the bytes after the header even at its
// smallest (ASCII: two characters per value), so no count reserves more
// than the file can hold.
absl::Status CheckCounts(absl::string_view name, const PlyHeader& header,
                         size_t body_size) {
  double needed = 0;
  for (const PlyElement& e : header.elements) {
    double record = 0;
    for (const PlyProperty& p : e.properties) {
      const int values = p.list && e.role == PlyRole::kFace ? 4 : 1;
      record += header.format == PlyFormat::kAscii
                    ? 2.0 * values
                    : static_cast<double>(p.list ? PlyTypeSize(p.count_type) +
                                                       (values - 1) *
                                                           PlyTypeSize(p.type)
                                                 : PlyTypeSize(p.type));
    }
    needed += record * static_cast<double>(e.count);
  }
  if (needed > static_cast<double>(body_size) + 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        name, ": the header declares more elements than the ", body_size,
        " bytes after it can hold (truncated file or wrong counts)"));
  }
  return absl::OkStatus();
}

absl::Status ClassifyElements(TextCursor& cursor, PlyHeader& header) {
  bool vertex = false;
  for (PlyElement& e : header.elements) {
    if (e.name == "vertex") {
      if (e.xyz[0] < 0 || e.xyz[1] < 0 || e.xyz[2] < 0) {
        return cursor.Error("the vertex element lacks an x, y or z property");
      }
      e.role = PlyRole::kVertex;
      header.vertices = e.count;
      vertex = true;
    } else if (e.name == "face") {
      if (e.indices < 0) {
        return cursor.Error("the face element has no vertex_indices list");
      }
      e.role = PlyRole::kFace;
    }
  }
  if (!vertex) return cursor.Error("the header declares no vertex element");
  return absl::OkStatus();
}

}  // namespace

absl::Status ReadPlyHeader(absl::string_view name, absl::string_view bytes,
                           PlyHeader& header) {
  TextCursor cursor(name, bytes, '\0');
  if (!cursor.NextLine() || cursor.Word() != "ply" || !cursor.LineDone()) {
    return cursor.Error("not a PLY file (the first line must be 'ply')");
  }
  bool format = false;
  while (true) {
    if (!cursor.NextLine()) return cursor.Error("file ends inside the header");
    const absl::string_view keyword = cursor.Word();
    if (keyword == "end_header") break;
    if (keyword == "format") {
      const absl::string_view f = cursor.Word();
      header.format = f == "ascii"                  ? PlyFormat::kAscii
                      : f == "binary_little_endian" ? PlyFormat::kLittle
                      : f == "binary_big_endian"    ? PlyFormat::kBig
                                                    : PlyFormat::kAscii;
      if (f != "ascii" && f != "binary_little_endian" &&
          f != "binary_big_endian") {
        return cursor.Error(
            absl::StrCat("unknown PLY format '", f.substr(0, 24), "'"));
      }
      format = true;
    } else if (keyword == "element") {
      RIDGELINE_RETURN_IF_ERROR(ReadElement(cursor, header));
    } else if (keyword == "property") {
      if (header.elements.empty())
        return cursor.Error("property before any element");
      RIDGELINE_RETURN_IF_ERROR(ReadProperty(cursor, header.elements.back()));
    } else if (keyword != "comment" && keyword != "obj_info") {
      return cursor.Error(
          absl::StrCat("unknown header line '", keyword.substr(0, 24), "'"));
    }
  }
  if (!format) return cursor.Error("the header has no format line");
  RIDGELINE_RETURN_IF_ERROR(ClassifyElements(cursor, header));
  header.body_offset = cursor.NextLineOffset();
  return CheckCounts(name, header, bytes.size() - header.body_offset);
}

}  // namespace ridgeline
