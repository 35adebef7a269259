#ifndef RIDGELINE_CLIENT_EXPORTS_H_
#define RIDGELINE_CLIENT_EXPORTS_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/detection_result.h"
#include "core/mesh_arrays.h"

namespace ridgeline {

// Files other tools read, written next to a result's JSON.
enum class ExportFormat {
  kVtp,  // VTK XML PolyData: ParaView, VTK.
  kPly,  // The feature lines as PLY edges: MeshLab, Blender.
  kObj,  // The feature lines as OBJ polylines, one object per curve.
};

// "vtp,ply,obj" (any subset, any order) -> formats; InvalidArgument naming
// an unknown entry.
absl::StatusOr<std::vector<ExportFormat>> ParseExportFormats(
    const std::string& list);

// The export's path: `json_path` with ".json" replaced by the format's
// extension (appended when there is no ".json").
std::string ExportPath(const std::string& json_path, ExportFormat format);

// VTK XML PolyData (ASCII, version 1.0), one piece:
// - Points: every input vertex, Float64.
// - Verts: one per corner; Lines: one two-point line per feature edge;
//   Polys: every input triangle, in input order.
// - CellData over all cells (verts, then lines, then polys): `patch`
//   (Int32, the face's patch; -1 on verts and lines), `curve` (Int32, the
//   line's curve; -1 where none) and `face_angle_deg` (Float64, the line's
//   face angle; 0 on verts and polys).
// - PointData: `kind` (Int32: 0 not a corner, 1 tip, 2 terminus, 3 turn,
//   4 junction, 5 open end, the wire's CornerKind values) and `rank`
//   (Int32, the corner's rank; 0 where kind is 0).
std::string ToVtp(const MeshArrays& mesh, const DetectionResult& result);

// ASCII PLY: the vertices the feature edges use (double x y z), and one
// `edge` element per feature edge (vertex1 vertex2, curve).
std::string ToPly(const MeshArrays& mesh, const DetectionResult& result);

// Wavefront OBJ: the vertices the feature edges use, one object
// `curve_<i>` per curve holding one `l` polyline (a loop repeats its first
// vertex), then any feature edge on no curve as its own `l`.
std::string ToObj(const MeshArrays& mesh, const DetectionResult& result);

// Writes each format next to `json_path`; FailedPrecondition naming the
// file that could not be written.
absl::Status WriteExports(const MeshArrays& mesh, const DetectionResult& result,
                          const std::string& json_path,
                          const std::vector<ExportFormat>& formats);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_EXPORTS_H_
