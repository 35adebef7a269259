#ifndef RIDGELINE_CORE_VERTEX_STRENGTH_H_
#define RIDGELINE_CORE_VERTEX_STRENGTH_H_

#include <cstdint>
#include <vector>

#include "core/tri_mesh.h"
#include "core/url_thresholds.h"

namespace ridgeline {

// Strongness of vertices (docs/DETECTOR.md, "Definitions"; the
// paper's "Strong Vertices"), in two independent senses.

// Strong in angle defect: |d(v)| >= theta_u, or |d(v)| >= theta_l and
// |d(v)| >= r * |d(u)| for every vertex u of v's one-ring. `defect` is
// MeshMeasures::angle_defect. Answers are memoised per vertex, so asking
// about the same vertex again is O(1); the first answer costs O(valence).
// Not thread-safe.
//
// With `line_angle` (MeshMeasures::face_angle; rule strength_past_lines,
// docs/DETECTOR.md, "Filtration and breaking"), a neighbour that is a line
// point (core/straight_lines.h) along the edge from v is read past: v is
// also compared with the vertex that ends the line. A 1-to-4 split puts a
// line point of zero defect in the middle of every edge, so without this
// every split vertex of defect theta_l or more reads strong against its
// midpoints; looking past them it meets the same neighbours as unsplit.
class AngleDefectStrength {
 public:
  AngleDefectStrength(const TriMesh& mesh, const std::vector<double>& defect,
                      const UrlThresholds& thresholds,
                      const std::vector<double>* line_angle = nullptr);

  bool IsStrong(int vertex);

 private:
  bool Compute(int vertex) const;
  double PastLine(TriMesh::HalfedgeHandle h) const;

  const TriMesh& mesh_;
  const std::vector<double>& defect_;
  UrlThresholds thresholds_;
  const std::vector<double>* line_angle_;
  std::vector<int8_t> memo_;  // -1 unknown, else 0 / 1.
};

// Edge angles along a chain of vertex ids: the turning angle at each vertex
// between its two chain edges, in radians; pi at the two ends of an open
// chain. A closed chain lists each vertex once (its closing
// edge is back() -> front()) and has no ends. O(length).
std::vector<double> ChainEdgeAngles(const TriMesh& mesh,
                                    const std::vector<int>& vertices,
                                    bool closed);

// Strong in the curve at position i of `edge_angles` (from ChainEdgeAngles):
// its edge angle >= theta_u, or >= theta_l and >= r times the edge angle at
// each neighbouring position: the paper's "and" between the two read as
// "or", as for edges. Neighbours wrap around on a closed chain;
// an open chain's ends (pi) are always strong.
//
// Departure from the paper (docs/DETECTOR.md, "Filtration and
// breaking"): "neighbouring" is the two positions on each
// side (kCurveNeighbourhood), not one. Noise of a few percent of the edge
// length makes a smooth circle's turning angles alternate (15 +- 6 degrees
// on 24 segments), and against its two nearest neighbours alone a vertex
// passes r = 2 by chance; a real corner stands out over a wider window.
// The paper's neighbourhood is 1.
inline constexpr int kCurveNeighbourhood = 2;
bool IsStrongInCurve(const std::vector<double>& edge_angles, size_t i,
                     bool closed, const UrlThresholds& thresholds,
                     int neighbourhood = kCurveNeighbourhood);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_VERTEX_STRENGTH_H_
