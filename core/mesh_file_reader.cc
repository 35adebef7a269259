#include "core/mesh_file_reader.h"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "core/vertex_weld.h"

namespace ridgeline {
namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;
using OpenMesh::Vec2f;
using OpenMesh::Vec3d;
using OpenMesh::Vec3f;
using OpenMesh::Vec3uc;
using OpenMesh::Vec4f;
using OpenMesh::Vec4uc;
using StatusInfo = OpenMesh::Attributes::StatusInfo;

// Collects what a reader delivers into MeshArrays and nothing else: no
// half-edge structure, so no vertex is merged or face refused on the way.
// Every attribute setter is deliberately a no-op.
class ArraysImporter : public OpenMesh::IO::BaseImporter {
 public:
  explicit ArraysImporter(MeshArrays& arrays) : arrays_(arrays) {}

  VertexHandle add_vertex(const Vec3f& p) override {
    return add_vertex(Vec3d(p[0], p[1], p[2]));
  }
  VertexHandle add_vertex(const Vec3d& p) override {
    arrays_.positions.push_back({p[0], p[1], p[2]});
    return VertexHandle(static_cast<int>(arrays_.positions.size() - 1));
  }
  VertexHandle add_vertex() override { return add_vertex(Vec3d(0, 0, 0)); }
  void set_point(VertexHandle v, const Vec3f& p) override {
    if (v.is_valid() && size_t(v.idx()) < arrays_.positions.size()) {
      arrays_.positions[v.idx()] = {p[0], p[1], p[2]};
    }
  }

  FaceHandle add_face(const VHandles& corners) override {
    if (corners.size() < 3) return FaceHandle();
    ++polygons_;
    if (corners.size() > 3) ++fanned_;
    const FaceHandle first(static_cast<int>(arrays_.triangles.size()));
    // An invalid handle (-1) becomes an index no vertex list reaches, so
    // the range check names the face.
    auto id = [](VertexHandle v) { return static_cast<uint32_t>(v.idx()); };
    for (size_t k = 1; k + 1 < corners.size(); ++k) {
      arrays_.triangles.push_back(
          {id(corners[0]), id(corners[k]), id(corners[k + 1])});
    }
    return first;
  }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override {
    return HalfedgeHandle();
  }

  size_t n_vertices() const override { return arrays_.positions.size(); }
  size_t n_faces() const override { return arrays_.triangles.size(); }
  size_t n_edges() const override { return 0; }
  int64_t polygons() const { return polygons_; }
  int64_t fanned() const { return fanned_; }

  void add_face_texcoords(FaceHandle, VertexHandle,
                          const std::vector<Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle,
                          const std::vector<Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const Vec3f&) override {}
  void set_normal(VertexHandle, const Vec3d&) override {}
  void set_color(VertexHandle, const Vec3uc&) override {}
  void set_color(VertexHandle, const Vec4uc&) override {}
  void set_color(VertexHandle, const Vec3f&) override {}
  void set_color(VertexHandle, const Vec4f&) override {}
  void set_texcoord(VertexHandle, const Vec2f&) override {}
  void set_status(VertexHandle, const StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const Vec2f&) override {}
  void set_texcoord(VertexHandle, const Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const Vec3f&) override {}
  void set_status(HalfedgeHandle, const StatusInfo&) override {}
  void set_color(EdgeHandle, const Vec3uc&) override {}
  void set_color(EdgeHandle, const Vec4uc&) override {}
  void set_color(EdgeHandle, const Vec3f&) override {}
  void set_color(EdgeHandle, const Vec4f&) override {}
  void set_status(EdgeHandle, const StatusInfo&) override {}
  void set_normal(FaceHandle, const Vec3f&) override {}
  void set_normal(FaceHandle, const Vec3d&) override {}
  void set_color(FaceHandle, const Vec3uc&) override {}
  void set_color(FaceHandle, const Vec4uc&) override {}
  void set_color(FaceHandle, const Vec3f&) override {}
  void set_color(FaceHandle, const Vec4f&) override {}
  void set_status(FaceHandle, const StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  MeshArrays& arrays_;
  int64_t polygons_ = 0;
  int64_t fanned_ = 0;
};

// The number of faces the file says it has, read without OpenMesh, so that
// faces its readers skip are counted rather than lost unseen. nullopt when
// the header is not in a form read here.
std::optional<int64_t> DeclaredFaces(const std::string& path,
                                     const std::string& format) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string line;
  if (format == "obj") {
    int64_t faces = 0;
    while (std::getline(in, line)) {
      size_t i = line.find_first_not_of(" \t");
      if (i != std::string::npos && line[i] == 'f' && i + 1 < line.size() &&
          std::isspace(static_cast<unsigned char>(line[i + 1]))) {
        ++faces;
      }
    }
    return faces;
  }
  if (format == "off") {
    // "[ST][C][N][4][n]OFF" then "nv nf ne", comments '#'; maybe one line.
    std::vector<std::string> tokens;
    while (tokens.size() < 4 && std::getline(in, line)) {
      line = line.substr(0, line.find('#'));
      std::istringstream words(line);
      std::string w;
      while (words >> w && tokens.size() < 4) tokens.push_back(w);
    }
    if (tokens.size() < 3 || !absl::StrContains(tokens[0], "OFF")) {
      return std::nullopt;
    }
    try {
      return std::stoll(tokens[2]);
    } catch (...) {
      return std::nullopt;
    }
  }
  if (format == "ply") {
    while (std::getline(in, line)) {
      std::istringstream words(line);
      std::string a, b;
      int64_t n = 0;
      if (words >> a >> b >> n && a == "element" && b == "face") return n;
      if (absl::StartsWith(line, "end_header")) break;
    }
    return std::nullopt;
  }
  if (format == "stl") {
    in.seekg(0, std::ios::end);
    const int64_t size = in.tellg();
    in.seekg(0);
    if (size >= 84) {
      char header[84];
      in.read(header, 84);
      uint32_t n = 0;
      for (int b = 3; b >= 0; --b) n = (n << 8) | uint8_t(header[80 + b]);
      // The same test OpenMesh's reader makes for binary.
      if (84 + 50 * int64_t{n} == size) return n;
    }
    in.clear();
    in.seekg(0);
    int64_t facets = 0;
    while (std::getline(in, line)) {
      std::istringstream words(line);
      std::string first;
      // Lines starting "outer loop", as the reader counts facets (a solid
      // named "outer..." must not count).
      if (words >> first && absl::AsciiStrToLower(first) == "outer") ++facets;
    }
    return facets;
  }
  return std::nullopt;
}

}  // namespace

absl::StatusOr<MeshArrays> ReadMeshFile(const std::string& path,
                                        MeshFileInfo* info) {
  struct stat st;
  if (stat(path.c_str(), &st) != 0) {
    return absl::NotFoundError(absl::StrCat(path, ": no such file"));
  }
  const size_t dot = path.rfind('.');
  const std::string format =
      dot == std::string::npos ? "" : absl::AsciiStrToLower(path.substr(dot + 1));
  if (format != "obj" && format != "off" && format != "ply" &&
      format != "stl") {
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": unsupported file type '", format,
        "' (read: .obj, .off, .ply, .stl)"));
  }
  MeshArrays arrays;
  ArraysImporter importer(arrays);
  OpenMesh::IO::Options options;
  // OpenMesh's readers are process-wide singletons that keep per-file state
  // (the OBJ reader its directory and materials): one file at a time.
  static std::mutex* const reader_mutex = new std::mutex;
  bool read_ok;
  {
    std::lock_guard<std::mutex> lock(*reader_mutex);
    // OpenMesh picks readers by extension, in lower case.
    read_ok = OpenMesh::IO::IOManager().read(path, importer, options);
  }
  if (!read_ok) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": OpenMesh's ", format, " reader could not parse the file"));
  }
  MeshFileInfo local;
  MeshFileInfo& out = info != nullptr ? *info : local;
  out = MeshFileInfo{};
  out.format = format;
  out.reader_vertices = static_cast<int64_t>(arrays.positions.size());
  out.reader_polygons = importer.polygons();
  out.fanned_polygons = importer.fanned();
  out.declared_faces = DeclaredFaces(path, format);
  if (out.declared_faces) {
    out.reader_dropped_faces =
        std::max<int64_t>(0, *out.declared_faces - out.reader_polygons);
  }
  if (arrays.triangles.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": no faces"));
  }
  const size_t nv = arrays.positions.size();
  for (size_t f = 0; f < arrays.triangles.size(); ++f) {
    for (uint32_t v : arrays.triangles[f]) {
      if (v >= nv) {
        return absl::InvalidArgumentError(absl::StrCat(
            path, ": triangle ", f, " refers to vertex ",
            static_cast<int32_t>(v), " but the file has ", nv, " vertices"));
      }
    }
  }
  if (format == "stl") {
    WeldVertices(arrays, kStlWeldToleranceRel);
    out.welded_vertices =
        static_cast<int64_t>(nv) - static_cast<int64_t>(arrays.positions.size());
  }
  return arrays;
}

}  // namespace ridgeline
