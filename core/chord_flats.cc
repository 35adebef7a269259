#include "core/chord_flats.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/edge_across.h"
#include "core/edge_contrast.h"

namespace ridgeline {
namespace {

using edge_across::Across;
using edge_across::Neighbour;
using Vec3 = OpenMesh::Vec3d;
using HalfedgeHandle = TriMesh::HalfedgeHandle;

// The edges of one mesh as chord flats read them (header).
class FlatJudge {
 public:
  FlatJudge(const TriMesh& mesh, const MeshMeasures& m,
            const std::vector<double>& angle, double upper_rad, bool holed)
      : mesh_(mesh),
        m_(m),
        angle_(angle),
        holed_upper_rad_(holed ? upper_rad : HUGE_VAL),
        across_cos_(std::cos(kAcrossMaxDeg * kRadPerDeg)),
        parallel_cos_(std::cos(kChordFlatParallelDeg * kRadPerDeg)),
        tilt_sin_(std::sin(kChordFlatTiltDeg * kRadPerDeg)) {}

  // Is edge e (both faces valid, positive length) a line of a chord flat?
  bool OnFlat(int e) const {
    const double a = angle_[e];
    const HalfedgeHandle h[2] = {
        mesh_.halfedge_handle(TriMesh::EdgeHandle(e), 0),
        mesh_.halfedge_handle(TriMesh::EdgeHandle(e), 1)};
    const Vec3 dir = Direction(e);
    const int convex = EdgeConvexity(mesh_, m_, e);
    if (convex == 0) return false;
    for (int k = 0; k < 2; ++k) {
      // The flat's other line, across one plane.
      const Neighbour other = Walk(h[k], dir, a);
      if (Holed(other)) {
        if (Outfolds(e, h[1 - k], dir, convex, other.width)) return true;
        continue;
      }
      if (!OtherLine(e, convex, other.edge) || !(other.width > 0)) continue;
      const double b = angle_[other.edge];
      if (a * kSimilarRatio < b || b * kSimilarRatio < a) continue;
      // Each line outfolds its own cylinder side's facets.
      if (!Outfolds(e, h[1 - k], dir, convex, other.width)) continue;
      const HalfedgeHandle away = Away(other.edge, e);
      if (!away.is_valid()) continue;
      if (Outfolds(other.edge, away, Direction(other.edge), convex,
                   other.width)) {
        return true;
      }
    }
    return false;
  }

 private:
  Vec3 Direction(int e) const {
    return mesh_.calc_edge_vector(TriMesh::EdgeHandle(e)).normalized();
  }

  // The walk across the side of `inside` (a halfedge of an edge of face
  // angle a) to the first edge that bends by kFlatBandMaxDeg: as on noisy
  // ground, so that nothing bending is crossed as flat.
  Neighbour Walk(HalfedgeHandle inside, const Vec3& dir, double a) const {
    return Across(mesh_, angle_, m_.face_angle, inside, dir, across_cos_, a,
                  true, true);
  }

  // With holed_flats: does the walk across the flat meet a sharp edge (of
  // theta_u or more: a hole or pocket cut into the flat, header) before
  // its other line?
  bool Holed(const Neighbour& other) const {
    return other.edge >= 0 && other.width > 0 &&
           angle_[other.edge] >= holed_upper_rad_;
  }

  // Is g an edge other than e, bending as `convex`, parallel to e within
  // kChordFlatParallelDeg (the flat's other line)?
  bool OtherLine(int e, int convex, int g) const {
    return g >= 0 && g != e &&
           std::fabs(OpenMesh::dot(Direction(e), Direction(g))) >=
               parallel_cos_ &&
           EdgeConvexity(mesh_, m_, g) == convex;
  }

  // Is g an edge other than e, bending as `convex`, both of whose faces
  // lie within kChordFlatTiltDeg of parallel to e (a facet line of a
  // cylinder whose axis e is parallel to, however its facets are cut)?
  bool FacetLine(int e, int convex, int g) const {
    if (g < 0 || g == e || EdgeConvexity(mesh_, m_, g) != convex) {
      return false;
    }
    const Vec3 dir = Direction(e);
    for (int i = 0; i < 2; ++i) {
      const auto f =
          mesh_.face_handle(mesh_.halfedge_handle(TriMesh::EdgeHandle(g), i));
      if (!f.is_valid() ||
          std::fabs(OpenMesh::dot(m_.face_normal[f.idx()], dir)) > tilt_sin_) {
        return false;
      }
    }
    return true;
  }

  // The halfedge of g whose face lies away from edge e: its far vertex the
  // farther from e's line. Invalid at a boundary.
  HalfedgeHandle Away(int g, int e) const {
    const auto he = mesh_.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    const Vec3& p = mesh_.point(mesh_.from_vertex_handle(he));
    const Vec3 dir = Direction(e);
    HalfedgeHandle best;
    double best_distance = -1;
    for (int i = 0; i < 2; ++i) {
      const auto hg = mesh_.halfedge_handle(TriMesh::EdgeHandle(g), i);
      if (!mesh_.face_handle(hg).is_valid()) return HalfedgeHandle();
      const Vec3& far =
          mesh_.point(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(hg)));
      const double d = OpenMesh::cross(far - p, dir).norm();
      if (d > best_distance) best_distance = d, best = hg;
    }
    return best;
  }

  // Beyond line e on the side of `inside`, away from a flat `flat_width`
  // wide: are the first two lines a cylinder's facet lines parallel to e,
  // bending as e does (`convex`), alike, the first folding
  // kChordFlatFoldRatio times less than e over a band kChordFlatFoldRatio
  // times narrower than the flat?
  bool Outfolds(int e, HalfedgeHandle inside, const Vec3& dir, int convex,
                double flat_width) const {
    const double a = angle_[e];
    const Neighbour first = Walk(inside, dir, a);
    if (!FacetLine(e, convex, first.edge)) return false;
    const double b = angle_[first.edge];
    if (a < kChordFlatFoldRatio * b ||
        flat_width < kChordFlatFoldRatio * first.width) {
      return false;
    }
    const HalfedgeHandle away = Away(first.edge, e);
    if (!away.is_valid()) return false;
    const Neighbour second = Walk(away, Direction(first.edge), b);
    if (!FacetLine(e, convex, second.edge) || second.edge == first.edge) {
      return false;
    }
    const double c = angle_[second.edge];
    return c * kSimilarRatio >= b && b * kSimilarRatio >= c;
  }

  const TriMesh& mesh_;
  const MeshMeasures& m_;
  const std::vector<double>& angle_;
  const double holed_upper_rad_;  // HUGE_VAL without holed_flats.
  const double across_cos_;
  const double parallel_cos_;
  const double tilt_sin_;
};

}  // namespace

std::vector<int> ChordFlatEdges(const TriMesh& mesh, const MeshMeasures& m,
                                const std::vector<double>& angle,
                                double upper_rad,
                                const std::vector<uint8_t>* noisy_edge,
                                const std::vector<int>& crisp, bool holed,
                                const std::vector<int>* among) {
  const FlatJudge judge(mesh, m, angle, upper_rad, holed);
  std::vector<int> out;
  const double floor = kCrispMinDeg * kRadPerDeg;
  auto ask = [&](int e) {
    if (!(angle[e] >= floor && angle[e] < upper_rad)) return;
    if (noisy_edge != nullptr && (*noisy_edge)[e]) return;
    if (std::binary_search(crisp.begin(), crisp.end(), e)) return;
    const TriMesh::EdgeHandle eh(e);
    if (mesh.is_boundary(eh) || !(mesh.calc_edge_length(eh) > 0)) return;
    if (judge.OnFlat(e)) out.push_back(e);
  };
  if (among != nullptr) {
    for (int e : *among) ask(e);
    return out;
  }
  const int n_edges = static_cast<int>(mesh.n_edges());
  for (int e = 0; e < n_edges; ++e) ask(e);
  return out;
}

}  // namespace ridgeline
