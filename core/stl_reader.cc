// STL, binary (80-byte header, uint32 facet count, 50 bytes per facet) and
// ASCII ("solid ... facet normal ... outer loop / vertex x y z x3 / endloop /
// endfacet ... endsolid"). Corners with equal coordinates are merged here;
// the tolerance weld is ReadMeshBytes'.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "absl/container/flat_hash_map.h"
#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "core/mesh_format_readers.h"
#include "core/status_macros.h"
#include "core/text_cursor.h"

namespace ridgeline {
namespace {

constexpr size_t kBinaryHeaderBytes = 84;
constexpr size_t kBinaryFacetBytes = 50;

// Numbers corners by first appearance, equal coordinates (-0 == +0) once.
class CornerMerger {
 public:
  explicit CornerMerger(MeshArrays& out) : out_(out) {}
  void Reserve(size_t facets) {
    ids_.reserve(facets / 2 + 16);  // A closed mesh has ~f/2 vertices.
    ReserveArrays(facets / 2 + 16, facets, out_);
  }
  uint32_t Id(std::array<double, 3> p) {
    for (double& c : p) c += 0.0;  // -0 becomes +0.
    const auto [it, inserted] =
        ids_.try_emplace(p, static_cast<uint32_t>(out_.positions.size()));
    if (inserted) out_.positions.push_back(p);
    return it->second;
  }

 private:
  MeshArrays& out_;
  absl::flat_hash_map<std::array<double, 3>, uint32_t> ids_;
};

absl::Status ReadBinary(absl::string_view name, absl::string_view bytes,
                        uint32_t facets, MeshArrays& out) {
  CornerMerger merger(out);
  merger.Reserve(facets);
  for (uint32_t f = 0; f < facets; ++f) {
    const size_t base = kBinaryHeaderBytes + kBinaryFacetBytes * size_t{f};
    float xyz[9];
    std::memcpy(xyz, bytes.data() + base + 12, sizeof xyz);
    std::array<uint32_t, 3> t;
    for (int k = 0; k < 3; ++k) {
      const std::array<double, 3> p = {xyz[3 * k], xyz[3 * k + 1],
                                       xyz[3 * k + 2]};
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) ||
          !std::isfinite(p[2])) {
        return absl::InvalidArgumentError(
            absl::StrCat(name, ": byte ", base + 12 + 12 * k, ": facet ", f,
                         " corner ", k, " has a non-finite coordinate"));
      }
      t[static_cast<size_t>(k)] = merger.Id(p);
    }
    out.triangles.push_back(t);
  }
  return absl::OkStatus();
}

absl::Status ReadAscii(absl::string_view name, absl::string_view bytes,
                       MeshArrays& out) {
  CornerMerger merger(out);
  merger.Reserve(bytes.size() / 256);  // An ASCII facet takes ~250 bytes.
  TextCursor cursor(name, bytes, '\0');
  std::array<uint32_t, 3> t;
  int corners = -1;  // -1: outside a facet.
  bool ended = false;
  while (cursor.NextLine()) {
    const std::string word = absl::AsciiStrToLower(cursor.Word());
    if (word == "facet") {
      if (corners >= 0)
        return cursor.Error("'facet' inside a facet (no 'endfacet')");
      corners = 0;
    } else if (word == "vertex") {
      if (corners < 0) return cursor.Error("'vertex' outside a facet");
      if (corners == 3)
        return cursor.Error("a facet with more than 3 vertices");
      std::array<double, 3> p;
      RIDGELINE_RETURN_IF_ERROR(cursor.Point(p));
      t[static_cast<size_t>(corners++)] = merger.Id(p);
    } else if (word == "endfacet") {
      if (corners != 3) {
        return cursor.Error(
            absl::StrCat("a facet needs 3 vertices, this one has ",
                         corners < 0 ? 0 : corners));
      }
      out.triangles.push_back(t);
      corners = -1;
    } else if (word == "endsolid") {
      ended = corners < 0;
    } else if (word == "solid") {
      ended = false;
    } else if (word != "outer" && word != "endloop") {
      return cursor.TokenError("is not an ASCII STL keyword");
    }
  }
  if (corners >= 0 || !ended) {
    return cursor.Error(corners >= 0
                            ? "file ends inside a facet (truncated)"
                            : "file ends without 'endsolid' (truncated)");
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ReadStl(absl::string_view name, absl::string_view bytes,
                     MeshArrays& out, MeshFileInfo& info) {
  if (bytes.size() >= kBinaryHeaderBytes) {
    uint32_t facets;
    std::memcpy(&facets, bytes.data() + 80, 4);
    if (kBinaryHeaderBytes + kBinaryFacetBytes * uint64_t{facets} ==
        bytes.size()) {
      info.binary = true;
      RIDGELINE_RETURN_IF_ERROR(ReadBinary(name, bytes, facets, out));
      info.declared_faces = facets;
      info.reader_polygons = facets;
      return absl::OkStatus();
    }
  }
  const absl::string_view start =
      absl::StripLeadingAsciiWhitespace(bytes.substr(0, 512));
  // A binary file may start "solid" too; a NUL byte tells it apart.
  const bool ascii = absl::StartsWithIgnoreCase(start, "solid") &&
                     std::memchr(bytes.data(), '\0', bytes.size()) == nullptr;
  if (!ascii) {
    if (bytes.size() < kBinaryHeaderBytes) {
      return absl::InvalidArgumentError(
          absl::StrCat(name, ": ", bytes.size(),
                       " bytes: too short for binary STL and not ASCII STL"));
    }
    uint32_t facets;
    std::memcpy(&facets, bytes.data() + 80, 4);
    return absl::InvalidArgumentError(absl::StrCat(
        name, ": byte 80: binary STL declares ", facets, " facets, which take ",
        kBinaryHeaderBytes + kBinaryFacetBytes * uint64_t{facets},
        " bytes, but the file has ", bytes.size(),
        " (truncated or corrupt; not ASCII STL either)"));
  }
  RIDGELINE_RETURN_IF_ERROR(ReadAscii(name, bytes, out));
  info.reader_polygons = static_cast<int64_t>(out.triangles.size());
  info.declared_faces = info.reader_polygons;
  return absl::OkStatus();
}

}  // namespace ridgeline
