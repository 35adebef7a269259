#include "core/corner_connectors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "absl/container/flat_hash_map.h"
#include "absl/container/flat_hash_set.h"
#include "core/angles.h"
#include "core/edge_across.h"
#include "core/edge_contrast.h"
#include "core/far_rims.h"
#include "core/measures.h"
#include "core/straight_lines.h"
#include "core/tangent_ends.h"
#include "core/trihedral_corners.h"
#include "core/true_face_angle.h"

namespace ridgeline {
namespace {

// A corner end's partner: none needed, or no corner at all.
constexpr int kAlone = -1;
constexpr int kNone = -2;

// A connector's edges from end to end, and the partner edge each end needs
// (a shallow crease that must itself be a connector), or kAlone.
struct Line {
  std::vector<int> edges;
  std::array<int, 2> partner = {kAlone, kAlone};
};

// Drops each line whose partner at either end starts or ends no kept line,
// until none is dropped: a pair of shallow creases at a corner stands only
// together.
void KeepPaired(std::vector<Line>& lines) {
  for (bool dropped = true; dropped;) {
    absl::flat_hash_set<int> ends;
    for (const Line& line : lines) {
      ends.insert(line.edges.front());
      ends.insert(line.edges.back());
    }
    const size_t before = lines.size();
    lines.erase(std::remove_if(lines.begin(), lines.end(),
                               [&](const Line& line) {
                                 for (int p : line.partner) {
                                   if (p != kAlone && !ends.count(p)) {
                                     return true;
                                   }
                                 }
                                 return false;
                               }),
                lines.end());
    dropped = lines.size() != before;
  }
}

using HalfedgeHandle = TriMesh::HalfedgeHandle;
using VertexHandle = TriMesh::VertexHandle;

class ConnectorSearch {
 public:
  ConnectorSearch(const TriMesh& mesh, const std::vector<double>& crease,
                  const std::vector<OpenMesh::Vec3d>& face_normal,
                  const std::vector<double>& angle_defect,
                  const UrlThresholds& face,
                  const std::vector<uint8_t>& feature,
                  const std::vector<int>& rank,
                  const std::vector<uint8_t>* noisy_vertex, bool junctions,
                  bool pairs, bool far_rims, bool open_ends, bool planar_ends,
                  bool round_rivals)
      : mesh_(mesh),
        crease_(crease),
        face_normal_(face_normal),
        angle_defect_(angle_defect),
        face_(face),
        feature_(feature),
        rank_(rank),
        noisy_vertex_(noisy_vertex),
        junctions_(junctions),
        pairs_(pairs),
        far_rims_(far_rims),
        open_ends_(open_ends),
        planar_ends_(planar_ends),
        round_rivals_(round_rivals) {}

  // The connector's edges leaving v by halfedge h (from v to the far end,
  // ascending vertex order between the ends so each line is found once),
  // and the partner at each end (kAlone: none), or no edges.
  Line From(HalfedgeHandle h) const {
    const int v = mesh_.from_vertex_handle(h).idx();
    Line found;
    std::vector<int>& line = found.edges;
    int at = v, edge = mesh_.edge_handle(h).idx();
    for (int step = 0; step <= kMaxLineSteps; ++step) {
      if (feature_[edge] || !Shallow(edge)) return {};
      line.push_back(edge);
      at = OtherEnd(edge, at);
      // With junctions a hub may end the line, and is taken for no line
      // point: scanning its star per arriving line would be quadratic (its
      // own star is summed once, StarAt).
      if (junctions_ && edge_across::IsHub(mesh_, VertexHandle(at))) break;
      const std::array<int, 2> on = LineEdgesAt(mesh_, crease_, at);
      if (on[0] != edge && on[1] != edge) break;
      edge = on[0] == edge ? on[1] : on[0];
    }
    if (at <= v || !Qualifies(at)) return {};
    found.partner = {Corner(v, line.front()), Corner(at, line.back())};
    if (found.partner[0] == kNone || found.partner[1] == kNone) return {};
    return found;
  }

  // Crisp's contrast (EdgeJudge::StandsOut in edge_contrast.cc), by the true
  // face angles `face_angle` (a run's flattened facet lines must still speak
  // against their last one): no side of e turns by more than A / r unless its
  // neighbour is theta_u-strong or lies more than kBandWidthRatio times as
  // far as the other side reaches. With far_rims (far_connectors), a rival
  // across a plane (FarAcrossPlane: a band kFarRimAspect times as wide as
  // e's line is long, a theta_u-strong crease apart from e on the other
  // side) counts for nothing either, as in crisp's own contrast: a
  // polygon-cut plate's two like bends either side of one flat face.
  bool StandsOut(const std::vector<double>& face_angle, int e) const {
    const auto h0 = mesh_.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    const double len = mesh_.calc_edge_length(h0);
    if (!(len > 0)) return false;
    const OpenMesh::Vec3d dir = (mesh_.point(mesh_.to_vertex_handle(h0)) -
                                 mesh_.point(mesh_.from_vertex_handle(h0))) /
                                len;
    const double a = face_angle[e];
    const double min_cos = std::cos(kAcrossMaxDeg * kRadPerDeg);
    const HalfedgeHandle h[2] = {h0, mesh_.opposite_halfedge_handle(h0)};
    edge_across::Neighbour side[2];
    for (int k = 0; k < 2; ++k) {
      side[k] = edge_across::Across(mesh_, face_angle, face_angle, h[k], dir,
                                    min_cos, a, false);
    }
    for (int k = 0; k < 2; ++k) {
      const edge_across::Neighbour& n = side[k];
      if (n.edge < 0 || n.angle * face_.ratio <= a ||
          n.angle >= face_.upper_rad) {
        continue;
      }
      if (n.width > kBandWidthRatio * side[1 - k].width) continue;
      if (far_rims_ && FarAcrossPlane(mesh_, face_angle, e, n, side[1 - k],
                                      face_.upper_rad, true)) {
        continue;
      }
      if (round_rivals_ && RoundRival(face_angle, e, a, n)) continue;
      return false;
    }
    return true;
  }

  // May v end a connector: two feature edges (or three, with junctions),
  // no noise, no hub (with junctions, a hub will do: CAD exports fan a
  // chamfer's top from its corner)?
  bool Qualifies(int v) const {
    const VertexHandle vh(v);
    const bool rank = rank_[v] == 2 || (junctions_ && rank_[v] == 3) ||
                      (open_ends_ && rank_[v] == 1);
    return rank && !mesh_.is_boundary(vh) &&
           (junctions_ || !edge_across::IsHub(mesh_, vh)) &&
           !(noisy_vertex_ != nullptr && (*noisy_vertex_)[v]);
  }

 private:
  // Is the rival n (across from e, whose face angle is a) a facet line of a
  // round (round_rivals): beyond it, on its face away from e, a like line
  // (face angles within kSimilarRatio) over a band within kBandWidthRatio of
  // n's, such that the round, ending at e as at its tangent line, would make
  // of e under 1 / kTangentEndRatio of a (tangent_ends.h: the band of width
  // w beside n takes n's fold times w / (w + w'))?
  bool RoundRival(const std::vector<double>& face_angle, int e, double a,
                  const edge_across::Neighbour& n) const {
    const auto g = mesh_.halfedge_handle(TriMesh::EdgeHandle(n.edge), 0);
    const auto h = mesh_.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    const double len = mesh_.calc_edge_length(g);
    if (!(len > 0) || mesh_.is_boundary(mesh_.edge_handle(g))) return false;
    const OpenMesh::Vec3d dir = (mesh_.point(mesh_.to_vertex_handle(g)) -
                                 mesh_.point(mesh_.from_vertex_handle(g))) /
                                len;
    // n's face away from e: the one whose far vertex lies farther from e's
    // line.
    const HalfedgeHandle g1 = mesh_.opposite_halfedge_handle(g);
    const HalfedgeHandle away =
        LineDistanceTo(h, FarVertex(g)) >= LineDistanceTo(h, FarVertex(g1))
            ? g
            : g1;
    const edge_across::Neighbour m = edge_across::Across(
        mesh_, face_angle, face_angle, away, dir,
        std::cos(kAcrossMaxDeg * kRadPerDeg), n.angle, false);
    if (m.edge < 0 || m.angle > kSimilarRatio * n.angle ||
        n.angle > kSimilarRatio * m.angle ||
        m.width > kBandWidthRatio * n.width ||
        n.width > kBandWidthRatio * m.width) {
      return false;
    }
    const double share = n.angle * n.width / (n.width + m.width);
    return a >= kTangentEndRatio * share;
  }

  VertexHandle FarVertex(HalfedgeHandle g) const {
    return mesh_.to_vertex_handle(mesh_.next_halfedge_handle(g));
  }

  // Distance from the line through halfedge h's edge to vertex v.
  double LineDistanceTo(HalfedgeHandle h, VertexHandle v) const {
    const OpenMesh::Vec3d p = mesh_.point(mesh_.from_vertex_handle(h));
    const OpenMesh::Vec3d d = mesh_.point(mesh_.to_vertex_handle(h)) - p;
    const OpenMesh::Vec3d q = mesh_.point(v) - p;
    const double dd = OpenMesh::dot(d, d);
    if (!(dd > 0)) return 0;
    return (q - d * (OpenMesh::dot(q, d) / dd)).norm();
  }

  int OtherEnd(int e, int v) const {
    const auto h = mesh_.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    const int a = mesh_.from_vertex_handle(h).idx();
    return a == v ? mesh_.to_vertex_handle(h).idx() : a;
  }

  bool Shallow(int e) const {
    return crease_[e] >= face_.Floor(kCrispMinDeg) &&
           crease_[e] < face_.upper_rad;
  }

  // Is v a corner the line's edge `e` must bend: the feature edges and e
  // the only bent edges (the rest flat together by A(e) / ratio), and
  // - two feature edges: |d| the excess of three flat sectors (e and the
  //   two), at least kCrispMinDeg; with junctions, a smaller |d| will do
  //   where the two turn by kTrihedralMinTurnDeg or more (two creases
  //   between flat sectors lie on one line: a turn needs a third);
  // - three (junctions only): |d| at least kCrispMinDeg and not the excess
  //   of the three, so flat sectors need a fourth crease.
  // With pairs, a rank-2 end bent by one more shallow edge beside the line
  // may be a corner of four (Partner): then the partner edge is returned.
  // With open_ends too, an open end (one feature edge) may be a corner of
  // three planes with one more shallow edge (OpenEndPartner), returned.
  // Otherwise kAlone for a corner, kNone for none.
  int Corner(int v, int e) const {
    const Star star = StarAt(v);
    if (!star.closed) return kNone;
    const double a = TrueFaceAngle(mesh_, face_normal_, e);
    std::array<double, 4> angle = {a, 0, 0, 0};
    for (int k = 0; k < 3; ++k) angle[k + 1] = star.angle[k];
    const int creases = star.features + 1;
    if (creases == 2) {
      return open_ends_ && pairs_ ? OpenEndPartner(v, e, star) : kNone;
    }
    const double sector_turning = star.turning - a;
    if (sector_turning * kTrihedralSectorRatio > a) {
      return creases == 3 && pairs_ ? Partner(v, e, star) : kNone;
    }
    const auto& far = star.far;
    const double defect = std::fabs(angle_defect_[v]);
    const double floor = face_.Floor(kCrispMinDeg);
    const double tolerance = kTrihedralDefectTolerance * defect;
    if (creases == 3) {
      const double excess = SphericalExcess(angle[0], angle[1], angle[2]);
      if (!(excess > 0) || std::fabs(defect - excess) > tolerance) {
        return kNone;
      }
      const bool turns = junctions_ && Turns(v, far[0], far[1]);
      // Three planes make a corner whatever its defect (planar_ends).
      const bool planes =
          planar_ends_ && sector_turning <= kFlatBandMaxDeg * kRadPerDeg;
      return defect >= floor || turns || planes ? kAlone : kNone;
    }
    if (creases != 4 || !junctions_ || defect < floor) return kNone;
    const double kept = SphericalExcess(angle[1], angle[2], angle[3]);
    return kept > 0 && std::fabs(defect - kept) <= tolerance ? kNone : kAlone;
  }

  // What v's star holds: its feature edges' true face angles and far ends
  // (the first three), the summed true face angles of its other edges, and
  // whether every edge has two faces. Summed once per vertex, so that the
  // lines ending at a hub cost O(1) each after the first.
  struct Star {
    std::array<double, 3> angle = {0, 0, 0};
    std::array<int, 3> far = {-1, -1, -1};
    int features = 0;
    double turning = 0;
    bool closed = true;
  };

  // Kept by vertex in a map: only the ends of candidate lines are asked,
  // a few per curve corner, not a table the size of the mesh.
  Star StarAt(int v) const {
    const auto [it, inserted] = star_.try_emplace(v);
    Star& star = it->second;
    if (!inserted) return star;
    for (auto h : mesh_.voh_range(VertexHandle(v))) {
      const int g = mesh_.edge_handle(h).idx();
      const double b = TrueFaceAngle(mesh_, face_normal_, g);
      if (b < 0) star.closed = false;
      if (!feature_[g]) {
        star.turning += b;
      } else if (star.features < 3) {
        star.far[star.features] = mesh_.to_vertex_handle(h).idx();
        star.angle[star.features++] = b;
      }
    }
    return star;
  }

  // Do the creases to far ends f and g turn at v by kTrihedralMinTurnDeg?
  bool Turns(int v, int f, int g) const {
    return TurningAngle(mesh_.point(VertexHandle(f)),
                        mesh_.point(VertexHandle(v)),
                        mesh_.point(VertexHandle(g))) >=
           kTrihedralMinTurnDeg * kRadPerDeg;
  }

  // The shallow edge g beside the line's edge e at a rank-2 end v such that
  // the kept two, e and g meet as four flat sectors: every other edge
  // turns together by at most 1 / kTrihedralSectorRatio of the lesser of
  // e and g, |d| is at least kCrispMinDeg and not the excess of e and the
  // kept two (three creases would leave the fourth sector bent). kNone if
  // there is none. Not at a hub: its star would be scanned per line.
  int Partner(int v, int e, const Star& star) const {
    const FlatSectors s = FlatSectorsAt(v, e, star);
    if (s.g == kNone) return kNone;
    const double excess = SphericalExcess(s.a, star.angle[0], star.angle[1]);
    return ExcessMatches(excess, s.defect) ? kNone : s.g;
  }

  // The shallow edge g beside the line's edge e at an open end v (one
  // feature edge) such that the kept edge, e and g meet as three flat
  // sectors: every other edge turns together by at most 1 /
  // kTrihedralSectorRatio of the lesser of e and g, |d| is at least
  // kCrispMinDeg and within kTrihedralDefectTolerance of the excess of the
  // three face angles. kNone if there is none. Not at a hub.
  int OpenEndPartner(int v, int e, const Star& star) const {
    const FlatSectors s = FlatSectorsAt(v, e, star);
    if (s.g == kNone) return kNone;
    const double excess = SphericalExcess(s.a, s.b, star.angle[0]);
    return ExcessMatches(excess, s.defect) ? s.g : kNone;
  }

  // What Partner and OpenEndPartner both ask first: the shallow strongest
  // other edge g at v (not a hub) with e's angle a and g's b, where the
  // rest of the star turns by at most 1 / kTrihedralSectorRatio of the
  // lesser and |d| reaches kCrispMinDeg. g is kNone if any of it fails.
  struct FlatSectors {
    int g = kNone;
    double a = 0, b = 0, defect = 0;
  };
  FlatSectors FlatSectorsAt(int v, int e, const Star& star) const {
    if (edge_across::IsHub(mesh_, VertexHandle(v))) return {};
    const auto [g, b] = LargestOther(v, e);
    if (g == kNone || !Shallow(g)) return {};
    const double a = TrueFaceAngle(mesh_, face_normal_, e);
    const double rest = star.turning - a - b;
    if (rest * kTrihedralSectorRatio > std::min(a, b)) return {};
    const double defect = std::fabs(angle_defect_[v]);
    if (defect < face_.Floor(kCrispMinDeg)) return {};
    return {g, a, b, defect};
  }

  // Is |d| within kTrihedralDefectTolerance of a positive excess?
  static bool ExcessMatches(double excess, double defect) {
    return excess > 0 &&
           std::fabs(defect - excess) <= kTrihedralDefectTolerance * defect;
  }

  // The non-feature edge at v other than e with the largest true face
  // angle, and that angle; kNone if there is none.
  std::pair<int, double> LargestOther(int v, int e) const {
    int g = kNone;
    double b = 0;
    for (auto h : mesh_.voh_range(VertexHandle(v))) {
      const int k = mesh_.edge_handle(h).idx();
      if (feature_[k] || k == e) continue;
      const double t = TrueFaceAngle(mesh_, face_normal_, k);
      if (t > b) g = k, b = t;
    }
    return {g, b};
  }

  const TriMesh& mesh_;
  const std::vector<double>& crease_;
  const std::vector<OpenMesh::Vec3d>& face_normal_;
  const std::vector<double>& angle_defect_;
  const UrlThresholds& face_;
  const std::vector<uint8_t>& feature_;
  const std::vector<int>& rank_;
  const std::vector<uint8_t>* noisy_vertex_;
  const bool junctions_;
  const bool pairs_;
  const bool far_rims_;
  const bool open_ends_;
  const bool planar_ends_;
  const bool round_rivals_;
  mutable absl::flat_hash_map<int, Star> star_;
};

}  // namespace

std::vector<int> CornerConnectorEdges(
    const TriMesh& mesh, const std::vector<double>& crease_angle,
    const std::vector<OpenMesh::Vec3d>& face_normal,
    const std::vector<double>& angle_defect, const UrlThresholds& face,
    const std::vector<int>& feature_edges,
    const std::vector<uint8_t>* noisy_vertex, bool junctions, bool pairs,
    bool far_rims, bool open_ends, bool planar_ends, bool round_rivals) {
  std::vector<uint8_t> feature(mesh.n_edges(), 0);
  std::vector<int> rank(mesh.n_vertices(), 0);
  std::vector<int> ends;
  for (int e : feature_edges) {
    feature[e] = 1;
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    for (const VertexHandle v :
         {mesh.from_vertex_handle(h), mesh.to_vertex_handle(h)}) {
      if (++rank[v.idx()] == (open_ends ? 1 : 2)) ends.push_back(v.idx());
    }
  }
  std::sort(ends.begin(), ends.end());
  const ConnectorSearch search(mesh, crease_angle, face_normal, angle_defect,
                               face, feature, rank, noisy_vertex, junctions,
                               pairs, far_rims, open_ends, planar_ends,
                               round_rivals);
  std::vector<Line> lines;
  for (int v : ends) {
    if (!search.Qualifies(v)) continue;
    for (auto h : mesh.voh_range(VertexHandle(v))) {
      Line line = search.From(h);
      if (!line.edges.empty()) lines.push_back(std::move(line));
    }
  }
  if (lines.empty()) return {};
  // The true face angles, once and only when some line has corners at both
  // ends (most meshes have none); boundary edges at pi, as in the measures.
  std::vector<double> face_angle(mesh.n_edges());
  for (size_t e = 0; e < mesh.n_edges(); ++e) {
    const double t = TrueFaceAngle(mesh, face_normal, static_cast<int>(e));
    face_angle[e] = t < 0 ? M_PI : t;
  }
  lines.erase(std::remove_if(lines.begin(), lines.end(),
                             [&](const Line& line) {
                               return !std::all_of(
                                   line.edges.begin(), line.edges.end(),
                                   [&](int e) {
                                     return search.StandsOut(face_angle, e);
                                   });
                             }),
              lines.end());
  KeepPaired(lines);
  std::vector<int> out;
  for (const Line& line : lines) {
    out.insert(out.end(), line.edges.begin(), line.edges.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace ridgeline
