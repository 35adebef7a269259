#ifndef RIDGELINE_CORE_EDGE_STRENGTH_H_
#define RIDGELINE_CORE_EDGE_STRENGTH_H_

#include <optional>
#include <vector>

#include "absl/functional/function_ref.h"
#include "core/hub_index.h"
#include "core/measures.h"
#include "core/tri_mesh.h"
#include "core/url_thresholds.h"

namespace ridgeline {

// url-strongness of edges (docs/DETECTOR.md, "Definitions"; the
// paper's "Strong Edges"). Throughout, e is the edge a curve arrives by at
// vertex v = e ∩ g, given as the halfedge `arriving` (its to-vertex is v), and
// each candidate g is an outgoing halfedge of v other than e's twin. All angles
// are radians; `face_angle` is MeshMeasures::face_angle.

// One candidate continuation g of a curve at v, with its measures w.r.t. e.
struct EdgeCandidate {
  TriMesh::HalfedgeHandle leaving;  // g, leaving v.
  double face_angle = 0;            // A(g).
  double edge_angle = 0;            // B(e, g), the turning angle.
  double weighted = 0;              // w(g, e) = |cos B(e, g)| * A(g).
};

// The candidates at the to-vertex of `arriving`, in OpenMesh's circulation
// order. O(valence).
std::vector<EdgeCandidate> EdgeCandidates(const TriMesh& mesh,
                                          const std::vector<double>& face_angle,
                                          TriMesh::HalfedgeHandle arriving);

// s(g, e, r, theta): A(g) >= B(g, e), w(g, e) >= theta, and
// w(g, e) >= r * w(h, e) for every other candidate h. `g` indexes
// `candidates`.
// A turn of at most `straight_rad` is exempt from A(g) >= B(g, e)
// (UrlThresholds::straight_rad).
bool IsRThetaStrong(const std::vector<EdgeCandidate>& candidates, size_t g,
                    double ratio, double theta_rad, double straight_rad = 0);

// The result of looking for a curve's next edge at one end.
struct StrongestEdge {
  TriMesh::HalfedgeHandle leaving;  // g, leaving v.
  bool relaxed = false;             // Found only by the gap-filling step.
};

// The url-strongest edge w.r.t. e at v: the r-theta_l-strong candidate if
// there is one; else the theta_u-strong candidate with the largest face
// angle; else, by the paper's relaxed step, the
// candidate g with s(g, e, 1, theta_l) provided `far_end_ok(w)` holds for
// g's far end w (w is on a known feature or strong in angle defect); else
// none. Ties are broken by geometry (EdgeBeforeByGeometry), so the answer
// depends neither on circulation order nor on the input's numbering.
// O(valence); at a hub (HubIndex::IsHub) with `hubs` given, about O(log
// valence) after the hub's first visit, and the work done is counted in `hubs`
// either way.
std::optional<StrongestEdge> UrlStrongestEdge(
    const TriMesh& mesh, const std::vector<double>& face_angle,
    const UrlThresholds& thresholds, TriMesh::HalfedgeHandle arriving,
    absl::FunctionRef<bool(int vertex)> far_end_ok, HubIndex* hubs = nullptr);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_EDGE_STRENGTH_H_
