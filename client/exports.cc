#include "client/exports.h"

#include <algorithm>
#include <map>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "client/json_writer.h"
#include "client/output_plan.h"

namespace ridgeline {
namespace {

// The wire's CornerKind numbers (feature_service.proto), 0 = no corner.
int KindCode(CornerKind kind) {
  switch (kind) {
    case CornerKind::kTip:
      return 1;
    case CornerKind::kTerminus:
      return 2;
    case CornerKind::kTurn:
      return 3;
    case CornerKind::kJunction:
      return 4;
    case CornerKind::kOpenEnd:
      return 5;
  }
  return 0;
}

void AppendPoint(const std::array<double, 3>& p, std::string* out) {
  absl::StrAppend(out, JsonNumber(p[0]), " ", JsonNumber(p[1]), " ",
                  JsonNumber(p[2]), "\n");
}

template <typename T>
void DataArray(const char* type, const char* name, const std::vector<T>& values,
               std::string* out) {
  absl::StrAppend(out, "<DataArray type=\"", type, "\" Name=\"", name,
                  "\" format=\"ascii\">\n");
  for (size_t i = 0; i < values.size(); ++i) {
    absl::StrAppend(out, values[i],
                    (i % 16 == 15 || i + 1 == values.size()) ? "\n" : " ");
  }
  absl::StrAppend(out, "</DataArray>\n");
}

void DoubleArray(const char* name, const std::vector<double>& values,
                 std::string* out) {
  std::vector<std::string> text;
  text.reserve(values.size());
  for (double v : values) text.push_back(JsonNumber(v));
  DataArray("Float64", name, text, out);
}

// One cell section (<Verts>, <Lines>, <Polys>) of cells of `size` points.
void CellSection(const char* tag, const std::vector<int64_t>& connectivity,
                 int size, std::string* out) {
  if (connectivity.empty()) return;
  std::vector<int64_t> offsets;
  for (size_t k = size; k <= connectivity.size(); k += size)
    offsets.push_back(k);
  absl::StrAppend(out, "<", tag, ">\n");
  DataArray("Int64", "connectivity", connectivity, out);
  DataArray("Int64", "offsets", offsets, out);
  absl::StrAppend(out, "</", tag, ">\n");
}

// The vertices the feature edges use, in id order, and their new numbers.
std::map<uint32_t, int64_t> UsedVertices(const DetectionResult& result) {
  std::map<uint32_t, int64_t> used;
  for (const FeatureEdge& e : result.edges) {
    used.emplace(e.v0, 0);
    used.emplace(e.v1, 0);
  }
  int64_t next = 0;
  for (auto& [v, index] : used) index = next++;
  return used;
}

int32_t EdgeCurve(const DetectionResult& result, size_t i) {
  return i < result.feature_edge_curves.size() ? result.feature_edge_curves[i]
                                               : -1;
}

}  // namespace

absl::StatusOr<std::vector<ExportFormat>> ParseExportFormats(
    const std::string& list) {
  std::vector<ExportFormat> formats;
  for (absl::string_view name :
       absl::StrSplit(list, ',', absl::SkipWhitespace())) {
    ExportFormat f;
    if (name == "vtp") {
      f = ExportFormat::kVtp;
    } else if (name == "ply") {
      f = ExportFormat::kPly;
    } else if (name == "obj") {
      f = ExportFormat::kObj;
    } else {
      return absl::InvalidArgumentError(absl::StrCat(
          "--export: unknown format \"", name, "\" (known: vtp, ply, obj)"));
    }
    if (std::find(formats.begin(), formats.end(), f) == formats.end()) {
      formats.push_back(f);
    }
  }
  return formats;
}

std::string ExportPath(const std::string& json_path, ExportFormat format) {
  const char* ext = format == ExportFormat::kVtp   ? ".vtp"
                    : format == ExportFormat::kPly ? ".ply"
                                                   : ".obj";
  std::string base = json_path;
  if (absl::EndsWith(base, ".json")) base.resize(base.size() - 5);
  return base + ext;
}

std::string ToVtp(const MeshArrays& mesh, const DetectionResult& result) {
  const size_t n_verts = result.corners.size();
  const size_t n_lines = result.edges.size();
  const size_t n_polys = mesh.triangles.size();
  std::string out = absl::StrCat(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n<PolyData>\n<Piece NumberOfPoints=\"",
      mesh.positions.size(), "\" NumberOfVerts=\"", n_verts,
      "\" NumberOfLines=\"", n_lines,
      "\" NumberOfStrips=\"0\" NumberOfPolys=\"", n_polys, "\">\n");
  std::vector<int32_t> kind(mesh.positions.size(), 0),
      rank(mesh.positions.size(), 0);
  for (const Corner& c : result.corners) {
    kind[c.vertex] = KindCode(c.kind);
    rank[c.vertex] = c.rank;
  }
  absl::StrAppend(&out, "<PointData>\n");
  DataArray("Int32", "rank", rank, &out);
  DataArray("Int32", "kind", kind, &out);
  absl::StrAppend(&out, "</PointData>\n<CellData>\n");
  std::vector<int32_t> patch(n_verts + n_lines, -1), curve(n_verts, -1);
  for (size_t f = 0; f < n_polys; ++f) {
    patch.push_back(f < result.patches.face_patch.size()
                        ? result.patches.face_patch[f]
                        : -1);
  }
  std::vector<double> angle(n_verts, 0);
  for (size_t i = 0; i < n_lines; ++i) {
    curve.push_back(EdgeCurve(result, i));
    angle.push_back(result.edges[i].face_angle_deg);
  }
  curve.resize(n_verts + n_lines + n_polys, -1);
  angle.resize(n_verts + n_lines + n_polys, 0);
  DataArray("Int32", "patch", patch, &out);
  DataArray("Int32", "curve", curve, &out);
  DoubleArray("face_angle_deg", angle, &out);
  absl::StrAppend(&out,
                  "</CellData>\n<Points>\n<DataArray type=\"Float64\" "
                  "NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const auto& p : mesh.positions) AppendPoint(p, &out);
  absl::StrAppend(&out, "</DataArray>\n</Points>\n");
  std::vector<int64_t> cells;
  for (const Corner& c : result.corners) cells.push_back(c.vertex);
  CellSection("Verts", cells, 1, &out);
  cells.clear();
  for (const FeatureEdge& e : result.edges) {
    cells.push_back(e.v0);
    cells.push_back(e.v1);
  }
  CellSection("Lines", cells, 2, &out);
  cells.clear();
  for (const auto& t : mesh.triangles)
    cells.insert(cells.end(), t.begin(), t.end());
  CellSection("Polys", cells, 3, &out);
  absl::StrAppend(&out, "</Piece>\n</PolyData>\n</VTKFile>\n");
  return out;
}

std::string ToPly(const MeshArrays& mesh, const DetectionResult& result) {
  const std::map<uint32_t, int64_t> used = UsedVertices(result);
  std::string out = absl::StrCat(
      "ply\nformat ascii 1.0\ncomment Ridgeline feature edges\nelement vertex ",
      used.size(),
      "\nproperty double x\nproperty double y\nproperty double z\n"
      "element edge ",
      result.edges.size(),
      "\nproperty int vertex1\nproperty int vertex2\nproperty int curve\n"
      "end_header\n");
  for (const auto& [v, index] : used) AppendPoint(mesh.positions[v], &out);
  for (size_t i = 0; i < result.edges.size(); ++i) {
    absl::StrAppend(&out, used.at(result.edges[i].v0), " ",
                    used.at(result.edges[i].v1), " ", EdgeCurve(result, i),
                    "\n");
  }
  return out;
}

std::string ToObj(const MeshArrays& mesh, const DetectionResult& result) {
  const std::map<uint32_t, int64_t> used = UsedVertices(result);
  std::string out = "# Ridgeline feature curves: one object per curve\n";
  for (const auto& [v, index] : used) {
    absl::StrAppend(&out, "v ");
    AppendPoint(mesh.positions[v], &out);
  }
  auto number = [&used](uint32_t v) { return used.at(v) + 1; };
  for (size_t c = 0; c < result.curves.size(); ++c) {
    const FeatureCurve& curve = result.curves[c];
    if (curve.vertices.size() < 2) continue;
    absl::StrAppend(&out, "o curve_", c, "\nl");
    for (uint32_t v : curve.vertices) absl::StrAppend(&out, " ", number(v));
    if (curve.closed)
      absl::StrAppend(&out, " ", number(curve.vertices.front()));
    absl::StrAppend(&out, "\n");
  }
  bool header = false;
  for (size_t i = 0; i < result.edges.size(); ++i) {
    if (EdgeCurve(result, i) >= 0) continue;
    if (!header) absl::StrAppend(&out, "o loose_edges\n");
    header = true;
    absl::StrAppend(&out, "l ", number(result.edges[i].v0), " ",
                    number(result.edges[i].v1), "\n");
  }
  return out;
}

absl::Status WriteExports(const MeshArrays& mesh, const DetectionResult& result,
                          const std::string& json_path,
                          const std::vector<ExportFormat>& formats) {
  for (ExportFormat f : formats) {
    const std::string text = f == ExportFormat::kVtp   ? ToVtp(mesh, result)
                             : f == ExportFormat::kPly ? ToPly(mesh, result)
                                                       : ToObj(mesh, result);
    absl::Status written = WriteOutputFile(ExportPath(json_path, f), text);
    if (!written.ok()) return written;
  }
  return absl::OkStatus();
}

}  // namespace ridgeline
