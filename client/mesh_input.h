#ifndef RIDGELINE_CLIENT_MESH_INPUT_H_
#define RIDGELINE_CLIENT_MESH_INPUT_H_

#include <string>

#include "absl/status/statusor.h"
#include "core/mesh_arrays.h"
#include "proto/draco_codec.h"

namespace ridgeline {

// Copies standard input to a new private temporary file named
// stdin.<format> (format: obj, off, ply, stl or drc), so the readers, which
// choose by extension, can read it. InvalidArgument for another format;
// FailedPrecondition if the copy cannot be written. Remove it with
// RemoveStdinCopy.
absl::StatusOr<std::string> CopyStdinToFile(const std::string& format);
void RemoveStdinCopy(const std::string& path);

// True for a ".drc" path (case-insensitive).
bool IsDracoPath(const std::string& path);

// A mesh file's arrays in the numbering results use: OBJ/OFF/PLY/STL via the
// core's ReadMeshFile (the file's own vertex order), .drc via
// DecodeDracoMesh (the wire's vertex-id rule). Errors: those of the reader
// or decoder, naming the path; InvalidArgument listing the five readable
// types for any other extension.
absl::StatusOr<MeshArrays> LoadMeshArrays(const std::string& path);

// The Draco buffer to send for a mesh file: a .drc file's bytes unchanged
// (so the server numbers it exactly as LoadMeshArrays does), anything else
// read and encoded with `options`.
absl::StatusOr<std::string> LoadEncodedMesh(const std::string& path,
                                            const DracoEncodeOptions& options);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_MESH_INPUT_H_
