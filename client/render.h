#ifndef RIDGELINE_CLIENT_RENDER_H_
#define RIDGELINE_CLIENT_RENDER_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/detection_result.h"
#include "core/mesh_arrays.h"

namespace ridgeline {

// Directions a picture is taken from (orthographic; +Z is up except for
// `top`, which looks down it).
enum class RenderView { kIso, kTop, kFront, kSide };

// "iso,top,front,side" (any subset, in order) -> views; InvalidArgument
// naming an unknown entry or an empty list.
absl::StatusOr<std::vector<RenderView>> ParseRenderViews(
    const std::string& list);

struct RenderOptions {
  std::vector<RenderView> views = {RenderView::kIso};
  int panel_pixels = 512;  // Each view is a square this wide.
  std::string title;       // Shown in the legend (usually the file name).
  bool legend = true;
};

// Draws `mesh` with its features, one panel per view side by side and a
// legend below: faces shaded (Lambert, depth-sorted, painter's algorithm)
// and tinted by patch, each curve in its own colour, corners marked by
// kind (junction disc, turn square, terminus triangle, tip diamond, open
// end ring). `result` must come from detecting `mesh`.
// Cost: O(F log F) for F faces.

// As PNG bytes (the report embeds these).
absl::StatusOr<std::string> RenderPng(const MeshArrays& mesh,
                                      const DetectionResult& result,
                                      const RenderOptions& options);

// To `path`: PNG or SVG by its extension (.png / .svg). InvalidArgument
// for another extension; FailedPrecondition when it cannot be written.
absl::Status RenderToFile(const MeshArrays& mesh, const DetectionResult& result,
                          const RenderOptions& options,
                          const std::string& path);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_RENDER_H_
