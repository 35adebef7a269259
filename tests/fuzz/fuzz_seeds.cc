// ridgeline-fuzz-seeds OUTDIR: writes the seed corpora of the three fuzz
// targets (tests/fuzz/fuzz_targets.h) from the fixtures and tests/data:
//   OUTDIR/draco   Draco buffers of fixture meshes (both codings, lossless
//                  and quantized) and of the small tests/data meshes;
//   OUTDIR/reader  small OBJ/OFF/PLY/STL files, with their extension byte;
//   OUTDIR/upload  request streams in the upload target's format.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/mesh_file_reader.h"
#include "proto/draco_codec.h"
#include "tests/fixtures/analytic_fixtures.h"

namespace ridgeline {
namespace {

namespace fs = std::filesystem;

void Write(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string Obj(const MeshArrays& m) {
  std::ostringstream out;
  for (const auto& p : m.positions)
    out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& t : m.triangles)
    out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return out.str();
}

std::string Off(const MeshArrays& m) {
  std::ostringstream out;
  out << "OFF\n" << m.positions.size() << " " << m.triangles.size() << " 0\n";
  for (const auto& p : m.positions)
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& t : m.triangles)
    out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return out.str();
}

std::string Ply(const MeshArrays& m) {
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\nelement vertex " << m.positions.size()
      << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face " << m.triangles.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& p : m.positions)
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& t : m.triangles)
    out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return out.str();
}

std::string Stl(const MeshArrays& m) {
  std::ostringstream out;
  out << "solid s\n";
  for (const auto& t : m.triangles) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (uint32_t v : t) {
      const auto& p = m.positions[v];
      out << "vertex " << p[0] << " " << p[1] << " " << p[2] << "\n";
    }
    out << "endloop\nendfacet\n";
  }
  out << "endsolid s\n";
  return out.str();
}

// One upload stream in FuzzDetectUpload's format carrying `encoded`.
std::string UploadStream(const std::string& encoded) {
  std::string out = {0, static_cast<char>(encoded.size() & 0xff),
                     static_cast<char>((encoded.size() >> 8) & 0xff)};
  for (size_t at = 0; at < encoded.size(); at += 255) {
    const std::string chunk = encoded.substr(at, 255);
    out += {1, static_cast<char>(chunk.size())};
    out += chunk;
  }
  return out;
}

int Main(const fs::path& out_dir) {
  for (const char* sub : {"draco", "reader", "upload"}) {
    fs::create_directories(out_dir / sub);
  }
  std::vector<std::pair<std::string, MeshArrays>> meshes = {
      {"cube", Cube(2).mesh},
      {"sphere", Sphere(8).mesh},
      {"tube", OpenTube(6).mesh},
      {"torus", Torus(6).mesh}};
  const fs::path data = RIDGELINE_TEST_DATA_DIR;
  for (const char* name : {"abc_00000006_onshape_meters.stl", "block.off"}) {
    absl::StatusOr<MeshArrays> m = ReadMeshFile((data / name).string());
    if (m.ok()) meshes.emplace_back(name, *m);
  }
  int written = 0;
  for (const auto& [name, mesh] : meshes) {
    for (DracoMethod method :
         {DracoMethod::kEdgebreaker, DracoMethod::kSequential}) {
      for (int bits : {0, 11}) {
        DracoEncodeOptions options;
        options.method = method;
        if (bits > 0) options.quantization_bits = bits;
        absl::StatusOr<std::string> encoded = EncodeDracoMesh(mesh, options);
        if (!encoded.ok()) continue;
        const std::string stem =
            name + "_" + (method == DracoMethod::kEdgebreaker ? "eb" : "seq") +
            "_q" + std::to_string(bits);
        Write(out_dir / "draco" / (stem + ".drc"), *encoded);
        if (encoded->size() < 0xffff) {
          Write(out_dir / "upload" / stem, UploadStream(*encoded));
        }
        written += 2;
      }
    }
    if (mesh.triangles.size() > 2000) continue;  // Readers: small files.
    const std::string texts[4] = {Obj(mesh), Off(mesh), Ply(mesh), Stl(mesh)};
    for (char format = 0; format < 4; ++format) {
      Write(out_dir / "reader" / (name + "_" + std::to_string(format)),
            std::string(1, format) + texts[static_cast<int>(format)]);
      ++written;
    }
  }
  std::printf("ridgeline-fuzz-seeds: %d seeds in %s\n", written,
              out_dir.string().c_str());
  return 0;
}

}  // namespace
}  // namespace ridgeline

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: ridgeline-fuzz-seeds OUTDIR\n");
    return 2;
  }
  return ridgeline::Main(argv[1]);
}
