#include "core/detect_and_match.h"

#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/prepared_mesh.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace {

// Forwards `control`, reporting progress as `prefix/stage` over the part
// [from, from + span] of the whole task.
RunControl Part(const RunControl& control, const char* prefix, double from,
                double span) {
  RunControl part;
  part.stop = control.stop;
  if (control.progress) {
    part.progress = [&control, prefix, from, span](std::string_view stage,
                                                   double fraction) {
      control.progress(
          absl::StrCat(prefix, "/",
                       absl::string_view(stage.data(), stage.size())),
          from + span * fraction);
    };
  }
  return part;
}

// One side: its mesh prepared (and returned, for matching) and detected
// into `detection`, errors naming the side.
absl::StatusOr<PreparedMesh> DetectSide(const MeshArrays& arrays,
                                        const DetectOptions& options,
                                        const RunControl& control,
                                        const char* name,
                                        DetectionResult& detection) {
  // Bad options cost no intake.
  RIDGELINE_RETURN_IF_ERROR(NameMesh(name, ValidateDetectOptions(options)));
  absl::StatusOr<PreparedMesh> mesh = PrepareMesh(arrays, control);
  if (!mesh.ok()) return NameMesh(name, mesh.status());
  absl::StatusOr<DetectionResult> detected =
      DetectFeatures(*mesh, options, control);
  if (!detected.ok()) return NameMesh(name, detected.status());
  detection = *std::move(detected);
  return mesh;
}

}  // namespace

absl::StatusOr<MatchReport> DetectAndMatch(const MeshArrays& mesh_a,
                                           const DetectOptions& options_a,
                                           const MeshArrays& mesh_b,
                                           const DetectOptions& options_b,
                                           const MatchOptions& match_options,
                                           const RunControl& control) {
  // Bad match options cost no detection.
  RIDGELINE_RETURN_IF_ERROR(ValidateMatchOptions(match_options));
  MatchReport report;
  RIDGELINE_ASSIGN_OR_RETURN(
      const PreparedMesh a,
      DetectSide(mesh_a, options_a, Part(control, "a", 0.0, 0.4), "a",
                 report.detection_a));
  RIDGELINE_ASSIGN_OR_RETURN(
      const PreparedMesh b,
      DetectSide(mesh_b, options_b, Part(control, "b", 0.4, 0.4), "b",
                 report.detection_b));
  RIDGELINE_ASSIGN_OR_RETURN(
      report.match,
      MatchFeatures(a, report.detection_a, b, report.detection_b, match_options,
                    Part(control, "match", 0.8, 0.2)));
  return report;
}

}  // namespace ridgeline
