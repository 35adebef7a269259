#include "client/match_runner.h"

#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "client/mesh_input.h"
#include "core/status_macros.h"
#include "proto/match_conversion.h"
#include "proto/wire_conversion.h"

namespace ridgeline {

absl::StatusOr<MatchReport> RunMatchFiles(const std::string& path_a,
                                          const std::string& path_b,
                                          const MatchRunOptions& options) {
  if (!std::isfinite(options.scale_b) || !(options.scale_b > 0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "the scale of mesh b must be finite and > 0, got ", options.scale_b));
  }
  const bool scaled = options.scale_b != 1.0;
  if (options.client == nullptr || scaled) {
    RIDGELINE_ASSIGN_OR_RETURN(MeshArrays a, LoadMeshArrays(path_a));
    RIDGELINE_ASSIGN_OR_RETURN(MeshArrays b, LoadMeshArrays(path_b));
    for (auto& p : b.positions) {
      for (double& x : p) x *= options.scale_b;
    }
    if (options.client == nullptr) {
      RunControl control;
      if (options.call.progress) {
        control.progress = [&options](std::string_view stage, double f) {
          options.call.progress(absl::string_view(stage.data(), stage.size()),
                                f);
        };
      }
      RIDGELINE_ASSIGN_OR_RETURN(DetectOptions options_a,
                                 OptionsFromProto(options.call.parameters_a));
      RIDGELINE_ASSIGN_OR_RETURN(DetectOptions options_b,
                                 OptionsFromProto(options.call.parameters_b));
      return DetectAndMatch(
          a, options_a, b, options_b,
          MatchOptionsFromProto(options.call.match_parameters), control);
    }
    // Remote with a scale: send the scaled arrays (a .drc A keeps its bytes).
    RIDGELINE_ASSIGN_OR_RETURN(std::string encoded_a,
                               LoadEncodedMesh(path_a, options.encode));
    RIDGELINE_ASSIGN_OR_RETURN(std::string encoded_b,
                               EncodeDracoMesh(b, options.encode));
    return options.client->Match(encoded_a, encoded_b, options.call);
  }
  RIDGELINE_ASSIGN_OR_RETURN(std::string encoded_a,
                             LoadEncodedMesh(path_a, options.encode));
  RIDGELINE_ASSIGN_OR_RETURN(std::string encoded_b,
                             LoadEncodedMesh(path_b, options.encode));
  return options.client->Match(encoded_a, encoded_b, options.call);
}

}  // namespace ridgeline
