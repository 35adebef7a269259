// A misbehaving ridgeline-draco-decoder, for the tests of
// server/isolated_decode.h: a real process whose behaviour is picked by the
// name it is started under (the tests symlink it):
//   crash    decodes like the real one but dies of SIGSEGV on a mesh of
//            exactly 4 vertices (a tetrahedron), as a Draco bug would;
//   hang     reads its input, then never answers;
//   garbage  answers a mesh whose face uses a vertex past the last one;
//   short    answers the real reply less its last byte;
//   fail     exits with status 7 without a word;
//   flood    writes zeros until it is killed.
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "proto/draco_codec.h"
#include "proto/draco_reply.h"

namespace {

std::string ReadStdin() {
  std::string all;
  char chunk[1 << 16];
  while (true) {
    const ssize_t n = read(STDIN_FILENO, chunk, sizeof(chunk));
    if (n == 0 || (n < 0 && errno != EINTR)) return all;
    if (n > 0) all.append(chunk, static_cast<size_t>(n));
  }
}

void WriteAll(const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n =
        write(STDOUT_FILENO, bytes.data() + done, bytes.size() - done);
    if (n <= 0) return;
    done += static_cast<size_t>(n);
  }
}

}  // namespace

int main(int, char** argv) {
  const char* slash = std::strrchr(argv[0], '/');
  const std::string mode = slash != nullptr ? slash + 1 : argv[0];
  const std::string input = ReadStdin();
  if (mode == "fail") return 7;
  if (mode == "hang") {
    while (true) pause();
  }
  if (mode == "flood") {
    const std::string zeros(1 << 16, '\0');
    while (true) WriteAll(zeros);
  }
  absl::StatusOr<ridgeline::MeshArrays> mesh =
      ridgeline::DecodeDracoMesh(input);
  if (mode == "crash" && mesh.ok() && mesh->positions.size() == 4) {
    raise(SIGSEGV);
  }
  if (mode == "garbage" && mesh.ok() && !mesh->triangles.empty()) {
    mesh->triangles[0][1] = static_cast<uint32_t>(mesh->positions.size());
  }
  std::string reply = ridgeline::EncodeDracoReply(mesh);
  if (mode == "short") reply.pop_back();
  WriteAll(reply);
  return 0;
}
