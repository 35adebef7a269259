#include <string>

#include "core/mesh_intake.h"
#include "server/detect_job.h"
#include "tests/fuzz/fuzz_targets.h"

namespace ridgeline {

int FuzzDracoDecode(const uint8_t* data, size_t size) {
  const std::string encoded(reinterpret_cast<const char*>(data), size);
  double decode_seconds = 0;
  // Small caps, as a busy server would set them: the fuzzer explores
  // refusals, not gigabyte meshes.
  absl::StatusOr<MeshArrays> mesh = DecodeUploadedMesh(
      encoded, "", MeshLimits{200'000, 400'000}, &decode_seconds);
  if (mesh.ok()) BuildIntakeMesh(*mesh).IgnoreError();
  return 0;
}

}  // namespace ridgeline
