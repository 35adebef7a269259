#include "server/detect_job.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "core/status_macros.h"
#include "proto/draco_header.h"
#include "proto/sha256.h"
#include "server/isolated_decode.h"

namespace ridgeline {
namespace {

// Refuses, before Draco allocates anything, a buffer whose declared counts
// exceed the caps. A vertex on attribute seams is several points (at most
// one per corner) and unreferenced vertices are points too, hence the
// points bound.
absl::Status CheckDeclaredCounts(const DracoDeclaredCounts& declared,
                                 const MeshLimits& limits) {
  if (declared.faces > static_cast<uint64_t>(limits.max_faces)) {
    return absl::ResourceExhaustedError(
        absl::StrCat("the mesh declares ", declared.faces,
                     " faces; this server accepts at most ", limits.max_faces,
                     " (--max_faces)"));
  }
  const uint64_t max_points = 3 * static_cast<uint64_t>(limits.max_faces) +
                              static_cast<uint64_t>(limits.max_vertices);
  if (declared.points > max_points) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "the mesh declares ", declared.points, " points; this server accepts ",
        "at most ", max_points, " (3 x --max_faces + --max_vertices)"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<MeshArrays> DecodeUploadedMesh(const std::string& encoded,
                                              const std::string& sha256,
                                              const MeshLimits& limits,
                                              double* decode_seconds,
                                              const StopToken* stop) {
  if (!sha256.empty() && Sha256Digest(encoded) != sha256) {
    return absl::InvalidArgumentError(
        "the mesh bytes do not match the header's sha256");
  }
  const absl::Time decode_start = absl::Now();
  RIDGELINE_ASSIGN_OR_RETURN(const DracoDeclaredCounts declared,
                             ReadDracoDeclaredCounts(encoded));
  RIDGELINE_RETURN_IF_ERROR(CheckDeclaredCounts(declared, limits));
  IsolatedDecodeOptions isolated;
  isolated.decoder_path = limits.draco_decoder.empty()
                              ? DefaultDracoDecoderPath()
                              : limits.draco_decoder;
  isolated.max_vertices = limits.max_vertices;
  isolated.max_faces = limits.max_faces;
  isolated.stop = stop;
  RIDGELINE_ASSIGN_OR_RETURN(MeshArrays mesh,
                             DecodeDracoMeshIsolated(encoded, isolated));
  // The caps on the decoded mesh were applied to the child's reply, before
  // it was read (DecodeDracoMeshIsolated).
  *decode_seconds = absl::ToDoubleSeconds(absl::Now() - decode_start);
  return mesh;
}

absl::StatusOr<MemoryReservation> ReserveDetectionMemory(
    const MeshLimits& limits, int64_t vertices, int64_t faces) {
  if (limits.memory == nullptr) return MemoryReservation();
  return limits.memory->Reserve(
      DetectionMemoryEstimate(vertices, faces),
      absl::StrCat("detecting ", faces, " faces and ", vertices, " vertices"));
}

absl::StatusOr<DetectionResult> RunDetectJob(const DetectJob& job,
                                             const MeshLimits& limits,
                                             const RunControl& control) {
  if (control.stop != nullptr) RIDGELINE_RETURN_IF_ERROR(control.stop->Check());
  RIDGELINE_RETURN_IF_ERROR(ValidateDetectOptions(job.options));
  if (control.progress) control.progress("decode", 0.0);
  double decode_seconds = 0;
  RIDGELINE_ASSIGN_OR_RETURN(MeshArrays mesh,
                             DecodeUploadedMesh(job.encoded, job.sha256, limits,
                                                &decode_seconds, control.stop));
  RIDGELINE_ASSIGN_OR_RETURN(
      MemoryReservation held,
      ReserveDetectionMemory(limits,
                             static_cast<int64_t>(mesh.positions.size()),
                             static_cast<int64_t>(mesh.triangles.size())));
  RIDGELINE_ASSIGN_OR_RETURN(DetectionResult result,
                             DetectFeatures(mesh, job.options, control));
  result.timings.insert(result.timings.begin(),
                        StageTiming{"decode", decode_seconds});
  return result;
}

}  // namespace ridgeline
