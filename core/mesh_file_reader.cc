#include "core/mesh_file_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "core/mesh_format_readers.h"
#include "core/status_macros.h"
#include "core/vertex_weld.h"

namespace ridgeline {
namespace {

// A whole file in memory, in its own mapping with transparent huge pages
// asked for: on a VM each 4 KiB page fault of a fresh buffer costs more than
// parsing the page (a 68 MB OBJ: 17k faults, a third of the read time).
class FileBytes {
 public:
  FileBytes() = default;
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  ~FileBytes() {
    if (data_ != nullptr) ::munmap(data_, size_);
  }
  bool Allocate(size_t size) {
    size_ = size;
    if (size == 0) return true;
    void* p = ::mmap(nullptr, size, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return false;
    data_ = static_cast<char*>(p);
    ::madvise(data_, size, MADV_HUGEPAGE);  // A hint: failure changes nothing.
    return true;
  }
  char* data() { return data_; }
  size_t size() const { return size_; }

 private:
  char* data_ = nullptr;
  size_t size_ = 0;
};

absl::Status ReadWholeFile(const std::string& path, FileBytes& file) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    if (error == ENOENT)
      return absl::NotFoundError(absl::StrCat(path, ": no such file"));
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": cannot open: ", std::strerror(error)));
  }
  struct stat st;
  absl::Status status;
  if (::fstat(fd, &st) != 0) {
    status = absl::InvalidArgumentError(absl::StrCat(path, ": cannot stat"));
  } else if (S_ISDIR(st.st_mode)) {
    status = absl::InvalidArgumentError(
        absl::StrCat(path, ": is a directory, not a mesh file"));
  } else if (!S_ISREG(st.st_mode)) {
    status =
        absl::InvalidArgumentError(absl::StrCat(path, ": not a regular file"));
  } else {
    const size_t size = static_cast<size_t>(st.st_size);
    if (!file.Allocate(size)) {
      ::close(fd);
      return absl::ResourceExhaustedError(
          absl::StrCat(path, ": cannot allocate ", size, " bytes to read it"));
    }
    size_t done = 0;
    while (done < size) {
      const ssize_t n = ::read(fd, file.data() + done, size - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        status = absl::InvalidArgumentError(
            absl::StrCat(path, ": read failed at byte ", done,
                         n < 0 ? ": " : " (file shrank)",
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
  if (dot == absl::string_view::npos ||
      (slash != absl::string_view::npos && slash > dot)) {
    return "";
  }
  return absl::AsciiStrToLower(path.substr(dot + 1));
}

absl::Status UnsupportedFormat(absl::string_view name,
                               absl::string_view format) {
  return absl::InvalidArgumentError(
      absl::StrCat(name, ": unsupported file type '", format,
                   "' (read: .obj, .off, .ply, .stl)"));
}

bool Supported(const std::string& format) {
  return format == "obj" || format == "off" || format == "ply" ||
         format == "stl";
}

// Advice only: the range's whole pages, where the kernel can use huge ones.
void AdviseHugePages(const void* begin, size_t bytes) {
  constexpr uintptr_t kPage = 4096;
  const uintptr_t first =
      (reinterpret_cast<uintptr_t>(begin) + kPage - 1) & ~(kPage - 1);
  const uintptr_t last =
      (reinterpret_cast<uintptr_t>(begin) + bytes) & ~(kPage - 1);
  if (last > first)
    ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

}  // namespace

void ReserveArrays(size_t vertices, size_t triangles, MeshArrays& out) {
  out.positions.reserve(vertices);
  out.triangles.reserve(triangles);
  AdviseHugePages(out.positions.data(),
                  out.positions.capacity() * sizeof(out.positions[0]));
  AdviseHugePages(out.triangles.data(),
                  out.triangles.capacity() * sizeof(out.triangles[0]));
}

void AppendFan(const uint32_t* corners, size_t count, MeshArrays& out) {
  for (size_t k = 1; k + 1 < count; ++k) {
    out.triangles.push_back({corners[0], corners[k], corners[k + 1]});
  }
}

absl::StatusOr<MeshArrays> ReadMeshBytes(absl::string_view bytes,
                                         absl::string_view format,
                                         absl::string_view name,
                                         MeshFileInfo* info) {
  const std::string lower = absl::AsciiStrToLower(format);
  if (!Supported(lower)) return UnsupportedFormat(name, format);
  MeshFileInfo local;
  MeshFileInfo& out = info != nullptr ? *info : local;
  out = MeshFileInfo{};
  out.format = lower;
  if (bytes.empty())
    return absl::InvalidArgumentError(absl::StrCat(name, ": empty file"));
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

absl::StatusOr<MeshArrays> ReadMeshFile(const std::string& path,
                                        MeshFileInfo* info) {
  const std::string format = Extension(path);
  if (!Supported(format)) return UnsupportedFormat(path, format);
  FileBytes file;
  RIDGELINE_RETURN_IF_ERROR(ReadWholeFile(path, file));
  return ReadMeshBytes(absl::string_view(file.data(), file.size()), format,
                       path, info);
}

}  // namespace ridgeline
