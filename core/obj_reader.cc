// Wavefront OBJ: "v x y z [w]" and "f i[/t[/n]] ..." lines; everything else
// (vt, vn, g, o, s, usemtl, mtllib, l, p, ...) is skipped.

#include <cstdint>
#include <cstring>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "core/mesh_format_readers.h"
#include "core/status_macros.h"
#include "core/text_cursor.h"

namespace ridgeline {
namespace {

// A positive index beyond the vertices read so far: legal only if the file
// defines that vertex later, checked once all are read.
struct ForwardReference {
  int64_t index;  // 1-based, as written.
  int64_t line;
};

// Lines starting "v " and "f " (after no indentation), to reserve exactly.
void CountStatements(absl::string_view text, size_t& vertices, size_t& faces) {
  vertices = faces = 0;
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    if (end - p > 1 && (p[1] == ' ' || p[1] == '\t')) {
      vertices += p[0] == 'v';
      faces += p[0] == 'f';
    }
    const auto* newline = static_cast<const char*>(
        std::memchr(p, '\n', static_cast<size_t>(end - p)));
    if (newline == nullptr) break;
    p = newline + 1;
  }
}

absl::Status ReadVertex(TextCursor& cursor, MeshArrays& out) {
  std::array<double, 3> p;
  RIDGELINE_RETURN_IF_ERROR(cursor.Point(p));
  out.positions.push_back(p);
  return absl::OkStatus();
}

// One "f" line's corners, resolved to 0-based vertex ids.
absl::Status ReadFace(TextCursor& cursor, std::vector<uint32_t>& corners,
                      std::vector<ForwardReference>& forward, MeshArrays& out) {
  corners.clear();
  const int64_t so_far = static_cast<int64_t>(out.positions.size());
  while (!cursor.LineDone()) {
    int64_t index;
    RIDGELINE_RETURN_IF_ERROR(cursor.Integer("vertex index", index));
    cursor.SkipToSpace();  // "/vt/vn".
    if (index == 0) {
      return cursor.Error("vertex index 0 (OBJ indices start at 1)");
    }
    if (index < 0) {
      if (-index > so_far) {
        return cursor.Error(absl::StrCat("relative vertex index ", index,
                                         " reaches before the first vertex (",
                                         so_far, " vertices so far)"));
      }
      index += so_far + 1;
    } else if (index > so_far) {
      if (index > uint32_t{0xffffffff}) {
        return cursor.Error(
            absl::StrCat("vertex index ", index, " is too large"));
      }
      forward.push_back({index, cursor.line()});
    }
    corners.push_back(static_cast<uint32_t>(index - 1));
  }
  if (corners.size() < 3) {
    return cursor.Error(absl::StrCat(
        "a face needs at least 3 vertices, this one has ", corners.size()));
  }
  AppendFan(corners.data(), corners.size(), out);
  return absl::OkStatus();
}

}  // namespace

absl::Status ReadObj(absl::string_view name, absl::string_view bytes,
                     MeshArrays& out, MeshFileInfo& info) {
  RIDGELINE_RETURN_IF_ERROR(RejectBinary(name, bytes, "OBJ"));
  size_t vertex_lines, face_lines;
  CountStatements(bytes, vertex_lines, face_lines);
  ReserveArrays(vertex_lines, face_lines, out);
  TextCursor cursor(name, bytes, '#');
  std::vector<uint32_t> corners;
  std::vector<ForwardReference> forward;
  while (cursor.NextLine()) {
    const absl::string_view keyword = cursor.Word();
    if (keyword == "v") {
      RIDGELINE_RETURN_IF_ERROR(ReadVertex(cursor, out));
    } else if (keyword == "f") {
      const size_t before = out.triangles.size();
      RIDGELINE_RETURN_IF_ERROR(ReadFace(cursor, corners, forward, out));
      ++info.reader_polygons;
      info.fanned_polygons += out.triangles.size() - before > 1;
    }
  }
  const int64_t nv = static_cast<int64_t>(out.positions.size());
  for (const ForwardReference& ref : forward) {
    if (ref.index > nv) {
      return absl::InvalidArgumentError(
          absl::StrCat(name, ":", ref.line, ": vertex index ", ref.index,
                       " is out of range (the file has ", nv, " vertices)"));
    }
  }
  info.declared_faces = info.reader_polygons;
  return absl::OkStatus();
}

}  // namespace ridgeline
