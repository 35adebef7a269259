// Object File Format, ASCII: "[ST][C][N]OFF", then "nv nf ne" (on the same
// line or the next), nv vertex lines, nf face lines "k i0 .. ik-1 [colour]".

#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "core/mesh_format_readers.h"
#include "core/status_macros.h"
#include "core/text_cursor.h"

namespace ridgeline {
namespace {

// The shortest records a file can hold: "0 0 0\n" and "3 0 1 2\n".
constexpr int64_t kMinVertexBytes = 6;
constexpr int64_t kMinFaceBytes = 8;

struct OffCounts {
  int64_t vertices = 0;
  int64_t faces = 0;
};

// The keyword and the counts. Leaves the cursor at the end of the counts.
absl::Status ReadHeader(TextCursor& cursor, size_t file_size,
                        OffCounts& counts) {
  if (!cursor.NextLine()) return cursor.Error("no OFF header");
  const absl::string_view keyword = cursor.Word();
  if (!absl::EndsWith(keyword, "OFF")) {
    return cursor.Error(absl::StrCat("'", keyword.substr(0, 24),
                                     "' is not an OFF header ([ST][C][N]OFF)"));
  }
  const absl::string_view prefix = keyword.substr(0, keyword.size() - 3);
  if (absl::StrContains(prefix, "4") || absl::StrContains(prefix, "n")) {
    return cursor.Error(
        absl::StrCat("'", keyword, "': only 3-dimensional OFF is read"));
  }
  for (char c : prefix) {
    if (c != 'S' && c != 'T' && c != 'C' && c != 'N') {
      return cursor.Error(absl::StrCat("'", keyword, "' is not an OFF header"));
    }
  }
  TextCursor probe = cursor;
  if (probe.Word() == "BINARY") return cursor.Error("binary OFF is not read");
  if (cursor.LineDone() && !cursor.NextLine()) {
    return cursor.Error("file ends before the vertex and face counts");
  }
  RIDGELINE_RETURN_IF_ERROR(cursor.Integer("vertex count", counts.vertices));
  RIDGELINE_RETURN_IF_ERROR(cursor.Integer("face count", counts.faces));
  if (counts.vertices < 0 || counts.faces < 0) {
    return cursor.Error("negative vertex or face count");
  }
  const int64_t size = static_cast<int64_t>(file_size);
  if (counts.vertices * kMinVertexBytes + counts.faces * kMinFaceBytes >
      size + 2) {
    return cursor.Error(absl::StrCat(
        "the header declares ", counts.vertices, " vertices and ", counts.faces,
        " faces, more than a file of ", size, " bytes can hold"));
  }
  return absl::OkStatus();
}

absl::Status ReadVertices(TextCursor& cursor, int64_t count, MeshArrays& out) {
  for (int64_t v = 0; v < count; ++v) {
    if (!cursor.NextLine()) {
      return cursor.Error(absl::StrCat("file ends after ", v, " of the ", count,
                                       " vertices the header declares"));
    }
    std::array<double, 3> p;
    RIDGELINE_RETURN_IF_ERROR(cursor.Point(p));
    out.positions.push_back(p);
  }
  return absl::OkStatus();
}

absl::Status ReadFaces(TextCursor& cursor, int64_t count, MeshArrays& out,
                       MeshFileInfo& info) {
  const int64_t nv = static_cast<int64_t>(out.positions.size());
  std::vector<uint32_t> corners;
  for (int64_t f = 0; f < count; ++f) {
    if (!cursor.NextLine()) {
      return cursor.Error(absl::StrCat("file ends after ", f, " of the ", count,
                                       " faces the header declares"));
    }
    int64_t k;
    RIDGELINE_RETURN_IF_ERROR(cursor.Integer("corner count", k));
    if (k < 3) {
      return cursor.Error(
          absl::StrCat("a face needs at least 3 vertices, this one has ", k));
    }
    corners.clear();
    for (int64_t i = 0; i < k; ++i) {
      int64_t index;
      RIDGELINE_RETURN_IF_ERROR(cursor.Integer("vertex index", index));
      if (index < 0 || index >= nv) {
        return cursor.Error(absl::StrCat("vertex index ", index,
                                         " is out of range (the file has ", nv,
                                         " vertices)"));
      }
      corners.push_back(static_cast<uint32_t>(index));
    }
    AppendFan(corners.data(), corners.size(), out);
    ++info.reader_polygons;
    info.fanned_polygons += k > 3;
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ReadOff(absl::string_view name, absl::string_view bytes,
                     MeshArrays& out, MeshFileInfo& info) {
  RIDGELINE_RETURN_IF_ERROR(RejectBinary(name, bytes, "OFF"));
  TextCursor cursor(name, bytes, '#');
  OffCounts counts;
  RIDGELINE_RETURN_IF_ERROR(ReadHeader(cursor, bytes.size(), counts));
  ReserveArrays(static_cast<size_t>(counts.vertices),
                static_cast<size_t>(counts.faces), out);
  RIDGELINE_RETURN_IF_ERROR(ReadVertices(cursor, counts.vertices, out));
  RIDGELINE_RETURN_IF_ERROR(ReadFaces(cursor, counts.faces, out, info));
  if (cursor.NextLine()) {
    return cursor.Error(absl::StrCat("data after the ", counts.faces,
                                     " faces the header declares"));
  }
  info.declared_faces = counts.faces;
  return absl::OkStatus();
}

}  // namespace ridgeline
