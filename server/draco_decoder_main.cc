// ridgeline-draco-decoder: reads one Draco mesh buffer on stdin, decodes it
// with DecodeDracoMesh (every check of proto/draco_decode.cc) and writes the
// outcome on stdout in the reply format of proto/draco_reply.h; exit 0.
//
// Why a process: Draco 1.5 has memory-safety bugs on corrupt buffers
// (out-of-bounds reads and writes in its entropy decoders) that a Debian
// package does not let us fix. The server (server/isolated_decode.h) runs
// this per upload, so such a bug kills this process, never the server, and
// the server checks the reply as untrusted data. Before decoding, it caps
// its own address space from the counts the header declares (not under
// AddressSanitizer, which reserves terabytes of shadow) and its CPU time
// from the buffer's size.
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <string>

#include "absl/strings/string_view.h"
#include "proto/draco_codec.h"
#include "proto/draco_header.h"
#include "proto/draco_reply.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RIDGELINE_DECODER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define RIDGELINE_DECODER_ASAN 1
#endif

namespace {

// Generous: Draco's corner table, its attribute buffers, our weld sorts and
// the reply each hold a few dozen bytes per element; a 1M-face mesh peaks
// far below this.
constexpr uint64_t kBaseBytes = uint64_t{256} << 20;
constexpr uint64_t kBytesPerElement = 512;
constexpr uint64_t kBytesPerBufferByte = 8;
// Draco decodes well over 1 MiB of buffer per CPU second.
constexpr uint64_t kBaseCpuSeconds = 30;
constexpr uint64_t kBufferBytesPerCpuSecond = uint64_t{1} << 20;

bool ReadAll(int fd, std::string* out) {
  char chunk[1 << 16];
  while (true) {
    const ssize_t n = read(fd, chunk, sizeof(chunk));
    if (n == 0) return true;
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    out->append(chunk, static_cast<size_t>(n));
  }
}

bool WriteAll(int fd, absl::string_view bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

void LimitResources(const std::string& buffer) {
  const uint64_t cpu_seconds =
      kBaseCpuSeconds + buffer.size() / kBufferBytesPerCpuSecond;
  const rlimit cpu{cpu_seconds, cpu_seconds + 1};
  setrlimit(RLIMIT_CPU, &cpu);
#ifndef RIDGELINE_DECODER_ASAN
  // Unreadable counts: DecodeDracoMesh refuses the buffer before Draco
  // allocates, so the base suffices.
  const auto declared = ridgeline::ReadDracoDeclaredCounts(buffer);
  const uint64_t elements =
      declared.ok() ? declared->faces + declared->points : 0;
  const uint64_t bytes = kBaseBytes + kBytesPerElement * elements +
                         kBytesPerBufferByte * buffer.size();
  const rlimit memory{bytes, bytes};
  setrlimit(RLIMIT_AS, &memory);
#endif
}

}  // namespace

int main() {
  std::string buffer;
  if (!ReadAll(STDIN_FILENO, &buffer)) return 2;
  LimitResources(buffer);
  const absl::StatusOr<ridgeline::MeshArrays> mesh =
      ridgeline::DecodeDracoMesh(buffer);
  if (!mesh.ok()) {
    return WriteAll(STDOUT_FILENO, ridgeline::EncodeDracoReply(mesh)) ? 0 : 3;
  }
  // The arrays' bytes as EncodeDracoReply lays them out, without the copy.
  const bool written =
      WriteAll(STDOUT_FILENO, ridgeline::DracoMeshReplyHeader(*mesh)) &&
      WriteAll(STDOUT_FILENO,
               {reinterpret_cast<const char*>(mesh->positions.data()),
                mesh->positions.size() * sizeof(mesh->positions[0])}) &&
      WriteAll(STDOUT_FILENO,
               {reinterpret_cast<const char*>(mesh->triangles.data()),
                mesh->triangles.size() * sizeof(mesh->triangles[0])});
  return written ? 0 : 3;
}
