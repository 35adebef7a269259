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
  // With `foot`, the flank found beyond n is also stored there.
  Flank Partner(double a, int bend, const edge_across::Neighbour& n,
                edge_across::Neighbour* foot = nullptr) const {
    if (!Alike(a, bend, n) || n.angle < kCrispMinDeg * kRadPerDeg) {
      return kExplains;
    }
    edge_across::Neighbour side[2];
    if (!Sides(n.edge, n.angle, side)) return kExplains;
    for (int j = 0; j < 2; ++j) {
      if (!Alike(a, bend, side[j])) continue;
      const Flank flank = FlankOf(n.edge, bend, side[1 - j]);
      if (foot != nullptr) *foot = side[1 - j];
      if (flank != kExplains) return flank;
    }
    return kExplains;
  }

  // Bead bands: is the line `foot` (a flank bending back from a band's
  // line) quiet beyond: is its side away from the band (the side whose
  // neighbour bends back from it, as the band's line does) flat as far as
  // it was seen, or a flat up to a crease? Then the foot is where the band
  // leaves a face of the part, not one fold of a wavy surface, whose next
  // line beyond bends like the foot again.
  bool QuietFoot(const edge_across::Neighbour& foot) const {
    edge_across::Neighbour side[2];
    const int bend = Bend(foot.edge);
    if (bend == 0 || !Sides(foot.edge, foot.angle, side)) return false;
    for (int j = 0; j < 2; ++j) {
      if (FlankOf(foot.edge, bend, side[j]) != kGoesBack) continue;
      const edge_across::Neighbour& beyond = side[1 - j];
      return beyond.edge < 0 ||
             FlankOf(foot.edge, bend, beyond) == kFlatToCrease;
    }
    return false;
  }

 private:
  // The across neighbours of edge e (face angle a) on both sides
  // (edge_across.h, by the true face angles, faces along the edge read as
  // along_faces does); false for a boundary or degenerate edge.
  bool Sides(int e, double a, edge_across::Neighbour (&side)[2]) const {
    const auto h0 = mesh_.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    const auto h1 = mesh_.opposite_halfedge_handle(h0);
    if (!mesh_.face_handle(h0).is_valid() ||
        !mesh_.face_handle(h1).is_valid()) {
      return false;
    }
    const double len = mesh_.calc_edge_length(h0);
    if (!(len > 0)) return false;
    const OpenMesh::Vec3d dir = (mesh_.point(mesh_.to_vertex_handle(h0)) -
                                 mesh_.point(mesh_.from_vertex_handle(h0))) /
                                len;
    const double min_cos = std::cos(kAcrossMaxDeg * kRadPerDeg);
    side[0] = edge_across::Across(mesh_, m_.face_angle, m_.face_angle, h0, dir,
                                  min_cos, a, false, true);
    side[1] = edge_across::Across(mesh_, m_.face_angle, m_.face_angle, h1, dir,
                                  min_cos, a, false, true);
    return true;
  }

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
                   int e, double a, const edge_across::Neighbour (&side)[2],
                   bool beads) {
  const BandJudge judge(mesh, m, convexity, upper_rad);
  const int bend = judge.Bend(e);
  if (bend == 0) return false;
  for (int k = 0; k < 2; ++k) {
    const Flank near = judge.FlankOf(e, bend, side[k]);
    if (near == kExplains) continue;
    edge_across::Neighbour foot;
    const Flank far = judge.Partner(a, bend, side[1 - k], &foot);
    if (far == kExplains) continue;
    // Bead bands: both flanks go back, each to quiet ground (QuietFoot).
    if (beads && near == kGoesBack && far == kGoesBack &&
        judge.QuietFoot(side[k]) && judge.QuietFoot(foot)) {
      return true;
    }
    // One flank a face of the part (a flat up to a crease), the other a
    // surface turning back: both alike, a wavy surface's facets (crank.off's
    // ring of 0.0006-wide bands) or one face cut into three facets between
    // two creases (a gear's flank) pass as well.
    if (near != far) return true;
  }
  return false;
}

}  // namespace ridgeline
