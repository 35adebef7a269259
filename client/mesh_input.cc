#include "client/mesh_input.h"

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "core/mesh_file_reader.h"
#include "core/status_macros.h"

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
  return absl::Status(status.code(),
                      absl::StrCat(path, ": ", status.message()));
}

constexpr const char* kInputTypes[] = {"obj", "off", "ply", "stl", "drc"};

// InvalidArgument for a type neither the core's readers nor Draco read.
absl::Status CheckInputType(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  const std::string type =
      dot == std::string::npos || (slash != std::string::npos && dot < slash)
          ? ""
          : absl::AsciiStrToLower(path.substr(dot + 1));
  for (const char* known : kInputTypes) {
    if (type == known) return absl::OkStatus();
  }
  return absl::InvalidArgumentError(absl::StrCat(
      path, ": unsupported file type '", type,
      "' (read: .obj, .off, .ply, .stl, .drc; '-' with --input_format)"));
}

}  // namespace

absl::StatusOr<std::string> CopyStdinToFile(const std::string& format) {
  const std::string type = absl::AsciiStrToLower(format);
  if (std::find(std::begin(kInputTypes), std::end(kInputTypes), type) ==
      std::end(kInputTypes)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--input_format must be one of obj, off, ply, stl, drc (got '", format,
        "')"));
  }
  const char* tmp = getenv("TMPDIR");
  std::string dir = absl::StrCat(tmp != nullptr && *tmp ? tmp : "/tmp",
                                 "/ridgeline-stdin-XXXXXX");
  if (mkdtemp(dir.data()) == nullptr) {
    return absl::FailedPreconditionError(
        "cannot make a folder for stdin's copy");
  }
  const std::string path = absl::StrCat(dir, "/stdin.", type);
  std::ofstream out(path, std::ios::binary);
  out << std::cin.rdbuf();
  out.close();
  if (!out) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot copy stdin to ", path));
  }
  return path;
}

void RemoveStdinCopy(const std::string& path) {
  if (path.empty()) return;
  unlink(path.c_str());
  rmdir(path.substr(0, path.find_last_of('/')).c_str());
}

bool IsDracoPath(const std::string& path) {
  return absl::EndsWith(absl::AsciiStrToLower(path), ".drc");
}

absl::StatusOr<MeshArrays> LoadMeshArrays(const std::string& path) {
  RIDGELINE_RETURN_IF_ERROR(CheckInputType(path));
  if (!IsDracoPath(path)) return ReadMeshFile(path);
  absl::StatusOr<std::string> bytes = ReadBytes(path);
  if (!bytes.ok()) return bytes.status();
  absl::StatusOr<MeshArrays> mesh = DecodeDracoMesh(*bytes);
  if (!mesh.ok()) return Annotate(mesh.status(), path);
  return mesh;
}

absl::StatusOr<std::string> LoadEncodedMesh(const std::string& path,
                                            const DracoEncodeOptions& options) {
  RIDGELINE_RETURN_IF_ERROR(CheckInputType(path));
  if (IsDracoPath(path)) return ReadBytes(path);
  absl::StatusOr<MeshArrays> mesh = ReadMeshFile(path);
  if (!mesh.ok()) return mesh.status();
  absl::StatusOr<std::string> encoded = EncodeDracoMesh(*mesh, options);
  if (!encoded.ok()) return Annotate(encoded.status(), path);
  return encoded;
}

}  // namespace ridgeline
