#ifndef RIDGELINE_CORE_CURVE_BREAKING_H_
#define RIDGELINE_CORE_CURVE_BREAKING_H_

#include <vector>

#include "core/curve_growing.h"
#include "core/tri_mesh.h"
#include "core/url_thresholds.h"
#include "core/vertex_strength.h"

namespace ridgeline {

// One piece of a grown curve between strong vertices (docs/DETECTOR.md,
// "The algorithm"). Same layout as GrownCurve: vertices.size() == edges.size()
// + 1, and a closed subcurve (a loop with no strong vertex) repeats its first
// vertex at the end.
struct Subcurve {
  std::vector<int> vertices;
  std::vector<int> edges;
  bool closed = false;
  // The end is a corner on the curves' own evidence, whatever its angle
  // defect: the grown curve turned by at least theta_u of the edge-angle
  // group there (set here; turn_corners.h keeps it only with some angle
  // defect behind it), three creases meet there as three flat sectors
  // (trihedral_corners.h), or pieces of three or more grown curves end
  // there (set by the second look at short pieces, second_look.h).
  bool corner_front = false;
  bool corner_back = false;
};

// Breaks `curve` at its vertices that are strong in it by edge angle
// (IsStrongInCurve with `edge_angle` thresholds over `neighbourhood`
// positions either side). An open curve's ends stay
// ends; a closed curve with no strong vertex stays one closed subcurve, one
// with k strong vertices becomes k open subcurves. O(length).
// With `line_angle` (MeshMeasures::face_angle; rule strength_past_lines,
// docs/DETECTOR.md, "Filtration and breaking"), the neighbourhood skips
// the curve's inner line points (core/straight_lines.h): a 1-to-4 split
// puts one of angle 0 between every two vertices, so a vertex would be
// compared with half its neighbours. O(length * valence) then.
std::vector<Subcurve> BreakAtStrongVertices(
    const TriMesh& mesh, const GrownCurve& curve,
    const UrlThresholds& edge_angle, int neighbourhood = kCurveNeighbourhood,
    const std::vector<double>* line_angle = nullptr);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CURVE_BREAKING_H_
