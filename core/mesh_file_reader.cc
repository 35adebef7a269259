#include "core/mesh_file_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <string>
#include "absl/strings/string_view.h"

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "core/mesh_format_readers.h"
#include "core/status_macros.h"
#include "core/vertex_weld.h"

namespace ridgeline {
namespace {

// A whole file in memory (no zero-fill: it is overwritten by read()).
struct FileBytes {
  std::unique_ptr<char[]> data;
  size_t size = 0;
};

absl::Status ReadWholeFile(const std::string& path, FileBytes& file) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    if (error == ENOENT) return absl::NotFoundError(absl::StrCat(path, ": no such file"));
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": cannot open: ", std::strerror(error)));
  }
  struct stat st;
  absl::Status status;
  if (::fstat(fd, &st) != 0) {
    status = absl::InvalidArgumentError(absl::StrCat(path, ": cannot stat"));
  } else if (S_ISDIR(st.st_mode)) {
    status = absl::InvalidArgumentError(absl::StrCat(path, ": is a directory, not a mesh file"));
  } else if (!S_ISREG(st.st_mode)) {
    status = absl::InvalidArgumentError(absl::StrCat(path, ": not a regular file"));
  } else {
    file.size = static_cast<size_t>(st.st_size);
    file.data.reset(new char[file.size + 1]);
    size_t done = 0;
    while (done < file.size) {
      const ssize_t n = ::read(fd, file.data.get() + done, file.size - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        status = absl::InvalidArgumentError(absl::StrCat(
            path, ": read failed at byte ", done, n < 0 ? ": " : " (file shrank)",
            n < 0 ? std::strerror(errno) : ""));
        break;
      }
      done += static_cast<size_t>(n);
    }
  }
  ::close(fd);
  return status;
}

std::string Extension(absl::string_view path) {
  const size_t dot = path.rfind('.');
  const size_t slash = path.rfind('/');
  if (dot == absl::string_view::npos || (slash != absl::string_view::npos && slash > dot)) {
    return "";
  }
  return absl::AsciiStrToLower(path.substr(dot + 1));
}

absl::Status UnsupportedFormat(absl::string_view name, absl::string_view format) {
  return absl::InvalidArgumentError(absl::StrCat(
      name, ": unsupported file type '", format, "' (read: .obj, .off, .ply, .stl)"));
}

bool Supported(const std::string& format) {
  return format == "obj" || format == "off" || format == "ply" || format == "stl";
}

}  // namespace

void AppendFan(const uint32_t* corners, size_t count, MeshArrays& out) {
  for (size_t k = 1; k + 1 < count; ++k) {
    out.triangles.push_back({corners[0], corners[k], corners[k + 1]});
  }
}

absl::StatusOr<MeshArrays> ReadMeshBytes(absl::string_view bytes, absl::string_view format,
                                         absl::string_view name, MeshFileInfo* info) {
  const std::string lower = absl::AsciiStrToLower(format);
  if (!Supported(lower)) return UnsupportedFormat(name, format);
  MeshFileInfo local;
  MeshFileInfo& out = info != nullptr ? *info : local;
  out = MeshFileInfo{};
  out.format = lower;
  if (bytes.empty()) return absl::InvalidArgumentError(absl::StrCat(name, ": empty file"));
  MeshArrays arrays;
  if (lower == "obj") {
    RIDGELINE_RETURN_IF_ERROR(ReadObj(name, bytes, arrays, out));
  } else if (lower == "off") {
    RIDGELINE_RETURN_IF_ERROR(ReadOff(name, bytes, arrays, out));
  } else if (lower == "ply") {
    RIDGELINE_RETURN_IF_ERROR(ReadPly(name, bytes, arrays, out));
  } else {
    RIDGELINE_RETURN_IF_ERROR(ReadStl(name, bytes, arrays, out));
  }
  out.reader_vertices = static_cast<int64_t>(arrays.positions.size());
  if (arrays.triangles.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(name, ": no faces"));
  }
  if (lower == "stl") {
    WeldVertices(arrays, kStlWeldToleranceRel);
    out.welded_vertices =
        out.reader_vertices - static_cast<int64_t>(arrays.positions.size());
  }
  return arrays;
}

absl::StatusOr<MeshArrays> ReadMeshFile(const std::string& path, MeshFileInfo* info) {
  const std::string format = Extension(path);
  if (!Supported(format)) return UnsupportedFormat(path, format);
  FileBytes file;
  RIDGELINE_RETURN_IF_ERROR(ReadWholeFile(path, file));
  return ReadMeshBytes(absl::string_view(file.data.get(), file.size), format, path, info);
}

}  // namespace ridgeline
