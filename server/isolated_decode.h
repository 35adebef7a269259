#ifndef RIDGELINE_SERVER_ISOLATED_DECODE_H_
#define RIDGELINE_SERVER_ISOLATED_DECODE_H_

#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/time/time.h"
#include "core/mesh_arrays.h"
#include "core/stop_token.h"

namespace ridgeline {

// How to run the decoder child on one upload.
struct IsolatedDecodeOptions {
  // The ridgeline-draco-decoder executable (server/draco_decoder_main.cc).
  std::string decoder_path;
  // Caps on the decoded mesh, checked on the counts at the start of the
  // reply, before the rest is read (ResourceExhausted naming the flag).
  int64_t max_vertices = 0;
  int64_t max_faces = 0;
  // Set: its stop or deadline kills the child.
  const StopToken* stop = nullptr;
  // The child is killed past this, whatever `stop` says.
  absl::Duration time_limit = absl::Minutes(10);
};

// DecodeDracoMesh(buffer), run in a fresh ridgeline-draco-decoder process
// (posix_spawn, not fork: a forked gRPC server would run its atfork
// handlers and copy-on-write its whole heap). Draco has memory-safety bugs
// on corrupt buffers that we cannot fix; here one kills a child and fails
// one request. The reply is checked as untrusted (ParseDracoReply), so the
// result is what an in-process DecodeDracoMesh returns, or an error.
//
// Errors: those of DecodeDracoMesh; InvalidArgument "malformed Draco mesh:
// the decoder crashed on it (signal N ...)" for a child killed by a
// signal, naming the exit status for a failed one, "malformed decoder
// reply: ..." for a reply that does not parse; ResourceExhausted for a
// mesh over `max_vertices` / `max_faces` (naming --max_vertices /
// --max_faces); the stop's Cancelled / DeadlineExceeded, or
// DeadlineExceeded past `time_limit` (the child is killed); Internal when
// the decoder cannot be started (naming the path). Cost: one process spawn (~5
// ms CPU, the decoder's dynamic linking) plus the pipe copies and the child's
// fresh pages: ridgeline-isolation-bench measured +125 ms CPU on 1M faces.
absl::StatusOr<MeshArrays> DecodeDracoMeshIsolated(
    absl::string_view buffer, const IsolatedDecodeOptions& options);

// ridgeline-draco-decoder in the directory of this process's executable
// (/proc/self/exe), where the build and the image put it next to
// ridgeline-server.
std::string DefaultDracoDecoderPath();

// OK if `path` is an executable file; else FailedPrecondition naming it,
// so a server without its decoder refuses to start rather than failing
// every upload.
absl::Status CheckDracoDecoder(const std::string& path);

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_ISOLATED_DECODE_H_
