#ifndef RIDGELINE_CORE_MESH_FILE_READER_H_
#define RIDGELINE_CORE_MESH_FILE_READER_H_

#include <cstdint>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "core/mesh_arrays.h"

namespace ridgeline {

// STL soups are welded at this fraction of their largest bounding-box
// extent after the exact weld of identical corners: CAD exporters write
// shared corners with float noise (featuretype.stl is closed only after such
// a weld, tests/data/README.md). 1e-6 is about eight float ulps at the extent's
// magnitude: far below any real feature, above the noise.
inline constexpr double kStlWeldToleranceRel = 1e-6;

// What reading a file did, for reports and for the vertex numbering.
struct MeshFileInfo {
  std::string format;           // "obj", "off", "ply" or "stl".
  bool binary = false;          // Binary PLY or STL.
  int64_t reader_vertices = 0;  // Vertices read (STL: distinct corners).
  int64_t reader_polygons = 0;  // Faces read (STL: facets).
  int64_t fanned_polygons = 0;  // Of those, with more than 3 corners.
  // Faces the file declares: the OFF/PLY header's count, the binary STL
  // facet count; for OBJ and ASCII STL the faces read. Always equal to
  // reader_polygons (a mismatch is an error).
  std::optional<int64_t> declared_faces;
  int64_t welded_vertices = 0;  // Merged by the STL tolerance weld.
};

// Reads an OBJ, OFF, PLY (ASCII, binary little or big endian) or STL (ASCII
// or binary) file into arrays, coordinates in double exactly as the file
// writes them (text parsed with correct rounding; binary float widened).
// The format is chosen by the extension (case-insensitive); a binary STL is
// one whose size is 84 + 50 x its facet count.
//
// Numbering: vertex i is the file's i-th vertex (OBJ "v" lines, OFF/PLY
// vertex records). STL has no shared vertices: corners with equal
// coordinates are merged, numbered in order of first appearance in the facet
// list, then WeldVertices(kStlWeldToleranceRel) merges near-identical ones
// keeping that order: STL vertex i is the i-th distinct corner position met
// reading the facets in order. Triangles are the file's faces in order (STL
// facet i is triangle i), a polygon with k corners fanned into k-2
// triangles (c0, ci, ci+1) in place. Faces with a repeated corner are kept
// (intake counts them). OBJ: indices may be negative (relative to the
// vertices read so far, as the format defines); texture and normal indices
// ("v/vt/vn") and every statement other than "v" and "f" are ignored.
// OFF: "[ST][C][N]OFF" headers, '#' comments anywhere, the first three
// numbers of each vertex line are its coordinates (colours and normals
// after them are skipped), the rest of a face line (colours) is skipped.
// PLY: any scalar type for x/y/z, a list property named vertex_indices or
// vertex_index for faces; other properties and elements are skipped.
//
// Errors: NotFound when the file does not exist; InvalidArgument, naming the
// file and the line (text) or byte offset (binary) and the problem, for: a
// directory or empty file, an unknown extension, binary data in a text
// format, a NaN, Inf or unparsable number, a truncated file, header counts
// the data does not match (or that the file's size cannot hold), an index
// that is zero (OBJ), negative past the first vertex or beyond the last, a
// face with fewer than 3 corners, no faces at all.
// Thread-safe (no shared state). Cost: linear in the file size, which is
// read into memory once; peak memory about the file size plus the arrays
// (the arrays are never reserved beyond what the file size can hold).
absl::StatusOr<MeshArrays> ReadMeshFile(const std::string& path,
                                        MeshFileInfo* info = nullptr);

// The same for a file's bytes already in memory (for fuzzing and for
// streams): `format` is the extension ("obj", "off", "ply", "stl",
// case-insensitive) and `name` is used in messages in place of the path.
absl::StatusOr<MeshArrays> ReadMeshBytes(absl::string_view bytes,
                                         absl::string_view format,
                                         absl::string_view name,
                                         MeshFileInfo* info = nullptr);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_MESH_FILE_READER_H_
