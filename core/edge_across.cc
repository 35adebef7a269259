#include "core/edge_across.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "core/straight_lines.h"

namespace ridgeline {
namespace edge_across {

using Vec3 = OpenMesh::Vec3d;
using HalfedgeHandle = TriMesh::HalfedgeHandle;
using VertexHandle = TriMesh::VertexHandle;

namespace {

// Is the edge of `g` within the across cone (cosine `min_cos`) of parallel
// to the unit direction `dir`?
bool NearParallel(const TriMesh& mesh, HalfedgeHandle g, const Vec3& dir,
                  double min_cos) {
  const Vec3 d = mesh.point(mesh.to_vertex_handle(g)) -
                 mesh.point(mesh.from_vertex_handle(g));
  const double len = d.norm();
  return len > 0 && std::fabs(OpenMesh::dot(d, dir)) >= min_cos * len;
}

}  // namespace

// Has `v` more than kMaxScanValence edges? Counts no further, so that
// asking at every spoke of a hub costs O(1) a spoke, not O(valence).
bool IsHub(const TriMesh& mesh, VertexHandle v) {
  int valence = 0;
  for (auto g = mesh.cvoh_begin(v); g.is_valid(); ++g) {
    if (++valence > kMaxScanValence) return true;
  }
  return false;
}

// The halfedge that arrives where the straight line of `arriving` ends:
// walking on through line points (straight_lines.h, by `face_angle`), at
// most kMaxLineSteps of them. A hub (IsHub) ends the walk unscanned, so that
// the spokes arriving at it cost O(1) each.
HalfedgeHandle LineEndArriving(const TriMesh& mesh,
                               const std::vector<double>& face_angle,
                               HalfedgeHandle arriving) {
  for (int step = 0; step < kMaxLineSteps; ++step) {
    const auto v = mesh.to_vertex_handle(arriving);
    if (IsHub(mesh, v)) break;
    const int e = mesh.edge_handle(arriving).idx();
    const std::array<int, 2> line = LineEdgesAt(mesh, face_angle, v.idx());
    if (line[0] != e && line[1] != e) break;
    const TriMesh::EdgeHandle next(line[0] == e ? line[1] : line[0]);
    const HalfedgeHandle g = mesh.halfedge_handle(next, 0);
    arriving =
        mesh.from_vertex_handle(g) == v ? g : mesh.opposite_halfedge_handle(g);
  }
  return arriving;
}

// The length of the straight line of `h` (header).
double StraightLineLength(const TriMesh& mesh,
                          const std::vector<double>& face_angle,
                          HalfedgeHandle h) {
  const HalfedgeHandle end[2] = {
      LineEndArriving(mesh, face_angle, h),
      LineEndArriving(mesh, face_angle, mesh.opposite_halfedge_handle(h))};
  return (mesh.point(mesh.to_vertex_handle(end[0])) -
          mesh.point(mesh.to_vertex_handle(end[1])))
      .norm();
}

namespace {

// Does the face of `inside` (a halfedge of e, direction `dir`) lie along e
// rather than across it: is one of its other edges e's own line going on
// past e's end, within kAlongMaxDeg of e's direction? A plane fanned from
// its boundary (a CAD export's disk, a circle's cap) puts the circle's next
// edge in the face beside each rim edge: that edge is the curve continuing,
// as sharp as e, and read as a parallel across it would make every rim edge
// its own rival.
bool AlongE(const TriMesh& mesh, HalfedgeHandle inside, const Vec3& dir) {
  const HalfedgeHandle n1 = mesh.next_halfedge_handle(inside);
  const HalfedgeHandle n2 = mesh.next_halfedge_handle(n1);
  const Vec3& a = mesh.point(mesh.from_vertex_handle(inside));
  const Vec3& b = mesh.point(mesh.to_vertex_handle(inside));
  const Vec3& c = mesh.point(mesh.to_vertex_handle(n1));
  const double min_cos = std::cos(kAlongMaxDeg * kRadPerDeg);
  const bool on_past_b = OpenMesh::dot(c - b, b - a) > 0;
  const bool on_past_a = OpenMesh::dot(c - a, a - b) > 0;
  return (on_past_b && NearParallel(mesh, n1, dir, min_cos)) ||
         (on_past_a && NearParallel(mesh, n2, dir, min_cos));
}

// The strongest near-parallel edge among the other edges of the face of
// `inside` (a halfedge of e whose face is that side) and the edges at its
// vertex opposite e. A vertex of valence above kMaxScanValence (a sliver
// fan's hub) is not scanned: every edge of its fan would scan it again, and
// AcrossBand crosses the fan by geometry instead. An opposite vertex that is
// a line point (straight_lines.h, by the true face angle `face_angle`) is no
// vertex of the geometry: the edges at the ends of its line that lie farther
// from e are scanned too, so that the same face split 1-to-4 (its far vertex
// now the midpoint of a bent edge) shows what the whole face showed; the
// width is then that of the vertex where the neighbour was found. With
// `along_faces`, a face along e (AlongE) shows no neighbour, only its width.
Neighbour AcrossFace(const TriMesh& mesh, const std::vector<double>& angle,
                     const std::vector<double>& face_angle,
                     HalfedgeHandle inside, const Vec3& dir, double min_cos,
                     bool along_faces) {
  const Vec3& start = mesh.point(mesh.from_vertex_handle(inside));
  auto distance = [&](VertexHandle v) {
    return OpenMesh::cross(mesh.point(v) - start, dir).norm();
  };
  Neighbour best;
  double best_width = 0;
  // The angle first: it is one load, the cone test a square root, and an
  // edge no stronger than the best so far is passed over either way.
  auto consider = [&](HalfedgeHandle g, double width) {
    const int ge = mesh.edge_handle(g).idx();
    if (best.edge >= 0 && !(angle[ge] > best.angle)) return;
    if (!NearParallel(mesh, g, dir, min_cos)) return;
    best = {ge, angle[ge], 0};
    best_width = width;
  };
  const HalfedgeHandle n1 = mesh.next_halfedge_handle(inside);
  const HalfedgeHandle n2 = mesh.next_halfedge_handle(n1);
  const VertexHandle opposite_vertex = mesh.to_vertex_handle(n1);
  const double width = distance(opposite_vertex);
  if (along_faces && AlongE(mesh, inside, dir)) {
    best.width = width;
    return best;
  }
  consider(n1, width);
  consider(n2, width);
  // `v` is no hub (IsHub).
  auto scan = [&](VertexHandle v, double w) {
    for (auto g : mesh.voh_range(v)) {
      if (g == n2 || mesh.opposite_halfedge_handle(g) == n1) continue;
      consider(g, w);
    }
  };
  if (IsHub(mesh, opposite_vertex)) {
    best.width = width;
    return best;
  }
  scan(opposite_vertex, width);
  for (int line_edge : LineEdgesAt(mesh, face_angle, opposite_vertex.idx())) {
    if (line_edge < 0) break;
    HalfedgeHandle out =
        mesh.halfedge_handle(TriMesh::EdgeHandle(line_edge), 0);
    if (mesh.from_vertex_handle(out) != opposite_vertex) {
      out = mesh.opposite_halfedge_handle(out);
    }
    const VertexHandle end =
        mesh.to_vertex_handle(LineEndArriving(mesh, face_angle, out));
    const double end_width = distance(end);
    // An end of the line may be a hub.
    if (end_width > width && !IsHub(mesh, end)) scan(end, end_width);
  }
  best.width = best.edge >= 0 ? best_width : width;
  return best;
}

// What the walk across a band crosses (Across): every edge flatter than
// `flat`, and an edge that is not near-parallel to e (one across the walk's
// path) when it bends less than `transverse`.
struct BandLimits {
  double flat = 0;
  double transverse = 0;
};

// Walks the section of the surface by the plane through e's midpoint normal
// to e, from e into the face of `inside` and on across every edge it
// crosses that `limits` let it cross, to the first edge that bends: the
// neighbour, when it is near-parallel to e. A vertex on the plane itself
// counts as beyond it, so the walk is defined however the faces are cut.
// At most kMaxBandFaces faces. A walk that goes round a small closed
// section and comes back to e finds e itself, and its band is as wide as
// the walk went, not 0: at width 0 any steep edge passed smooth-turning's
// strip test (its line at least as long as its band is wide), and the
// snail cam's 56-degree drop-face mitre (tests/data/cad_holdout6), whose
// section crosses only weaker creases, was flattened as a run's middle.
Neighbour AcrossBand(const TriMesh& mesh, const std::vector<double>& angle,
                     HalfedgeHandle inside, const Vec3& dir, double min_cos,
                     const BandLimits& limits) {
  const Vec3& start = mesh.point(mesh.from_vertex_handle(inside));
  const Vec3 mid = 0.5 * (start + mesh.point(mesh.to_vertex_handle(inside)));
  auto offset = [&](VertexHandle v) {
    return OpenMesh::dot(mesh.point(v) - mid, dir);
  };
  Neighbour reached;
  double farthest = 0;
  HalfedgeHandle h = inside;
  for (int step = 0; step < kMaxBandFaces; ++step) {
    const HalfedgeHandle n1 = mesh.next_halfedge_handle(h);
    const bool first_beyond = offset(mesh.from_vertex_handle(h)) >= 0;
    const bool opposite_beyond = offset(mesh.to_vertex_handle(n1)) >= 0;
    const HalfedgeHandle exit =
        opposite_beyond == first_beyond ? n1 : mesh.next_halfedge_handle(n1);
    // Round a closed section back to e: e is its own neighbour, as far
    // away as the walk went round, not at width 0.
    if (mesh.edge_handle(exit) == mesh.edge_handle(inside)) {
      const int e = mesh.edge_handle(inside).idx();
      return Neighbour{e, angle[e], farthest};
    }
    const VertexHandle p = mesh.from_vertex_handle(exit);
    const VertexHandle q = mesh.to_vertex_handle(exit);
    const double sp = offset(p), sq = offset(q);  // Opposite signs.
    const Vec3 crossing =
        mesh.point(p) + (sp / (sp - sq)) * (mesh.point(q) - mesh.point(p));
    reached.width = OpenMesh::cross(crossing - start, dir).norm();
    farthest = std::max(farthest, reached.width);
    const HalfedgeHandle beyond = mesh.opposite_halfedge_handle(exit);
    if (!mesh.face_handle(beyond).is_valid()) return reached;
    const int g = mesh.edge_handle(exit).idx();
    if (angle[g] >= limits.flat) {
      if (NearParallel(mesh, exit, dir, min_cos)) {
        return Neighbour{g, angle[g], reached.width};
      }
      if (angle[g] >= limits.transverse) return reached;
    }
    h = beyond;
  }
  return reached;
}

// How far the band across e (face angle a) reaches (header). On clean
// ground the walk crosses what cannot speak for the side: an edge below
// kFlatBandFraction of a (at the default ratio r = 4 it cannot spoil e's
// contrast, and it is never similar to e, within kSimilarRatio), and an
// edge across the walk's path weaker than e (the diagonal of a slightly
// twisted quad, a fan's sliver edge). Split 1-to-4, such an edge is met
// halfway to the next facet line, where the one-face search of the unsplit
// mesh saw past it; stopping there made coarse fillets' and hole walls'
// facet lines crisp (casting.off added 57% of its feature edges). On noisy
// ground nothing is flat: the walk stops at the first edge of
// kFlatBandMaxDeg, as a walk past noise below a / 4 would meet rivals ever
// farther away as the noise grows.
BandLimits BandLimitsFor(double a, bool noisy) {
  if (noisy) {
    return {std::min(kFlatBandFraction * a, kFlatBandMaxDeg * kRadPerDeg), 0};
  }
  return {kFlatBandFraction * a, a};
}

}  // namespace

// The side of e on the face of `inside` (header): the stronger of what the
// face shows and what lies beyond the flat band across it.
Neighbour Across(const TriMesh& mesh, const std::vector<double>& angle,
                 const std::vector<double>& face_angle, HalfedgeHandle inside,
                 const Vec3& dir, double min_cos, double a, bool noisy,
                 bool along_faces) {
  const Neighbour face =
      AcrossFace(mesh, angle, face_angle, inside, dir, min_cos, along_faces);
  const BandLimits limits = BandLimitsFor(a, noisy);
  const Neighbour band = AcrossBand(mesh, angle, inside, dir, min_cos, limits);
  if (band.edge >= 0 && (face.edge < 0 || band.angle > face.angle)) {
    return band;
  }
  if (face.edge >= 0 && face.angle >= limits.flat) {
    return Neighbour{face.edge, face.angle, std::max(face.width, band.width)};
  }
  return Neighbour{-1, 0, std::max(face.width, band.width)};
}

double LineDistance(const TriMesh& mesh, int e, int g) {
  const auto he = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  const auto hg = mesh.halfedge_handle(TriMesh::EdgeHandle(g), 0);
  const Vec3& p = mesh.point(mesh.from_vertex_handle(he));
  const Vec3 dir = mesh.point(mesh.to_vertex_handle(he)) - p;
  const Vec3 mid = 0.5 * (mesh.point(mesh.from_vertex_handle(hg)) +
                          mesh.point(mesh.to_vertex_handle(hg)));
  const double len = dir.norm();
  return len > 0 ? OpenMesh::cross(mid - p, dir).norm() / len : 0;
}

}  // namespace edge_across

// Declared in edge_contrast.h, whose rule it serves; it lives beside the
// line walk it is made of.
bool SharesVertex(const TriMesh& mesh, const std::vector<double>& face_angle,
                  int e, int other) {
  const auto a = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  const auto b = mesh.halfedge_handle(TriMesh::EdgeHandle(other), 0);
  for (auto ha : {a, mesh.opposite_halfedge_handle(a)}) {
    const auto u = mesh.to_vertex_handle(
        edge_across::LineEndArriving(mesh, face_angle, ha));
    for (auto hb : {b, mesh.opposite_halfedge_handle(b)}) {
      if (u == mesh.to_vertex_handle(
                   edge_across::LineEndArriving(mesh, face_angle, hb))) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace ridgeline
