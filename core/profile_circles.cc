#include "core/profile_circles.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/angles.h"
#include "core/bounded_valence.h"
#include "core/circle_walk.h"
#include "core/least_turn.h"
#include "core/profile_points.h"
#include "core/space_circle.h"
#include "core/straight_lines.h"
#include "core/uniform_circles.h"
#include "core/vector_angle.h"

namespace ridgeline {
namespace {

using HalfedgeHandle = TriMesh::HalfedgeHandle;
using Vec3 = OpenMesh::Vec3d;
using profile::Beyond;
using profile::OnLineAt;
using profile::SignedAngle;
using profile::VertexLines;
using Circle = SpaceCircle;

// The header's profile test of a closed loop, with the vertex labels it
// needs kept between loops (reset after each).
class SideProfiles {
 public:
  SideProfiles(const TriMesh& mesh, VertexLines& lines)
      : mesh_(mesh), lines_(lines), label_(mesh.n_vertices(), 0) {}

  // `open`: the loop is an open arc (profile arcs), its ends at its first
  // halfedge's start and its last one's end.
  bool Crease(const std::vector<HalfedgeHandle>& loop, double max_rad,
              bool steep, bool open = false) {
    open_ = open;
    const bool crease = Judge(loop, max_rad, steep);
    for (int v : touched_) label_[v] = 0;
    touched_.clear();
    for (auto& ring : near_) ring.clear();
    for (auto& ring : far_) ring.clear();
    inward_ = {false, false};
    return crease;
  }

 private:
  // kCut: an open arc's second-ring vertex that both sides reach (on the
  // faces that cut the circle off), on neither side.
  static constexpr uint8_t kLoop = 1, kNear = 2, kFar = 4, kCut = 8;

  // Labels x as `label` (kNear or kFar) of side s; false when it is the
  // other side's already (a part too thin to have two sides here).
  bool Mark(int x, uint8_t label, int s) {
    const uint8_t l = label_[x];
    if (l == kLoop || l == label + s || l == kCut) return true;
    if (l != 0) return false;
    label_[x] = static_cast<uint8_t>(label + s);
    touched_.push_back(x);
    (label == kNear ? near_ : far_)[s].push_back(x);
    return true;
  }

  // The fan of the loop's vertex between h_in and h_out, as its two sides'
  // first rings (each face's other vertices looked past along their line,
  // Beyond): side 0 turning counterclockwise from h_out to h_in's reverse
  // (left of the loop), side 1 the rest.
  bool Fan(HalfedgeHandle h_in, HalfedgeHandle h_out) {
    const int v = mesh_.from_vertex_handle(h_out).idx();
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
          int y = x.idx();
          if (y != v) {
            const bool ahead = y == mesh_.to_vertex_handle(g).idx();
            y = Beyond(
                mesh_, lines_, v,
                mesh_.edge_handle(ahead ? g : mesh_.prev_halfedge_handle(g))
                    .idx());
          }
          if (!Mark(y, kNear, s)) return false;
          off += label_[y] != kLoop;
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

  bool Judge(const std::vector<HalfedgeHandle>& loop, double max_rad,
             bool steep);
  bool Rings(const std::vector<HalfedgeHandle>& loop,
             const std::vector<uint8_t>& passed);
  bool Line(const Circle& circle, int s, std::array<double, 2>& dir) const;
  double Round(const Circle& circle, int s, const std::array<double, 2>& dir,
               double fold, double* reach_out = nullptr,
               double* back_out = nullptr) const;

  static constexpr int kMaxValence = 64;
  const TriMesh& mesh_;
  VertexLines& lines_;
  std::vector<uint8_t> label_;
  std::vector<int> touched_;
  std::array<std::vector<int>, 2> near_, far_;
  std::array<bool, 2> inward_ = {false, false};
  bool open_ = false;
};

// The loop's vertices labelled kLoop, its fans as the first rings, and
// their neighbours off the loop (looked past along their line) as the
// second rings. A line point the walk `passed` straight through adds no
// fan: its faces' other vertices are those of its line's ends' fans.
bool SideProfiles::Rings(const std::vector<HalfedgeHandle>& loop,
                         const std::vector<uint8_t>& passed) {
  for (HalfedgeHandle h : loop) {
    const int v = mesh_.to_vertex_handle(h).idx();
    label_[v] = kLoop;
    touched_.push_back(v);
  }
  if (open_) {
    const int v = mesh_.from_vertex_handle(loop[0]).idx();
    label_[v] = kLoop;
    touched_.push_back(v);
  }
  // An open arc's ends have no fan: their stars hold the faces that cut
  // the circle off (a slot's walls, a flat), which are no side of it.
  const size_t n = loop.size(), fans = open_ ? n - 1 : n;
  for (size_t i = 0; i < fans; ++i) {
    if (!passed[i] && !Fan(loop[i], loop[(i + 1) % n])) return false;
  }
  for (int s = 0; s < 2; ++s) {
    const std::vector<int> ring = near_[s];
    for (int x : ring) {
      for (auto h : mesh_.voh_range(TriMesh::VertexHandle(x))) {
        const int y = Beyond(mesh_, lines_, x, mesh_.edge_handle(h).idx());
        const uint8_t l = label_[y];
        if (l == kLoop || l == kNear + s) continue;
        if (open_ && l == kFar + 1 - s) {
          std::vector<int>& other = far_[1 - s];
          other.erase(std::find(other.begin(), other.end(), y));
          label_[y] = kCut;
          continue;
        }
        if (l == kNear + 1 - s || !Mark(y, kFar, s)) return false;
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

// How side s's second ring turns off its line as a round's next facet ring
// does: the same way as the circle's signed `fold`, by kCircleRoundShare
// to kCircleFacetMaxRatio times it, from the line's far end. The largest
// such turn, as a ratio to the fold; 0 when none turns so. `back_out`
// (may be null): the largest turn the other way, as a ratio to the fold.
double SideProfiles::Round(const Circle& circle, int s,
                           const std::array<double, 2>& dir, double fold,
                           double* reach_out, double* back_out) const {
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
  if (reach_out != nullptr) *reach_out = reach;
  double ratio = 0, back = 0;
  for (const auto& q : off) {
    const std::array<double, 2> v = {q[0] - reach * dir[0],
                                     q[1] - reach * dir[1]};
    // Side 0 is walked away from the circle against the profile's
    // direction through it, so its turns read reversed.
    const double turn = (s == 0 ? -1 : 1) * SignedAngle(dir, v);
    if (turn * fold > 0 &&
        std::fabs(turn) >= kCircleRoundShare * std::fabs(fold) &&
        std::fabs(turn) <= kCircleFacetMaxRatio * std::fabs(fold)) {
      ratio = std::max(ratio, std::fabs(turn) / std::fabs(fold));
    }
    if (turn * fold < 0) back = std::max(back, std::fabs(turn / fold));
  }
  if (back_out != nullptr) *back_out = back;
  return ratio;
}

// Steep profile circles (docs/DETECTOR.md, "Steep profile circles"): is a
// circle whose sides' next rings turn by `ratio` (Round's, per side) a
// round's facet ring? Under theta_u, when either side turns so. At theta_u
// or more, only as a round's rings turn: a tangent ring has the round's
// first full ring, folding twice as much, beyond one side, one chord
// across, and a wide face on the other, so the side that turns so is the
// narrower (`reach`, Round's, per side); a ring inside the round has rings
// folding alike or half as much on both sides. One like ring beyond one
// side only, a wide face on the other, is a chamfer's rim, or a round cut
// into one chord, which at theta_u or more the paper keeps as it keeps the
// chamfer; so is a rim whose wide side turns twice (a narrow flange face
// beyond a 45-degree chamfer, its 90-degree edge one face across) and
// whose narrow side is the chamfer, its other rim folding alike.
//
// Groove rims (docs/DETECTOR.md, "Profile circles"): under theta_u, a like
// ring beyond one side only, that side more than kGrooveRimWidthRatio times
// as wide as the other (`reach`), while the narrower side's far ring turns
// back the other way by kCircleRoundShare to kCircleFacetMaxRatio times the
// fold (`back`, Round's), is no round's ring. A round's strips are alike
// in width and its next ring lies beyond its own strip, never beyond a side
// much wider than the other; and no round turns back within one strip.
// Here the narrower side is a face between two creases of opposite sense,
// a groove's flank, and the wide side a face up to the next feature (a
// run-out groove's 30-degree flank, 1.2 long, rising onto a coarse bolt's
// 9.6-long bar strip that ends at its 30-degree thread chamfer).
bool RoundRing(const std::array<double, 2>& ratio,
               const std::array<double, 2>& reach,
               const std::array<double, 2>& back, bool steep_fold) {
  if (!steep_fold) {
    for (int s = 0; s < 2; ++s) {
      if (ratio[s] > 0 && ratio[1 - s] == 0 &&
          reach[s] > kGrooveRimWidthRatio * reach[1 - s] &&
          back[1 - s] >= kCircleRoundShare &&
          back[1 - s] <= kCircleFacetMaxRatio) {
        return false;
      }
    }
    return ratio[0] > 0 || ratio[1] > 0;
  }
  for (int s = 0; s < 2; ++s) {
    if (ratio[s] >= kSteepTangentRatio && reach[s] <= reach[1 - s]) return true;
  }
  return ratio[0] > 0 && ratio[1] > 0 &&
         (ratio[0] < kSteepTangentRatio && ratio[1] < kSteepTangentRatio);
}

bool SideProfiles::Judge(const std::vector<HalfedgeHandle>& loop,
                         double max_rad, bool steep) {
  // The loop's corners: its vertices but the line points it passed
  // straight through, which lie on its chords, not on the circle.
  const size_t n = loop.size();
  std::vector<uint8_t> passed(n, 0);
  std::vector<Vec3> corner;
  if (open_) corner.push_back(mesh_.point(mesh_.from_vertex_handle(loop[0])));
  for (size_t i = 0; i < n; ++i) {
    const auto v = mesh_.to_vertex_handle(loop[i]);
    passed[i] = (!open_ || i + 1 < n) &&
                OnLineAt(lines_, v, mesh_.edge_handle(loop[i]).idx()) &&
                OnLineAt(lines_, v, mesh_.edge_handle(loop[(i + 1) % n]).idx());
    if (!passed[i]) corner.push_back(mesh_.point(v));
  }
  // An open arc's corners: one more than its chords, its ends the circle's
  // first and last points.
  const size_t m = corner.size();
  if (static_cast<int>(m) < (open_ ? kArcMinEdges + 1 : kCircleMinEdges)) {
    return false;
  }
  const Circle circle =
      open_ ? CircleThrough(corner[0], corner[m / 2], corner[m - 1])
            : CircleThrough(corner[0], corner[m / 3], corner[2 * m / 3]);
  if (!(circle.radius > 0)) return false;
  for (const Vec3& p : corner) {
    if (!circle.On(p, kProfileOnCircle)) return false;
  }
  if (!Rings(loop, passed)) return false;
  std::array<std::array<double, 2>, 2> dir;
  if (!Line(circle, 0, dir[0]) || !Line(circle, 1, dir[1])) return false;
  // The profile arrives from side 0 (against its direction) and leaves
  // along side 1's.
  const double fold = SignedAngle({-dir[0][0], -dir[0][1]}, dir[1]);
  const bool steep_fold = !(std::fabs(fold) < max_rad);
  if (std::fabs(fold) < kProfileMinDeg * kRadPerDeg || (steep_fold && !steep)) {
    return false;
  }
  std::array<double, 2> reach = {0, 0}, back = {0, 0};
  const std::array<double, 2> ratio = {
      Round(circle, 0, dir[0], fold, &reach[0], &back[0]),
      Round(circle, 1, dir[1], fold, &reach[1], &back[1])};
  return !RoundRing(ratio, reach, back, steep_fold);
}

// The profile rule's walk (CircleWalk's Rule). The first step turns least
// on to a chord; each step after goes on to the chord whose far end lies
// on the circle through the walk's first three vertices.
struct ProfileRule {
  const TriMesh& mesh;
  const MeshMeasures& measures;
  const std::vector<double>& face_angle;
  VertexLines& lines;
  const std::vector<uint8_t>& taken;
  double max_rad;
  SideProfiles& sides;
  bool steep;  // Steep profile circles: chords and folds of theta_u too.
  int min_edges;
  int convexity;  // The first edge's.
  Vec3 start;
  Circle circle;  // None (radius 0) until the first step.
  // EdgeConvexity by edge, each asked once (kUnasked until then): every
  // step scans a star and asks it of each chord there, and on noisy ground
  // nearly every edge starts a walk, so the walks through a vertex would
  // ask its star's edges again and again. Sized at the first walk: a mesh
  // no walk starts on pays nothing.
  std::vector<int8_t> convexity_of;
  static constexpr int8_t kUnasked = 2;

  int Convexity(int e) {
    int8_t& c = convexity_of[e];
    if (c == kUnasked) {
      c = static_cast<int8_t>(EdgeConvexity(mesh, measures, e));
    }
    return c;
  }

  // A walk starts at a vertex of the geometry, not inside a chord.
  bool Start(int e) const {
    const double a = face_angle[e];
    const TriMesh::EdgeHandle eh(e);
    return a >= kProfileStartDeg * kRadPerDeg && a < max_rad &&
           (taken.empty() || !taken[e]) && !mesh.is_boundary(eh) &&
           !OnLineAt(lines,
                     mesh.from_vertex_handle(mesh.halfedge_handle(eh, 0)), e);
  }
  bool Chord(int e) {
    return face_angle[e] >= kProfileChordDeg * kRadPerDeg &&
           (steep || face_angle[e] < max_rad) &&
           !mesh.is_boundary(TriMesh::EdgeHandle(e)) &&
           Convexity(e) == convexity;
  }
  Vec3 To(HalfedgeHandle h) const {
    return mesh.point(mesh.to_vertex_handle(h));
  }
  void Begin(HalfedgeHandle h0) {
    if (convexity_of.empty()) convexity_of.assign(mesh.n_edges(), kUnasked);
    convexity = Convexity(mesh.edge_handle(h0).idx());
    start = mesh.point(mesh.from_vertex_handle(h0));
    circle = Circle();
  }

  // The far end of `out`, looked past along its line.
  Vec3 Far(HalfedgeHandle out) const {
    return mesh.point(TriMesh::VertexHandle(
        Beyond(mesh, lines, mesh.from_vertex_handle(out).idx(),
               mesh.edge_handle(out).idx())));
  }

  HalfedgeHandle Next(HalfedgeHandle h) {
    const auto v = mesh.to_vertex_handle(h);
    if (lines.Hub(v.idx())) return HalfedgeHandle();
    // A line point inside a chord (a split's midpoint): straight on.
    const int e = mesh.edge_handle(h).idx();
    const std::array<int, 2>& line = lines.Line(v.idx());
    if (line[0] == e || line[1] == e) {
      const int g = line[0] == e ? line[1] : line[0];
      if (!Chord(g)) return HalfedgeHandle();
      const HalfedgeHandle out =
          mesh.halfedge_handle(TriMesh::EdgeHandle(g), 0);
      return mesh.from_vertex_handle(out) == v
                 ? out
                 : mesh.opposite_halfedge_handle(out);
    }
    if (circle.radius > 0) return OnCircle(h);
    const HalfedgeHandle g =
        LeastTurningNext(mesh, h, kCircleMaxTurnDeg * kRadPerDeg,
                         [&](int c) { return Chord(c); });
    if (!g.is_valid()) return g;
    circle = CircleThrough(start, To(h), Far(g));
    return circle.radius > 0 ? g : HalfedgeHandle();
  }

  // The halfedge leaving h's end whose far end lies on `circle`, turning
  // the same way round its normal, by least (of the circle's vertices, the
  // next); invalid if none.
  HalfedgeHandle OnCircle(HalfedgeHandle h) {
    const Vec3 u = mesh.point(mesh.from_vertex_handle(h)), v = To(h);
    HalfedgeHandle best;
    double best_turn = kCircleMaxTurnDeg * kRadPerDeg;
    for (auto out : mesh.voh_range(mesh.to_vertex_handle(h))) {
      const int g = mesh.edge_handle(out).idx();
      if (g == mesh.edge_handle(h).idx() || !Chord(g)) continue;
      const Vec3 w = Far(out);
      if (!circle.On(w, kProfileOnCircle) ||
          OpenMesh::dot(OpenMesh::cross(v - u, w - v), circle.normal) <= 0) {
        continue;
      }
      const double turn = TurningAngle(u, v, w);
      if (turn <= best_turn) best = out, best_turn = turn;
    }
    return best;
  }

  bool Keep(const std::vector<HalfedgeHandle>& loop) const {
    for (HalfedgeHandle h : loop) {
      if (!taken.empty() && taken[mesh.edge_handle(h).idx()]) return false;
    }
    return sides.Crease(loop, max_rad, steep);
  }
};

// Profile arcs (docs/DETECTOR.md, "Profile arcs"): the profile walk both
// ways from a start, on the circle the first step gives, until no chord
// goes on. Into `arc` as halfedges in walk order; false when there is no
// circle, or the walk meets itself (a closed loop, profile circles' case).
class ArcWalk {
 public:
  ArcWalk(const TriMesh& mesh, ProfileRule& rule)
      : mesh_(mesh), rule_(rule), seen_(mesh.n_vertices(), 0) {}

  bool Walk(HalfedgeHandle h0, std::vector<HalfedgeHandle>& arc) {
    ++walk_id_;
    std::vector<HalfedgeHandle> ahead, back;
    rule_.Begin(h0);
    if (!On(h0, ahead)) return false;
    if (ahead.size() == 1) {
      // h0 ends the arc: walk from its other end, which starts it.
      ++walk_id_;
      rule_.Begin(mesh_.opposite_halfedge_handle(h0));
      if (!On(mesh_.opposite_halfedge_handle(h0), back)) return false;
      arc.assign(back.rbegin(), back.rend());
      for (HalfedgeHandle& h : arc) h = mesh_.opposite_halfedge_handle(h);
      return rule_.circle.radius > 0;
    }
    // The same circle, walked the other way round its normal.
    rule_.circle.normal = -rule_.circle.normal;
    if (!On(mesh_.opposite_halfedge_handle(h0), back)) return false;
    arc.clear();
    for (size_t i = back.size(); i-- > 1;) {
      arc.push_back(mesh_.opposite_halfedge_handle(back[i]));
    }
    arc.insert(arc.end(), ahead.begin(), ahead.end());
    return true;
  }

 private:
  // The walk from h on: false when it meets a vertex it has met.
  bool On(HalfedgeHandle h, std::vector<HalfedgeHandle>& out) {
    out.assign(1, h);
    seen_[mesh_.from_vertex_handle(h).idx()] = walk_id_;
    seen_[mesh_.to_vertex_handle(h).idx()] = walk_id_;
    while (static_cast<int>(out.size()) < kCircleMaxEdges) {
      h = rule_.Next(h);
      if (!h.is_valid()) return true;
      int& seen = seen_[mesh_.to_vertex_handle(h).idx()];
      if (seen == walk_id_) return false;
      seen = walk_id_;
      out.push_back(h);
    }
    return false;
  }

  const TriMesh& mesh_;
  ProfileRule& rule_;
  std::vector<int> seen_;
  int walk_id_ = 0;
};

// Does an edge of theta_u or more, none of the arc's, meet vertex v: a
// feature line that cuts the circle off?
bool CutAt(const TriMesh& mesh, const std::vector<double>& face_angle,
           TriMesh::VertexHandle v, int arc_edge, double max_rad) {
  for (auto out : mesh.voh_range(v)) {
    const int g = mesh.edge_handle(out).idx();
    if (g != arc_edge && !(face_angle[g] < max_rad)) return true;
  }
  return false;
}

}  // namespace

std::vector<std::vector<int>> ProfileArcs(const TriMesh& mesh,
                                          const MeshMeasures& measures,
                                          const std::vector<double>& face_angle,
                                          const std::vector<uint8_t>& taken,
                                          double max_rad, bool steep,
                                          const std::vector<int>* starts) {
  VertexLines lines(mesh, face_angle);
  SideProfiles sides(mesh, lines);
  ProfileRule rule{mesh,          measures, face_angle, lines,        taken,
                   max_rad,       sides,    steep,      kArcMinEdges, 0,
                   Vec3(0, 0, 0), Circle(), {}};
  ArcWalk walk(mesh, rule);
  std::vector<uint8_t> walked(mesh.n_edges(), 0);
  std::vector<std::vector<int>> out;
  std::vector<HalfedgeHandle> arc;
  const int n_edges = static_cast<int>(mesh.n_edges());
  const int n_starts =
      starts != nullptr ? static_cast<int>(starts->size()) : n_edges;
  for (int i = 0; i < n_starts; ++i) {
    const int e = starts != nullptr ? (*starts)[i] : i;
    if (walked[e] || !rule.Start(e)) continue;
    walked[e] = 1;
    if (!walk.Walk(mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0), arc) ||
        static_cast<int>(arc.size()) < kArcMinEdges) {
      continue;
    }
    for (auto h : arc) walked[mesh.edge_handle(h).idx()] = 1;
    const auto first = mesh.from_vertex_handle(arc.front());
    const auto last = mesh.to_vertex_handle(arc.back());
    if (!CutAt(mesh, face_angle, first, mesh.edge_handle(arc.front()).idx(),
               max_rad) ||
        !CutAt(mesh, face_angle, last, mesh.edge_handle(arc.back()).idx(),
               max_rad)) {
      continue;
    }
    bool free = true;
    for (auto h : arc) {
      free = free && (taken.empty() || !taken[mesh.edge_handle(h).idx()]);
    }
    if (!free || !sides.Crease(arc, max_rad, steep, true)) continue;
    out.emplace_back();
    for (auto h : arc) out.back().push_back(h.idx());
  }
  return out;
}

std::vector<std::vector<int>> ProfileCircles(
    const TriMesh& mesh, const MeshMeasures& measures,
    const std::vector<double>& face_angle, const std::vector<uint8_t>& taken,
    double max_rad, bool steep, const std::vector<int>* starts) {
  VertexLines lines(mesh, face_angle);
  SideProfiles sides(mesh, lines);
  ProfileRule rule{mesh,          measures, face_angle, lines,           taken,
                   max_rad,       sides,    steep,      kCircleMinEdges, 0,
                   Vec3(0, 0, 0), Circle(), {}};
  return WalkCircles(mesh, rule, starts);
}

}  // namespace ridgeline
