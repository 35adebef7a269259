#ifndef RIDGELINE_CORE_MESH_FILE_READER_H_
#define RIDGELINE_CORE_MESH_FILE_READER_H_

#include <cstdint>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "core/mesh_arrays.h"

namespace ridgeline {

// STL soups are welded at this fraction of their largest bounding-box
// extent after OpenMesh's exact weld: CAD exporters write shared corners
// with float noise (featuretype.stl is closed only after such a weld,
// SOURCES.md). 1e-6 is about eight float ulps at the extent's magnitude:
// far below any real feature, above the noise.
inline constexpr double kStlWeldToleranceRel = 1e-6;

// What reading a file did, for reports and for the vertex numbering.
struct MeshFileInfo {
  std::string format;             // "obj", "off", "ply" or "stl".
  int64_t reader_vertices = 0;    // Vertices OpenMesh's reader delivered.
  int64_t reader_polygons = 0;    // Polygons it delivered.
  int64_t fanned_polygons = 0;    // Of those, with more than 3 corners.
  // Faces the file declares (OFF/PLY header, OBJ "f" lines, STL facets),
  // when the header could be read; reader_dropped_faces = declared minus
  // delivered: OpenMesh's readers skip faces with a repeated corner
  // (OBJ, STL: two bit-identical corners) without telling the importer.
  std::optional<int64_t> declared_faces;
  int64_t reader_dropped_faces = 0;
  int64_t welded_vertices = 0;    // Merged by the STL tolerance weld.
};

// Reads an OBJ, OFF, PLY or STL (ASCII or binary) file into arrays through
// OpenMesh's readers and an importer that only collects (no half-edge
// mesh is built, so nothing is re-ordered, merged or refused on the way).
// The format is chosen by the file extension (case-insensitive).
//
// Numbering: vertex i is the file's i-th vertex (OBJ "v" lines, OFF/PLY
// vertex records). STL has no shared vertices: OpenMesh's reader merges
// bit-identical corner coordinates, numbering them in order of first
// appearance in the facet list, then WeldVertices(kStlWeldToleranceRel)
// merges near-identical ones keeping that order: STL vertex i is the i-th
// distinct corner position met reading the facets in order.
// Triangles are the file's faces in order, a polygon with k corners fanned
// into k-2 triangles (c0, ci, ci+1) in place. Coordinates are as OpenMesh
// parses them (single precision for every format in OpenMesh 9). OpenMesh's
// OFF reader takes no '#' comment lines between "OFF" and the counts (such
// a file reads as having no faces).
//
// Errors: NotFound when the file does not exist; InvalidArgument, with the
// path and the problem, for an unknown extension, a file the reader
// rejects, no faces, or a face index outside the vertex list.
// Thread-safe: calls are serialised around OpenMesh's readers, which are
// shared singletons with per-file state.
// Cost: O(file size) plus the weld (O(n) expected).
absl::StatusOr<MeshArrays> ReadMeshFile(const std::string& path,
                                        MeshFileInfo* info = nullptr);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_MESH_FILE_READER_H_
