#ifndef RIDGELINE_CORE_MESH_FORMAT_READERS_H_
#define RIDGELINE_CORE_MESH_FORMAT_READERS_H_

// One reader per format, behind ReadMeshBytes (core/mesh_file_reader.h),
// which documents the numbering and the errors. Each fills `out` and `info`
// from `bytes`; `name` starts every message. Internal to the core.

#include <cstdint>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "core/mesh_arrays.h"
#include "core/mesh_file_reader.h"

namespace ridgeline {

absl::Status ReadObj(absl::string_view name, absl::string_view bytes,
                     MeshArrays& out, MeshFileInfo& info);
absl::Status ReadOff(absl::string_view name, absl::string_view bytes,
                     MeshArrays& out, MeshFileInfo& info);
absl::Status ReadPly(absl::string_view name, absl::string_view bytes,
                     MeshArrays& out, MeshFileInfo& info);
// Before the tolerance weld: corners with equal coordinates merged.
absl::Status ReadStl(absl::string_view name, absl::string_view bytes,
                     MeshArrays& out, MeshFileInfo& info);

// Reserves room for this many vertices and triangles (counts the caller
// has made plausible for the file size), asking for transparent huge pages
// for the reserved memory: on a VM every 4 KiB page fault on fresh memory
// costs more than parsing what fills it.
void ReserveArrays(size_t vertices, size_t triangles, MeshArrays& out);

// Appends the fan (c0, ci, ci+1) of a polygon's corners.
void AppendFan(const uint32_t* corners, size_t count, MeshArrays& out);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_MESH_FORMAT_READERS_H_
