#ifndef RIDGELINE_CORE_CURVE_GROWING_H_
#define RIDGELINE_CORE_CURVE_GROWING_H_

#include <cstdint>
#include <vector>

#include "absl/functional/function_ref.h"
#include "core/curve_continuation.h"
#include "core/hub_index.h"
#include "core/tri_mesh.h"
#include "core/url_thresholds.h"

namespace ridgeline {

// Curve growing: seeds in decreasing strength, each grown at both ends by
// url-strongest edges (docs/DETECTOR.md, "The algorithm").

// The seeds: indices of the theta_u-strong edges (A(e) >= `upper_rad`) and
// of `extra` (crisp shallow creases, edge_contrast.h; not in the paper),
// largest face angle first, ties by geometry (EdgeBeforeByGeometry) so the
// order does not depend on the input's. O(n + m log m) for m seeds.
std::vector<int> SortedSeeds(const TriMesh& mesh,
                             const std::vector<double>& face_angle,
                             double upper_rad,
                             const std::vector<int>& extra = {});

// A url-strong curve as grown from one seed: vertices[i] and vertices[i+1]
// are the ends of edges[i]. A closed curve repeats its first vertex at the
// end (vertices.size() == edges.size() + 1 always).
struct GrownCurve {
  std::vector<int> vertices;
  std::vector<int> edges;
  bool closed = false;
  int64_t relaxed_steps = 0;    // Edges added by the gap-filling step.
  int64_t continued_steps = 0;  // Edges added by CurveContinuation.
};

// Grows the curve gamma = {seed} at both ends by url-strongest edges (or
// the relaxed step, whose far end must satisfy `known_or_strong`), marking
// every edge it takes in `visited` (by edge index; the seed too). An end
// stops when its strongest edge is already visited or none exists; a curve
// that comes back to its own start closes. O(length * valence).
GrownCurve GrowCurve(const TriMesh& mesh, const std::vector<double>& face_angle,
                     const UrlThresholds& thresholds, int seed,
                     std::vector<uint8_t>& visited,
                     absl::FunctionRef<bool(int vertex)> known_or_strong);

// The same with thresholds that depend on the vertex the curve arrives at
// (LocalNoise: noisy ground grows by other rules than clean ground).
using ThresholdsAt = absl::FunctionRef<UrlThresholds(int vertex)>;
// `hubs` (may be null) indexes the hubs of `face_angle` (edge_strength.h).
// `continuation` (may be null: the rule off) is asked where an end finds
// no url-strongest edge (curve_continuation.h).
// With `line_angle` (MeshMeasures::face_angle; null: the rule off,
// DetectOptions::Rules::relaxed_past_lines), the relaxed step's far end is
// read past line points (core/straight_lines.h): a step to a line point
// whose line, going on away from the curve, ends at a vertex that is known
// or strong is taken too. A 1-to-4 split puts a line point in the middle of
// every bent edge, so the step the whole mesh took to a known vertex
// arrived at the midpoint instead, and the curve stopped one edge short.
// With `corner_stops` (DetectOptions::Rules::corner_stops), an end stops at
// a corner rather than step on into an edge below theta_u
// (core/corner_stops.h, StopsAtCorner).
GrownCurve GrowCurve(const TriMesh& mesh, const std::vector<double>& face_angle,
                     ThresholdsAt thresholds, int seed,
                     std::vector<uint8_t>& visited,
                     absl::FunctionRef<bool(int vertex)> known_or_strong,
                     HubIndex* hubs = nullptr,
                     const CurveContinuation* continuation = nullptr,
                     const std::vector<double>* line_angle = nullptr,
                     bool corner_stops = false);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CURVE_GROWING_H_
