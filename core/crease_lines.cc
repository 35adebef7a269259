#include "core/crease_lines.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/chamfer_bands.h"
#include "core/disjoint_sets.h"
#include "core/edge_across.h"
#include "core/edge_contrast.h"
#include "core/measures.h"
#include "core/straight_lines.h"

namespace ridgeline {
namespace {

using HalfedgeHandle = TriMesh::HalfedgeHandle;
using VertexHandle = TriMesh::VertexHandle;

// Does the edge of `g` (leaving v) continue the edge of `arriving` (arriving
// at v) as a crease line does: turning by at most kCreaseLineTurnMaxDeg, of
// similar face angle?
bool Continues(const TriMesh& mesh, const std::vector<double>& angle,
               HalfedgeHandle arriving, HalfedgeHandle g) {
  const double max_turn_cos = std::cos(kCreaseLineTurnMaxDeg * kRadPerDeg);
  const double a = angle[mesh.edge_handle(arriving).idx()];
  const double b = angle[mesh.edge_handle(g).idx()];
  return WithinFactor(a, b, kSimilarRatio) &&
         TurningCosine(mesh.point(mesh.from_vertex_handle(arriving)),
                       mesh.point(mesh.to_vertex_handle(arriving)),
                       mesh.point(mesh.to_vertex_handle(g))) >= max_turn_cos;
}

// Has `v` at most kSheetCornerMaxValence edges? Counts no further.
bool WithinValence(const TriMesh& mesh, VertexHandle v) {
  int valence = 0;
  for (auto g = mesh.cvoh_begin(v); g.is_valid(); ++g) {
    if (++valence > kSheetCornerMaxValence) return false;
  }
  return true;
}

// Is the edge of `arriving` sharper than every edge meeting it at its head
// that neither continues it nor is theta_u-strong, by kTransverseRatio? A
// hub's star is not scanned (each of its spokes would scan it again) and
// counts as failing.
bool SharperThanTransverse(const TriMesh& mesh,
                           const std::vector<double>& angle, double upper_rad,
                           HalfedgeHandle arriving,
                           const std::vector<uint8_t>* corner_bends) {
  const VertexHandle v = mesh.to_vertex_handle(arriving);
  if (edge_across::IsHub(mesh, v) &&
      (corner_bends == nullptr || !WithinValence(mesh, v))) {
    return false;
  }
  const double a = angle[mesh.edge_handle(arriving).idx()];
  for (HalfedgeHandle g : mesh.voh_range(v)) {
    if (g == mesh.opposite_halfedge_handle(arriving)) continue;
    const double b = angle[mesh.edge_handle(g).idx()];
    if (b >= upper_rad || b * kTransverseRatio <= a) continue;
    if (corner_bends != nullptr && (*corner_bends)[mesh.edge_handle(g).idx()])
      continue;
    if (!Continues(mesh, angle, arriving, g)) return false;
  }
  return true;
}

// A contender sharper than its two across neighbours together and than the
// transverse edges at both ends.
bool Qualifies(const TriMesh& mesh, const std::vector<double>& angle,
               double upper_rad, const CreaseLineContender& c,
               const std::vector<uint8_t>& sheet_bends) {
  const double a = angle[c.edge];
  if (kCreaseLineSumRatio * (c.side_angle[0] + c.side_angle[1]) >= a) {
    return false;
  }
  if (c.band) return true;
  const HalfedgeHandle h = mesh.halfedge_handle(TriMesh::EdgeHandle(c.edge), 0);
  // Sheet corners: another sheet bend meeting a sheet bend's end is the
  // next bend of the same sheet, no facet line crossing it.
  const std::vector<uint8_t>* corner_bends =
      c.unexplained && !sheet_bends.empty() ? &sheet_bends : nullptr;
  return SharperThanTransverse(mesh, angle, upper_rad, h, corner_bends) &&
         SharperThanTransverse(mesh, angle, upper_rad,
                               mesh.opposite_halfedge_handle(h), corner_bends);
}

// What is known of one line (by its root in the union of edges).
struct LineTally {
  int edges = 0;
  int joins = 0;
  int line_point_joins = 0;
  int bent_joins = 0;
  int ends = 0;
  int strong_ends = 0;
  int unframed = 0;  // Edges neither beside a flat nor flanked.
  int beside = 0;    // Edges beside a flat.
};

// Does a theta_u-strong edge meet v? A hub's star is not scanned.
bool OnStrongEdge(const TriMesh& mesh, const std::vector<double>& angle,
                  double upper_rad, VertexHandle v, bool scan_hub) {
  if (edge_across::IsHub(mesh, v) && !(scan_hub && WithinValence(mesh, v))) {
    return false;
  }
  for (HalfedgeHandle g : mesh.voh_range(v)) {
    if (angle[mesh.edge_handle(g).idx()] >= upper_rad) return true;
  }
  return false;
}

// How an ended line's edge lies (CreaseLineEdges' `framed`).
constexpr uint8_t kUnframed = 0;
constexpr uint8_t kBesideFlat = 1;
constexpr uint8_t kFlanked = 2;

// The tallies of `edges` (tally[i] for edges[i]) summed per line, with
// each line's ends (vertices where no join was made) and how many of them
// lie on a theta_u-strong edge; indexed by the line's root in `lines`.
std::vector<LineTally> PerLine(
    const TriMesh& mesh, const std::vector<double>& angle, double upper_rad,
    const std::vector<int>& edges, const std::vector<uint8_t>& framed,
    const std::vector<LineTally>& tally, const std::vector<uint8_t>& joined,
    const std::vector<uint8_t>& corner_bends, DisjointSets& lines) {
  std::vector<LineTally> per_line(edges.size());
  for (size_t i = 0; i < edges.size(); ++i) {
    LineTally& t = per_line[lines.Find(i)];
    t.edges += tally[i].edges;
    t.joins += tally[i].joins;
    t.line_point_joins += tally[i].line_point_joins;
    t.bent_joins += tally[i].bent_joins;
    t.unframed += framed[i] == kUnframed;
    t.beside += framed[i] == kBesideFlat;
    for (int k = 0; k < 2; ++k) {
      const VertexHandle v = mesh.to_vertex_handle(
          mesh.halfedge_handle(TriMesh::EdgeHandle(edges[i]), k));
      if (joined[v.idx()]) continue;
      ++t.ends;
      t.strong_ends +=
          OnStrongEdge(mesh, angle, upper_rad, v,
                       !corner_bends.empty() && corner_bends[edges[i]]);
    }
  }
  return per_line;
}

// How contender c's edge lies (CreaseLineEdges' `framed`).
uint8_t Framing(const CreaseLineContender& c) {
  return c.beside_flat ? kBesideFlat : c.flanked ? kFlanked : kUnframed;
}

// Sheet corners (`on`): 1 for each edge of an `unexplained` contender
// (sheet bends, header); empty when there is none (most meshes) or off.
std::vector<uint8_t> SheetBends(
    const TriMesh& mesh, const std::vector<CreaseLineContender>& contenders,
    bool on) {
  std::vector<uint8_t> out;
  for (const CreaseLineContender& c : contenders) {
    if (!on) break;
    if (!c.unexplained) continue;
    if (out.empty()) out.assign(mesh.n_edges(), 0);
    out[c.edge] = 1;
  }
  return out;
}

}  // namespace

CreaseLineContender EndedLineContender(const TriMesh& mesh,
                                       const std::vector<double>& face_angle,
                                       double angle, double upper_rad, int edge,
                                       const edge_across::Neighbour (&side)[2],
                                       const SideBends* bends) {
  CreaseLineContender l{edge, {side[0].angle, side[1].angle}};
  bool flat[2] = {false, false};
  bool unlike[2] = {false, false};
  for (int k = 0; k < 2; ++k) {
    const edge_across::Neighbour& n = side[k];
    flat[k] = n.edge >= 0 && n.angle >= upper_rad &&
              !SharesVertex(mesh, face_angle, edge, n.edge);
    if (bends != nullptr && !flat[k]) {
      unlike[k] = n.edge >= 0 && n.angle < upper_rad &&
                  WithinFactor(n.angle, angle, kSimilarRatio) &&
                  bends->side[k] != 0 && bends->edge != 0 &&
                  bends->side[k] != bends->edge;
      flat[k] = unlike[k];
    }
    if (flat[k]) l.side_angle[k] = 0;
  }
  for (int k = 0; k < 2; ++k) {
    l.beside_flat |=
        flat[k] &&
        (unlike[1 - k] || side[1 - k].angle * kEndedLineFoldRatio < angle);
  }
  // No side explains the turning (sheet bends); flanked when neither side
  // is unlike (an unlike side makes the edge beside_flat).
  l.unexplained = flat[0] && flat[1];
  l.flanked = !l.beside_flat && l.unexplained;
  return l;
}

CreaseLineContender EndedLineContender(const TriMesh& mesh,
                                       const MeshMeasures& m,
                                       const std::vector<int8_t>* convexity,
                                       bool unlike, bool flanked, bool bands,
                                       double angle, double upper_rad, int edge,
                                       const edge_across::Neighbour (&side)[2],
                                       bool beads) {
  auto bend = [&](int e) {
    return convexity != nullptr ? (*convexity)[e] : EdgeConvexity(mesh, m, e);
  };
  SideBends bends{0, {0, 0}};
  if (unlike) {
    bends.edge = bend(edge);
    for (int k = 0; k < 2; ++k) {
      if (side[k].edge >= 0) bends.side[k] = bend(side[k].edge);
    }
  }
  CreaseLineContender l =
      EndedLineContender(mesh, m.face_angle, angle, upper_rad, edge, side,
                         unlike ? &bends : nullptr);
  l.flanked &= flanked;
  if (bands && !l.unexplained &&
      OnChamferBand(mesh, m, convexity, upper_rad, edge, angle, side, beads)) {
    l.side_angle[0] = l.side_angle[1] = 0;
    l.beside_flat = l.unexplained = l.band = true;
    l.flanked = false;
  }
  return l;
}

std::vector<int> CreaseLineEdges(
    const TriMesh& mesh, const std::vector<double>& angle,
    const std::vector<double>& face_angle, double upper_rad,
    const std::vector<CreaseLineContender>& contenders, bool ended_only,
    std::vector<int>* unexplained, bool sheet_corners) {
  // slot[e]: e's place in `edges` (-1: does not qualify). Tallies and
  // joins are kept per qualifying edge, not per mesh edge: a few of them
  // against the whole mesh's edges. The slots are filled only when some
  // edge qualifies (a clean mesh often has none): the fill is one write
  // per mesh edge.
  std::vector<int> edges;
  std::vector<uint8_t> framed, bare;
  const std::vector<uint8_t> sheet_bends =
      SheetBends(mesh, contenders, sheet_corners && ended_only);
  for (const CreaseLineContender& c : contenders) {
    if (Qualifies(mesh, angle, upper_rad, c, sheet_bends)) {
      edges.push_back(c.edge);
      bare.push_back(c.unexplained);
      framed.push_back(Framing(c));
    }
  }
  if (edges.empty()) return {};
  std::vector<int> slot(mesh.n_edges(), -1);
  for (size_t i = 0; i < edges.size(); ++i) {
    slot[edges[i]] = static_cast<int>(i);
  }
  // Join where exactly two qualifying edges meet and continue each other.
  DisjointSets lines(edges.size());
  std::vector<LineTally> tally(edges.size());
  std::vector<uint8_t> seen(mesh.n_vertices(), 0);
  std::vector<uint8_t> joined(mesh.n_vertices(), 0);
  const double straight_cos = std::cos(kCreaseLineStraightDeg * kRadPerDeg);
  for (size_t i = 0; i < edges.size(); ++i) {
    ++tally[i].edges;
    for (int k = 0; k < 2; ++k) {
      const HalfedgeHandle arriving =
          mesh.halfedge_handle(TriMesh::EdgeHandle(edges[i]), k);
      const VertexHandle v = mesh.to_vertex_handle(arriving);
      if (seen[v.idx()] || edge_across::IsHub(mesh, v)) continue;
      seen[v.idx()] = 1;
      HalfedgeHandle leaving[3];
      int n = 0;
      for (HalfedgeHandle g : mesh.voh_range(v)) {
        if (slot[mesh.edge_handle(g).idx()] >= 0 && n < 3) leaving[n++] = g;
      }
      if (n != 2) continue;
      const HalfedgeHandle in = mesh.opposite_halfedge_handle(leaving[0]);
      if (!Continues(mesh, angle, in, leaving[1])) continue;
      const int a = slot[mesh.edge_handle(leaving[0]).idx()];
      const int b = slot[mesh.edge_handle(leaving[1]).idx()];
      lines.Union(a, b);
      joined[v.idx()] = 1;
      // The join is credited to the earlier edge; summed per line below.
      LineTally& t = tally[std::min(a, b)];
      ++t.joins;
      t.bent_joins +=
          TurningCosine(mesh.point(mesh.from_vertex_handle(in)), mesh.point(v),
                        mesh.point(mesh.to_vertex_handle(leaving[1]))) <
          straight_cos;
      t.line_point_joins += LineEdgesAt(mesh, face_angle, v.idx())[0] >= 0;
    }
  }
  const std::vector<LineTally> per_line = PerLine(
      mesh, angle, upper_rad, edges, framed, tally, joined, sheet_bends, lines);
  std::vector<int> out;
  for (size_t i = 0; i < edges.size(); ++i) {
    const LineTally& t = per_line[lines.Find(i)];
    const bool closed = t.joins == t.edges && t.edges >= 3;
    const bool ended = t.ends == 2 && t.strong_ends == 2 && t.bent_joins == 0 &&
                       t.unframed == 0 && t.beside > 0;
    const bool long_line = t.edges - t.line_point_joins >= kCreaseLineMinEdges;
    if (ended_only ? ended : closed || long_line) {
      out.push_back(edges[i]);
      if (unexplained != nullptr && ended_only && bare[i]) {
        unexplained->push_back(edges[i]);
      }
    }
  }
  return out;
}

}  // namespace ridgeline
