#include <string>

#include "core/mesh_intake.h"
#include "server/detect_job.h"
#include "tests/fuzz/fuzz_targets.h"

namespace ridgeline {

int FuzzDracoDecode(const uint8_t* data, size_t size) {
  const std::string encoded(reinterpret_cast<const char*>(data), size);
  double decode_seconds = 0;
  // Small caps, as a busy server would set them: the fuzzer explores
  // refusals, not gigabyte meshes. The decode runs in the server's
  // ridgeline-draco-decoder child, as the server runs it: a Draco bug there
  // is an error status here, and what must not crash is this side (the
  // reply's checks, the caps, intake).
  absl::StatusOr<MeshArrays> mesh = DecodeUploadedMesh(
      encoded, "",
      MeshLimits{200'000, 400'000, nullptr, RIDGELINE_DRACO_DECODER},
      &decode_seconds);
  if (mesh.ok()) BuildIntakeMesh(*mesh).IgnoreError();
  return 0;
}

}  // namespace ridgeline
