#include "client/mesh_input.h"

#include <fstream>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "core/mesh_file_reader.h"

namespace ridgeline {
namespace {

absl::StatusOr<std::string> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot open ", path));
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

absl::Status Annotate(const absl::Status& status, const std::string& path) {
  if (absl::StrContains(status.message(), path)) return status;
  return absl::Status(status.code(), absl::StrCat(path, ": ", status.message()));
}

}  // namespace

bool IsDracoPath(const std::string& path) {
  return absl::EndsWith(absl::AsciiStrToLower(path), ".drc");
}

absl::StatusOr<MeshArrays> LoadMeshArrays(const std::string& path) {
  if (!IsDracoPath(path)) return ReadMeshFile(path);
  absl::StatusOr<std::string> bytes = ReadBytes(path);
  if (!bytes.ok()) return bytes.status();
  absl::StatusOr<MeshArrays> mesh = DecodeDracoMesh(*bytes);
  if (!mesh.ok()) return Annotate(mesh.status(), path);
  return mesh;
}

absl::StatusOr<std::string> LoadEncodedMesh(const std::string& path,
                                            const DracoEncodeOptions& options) {
  if (IsDracoPath(path)) return ReadBytes(path);
  absl::StatusOr<MeshArrays> mesh = ReadMeshFile(path);
  if (!mesh.ok()) return mesh.status();
  absl::StatusOr<std::string> encoded = EncodeDracoMesh(*mesh, options);
  if (!encoded.ok()) return Annotate(encoded.status(), path);
  return encoded;
}

}  // namespace ridgeline
