#include "core/uniform_circles.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/edge_across.h"
#include "core/edge_contrast.h"
#include "core/least_turn.h"

namespace ridgeline {
namespace {

using HalfedgeHandle = TriMesh::HalfedgeHandle;

// The uniform rule's walk (CircleWalk's Rule): each step on to a candidate
// folding within kCircleFoldRatio of the first edge's face angle, with its
// convexity, turning least and by at most kCircleMaxTurnDeg.
struct UniformRule {
  const TriMesh& mesh;
  const MeshMeasures& measures;
  const std::vector<double>& face_angle;
  const std::vector<uint8_t>& skip;
  double max_rad;
  bool next_rings;  // With the next-facet-ring guard (NextFacetRing).
  int min_edges;
  double angle;  // The first edge's face angle and convexity.
  int convexity;

  bool Candidate(int e) const {
    const double a = face_angle[e];
    return a >= kCircleMinDeg * kRadPerDeg && a < max_rad &&
           (skip.empty() || skip[e] != kCircleNoCrease) &&
           !mesh.is_boundary(TriMesh::EdgeHandle(e));
  }
  // A walk starts on clean ground.
  bool Start(int e) const { return Candidate(e) && (skip.empty() || !skip[e]); }
  void Begin(HalfedgeHandle h0) {
    const int e0 = mesh.edge_handle(h0).idx();
    angle = face_angle[e0];
    convexity = EdgeConvexity(mesh, measures, e0);
  }
  HalfedgeHandle Next(HalfedgeHandle h) const {
    return LeastTurningNext(
        mesh, h, kCircleMaxTurnDeg * kRadPerDeg, [&](int g) {
          const double b = face_angle[g];
          return Candidate(g) && b <= angle * kCircleFoldRatio &&
                 angle <= b * kCircleFoldRatio &&
                 EdgeConvexity(mesh, measures, g) == convexity;
        });
  }
  bool Keep(const std::vector<HalfedgeHandle>& loop) const;
};

int NoisyChords(const TriMesh& mesh, const std::vector<uint8_t>& skip,
                const std::vector<HalfedgeHandle>& loop) {
  int noisy = 0;
  for (HalfedgeHandle h : loop) {
    noisy += !skip.empty() && skip[mesh.edge_handle(h).idx()] == kCircleNoisy;
  }
  return noisy;
}

// Is the closed loop a circle: one plane, one radius, turning one way?
bool IsCircle(const TriMesh& mesh, const std::vector<HalfedgeHandle>& loop) {
  const int n = static_cast<int>(loop.size());
  if (n < kCircleMinEdges) return false;
  OpenMesh::Vec3d c(0, 0, 0), normal(0, 0, 0);
  for (HalfedgeHandle h : loop) c += mesh.point(mesh.from_vertex_handle(h));
  c /= n;
  for (HalfedgeHandle h : loop) {  // Newell's normal.
    normal += OpenMesh::cross(mesh.point(mesh.from_vertex_handle(h)) - c,
                              mesh.point(mesh.to_vertex_handle(h)) - c);
  }
  const double len = normal.norm();
  if (!(len > 0)) return false;
  normal /= len;
  double radius = 0;
  for (HalfedgeHandle h : loop) {
    radius += (mesh.point(mesh.from_vertex_handle(h)) - c).norm();
  }
  radius /= n;
  for (int i = 0; i < n; ++i) {
    const auto p = mesh.point(mesh.from_vertex_handle(loop[i]));
    const auto q = mesh.point(mesh.to_vertex_handle(loop[i]));
    const auto r = mesh.point(mesh.to_vertex_handle(loop[(i + 1) % n]));
    if (std::abs(OpenMesh::dot(p - c, normal)) > kCirclePlaneShare * radius ||
        std::abs((p - c).norm() - radius) > kCircleRadiusShare * radius ||
        OpenMesh::dot(OpenMesh::cross(q - p, r - q), normal) <= 0) {
      return false;
    }
  }
  return true;
}

// Next facet rings (DetectOptions::Rules::next_facet_rings): is `g`, a
// like neighbour across the circle's chord `e`, the next facet ring of a
// round the circle is a ring of? It is when the detector reads it as no
// crease (`skip`: noisy or smooth-turning), it bends the same way as `e`,
// and one strip of facets joins it to the circle (a face of `g` has its
// third vertex on the circle, `ring`: the circle's vertices, ascending,
// and neither of its own: a fanned disk's far chord is the circle itself).
// A sphere or torus cut into strips from a crease (a button head's dome
// from its rim) has its first ring there, folding like it, and nothing
// beside the ring folds more; a crease's like neighbour is another crease
// (a chamfer's other rim), bends the other way (an emboss wall's foot) or
// lies across a face, not one strip away.
bool NextFacetRing(const TriMesh& mesh, const MeshMeasures& measures,
                   const std::vector<uint8_t>& skip,
                   const std::vector<int>& ring, int e, int g) {
  auto on_ring = [&](TriMesh::VertexHandle v) {
    return std::binary_search(ring.begin(), ring.end(), v.idx());
  };
  const HalfedgeHandle g0 = mesh.halfedge_handle(TriMesh::EdgeHandle(g), 0);
  if (skip.empty() || !skip[g] || on_ring(mesh.from_vertex_handle(g0)) ||
      on_ring(mesh.to_vertex_handle(g0)) ||
      EdgeConvexity(mesh, measures, g) != EdgeConvexity(mesh, measures, e)) {
    return false;
  }
  for (int side : {0, 1}) {
    const HalfedgeHandle h = mesh.halfedge_handle(TriMesh::EdgeHandle(g), side);
    if (mesh.is_boundary(h)) continue;
    if (on_ring(mesh.to_vertex_handle(mesh.next_halfedge_handle(h))))
      return true;
  }
  return false;
}

// Does no edge across e, on either side, fold more than kCircleAcrossRatio
// (and at most kCircleFacetMaxRatio) times e, as the next facet ring of a
// fillet beside its tangent ring does? `ring`: the circle's vertices,
// ascending, for the next-facet-ring guard (empty: not asked).
bool StandsOut(const TriMesh& mesh, const MeshMeasures& measures,
               const std::vector<double>& face_angle,
               const std::vector<uint8_t>& skip, double max_rad,
               const std::vector<int>& ring, HalfedgeHandle h) {
  const int e = mesh.edge_handle(h).idx();
  const double a = face_angle[e];
  auto dir = mesh.point(mesh.to_vertex_handle(h)) -
             mesh.point(mesh.from_vertex_handle(h));
  const double length = dir.norm();
  dir.normalize();
  const double min_cos = std::cos(kAcrossMaxDeg * kRadPerDeg);
  int bent_sides = 0;
  for (HalfedgeHandle side : {h, mesh.opposite_halfedge_handle(h)}) {
    const edge_across::Neighbour n = edge_across::Across(
        mesh, face_angle, face_angle, side, dir, min_cos, a, false, true);
    if (n.edge < 0) continue;
    if (n.angle > kCircleAcrossRatio * a &&
        n.angle <= kCircleFacetMaxRatio * a && !skip.empty() && skip[n.edge]) {
      return false;
    }
    // A like ring one narrow strip across: a round cut into two chords;
    // or a round's next facet ring, however wide its strip.
    if (n.angle * kCircleFoldRatio >= a && a * kCircleFoldRatio >= n.angle &&
        (n.width < length ||
         (!ring.empty() &&
          NextFacetRing(mesh, measures, skip, ring, e, n.edge)))) {
      return false;
    }
    // A shallower fold one narrow strip across on both sides: the middle
    // chord of a round, its tangent rings folding half as much.
    if (n.angle >= kCircleRoundShare * a && n.angle < max_rad &&
        n.width < length && ++bent_sides == 2) {
      return false;
    }
  }
  return true;
}

// A closed loop is a circle: few noisy chords, one plane, one radius,
// turning one way, and most chords standing out from their neighbours.
bool UniformRule::Keep(const std::vector<HalfedgeHandle>& loop) const {
  if (NoisyChords(mesh, skip, loop) > kCircleNoisyShare * loop.size() ||
      !IsCircle(mesh, loop)) {
    return false;
  }
  std::vector<int> ring;
  if (next_rings) {
    for (HalfedgeHandle h : loop)
      ring.push_back(mesh.from_vertex_handle(h).idx());
    std::sort(ring.begin(), ring.end());
  }
  int standing = 0;
  for (HalfedgeHandle h : loop)
    standing += StandsOut(mesh, measures, face_angle, skip, max_rad, ring, h);
  return standing >= kCircleStandShare * loop.size();
}

}  // namespace

std::vector<std::vector<int>> UniformCircles(
    const TriMesh& mesh, const MeshMeasures& measures,
    const std::vector<double>& face_angle, const std::vector<uint8_t>& skip,
    double max_rad, bool next_rings, const std::vector<int>* starts) {
  // Short loops are walked (their edges walked), then fail IsCircle.
  UniformRule rule{mesh,       measures, face_angle, skip, max_rad,
                   next_rings, 0,        0,          0};
  return WalkCircles(mesh, rule, starts);
}

std::vector<int> UniformCircleEdges(const TriMesh& mesh,
                                    const MeshMeasures& measures,
                                    const std::vector<double>& face_angle,
                                    const std::vector<uint8_t>& skip,
                                    double max_rad, bool next_rings) {
  return CircleEdges(mesh, UniformCircles(mesh, measures, face_angle, skip,
                                          max_rad, next_rings));
}

std::vector<int> CircleEdges(const TriMesh& mesh,
                             const std::vector<std::vector<int>>& loops) {
  std::vector<int> out;
  for (const std::vector<int>& loop : loops) {
    for (int h : loop) out.push_back(mesh.edge_handle(HalfedgeHandle(h)).idx());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<uint8_t> CircleChords(const TriMesh& mesh,
                                  const std::vector<std::vector<int>>& loops) {
  std::vector<uint8_t> chord(mesh.n_edges(), 0);
  for (const std::vector<int>& loop : loops) {
    for (int h : loop) chord[mesh.edge_handle(HalfedgeHandle(h)).idx()] = 1;
  }
  return chord;
}

CircleSteps::CircleSteps(const TriMesh& mesh,
                         const std::vector<std::vector<int>>& loops,
                         const std::vector<std::vector<int>>& arcs) {
  for (const auto* open : {&loops, &arcs}) {
    for (const std::vector<int>& loop : *open) {
      const size_t n = loop.size(), steps = open == &arcs ? n - 1 : n;
      for (size_t i = 0; i < steps; ++i) {
        const auto h = HalfedgeHandle(loop[i]);
        const auto g = HalfedgeHandle(loop[(i + 1) % n]);
        next_.emplace_back(h.idx(), g.idx());
        next_.emplace_back(mesh.opposite_halfedge_handle(g).idx(),
                           mesh.opposite_halfedge_handle(h).idx());
      }
    }
  }
  std::sort(next_.begin(), next_.end());
}

int CircleSteps::Next(int arriving) const {
  const auto it = std::lower_bound(next_.begin(), next_.end(),
                                   std::make_pair(arriving, -1));
  return it != next_.end() && it->first == arriving ? it->second : -1;
}

}  // namespace ridgeline
