#include "core/chamfer_bands.h"

#include <cmath>

#include "core/angles.h"
#include "core/edge_contrast.h"

namespace ridgeline {
namespace {

// How a flank explains none of a line's turning.
enum Flank { kExplains = 0, kFlatToCrease = 1, kGoesBack = 2 };

class BandJudge {
 public:
  BandJudge(const TriMesh& mesh, const MeshMeasures& m,
            const std::vector<int8_t>* convexity, double upper_rad)
      : mesh_(mesh), m_(m), convexity_(convexity), upper_rad_(upper_rad) {}

  int Bend(int e) const {
    return convexity_ != nullptr ? (*convexity_)[e]
                                 : EdgeConvexity(mesh_, m_, e);
  }

  // How neighbour `n` of edge x (convexity `bend`) explains none of x's
  // turning: a theta_u-strong crease apart from x whose straight line is
  // at least kChamferFlankLength of x's (a flat up to another feature that
  // runs beside x, not a hole's rim cut into a facet beside it), or a bend
  // the other way.
  Flank FlankOf(int x, int bend, const edge_across::Neighbour& n) const {
    if (n.edge < 0) return kExplains;
    if (n.angle >= upper_rad_) {
      return !SharesVertex(mesh_, m_.face_angle, x, n.edge) &&
                     LineLength(n.edge) >= kChamferFlankLength * LineLength(x)
                 ? kFlatToCrease
                 : kExplains;
    }
    const int other = Bend(n.edge);
    return other != 0 && other != bend ? kGoesBack : kExplains;
  }

  // Does `n` bend as an edge of face angle `a` and convexity `bend` does,
  // within kSimilarRatio, under theta_u?
  bool Alike(double a, int bend, const edge_across::Neighbour& n) const {
    return n.edge >= 0 && n.angle < upper_rad_ &&
           WithinFactor(n.angle, a, kSimilarRatio) && Bend(n.edge) == bend;
  }

  // How the far side of `n` (across an edge of face angle `a` and
  // convexity `bend` on one side, alike, a crisp contender itself: both
  // lines of a band are creases) explains none of n's turning, the other
  // side of n holding a like neighbour (the line it was seen from);
  // kExplains when n is no such partner.
  Flank Partner(double a, int bend, const edge_across::Neighbour& n) const {
    if (!Alike(a, bend, n) || n.angle < kCrispMinDeg * kRadPerDeg) {
      return kExplains;
    }
    const auto h0 = mesh_.halfedge_handle(TriMesh::EdgeHandle(n.edge), 0);
    const auto h1 = mesh_.opposite_halfedge_handle(h0);
    if (!mesh_.face_handle(h0).is_valid() ||
        !mesh_.face_handle(h1).is_valid()) {
      return kExplains;
    }
    const double len = mesh_.calc_edge_length(h0);
    if (!(len > 0)) return kExplains;
    const OpenMesh::Vec3d dir = (mesh_.point(mesh_.to_vertex_handle(h0)) -
                                 mesh_.point(mesh_.from_vertex_handle(h0))) /
                                len;
    const double min_cos = std::cos(kAcrossMaxDeg * kRadPerDeg);
    const edge_across::Neighbour side[2] = {
        edge_across::Across(mesh_, m_.face_angle, m_.face_angle, h0, dir,
                            min_cos, n.angle, false, true),
        edge_across::Across(mesh_, m_.face_angle, m_.face_angle, h1, dir,
                            min_cos, n.angle, false, true)};
    for (int j = 0; j < 2; ++j) {
      if (!Alike(a, bend, side[j])) continue;
      const Flank flank = FlankOf(n.edge, bend, side[1 - j]);
      if (flank != kExplains) return flank;
    }
    return kExplains;
  }

 private:
  // The length of e's straight line through line points.
  double LineLength(int e) const {
    return edge_across::StraightLineLength(
        mesh_, m_.face_angle, mesh_.halfedge_handle(TriMesh::EdgeHandle(e), 0));
  }

  const TriMesh& mesh_;
  const MeshMeasures& m_;
  const std::vector<int8_t>* convexity_;
  const double upper_rad_;
};

}  // namespace

bool OnChamferBand(const TriMesh& mesh, const MeshMeasures& m,
                   const std::vector<int8_t>* convexity, double upper_rad,
                   int e, double a, const edge_across::Neighbour (&side)[2]) {
  const BandJudge judge(mesh, m, convexity, upper_rad);
  const int bend = judge.Bend(e);
  if (bend == 0) return false;
  for (int k = 0; k < 2; ++k) {
    const Flank near = judge.FlankOf(e, bend, side[k]);
    if (near == kExplains) continue;
    const Flank far = judge.Partner(a, bend, side[1 - k]);
    if (far == kExplains) continue;
    // One flank a face of the part (a flat up to a crease), the other a
    // surface turning back: both alike, a wavy surface's facets (crank.off's
    // ring of 0.0006-wide bands) or one face cut into three facets between
    // two creases (a gear's flank) pass as well.
    if (near != far) return true;
  }
  return false;
}

}  // namespace ridgeline
