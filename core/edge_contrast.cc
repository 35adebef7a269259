#include "core/edge_contrast.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>
#include <utility>

#include "core/angles.h"
#include "core/bent_runs.h"
#include "core/broad_flats.h"
#include "core/crease_lines.h"
#include "core/disk_rims.h"
#include "core/edge_across.h"
#include "core/edges_taken.h"
#include "core/far_rims.h"
#include "core/local_noise.h"
#include "core/noise_amplitude.h"
#include "core/overfolded_runs.h"
#include "core/status_macros.h"
#include "core/step_floors.h"
#include "core/straight_lines.h"
#include "core/tangent_ends.h"
#include "core/trough_middles.h"
#include "core/turning_sides.h"

namespace ridgeline {
namespace {

using edge_across::Across;
using edge_across::IsHub;
using edge_across::LineDistance;
using edge_across::LineEndArriving;
using edge_across::Neighbour;
using edge_across::StraightLineLength;
using Vec3 = OpenMesh::Vec3d;
using HalfedgeHandle = TriMesh::HalfedgeHandle;
using VertexHandle = TriMesh::VertexHandle;

constexpr size_t kCheckEvery = 1 << 14;
// See MarkSteadyMiddles.
constexpr double kBeyondFactor = 1.5;

// Does the edge of `h` (face angle a) go on as a line: nearly straight on
// at one end, into an edge of similar face angle, or at both ends, each
// straight on or turning by at most kCornerTurnMaxDeg into an edge of
// similar face angle that stands out too (`stands`, by edge index)? A
// crease is a line of such edges, one that may turn where the part has a
// corner (a chamfer round a box, each side one edge) or along a coarse
// circle (a 16-gon's rim turns 22.5 degrees at every vertex). The stray
// facet edges of an irregularly cut small cylinder are no line, nor are the
// facet edges of a thread's flank, which meet in pairs zig-zagging across
// it. The ends are those of the edge's straight line (LineEndArriving): a
// line point is no vertex of the geometry, and an edge split 1-to-4 goes
// straight on into its own other half. Inside its line the edge goes on
// when the line is a strip, kLineStripAspect times as long as `width`
// (EdgeJudge::BandWidth); else the line must go on where it ends. A hub (IsHub)
// is not scanned, since each of its spokes would scan it again (quadratic in
// its valence): its end counts as going on at a corner, not straight. Where
// that many edges meet, one of them nearly always is similar, stands out and
// turns by less than kCornerTurnMaxDeg; only a scan would find the apex of a
// cone where none does, or a line going straight through the hub.
bool IsLine(const TriMesh& mesh, const std::vector<double>& angle,
            const std::vector<double>& face_angle,
            const std::vector<uint8_t>& stands, HalfedgeHandle h, double a,
            double width) {
  const double straight_cos = std::cos(kAlongMaxDeg * kRadPerDeg);
  const double corner_cos = std::cos(kCornerTurnMaxDeg * kRadPerDeg);
  const HalfedgeHandle line_end[2] = {
      LineEndArriving(mesh, face_angle, h),
      LineEndArriving(mesh, face_angle, mesh.opposite_halfedge_handle(h))};
  const double line_length = (mesh.point(mesh.to_vertex_handle(line_end[0])) -
                              mesh.point(mesh.to_vertex_handle(line_end[1])))
                                 .norm();
  const bool strip = line_length >= kLineStripAspect * width;
  int ends_going_on = 0;
  for (int k = 0; k < 2; ++k) {
    const HalfedgeHandle start = k == 0 ? h : mesh.opposite_halfedge_handle(h);
    // An end inside the edge's own straight line: the line goes on there.
    if (start != line_end[k] && strip) return true;
    const HalfedgeHandle arriving = line_end[k];
    const auto v = mesh.to_vertex_handle(arriving);
    const Vec3& pu = mesh.point(mesh.from_vertex_handle(arriving));
    const Vec3& pv = mesh.point(v);
    if (IsHub(mesh, v)) {
      ++ends_going_on;
      continue;
    }
    bool goes_on = false;
    for (auto g : mesh.voh_range(v)) {
      if (g == mesh.opposite_halfedge_handle(arriving)) continue;
      const int ge = mesh.edge_handle(g).idx();
      const double b = angle[ge];
      if (b * kSimilarRatio < a || a * kSimilarRatio < b) continue;
      const double turning =
          TurningCosine(pu, pv, mesh.point(mesh.to_vertex_handle(g)));
      if (turning >= straight_cos) return true;
      goes_on |= stands[ge] && turning >= corner_cos;
    }
    ends_going_on += goes_on;
  }
  return ends_going_on == 2;
}

// Is the edge of `h` a crease framed by two faces (`side`, as Across found
// them): on each side a neighbour at least theta_u (`upper`) sharp, with
// nothing between that the across search stops at, at least kFramedAspect
// times as far from the edge as its straight line (LineEndArriving) is
// long? Such a line is where two planar faces meet, each bounded by real
// creases and broad for the line (a rib's sloped top meeting the plate at
// its toe, a roof's ridge); it need not go on at its ends (IsLine) to be a
// crease, since no smooth surface is cut into two broad flat facets between
// two sharp creases. A
// facet line of a coarse curved surface has a like facet line across it on
// some side, which is not theta_u-strong or lies closer than its facets are
// long; a diagonal across a narrow chamfer band between the band's two
// circles, or a thread flank's facet edge between its crests, has the
// creases beside it closer than it is long.
bool IsFramed(const TriMesh& mesh, const std::vector<double>& face_angle,
              HalfedgeHandle h, const Neighbour (&side)[2], double upper) {
  for (const Neighbour& n : side) {
    if (n.edge < 0 || n.angle < upper) return false;
  }
  return std::min(side[0].width, side[1].width) >=
         kFramedAspect * StraightLineLength(mesh, face_angle, h);
}

using Candidate = RunCandidate;  // overfolded_runs.h

using Contender = StepContender;  // may be crisp (step_floors.h)

// The length of the straight line each steep middle lies on: steep middles
// meeting at a vertex and continuing each other within kAlongMaxDeg of
// straight are one line (union-find). A vertex where more than
// kMaxScanValence steep middles meet joins none of them. By position in
// `steep` (edge indices, ascending).
std::vector<double> SteepLineLengths(const TriMesh& mesh,
                                     const std::vector<int>& steep) {
  std::vector<int> parent(steep.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<std::pair<int, int>> at;  // (vertex, position in steep).
  for (size_t i = 0; i < steep.size(); ++i) {
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(steep[i]), 0);
    at.emplace_back(mesh.from_vertex_handle(h).idx(), static_cast<int>(i));
    at.emplace_back(mesh.to_vertex_handle(h).idx(), static_cast<int>(i));
  }
  std::sort(at.begin(), at.end());
  const double min_cos = std::cos(kAlongMaxDeg * kRadPerDeg);
  for (size_t b = 0, end; b < at.size(); b = end) {
    for (end = b; end < at.size() && at[end].first == at[b].first;) ++end;
    if (end - b > static_cast<size_t>(kMaxScanValence)) continue;
    const VertexHandle v(at[b].first);
    auto far_end = [&](int i) {
      const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(steep[i]), 0);
      const VertexHandle u = mesh.from_vertex_handle(h);
      return mesh.point(u == v ? mesh.to_vertex_handle(h) : u);
    };
    for (size_t i = b; i < end; ++i) {
      for (size_t j = i + 1; j < end; ++j) {
        if (TurningCosine(far_end(at[i].second), mesh.point(v),
                          far_end(at[j].second)) >= min_cos) {
          parent[root(at[i].second)] = root(at[j].second);
        }
      }
    }
  }
  std::vector<double> line(steep.size(), 0);
  for (size_t i = 0; i < steep.size(); ++i) {
    line[root(static_cast<int>(i))] +=
        mesh.calc_edge_length(TriMesh::EdgeHandle(steep[i]));
  }
  for (size_t i = 0; i < steep.size(); ++i) {
    line[i] = line[root(static_cast<int>(i))];
  }
  return line;
}

// Raises each middle (smooth == 2) that turns steadily to 3: one below
// kOpenRunMaxDeg, or a strip (its line at least kStripAspect times as long
// as its bands are wide) that is one of three strip middles in a row across
// (itself, a middle beside it, and a middle beyond that or on its other
// side; header). A coarse octagonal cylinder keeps three in a row where
// noise spoils one. `candidates` ascend by edge.
void MarkSteadyMiddles(const TriMesh& mesh,
                       const std::vector<Candidate>& candidates,
                       const std::vector<double>& angle,
                       std::vector<uint8_t>& smooth) {
  const double steep = kOpenRunMaxDeg * kRadPerDeg;
  // The steep candidates, ascending by edge.
  std::vector<const Candidate*> steep_candidates;
  std::vector<int> steep_edges;
  for (const Candidate& c : candidates) {
    if (angle[c.edge] >= steep) {
      steep_candidates.push_back(&c);
      steep_edges.push_back(c.edge);
    } else if (smooth[c.edge] == 2) {
      smooth[c.edge] = 3;
    }
  }
  const std::vector<double> line = SteepLineLengths(mesh, steep_edges);
  auto middle = [&](int g) -> const Candidate* {
    if (g < 0 || smooth[g] != 2) return nullptr;
    auto it = std::lower_bound(steep_edges.begin(), steep_edges.end(), g);
    if (it == steep_edges.end() || *it != g) return nullptr;
    const size_t i = it - steep_edges.begin();
    const Candidate* c = steep_candidates[i];
    return line[i] >= kStripAspect * c->width ? c : nullptr;
  };
  std::vector<int> raise;
  for (const Candidate* c : steep_candidates) {
    if (middle(c->edge) == nullptr) continue;
    const Candidate* beside[2] = {middle(c->side[0]), middle(c->side[1])};
    bool steady = beside[0] != nullptr && beside[1] != nullptr;
    for (const Candidate* b : beside) {
      if (steady || b == nullptr) continue;
      // Beyond b: farther from e's line than b (an edge next to e on e's
      // own line may be b's neighbour too).
      const double b_distance = LineDistance(mesh, c->edge, b->edge);
      for (int g : b->side) {
        if (middle(g) != nullptr &&
            LineDistance(mesh, c->edge, g) > kBeyondFactor * b_distance) {
          steady = true;
        }
      }
    }
    if (steady) raise.push_back(c->edge);
  }
  for (int e : raise) smooth[e] = 3;
}

// Smooth-turning edges (header) from the candidates, ascending by edge:
// the steady middles and those beside one; with `troughs`, no trough
// (trough_middles.h) is a middle.
std::vector<int> SmoothTurning(const TriMesh& mesh,
                               const std::vector<Candidate>& candidates,
                               const std::vector<double>& angle, bool troughs,
                               const std::vector<uint8_t>* noisy_edge) {
  std::vector<uint8_t> smooth(mesh.n_edges(), 0);
  for (const Candidate& c : candidates) {
    if (c.side[0] >= 0 && c.side[1] >= 0 &&
        !(troughs && IsTroughMiddle(angle, noisy_edge, c.edge, c.side)))
      smooth[c.edge] = 2;
  }
  MarkSteadyMiddles(mesh, candidates, angle, smooth);
  std::vector<int> out;
  for (const Candidate& c : candidates) {
    bool beside_steady = smooth[c.edge] == 3;
    for (int g : c.side) beside_steady |= g >= 0 && smooth[g] == 3;
    if (beside_steady) out.push_back(c.edge);
  }
  return out;
}

// The per-edge rules of ClassifyEdgeContrast, over one mesh.
class EdgeJudge {
 public:
  EdgeJudge(const TriMesh& mesh, const MeshMeasures& m,
            const std::vector<double>& angle, const UrlThresholds& face,
            const std::vector<int8_t>* convexity,
            const std::vector<uint8_t>* noisy_edge, const ContrastRules& rules)
      : mesh_(mesh),
        m_(m),
        angle_(angle),
        face_(face),
        convexity_(convexity),
        noisy_edge_(noisy_edge),
        framed_creases_(rules.framed_creases),
        apart_strong_(rules.apart_strong_neighbours),
        along_faces_(rules.along_faces),
        noise_scaled_(rules.noise_scaled_floor),
        far_rims_(rules.far_rims),
        disk_rims_(rules.disk_rims),
        turning_sides_(rules.turning_sides),
        min_cos_(std::cos(kAcrossMaxDeg * kRadPerDeg)),
        levels_(mesh, angle),
        amplitudes_(mesh, m.face_angle) {}

  // Can edge e be a contender or a candidate at all: a face angle in
  // [theta_l, pi)?
  bool MayJudge(int e) const {
    return !(angle_[e] < face_.lower_rad || angle_[e] >= M_PI);
  }

  // Judges edge e (MayJudge): appends it to `contenders` (it may be crisp)
  // or `candidates` (it may be smooth-turning) where it is one.
  void Judge(int e, std::vector<Contender>& contenders,
             std::vector<Candidate>& candidates) const {
    const double a = angle_[e];
    const auto h0 = mesh_.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    const auto h1 = mesh_.opposite_halfedge_handle(h0);
    if (!mesh_.face_handle(h0).is_valid() ||
        !mesh_.face_handle(h1).is_valid()) {
      return;
    }
    const bool may_smooth = a < kSmoothMaxDeg * kRadPerDeg;
    const bool may_crisp = a >= face_.Floor(kCrispMinDeg) &&
                           a < face_.upper_rad && a >= CrispFloor(e, h0);
    if (!may_smooth && !may_crisp) return;
    const double len = mesh_.calc_edge_length(h0);
    if (!(len > 0)) return;
    const Vec3 dir = (mesh_.point(mesh_.to_vertex_handle(h0)) -
                      mesh_.point(mesh_.from_vertex_handle(h0))) /
                     len;
    const Neighbour side[2] = {Across(mesh_, angle_, m_.face_angle, h0, dir,
                                      min_cos_, a, Noisy(e), along_faces_),
                               Across(mesh_, angle_, m_.face_angle, h1, dir,
                                      min_cos_, a, Noisy(e), along_faces_)};
    if (may_crisp) contenders.push_back({e, {side[0], side[1]}});
    if (may_smooth) AddCandidate(e, side, candidates);
  }

  // The width of the wider band that ends at a neighbour: a side flat as
  // far as it was seen bounds no band.
  static double BandWidth(const Neighbour (&side)[2]) {
    double width = 0;
    for (const Neighbour& n : side) {
      if (n.edge >= 0) width = std::max(width, n.width);
    }
    return width;
  }

  // The crisp edges among `contenders` (ascending by edge): those that
  // stand out (StandsOut) and go on as a line (IsLine) or, with the
  // framed_creases rule, are framed by their faces (IsFramed). A second
  // pass, since whether an edge goes on as a line may depend on whether the
  // edge it goes on into stands out.
  // The contenders crease lines (crease_lines.h) may take: clean, not crisp
  // (`crisp` ascending), with their sides' angles (`ended`: as ended lines).
  std::vector<CreaseLineContender> LineContenders(
      const std::vector<Contender>& contenders, const std::vector<int>& crisp,
      const ContrastRules* ended) const {
    std::vector<CreaseLineContender> out;
    for (const Contender& c : contenders) {
      if (Noisy(c.edge) ||
          std::binary_search(crisp.begin(), crisp.end(), c.edge)) {
        continue;
      }
      out.push_back(
          ended != nullptr
              ? EndedLineContender(mesh_, m_, convexity_, ended->unlike_sides,
                                   ended->flanked_edges, ended->chamfer_bands,
                                   angle_[c.edge], face_.upper_rad, c.edge,
                                   c.side, ended->bead_bands)
              : CreaseLineContender{c.edge,
                                    {c.side[0].angle, c.side[1].angle}});
    }
    return out;
  }

  std::vector<int> Crisp(const std::vector<Contender>& contenders) const {
    std::vector<uint8_t> stands(mesh_.n_edges(), 0);
    for (const Contender& c : contenders) {
      stands[c.edge] = StandsOut(c.edge, angle_[c.edge], c.side);
    }
    std::vector<int> out;
    for (const Contender& c : contenders) {
      const auto h = mesh_.halfedge_handle(TriMesh::EdgeHandle(c.edge), 0);
      if (!stands[c.edge]) continue;
      if ((framed_creases_ &&
           IsFramed(mesh_, m_.face_angle, h, c.side, face_.upper_rad)) ||
          IsLine(mesh_, angle_, m_.face_angle, stands, h, angle_[c.edge],
                 BandWidth(c.side))) {
        out.push_back(c.edge);
      }
    }
    return out;
  }

 private:
  bool Noisy(int e) const {
    return noisy_edge_ != nullptr && (*noisy_edge_)[e];
  }

  int Convexity(int e) const {
    return convexity_ != nullptr ? (*convexity_)[e]
                                 : EdgeConvexity(mesh_, m_, e);
  }

  // kCrispMinDeg; on a noisy edge kNoisyCrispMinDeg (or, with
  // noise_scaled_floor, NoiseScaledCrispFloor of the raw face angles'
  // amplitude at its ends) and at least kCrispNoiseFactor times the noise
  // level around either end. Only there: on clean ground the level is the
  // median of feature edges, not of noise (a box's chamfer corner has no
  // edge that is not a feature).
  double CrispFloor(int e, HalfedgeHandle h) const {
    if (!Noisy(e)) return face_.Floor(kCrispMinDeg);
    const int u = mesh_.from_vertex_handle(h).idx();
    const int v = mesh_.to_vertex_handle(h).idx();
    const double level = std::max(levels_.Level(u), levels_.Level(v));
    const double fixed =
        noise_scaled_
            ? NoiseScaledCrispFloor(amplitudes_.At(u), amplitudes_.At(v))
            : kNoisyCrispMinDeg * kRadPerDeg;
    return std::max(fixed, kCrispNoiseFactor * level);
  }

  // Crisp's contrast test: no side turns more than a / r, unless its
  // neighbour is theta_u-strong itself or lies across a band more than
  // kBandWidthRatio times as wide as the other side's (a chamfer line with
  // the chamfer's other line close on one side and a like chamfer across the
  // whole top face on the other).
  // With apart_strong_neighbours, a theta_u-strong neighbour that meets e
  // at a vertex (SharesVertex) excuses nothing: it is no chamfer's other
  // line but a crease e runs into, as a rung across a band does.
  // With far_rims, a rival across a plane (FarAcrossPlane) counts for
  // nothing either: a disk's rim sees its own far rim.
  bool StandsOut(int e, double a, const Neighbour (&side)[2]) const {
    if (turning_sides_ && convexity_ != nullptr && Noisy(e) &&
        TurnsOnBothSides(mesh_, angle_, m_.face_angle, *convexity_,
                         face_.upper_rad, min_cos_, along_faces_, e, a, side)) {
      return false;
    }
    for (int k = 0; k < 2; ++k) {
      const Neighbour& n = side[k];
      if (n.edge < 0 || n.angle * face_.ratio <= a) continue;
      if (n.angle >= face_.upper_rad &&
          !(apart_strong_ && SharesVertex(mesh_, m_.face_angle, e, n.edge))) {
        continue;
      }
      if (n.width > kBandWidthRatio * side[1 - k].width) continue;
      if (far_rims_ && FarAcrossPlane(mesh_, m_.face_angle, e, n, side[1 - k],
                                      face_.upper_rad, apart_strong_)) {
        continue;
      }
      return false;
    }
    return true;
  }

  // A candidate has a similar neighbour (face angles within kSimilarRatio,
  // below kSmoothMaxDeg, the same convexity). A middle, with one on both
  // sides, must also sit between bands of about one width: a chamfer line
  // has the narrow chamfer on one side and a whole flat face on the other,
  // whose far side may well be a parallel chamfer of the same angle.
  // With disk_rims, a neighbour that is e's own rim across a disk
  // (OnOwnRim) is none.
  void AddCandidate(int e, const Neighbour (&side)[2],
                    std::vector<Candidate>& candidates) const {
    const int convex = Convexity(e);
    if (convex == 0) return;
    const double a = angle_[e], max_rad = kSmoothMaxDeg * kRadPerDeg;
    Candidate c{e, {-1, -1}, std::max(side[0].width, side[1].width), {}, {}};
    for (int k = 0; k < 2; ++k) {
      const double b = side[k].angle;
      c.side_width[k] = side[k].width;
      c.side_angle[k] = side[k].edge >= 0 ? b : -1;
      if (side[k].edge >= 0 && b < max_rad && b * kSimilarRatio >= a &&
          a * kSimilarRatio >= b && Convexity(side[k].edge) == convex &&
          !(disk_rims_ && OnOwnRim(mesh_, m_.face_angle, e, side[k]))) {
        c.side[k] = side[k].edge;
      }
    }
    if (c.side[0] >= 0 && c.side[1] >= 0 &&
        !(std::max(side[0].width, side[1].width) <=
          kBandWidthRatio * std::min(side[0].width, side[1].width))) {
      c.side[side[0].width > side[1].width ? 0 : 1] = -1;
    }
    if (c.side[0] >= 0 || c.side[1] >= 0) candidates.push_back(c);
  }

  const TriMesh& mesh_;
  const MeshMeasures& m_;
  const std::vector<double>& angle_;
  const UrlThresholds& face_;
  const std::vector<int8_t>* convexity_;
  const std::vector<uint8_t>* noisy_edge_;
  const bool framed_creases_;
  const bool apart_strong_;
  const bool along_faces_;
  const bool noise_scaled_;
  const bool far_rims_;
  const bool disk_rims_;
  const bool turning_sides_;
  const double min_cos_;
  // Each end's level once: a hub's spokes all ask for it.
  mutable NoiseLevels levels_;
  // Each end's amplitude once, as the levels.
  mutable NoiseAmplitudes amplitudes_;
};

// `lines` (ascending) are crisp and not smooth-turning.
void AddCrisp(const std::vector<int>& lines, EdgeContrast& out) {
  if (lines.empty()) return;
  std::vector<int> crisp;
  std::set_union(out.crisp.begin(), out.crisp.end(), lines.begin(), lines.end(),
                 std::back_inserter(crisp));
  out.crisp = std::move(crisp);
  std::vector<int> smooth;
  std::set_difference(out.smooth_turning.begin(), out.smooth_turning.end(),
                      lines.begin(), lines.end(), std::back_inserter(smooth));
  out.smooth_turning = std::move(smooth);
}

// Crease lines (crease_lines.h) are crisp, and no facet lines: each is
// sharper than a smooth surface's facet line can be beside its neighbours.
void AddCreaseLines(const TriMesh& mesh, const MeshMeasures& m,
                    const std::vector<double>& angle, const UrlThresholds& face,
                    const EdgeJudge& judge,
                    const std::vector<Contender>& contenders,
                    const ContrastRules& rules, EdgeContrast& out) {
  std::vector<int> lines = CreaseLineEdges(
      mesh, angle, m.face_angle, face.upper_rad,
      judge.LineContenders(contenders, out.crisp, nullptr), false);
  if (rules.ended_lines) {
    const std::vector<int> ended = CreaseLineEdges(
        mesh, angle, m.face_angle, face.upper_rad,
        judge.LineContenders(contenders, out.crisp, &rules), true,
        rules.sheet_bends ? &out.sheet_bends : nullptr, rules.sheet_corners);
    std::vector<int> both;
    std::set_union(lines.begin(), lines.end(), ended.begin(), ended.end(),
                   std::back_inserter(both));
    lines = std::move(both);
  }
  AddCrisp(lines, out);
}

// Edges between two broad flats (broad_flats.h) lie between two planes of
// the part: no facet lines; crisp where they are contenders.
void AddBroadFlats(const TriMesh& mesh, const MeshMeasures& m,
                   const std::vector<Contender>& contenders,
                   EdgeContrast& out) {
  std::vector<int> contending;
  for (const Contender& c : contenders) contending.push_back(c.edge);
  std::sort(contending.begin(), contending.end());
  std::vector<int> asked;
  std::set_union(contending.begin(), contending.end(),
                 out.smooth_turning.begin(), out.smooth_turning.end(),
                 std::back_inserter(asked));
  const std::vector<int> flats = BroadFlatEdges(mesh, m, asked);
  if (flats.empty()) return;
  out.between_flats = flats;
  std::vector<int> crisp_flats;
  std::set_intersection(flats.begin(), flats.end(), contending.begin(),
                        contending.end(), std::back_inserter(crisp_flats));
  std::vector<int> crisp;
  std::set_union(out.crisp.begin(), out.crisp.end(), crisp_flats.begin(),
                 crisp_flats.end(), std::back_inserter(crisp));
  out.crisp = std::move(crisp);
  std::vector<int> smooth;
  std::set_difference(out.smooth_turning.begin(), out.smooth_turning.end(),
                      flats.begin(), flats.end(), std::back_inserter(smooth));
  out.smooth_turning = std::move(smooth);
}

}  // namespace

absl::StatusOr<EdgeContrast> ClassifyEdgeContrast(
    const TriMesh& mesh, const MeshMeasures& m,
    const std::vector<double>& angle, const UrlThresholds& face,
    const StopToken* stop, const std::vector<int8_t>* convexity,
    const std::vector<uint8_t>* noisy_edge, const ContrastRules& rules,
    const std::vector<int>* among) {
  const EdgeJudge judge(mesh, m, angle, face, convexity, noisy_edge, rules);
  EdgeContrast out;
  std::vector<Contender> contenders;
  std::vector<Candidate> candidates;
  // Scanned apart from the judging: in one loop, the scan costs 3 times.
  RIDGELINE_ASSIGN_OR_RETURN(
      std::vector<int> judged,
      EdgesTaken(mesh.n_edges(), among, stop,
                 [&](int e) { return judge.MayJudge(e); }));
  for (size_t i = 0; i < judged.size(); ++i) {
    if (i % kCheckEvery == 0) RIDGELINE_RETURN_IF_ERROR(CheckStop(stop));
    judge.Judge(judged[i], contenders, candidates);
  }
  std::vector<Candidate> runs;  // With tangent_ends, cut (tangent_ends.h).
  const std::vector<int> ends =
      rules.tangent_ends ? CutUntangentEnds(mesh, m, angle, face.upper_rad,
                                            noisy_edge, candidates, runs)
                         : std::vector<int>{};
  out.smooth_turning =
      SmoothTurning(mesh, rules.tangent_ends ? runs : candidates, angle,
                    rules.trough_middles, noisy_edge);
  DropEdges(ends, out.smooth_turning);
  if (rules.overfolded_runs) {
    DropOverfolded(candidates, angle, noisy_edge, face.upper_rad,
                   out.smooth_turning);
  }
  if (rules.bent_runs) {
    DropBentRuns(mesh, candidates, angle, m.face_angle, noisy_edge,
                 face.upper_rad, out.smooth_turning);
  }
  out.crisp = judge.Crisp(contenders);
  if (rules.crease_lines)
    AddCreaseLines(mesh, m, angle, face, judge, contenders, rules, out);
  if (rules.step_floors) {
    AddCrisp(StepFloorEdges(mesh, m, angle, convexity, noisy_edge,
                            face.upper_rad, contenders, out.crisp),
             out);
  }
  if (rules.broad_flats) AddBroadFlats(mesh, m, contenders, out);
  out.judged = std::move(judged);
  return out;
}

}  // namespace ridgeline
