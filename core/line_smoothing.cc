#include "core/line_smoothing.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/angles.h"
#include "core/bend_sign.h"
#include "core/curve_continuation.h"
#include "core/line_corners.h"
#include "core/run_in_halves.h"
#include "core/sharp_line_gap.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace {

const double kRoundMinCos = std::cos(DegToRad(kLineRoundMaxDeg));

// Does an edge leaving a vertex go on with the crease of the edge arriving
// there, round a coarse curve (round_lines, line_smoothing.h)? Both bend
// the same way by kLineRoundMinDeg or more, and the crease turns steadily
// (TurnsSteadily, curve_continuation.h) through them and a third such edge
// ahead or behind: a CAD curve is cut into equal chords, while the facet
// edges of a coarse smooth surface that bend so far make no steady path.
// `round_angle` holds the signed face angles by edge index, or is empty
// (round_lines off: never).
class RoundOn {
 public:
  RoundOn(const TriMesh& mesh, const std::vector<double>& round_angle,
          int arriving_halfedge)
      : mesh_(mesh), angle_(round_angle) {
    if (angle_.empty()) return;
    const auto h = TriMesh::HalfedgeHandle(arriving_halfedge);
    sign_ = Sign(arriving_halfedge);
    // The arriving edge runs a_ -> b_ (back.halfedge leaves b_ along it).
    a_ = mesh_.to_vertex_handle(h).idx();
    b_ = mesh_.from_vertex_handle(h).idx();
  }

  bool Continues(int halfedge) const {
    if (sign_ == 0 || Sign(halfedge) != sign_) return false;
    const int c =
        mesh_.to_vertex_handle(TriMesh::HalfedgeHandle(halfedge)).idx();
    return Steady(a_, b_, c) || Steady(c, b_, a_);
  }

 private:
  // The bend sign of the halfedge's edge when it bends by kLineRoundMinDeg
  // or more, else 0.
  int Sign(int halfedge) const {
    const double a =
        angle_[mesh_.edge_handle(TriMesh::HalfedgeHandle(halfedge)).idx()];
    return std::fabs(a) >= DegToRad(kLineRoundMinDeg) ? BendSign(a) : 0;
  }

  // Some edge at `to`'s far side goes on steadily from from-via-to. A hub
  // is no point of a line (line_smoothing.h), nor scanned for each spoke.
  bool Steady(int from, int via, int to) const {
    const auto p = [&](int v) { return mesh_.point(TriMesh::VertexHandle(v)); };
    size_t seen = 0;
    for (auto g : mesh_.voh_range(TriMesh::VertexHandle(to))) {
      if (++seen > kLineMaxValence) return false;
      const int d = mesh_.to_vertex_handle(g).idx();
      if (d == via || Sign(g.idx()) != sign_) continue;
      if (TurnsSteadily(p(from), p(via), p(to), p(d))) return true;
    }
    return false;
  }

  const TriMesh& mesh_;
  const std::vector<double>& angle_;
  int sign_ = 0, a_ = -1, b_ = -1;
};

// straight[h] for every halfedge h: the outgoing halfedge at h's
// to-vertex that continues h most nearly straight on, turning by at most
// acos(min_cos), or -1. Ties go to the last in circulation order, which
// the mesh fixes (deterministic). One pass over the vertices with unit
// edge directions computed once: each vertex compares its incoming and
// outgoing edges pairwise (valence^2 dot products), far cheaper than a
// TurningCosine per candidate per walk step.
absl::StatusOr<std::vector<int>> StraightOnTable(
    const TriMesh& mesh, double min_cos, const std::vector<uint8_t>& at,
    const std::vector<double>& round_angle, const StopToken* stop) {
  using Vec3 = OpenMesh::Vec3d;
  const size_t n_edges = mesh.n_edges();
  std::vector<Vec3> unit(n_edges);  // From halfedge 0's from- to to-vertex.
  RIDGELINE_RETURN_IF_ERROR(
      RunInHalves(n_edges, stop, [&](size_t begin, size_t end, int) {
        for (size_t e = begin; e < end; ++e) {
          const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
          const Vec3 d = mesh.point(mesh.to_vertex_handle(h)) -
                         mesh.point(mesh.from_vertex_handle(h));
          const double len = d.norm();
          // A zero-length edge keeps the zero vector: TurningCosine calls
          // any turn through it straight (cosine 1), and so does the test
          // below.
          unit[e] = len > 0 ? d / len : Vec3(0, 0, 0);
        }
      }));
  std::vector<int> straight(mesh.n_halfedges(), -1);
  struct Out {
    int halfedge;
    Vec3 dir;  // Unit, leaving the vertex; zero for a zero-length edge.
  };
  // Each vertex writes only the entries of the halfedges arriving at it.
  RIDGELINE_RETURN_IF_ERROR(
      RunInHalves(mesh.n_vertices(), stop, [&](size_t begin, size_t end, int) {
        std::vector<Out> out;
        for (size_t v = begin; v < end; ++v) {
          if (!at.empty() && !at[v]) continue;
          out.clear();
          for (auto g :
               mesh.voh_range(TriMesh::VertexHandle(static_cast<int>(v)))) {
            const int e = mesh.edge_handle(g).idx();
            const bool forward =
                mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0) == g;
            out.push_back(Out{g.idx(), forward ? unit[e] : -unit[e]});
          }
          // A hub: no line goes on through it (the header), and pairing
          // its edges would cost valence^2.
          if (out.size() > kLineMaxValence) continue;
          for (const Out& back : out) {
            // The halfedge arriving along `back`'s edge travels -back.dir.
            const int arriving = mesh.opposite_halfedge_handle(
                                         TriMesh::HalfedgeHandle(back.halfedge))
                                     .idx();
            const bool zero_in = back.dir.sqrnorm() == 0;
            const RoundOn round(mesh, round_angle, back.halfedge);
            int best = -1, best_round = -1;
            double best_cos = min_cos, best_round_cos = kRoundMinCos;
            for (const Out& g : out) {
              if (g.halfedge == back.halfedge) continue;
              const double c =
                  zero_in || g.dir.sqrnorm() == 0
                      ? 1.0
                      : std::min(1.0, -OpenMesh::dot(back.dir, g.dir));
              if (c >= best_cos) {
                best_cos = c;
                best = g.halfedge;
              }
              if (c >= best_round_cos && round.Continues(g.halfedge)) {
                best_round_cos = c;
                best_round = g.halfedge;
              }
            }
            straight[arriving] =
                best_round >= 0 && (best < 0 || !round.Continues(best))
                    ? best_round
                    : best;
          }
        }
      }));
  return straight;
}

// The vertices a walk of kLineSteps from an edge of `only` may pass: the
// edges' ends and their neighbours. Empty `only`: every vertex (empty).
std::vector<uint8_t> WalkVertices(const TriMesh& mesh,
                                  const std::vector<uint8_t>& only) {
  std::vector<uint8_t> at;
  if (only.empty()) return at;
  at.assign(mesh.n_vertices(), 0);
  std::vector<uint8_t> end(mesh.n_vertices(), 0);
  for (auto e : mesh.edges()) {
    if (!only[e.idx()]) continue;
    end[e.v0().idx()] = 1;
    end[e.v1().idx()] = 1;
  }
  for (auto v : mesh.vertices()) {
    if (!end[v.idx()]) continue;
    at[v.idx()] = 1;
    for (auto u : v.vertices()) at[u.idx()] = 1;
  }
  return at;
}

// One side of a window: a walk straight on from a halfedge, adding up
// the signed face angles of the edges it takes.
struct SideWalk {
  int last = -1;           // The halfedge it arrived by last.
  int steps = 0;           // Edges taken.
  bool at_corner = false;  // Stopped at a corner (line_corners.h).
  bool on_sharp = false;   // Met an edge at or above theta_u.
  double least = 0;        // The least bend the way of `way` taken (rad).
};

// The walks of one mesh's windows.
class Window {
 public:
  Window(const TriMesh& mesh, const std::vector<double>& face_angle,
         const std::vector<double>& signed_angle,
         const std::vector<int>& straight, const LineCorners& corners,
         double upper_rad)
      : mesh_(mesh),
        face_angle_(face_angle),
        signed_angle_(signed_angle),
        straight_(straight),
        corners_(corners),
        upper_rad_(upper_rad) {}

  // Walks from `w.last` straight on for up to kLineSteps edges, adding
  // their signed angles to *sum and keeping in w.least the least of them
  // times `way` (+1, -1); stops at an edge at or above theta_u (on_sharp),
  // where no edge goes straight on, or (`at_corners`) at a corner.
  void Walk(bool at_corners, int way, SideWalk& w, double* sum) const {
    for (int k = 0; k < kLineSteps; ++k) {
      const auto in = TriMesh::HalfedgeHandle(w.last);
      const int h = straight_[w.last];
      const int g =
          h < 0 ? -1 : mesh_.edge_handle(TriMesh::HalfedgeHandle(h)).idx();
      // corner_lines: every vertex of the line, its corners too, on noisy
      // ground (line_corners.h).
      if (at_corners && !corners_.OnNoise(mesh_.to_vertex_handle(in).idx())) {
        return;
      }
      if (at_corners && corners_.StopsAt(mesh_.to_vertex_handle(in).idx(),
                                         mesh_.edge_handle(in).idx(), g)) {
        w.at_corner = true;
        return;
      }
      if (h < 0) return;
      // corner_lines: a line between corners is straight; a round_lines
      // walk round a coarse circle (line_corners.h) is no such line.
      if (at_corners && !Straight(w.last, h)) return;
      if (face_angle_[g] >= upper_rad_) {
        w.on_sharp = true;
        return;
      }
      *sum += signed_angle_[g];
      w.least = std::min(w.least, way * signed_angle_[g]);
      w.last = h;
      ++w.steps;
    }
  }

 private:
  // Does halfedge `out` go on from halfedge `in` within kLineStraightMaxDeg?
  bool Straight(int in, int out) const {
    const auto a = TriMesh::HalfedgeHandle(in);
    const auto b = TriMesh::HalfedgeHandle(out);
    return TurningCosine(mesh_.point(mesh_.from_vertex_handle(a)),
                         mesh_.point(mesh_.to_vertex_handle(a)),
                         mesh_.point(mesh_.to_vertex_handle(b))) >=
           std::cos(DegToRad(kLineStraightMaxDeg));
  }

  const TriMesh& mesh_;
  const std::vector<double>& face_angle_;
  const std::vector<double>& signed_angle_;
  const std::vector<int>& straight_;
  const LineCorners& corners_;
  double upper_rad_;
};

// corner_lines (line_corners.h): the mean over e's own line when both
// sides of its window stop at corners within kLineSteps, the line has two
// edges or more, and every edge of it bends e's way by kLineRoundMinDeg
// or more; else none.
std::optional<double> CornerLineMean(const Window& window, double own,
                                     const int (&starts)[2]) {
  const int way = own >= 0 ? 1 : -1;
  double sum = own;
  int walked = 1;
  for (const int start : starts) {
    SideWalk w;
    w.last = start;
    w.least = way * own;
    window.Walk(true, way, w, &sum);
    if (!w.at_corner || w.steps >= kLineSteps ||
        w.least < DegToRad(kLineRoundMinDeg)) {
      return std::nullopt;
    }
    walked += w.steps;
  }
  // One edge alone is no line: its own angle is not evidence enough.
  if (walked < 2) return std::nullopt;
  return sum / walked;
}

// The mean signed face angle over the window of edge e (header): e and up
// to kLineSteps edges continuing it straight on at each end, over the full
// window. None when the walk meets an edge at or above theta_u continuing
// e's line: e then lies on a sharp line (line_smoothing.h) and keeps its
// face angle. With `corner_lines`, a line ended by corners at both ends
// within the window has its own mean (CornerLineMean).
std::optional<double> LineMean(const TriMesh& mesh, const Window& window,
                               const std::vector<double>& signed_angle,
                               bool corner_lines, size_t e) {
  constexpr double kWindow = 2 * kLineSteps + 1;
  const auto h0 = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  const int starts[2] = {h0.idx(), mesh.opposite_halfedge_handle(h0).idx()};
  double sum = signed_angle[e];
  for (const int start : starts) {
    SideWalk w;
    w.last = start;
    window.Walk(false, 1, w, &sum);
    if (w.on_sharp) return std::nullopt;
  }
  if (corner_lines) {
    const std::optional<double> own =
        CornerLineMean(window, signed_angle[e], starts);
    if (own.has_value()) return own;
  }
  return sum / kWindow;
}

}  // namespace

absl::StatusOr<LineAverage> AverageAlongLines(
    const TriMesh& mesh, const MeshMeasures& m, double upper_rad,
    const StopToken* stop, const std::vector<uint8_t>& only, bool round_lines,
    bool sharp_line_gaps, bool corner_lines) {
  const size_t n = mesh.n_edges();
  LineAverage out;
  out.convexity.resize(n);
  std::vector<double> signed_angle(n);
  RIDGELINE_RETURN_IF_ERROR(
      RunInHalves(n, stop, [&](size_t begin, size_t end, int) {
        for (size_t e = begin; e < end; ++e) {
          out.convexity[e] =
              static_cast<int8_t>(EdgeConvexity(mesh, m, static_cast<int>(e)));
          signed_angle[e] = out.convexity[e] * m.face_angle[e];
        }
      }));
  const std::vector<uint8_t> walked = WalkVertices(mesh, only);
  RIDGELINE_ASSIGN_OR_RETURN(
      const std::vector<int> straight,
      StraightOnTable(mesh, std::cos(DegToRad(kLineStraightMaxDeg)), walked,
                      round_lines ? signed_angle : std::vector<double>{},
                      stop));
  out.crease_angle = m.face_angle;
  const LineCorners corners(mesh, m.face_angle, corner_lines, signed_angle,
                            walked);
  const Window window(mesh, m.face_angle, signed_angle, straight, corners,
                      upper_rad);
  int64_t averaged[2] = {0, 0};
  RIDGELINE_RETURN_IF_ERROR(
      RunInHalves(n, stop, [&](size_t begin, size_t end, int half) {
        for (size_t e = begin; e < end; ++e) {
          if (m.face_angle[e] >= upper_rad) continue;
          if (!only.empty() && !only[e]) continue;
          if (sharp_line_gaps &&
              IsSharpLineGap(mesh, m.face_angle, signed_angle, upper_rad,
                             static_cast<int>(e))) {
            continue;  // A sharp crease's one-edge gap keeps its angle.
          }
          const std::optional<double> mean =
              LineMean(mesh, window, signed_angle, corner_lines, e);
          if (!mean.has_value()) continue;  // On a sharp line.
          out.crease_angle[e] = std::fabs(*mean);
          out.convexity[e] = static_cast<int8_t>(BendSign(*mean));
          ++averaged[half];
        }
      }));
  out.averaged_edges = averaged[0] + averaged[1];
  return out;
}

}  // namespace ridgeline
