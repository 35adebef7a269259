#ifndef RIDGELINE_CLIENT_MATCH_RUNNER_H_
#define RIDGELINE_CLIENT_MATCH_RUNNER_H_

#include <string>

#include "absl/status/statusor.h"
#include "client/feature_client.h"
#include "core/detect_and_match.h"
#include "proto/draco_codec.h"

namespace ridgeline {

// How `ridgeline match` runs one pair.
struct MatchRunOptions {
  // Null: in-process (DetectAndMatch); else this server, one attempt.
  FeatureClient* client = nullptr;
  // Parameters (both meshes' detection and the matching), deadline, chunk
  // size, progress: used remotely; locally only the parameters and progress.
  MatchCall call;
  DracoEncodeOptions encode;  // How non-.drc inputs are encoded to send.
  // Mesh B's positions are multiplied by this before anything else (to
  // bring two exports into one length unit: 1000 turns metres into mm).
  double scale_b = 1.0;
};

// Reads both mesh files (LoadMeshArrays numbering: results use the files'
// own vertex ids), scales B, and detects and matches them, remotely or in
// process; both paths give the same report. Errors: the readers' (naming
// the path), InvalidArgument for a scale that is not finite and > 0, and
// the matching's or the server's status.
absl::StatusOr<MatchReport> RunMatchFiles(const std::string& path_a,
                                          const std::string& path_b,
                                          const MatchRunOptions& options);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_MATCH_RUNNER_H_
