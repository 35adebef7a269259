#include "core/profile_circles.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/angles.h"
#include "core/bounded_valence.h"
#include "core/least_turn.h"
#include "core/uniform_circles.h"

namespace ridgeline {
namespace {

using HalfedgeHandle = TriMesh::HalfedgeHandle;
using Vec3 = OpenMesh::Vec3d;

// The side test (SideProfiles::Fan) rejects a loop vertex whose fan on
// either side spans more than 64 faces, so a loop through a vertex of more
// than 130 edges always fails it. The walk stops at such a hub before
// scanning its star: otherwise every spoke's walk would scan the whole star,
// a cost quadratic in the hub's valence.
constexpr int kWalkMaxValence = 130;

// A circle in space: centre, unit normal, radius (0: none).
struct Circle {
  Vec3 centre{0, 0, 0}, normal{0, 0, 0};
  double radius = 0;

  // The point's profile: its height along the normal and its distance from
  // the axis less the radius (the circle itself is at (0, 0)).
  std::array<double, 2> Profile(const Vec3& p) const {
    const Vec3 d = p - centre;
    const double h = OpenMesh::dot(d, normal);
    return {h, (d - normal * h).norm() - radius};
  }
  bool On(const Vec3& p) const {
    const std::array<double, 2> q = Profile(p);
    return std::hypot(q[0], q[1]) <= kProfileOnCircle * radius;
  }
};

// The circle through a, b, c (none when they are nearly on one line).
Circle Through(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = a - c, v = b - c, w = OpenMesh::cross(u, v);
  const double w2 = w.sqrnorm();
  Circle out;
  if (!(w2 > 1e-12 * u.sqrnorm() * v.sqrnorm())) return out;
  out.centre =
      c + OpenMesh::cross(v * u.sqrnorm() - u * v.sqrnorm(), w) / (2 * w2);
  out.normal = w / std::sqrt(w2);
  out.radius = (a - out.centre).norm();
  return out;
}

struct Walk {
  const TriMesh& mesh;
  const MeshMeasures& measures;
  const std::vector<double>& face_angle;
  double max_rad;
  std::vector<int>& seen;  // The vertices the current walk has met.
  int& walk_id;

  bool Chord(int e, int convexity) const {
    return face_angle[e] >= kProfileChordDeg * kRadPerDeg &&
           face_angle[e] < max_rad &&
           !mesh.is_boundary(TriMesh::EdgeHandle(e)) &&
           EdgeConvexity(mesh, measures, e) == convexity;
  }
  Vec3 To(HalfedgeHandle h) const {
    return mesh.point(mesh.to_vertex_handle(h));
  }

  // The halfedge leaving h's end whose far end lies on `circle`, turning
  // the same way round its normal, by least (of the circle's vertices, the
  // next); invalid if none.
  HalfedgeHandle OnCircle(HalfedgeHandle h, const Circle& circle,
                          int convexity) const {
    const Vec3 u = mesh.point(mesh.from_vertex_handle(h)), v = To(h);
    HalfedgeHandle best;
    if (ValenceAbove(mesh, mesh.to_vertex_handle(h), kWalkMaxValence)) {
      return best;
    }
    double best_turn = kCircleMaxTurnDeg * kRadPerDeg;
    for (auto out : mesh.voh_range(mesh.to_vertex_handle(h))) {
      const int g = mesh.edge_handle(out).idx();
      if (g == mesh.edge_handle(h).idx() || !Chord(g, convexity)) continue;
      const Vec3 w = To(out);
      if (!circle.On(w) ||
          OpenMesh::dot(OpenMesh::cross(v - u, w - v), circle.normal) <= 0) {
        continue;
      }
      const double turn = TurningAngle(u, v, w);
      if (turn <= best_turn) best = out, best_turn = turn;
    }
    return best;
  }

  // The walk from h0 into `loop`; true when it closes at its start.
  bool Loop(HalfedgeHandle h0, std::vector<HalfedgeHandle>& loop) const {
    const int convexity =
        EdgeConvexity(mesh, measures, mesh.edge_handle(h0).idx());
    loop.assign(1, h0);
    const auto start = mesh.from_vertex_handle(h0);
    ++walk_id;
    seen[start.idx()] = seen[mesh.to_vertex_handle(h0).idx()] = walk_id;
    if (ValenceAbove(mesh, mesh.to_vertex_handle(h0), kWalkMaxValence)) {
      return false;
    }
    HalfedgeHandle h =
        LeastTurningNext(mesh, h0, kCircleMaxTurnDeg * kRadPerDeg,
                         [&](int g) { return Chord(g, convexity); });
    if (!h.is_valid()) return false;
    const Circle circle = Through(mesh.point(start), To(h0), To(h));
    if (!(circle.radius > 0)) return false;
    for (;;) {
      const auto v = mesh.to_vertex_handle(h);
      loop.push_back(h);
      if (v == start) return true;
      if (seen[v.idx()] == walk_id ||
          static_cast<int>(loop.size()) >= kCircleMaxEdges) {
        return false;
      }
      seen[v.idx()] = walk_id;
      h = OnCircle(h, circle, convexity);
      if (!h.is_valid()) return false;
    }
  }
};

// The signed angle from 2-vector a to b, in (-pi, pi].
double SignedAngle(const std::array<double, 2>& a,
                   const std::array<double, 2>& b) {
  return std::atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]);
}

// The header's profile test of a closed loop, with the vertex labels it
// needs kept between loops (reset after each).
class SideProfiles {
 public:
  explicit SideProfiles(const TriMesh& mesh)
      : mesh_(mesh), label_(mesh.n_vertices(), 0) {}

  bool Crease(const std::vector<HalfedgeHandle>& loop, double max_rad) {
    const bool crease = Judge(loop, max_rad);
    for (int v : touched_) label_[v] = 0;
    touched_.clear();
    for (auto& ring : near_) ring.clear();
    for (auto& ring : far_) ring.clear();
    inward_ = {false, false};
    return crease;
  }

 private:
  static constexpr uint8_t kLoop = 1, kNear = 2, kFar = 4;

  // Labels x as `label` (kNear or kFar) of side s; false when it is the
  // other side's already (a part too thin to have two sides here).
  bool Mark(int x, uint8_t label, int s) {
    const uint8_t l = label_[x];
    if (l == kLoop || l == label + s) return true;
    if (l != 0) return false;
    label_[x] = static_cast<uint8_t>(label + s);
    touched_.push_back(x);
    (label == kNear ? near_ : far_)[s].push_back(x);
    return true;
  }

  // The fan of the loop's vertex between h_in and h_out, as its two sides'
  // first rings: side 0 turning counterclockwise from h_out to h_in's
  // reverse (left of the loop), side 1 the rest.
  bool Fan(HalfedgeHandle h_in, HalfedgeHandle h_out) {
    const HalfedgeHandle ends[2][2] = {
        {h_out, mesh_.opposite_halfedge_handle(h_in)},
        {mesh_.opposite_halfedge_handle(h_in), h_out}};
    for (int s = 0; s < 2; ++s) {
      HalfedgeHandle g = ends[s][0];
      for (int k = 0;; ++k) {
        const auto f = mesh_.face_handle(g);
        if (!f.is_valid() || k > kMaxValence) return false;
        int off = 0;
        for (auto x : mesh_.fv_range(f)) {
          if (!Mark(x.idx(), kNear, s)) return false;
          off += label_[x.idx()] != kLoop;
        }
        // A face of three of the circle's vertices (a planar end fanned
        // from its rim, as CAD exports mesh one) lies inside it, in its
        // plane: towards the axis in the profile.
        inward_[s] = inward_[s] || off == 0;
        g = mesh_.opposite_halfedge_handle(mesh_.prev_halfedge_handle(g));
        if (g == ends[s][1]) break;
      }
    }
    return true;
  }

  bool Judge(const std::vector<HalfedgeHandle>& loop, double max_rad);
  bool Rings(const std::vector<HalfedgeHandle>& loop);
  bool Line(const Circle& circle, int s, std::array<double, 2>& dir) const;
  bool Round(const Circle& circle, int s, const std::array<double, 2>& dir,
             double fold) const;

  static constexpr int kMaxValence = 64;
  const TriMesh& mesh_;
  std::vector<uint8_t> label_;
  std::vector<int> touched_;
  std::array<std::vector<int>, 2> near_, far_;
  std::array<bool, 2> inward_ = {false, false};
};

// The loop's vertices labelled kLoop, its fans as the first rings, and
// their neighbours off the loop as the second rings.
bool SideProfiles::Rings(const std::vector<HalfedgeHandle>& loop) {
  for (HalfedgeHandle h : loop) {
    const int v = mesh_.to_vertex_handle(h).idx();
    label_[v] = kLoop;
    touched_.push_back(v);
  }
  const size_t n = loop.size();
  for (size_t i = 0; i < n; ++i) {
    if (!Fan(loop[i], loop[(i + 1) % n])) return false;
  }
  for (int s = 0; s < 2; ++s) {
    const std::vector<int> ring = near_[s];
    for (int x : ring) {
      for (auto y : mesh_.vv_range(TriMesh::VertexHandle(x))) {
        const uint8_t l = label_[y.idx()];
        if (l == kLoop || l == kNear + s) continue;
        if (l == kNear + 1 - s || !Mark(y.idx(), kFar, s)) return false;
      }
    }
  }
  return (inward_[0] || !near_[0].empty()) && (inward_[1] || !near_[1].empty());
}

// Side s's first ring on one straight line from the circle's profile
// point, its direction `dir` (unit).
bool SideProfiles::Line(const Circle& circle, int s,
                        std::array<double, 2>& dir) const {
  std::vector<std::array<double, 2>> points;
  if (inward_[s]) points.push_back({0, -1});
  for (int x : near_[s]) {
    points.push_back(circle.Profile(mesh_.point(TriMesh::VertexHandle(x))));
  }
  std::array<double, 2> sum = {0, 0};
  for (const auto& q : points) sum[0] += q[0], sum[1] += q[1];
  const double len = std::hypot(sum[0], sum[1]);
  if (!(len > 0)) return false;
  dir = {sum[0] / len, sum[1] / len};
  const double tolerance = std::sin(kProfileStraightDeg * kRadPerDeg);
  for (const auto& q : points) {
    const double d = std::hypot(q[0], q[1]);
    if (dir[0] * q[0] + dir[1] * q[1] <= 0 ||
        std::fabs(dir[0] * q[1] - dir[1] * q[0]) > tolerance * d) {
      return false;
    }
  }
  return true;
}

// Does side s's second ring turn off its line as a round's next facet ring
// does: the same way as the circle's signed `fold`, by kCircleRoundShare
// to kCircleFacetMaxRatio times it, from the line's far end?
bool SideProfiles::Round(const Circle& circle, int s,
                         const std::array<double, 2>& dir, double fold) const {
  const double tolerance = std::sin(kProfileStraightDeg * kRadPerDeg);
  double reach = 0;
  std::vector<std::array<double, 2>> off;
  for (const auto* ring : {&near_[s], &far_[s]}) {
    for (int x : *ring) {
      const auto q = circle.Profile(mesh_.point(TriMesh::VertexHandle(x)));
      const double d = std::hypot(q[0], q[1]);
      if (std::fabs(dir[0] * q[1] - dir[1] * q[0]) <= tolerance * d) {
        reach = std::max(reach, dir[0] * q[0] + dir[1] * q[1]);
      } else {
        off.push_back(q);
      }
    }
  }
  for (const auto& q : off) {
    const std::array<double, 2> v = {q[0] - reach * dir[0],
                                     q[1] - reach * dir[1]};
    // Side 0 is walked away from the circle against the profile's
    // direction through it, so its turns read reversed.
    const double turn = (s == 0 ? -1 : 1) * SignedAngle(dir, v);
    if (turn * fold > 0 &&
        std::fabs(turn) >= kCircleRoundShare * std::fabs(fold) &&
        std::fabs(turn) <= kCircleFacetMaxRatio * std::fabs(fold)) {
      return true;
    }
  }
  return false;
}

bool SideProfiles::Judge(const std::vector<HalfedgeHandle>& loop,
                         double max_rad) {
  const size_t n = loop.size();
  const auto at = [&](size_t i) {
    return mesh_.point(mesh_.to_vertex_handle(loop[i % n]));
  };
  const Circle circle = Through(at(0), at(n / 3), at(2 * n / 3));
  if (!(circle.radius > 0)) return false;
  for (size_t i = 0; i < n; ++i) {
    if (!circle.On(at(i))) return false;
  }
  if (!Rings(loop)) return false;
  std::array<std::array<double, 2>, 2> dir;
  if (!Line(circle, 0, dir[0]) || !Line(circle, 1, dir[1])) return false;
  // The profile arrives from side 0 (against its direction) and leaves
  // along side 1's.
  const double fold = SignedAngle({-dir[0][0], -dir[0][1]}, dir[1]);
  if (std::fabs(fold) < kProfileMinDeg * kRadPerDeg ||
      !(std::fabs(fold) < max_rad)) {
    return false;
  }
  return !Round(circle, 0, dir[0], fold) && !Round(circle, 1, dir[1], fold);
}

}  // namespace

std::vector<std::vector<int>> ProfileCircles(
    const TriMesh& mesh, const MeshMeasures& measures,
    const std::vector<double>& face_angle, const std::vector<uint8_t>& taken,
    double max_rad) {
  std::vector<int> seen(mesh.n_vertices(), 0);
  int walk_id = 0;
  const Walk walk{mesh, measures, face_angle, max_rad, seen, walk_id};
  std::vector<uint8_t> walked(mesh.n_edges(), 0);
  std::vector<std::vector<int>> out;
  std::vector<HalfedgeHandle> loop;
  SideProfiles sides(mesh);
  // The count once: n_edges() is a virtual call (as in UniformCircles).
  const int n_edges = static_cast<int>(mesh.n_edges());
  for (int e = 0; e < n_edges; ++e) {
    const double a = face_angle[e];
    if (walked[e] || a < kProfileStartDeg * kRadPerDeg || !(a < max_rad) ||
        (!taken.empty() && taken[e]) ||
        mesh.is_boundary(TriMesh::EdgeHandle(e))) {
      continue;
    }
    walked[e] = 1;
    if (!walk.Loop(mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0), loop) ||
        static_cast<int>(loop.size()) < kCircleMinEdges) {
      continue;
    }
    bool fresh = true;
    for (HalfedgeHandle h : loop) {
      const int g = mesh.edge_handle(h).idx();
      fresh = fresh && (taken.empty() || !taken[g]);
      walked[g] = 1;
    }
    if (!fresh || !sides.Crease(loop, max_rad)) {
      continue;
    }
    out.emplace_back();
    for (HalfedgeHandle h : loop) out.back().push_back(h.idx());
  }
  return out;
}

}  // namespace ridgeline
