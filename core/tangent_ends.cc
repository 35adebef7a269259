#include "core/tangent_ends.h"

#include <algorithm>
#include <iterator>
#include <utility>

#include "core/broad_flats.h"
#include "core/edge_contrast.h"

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;
using HalfedgeHandle = TriMesh::HalfedgeHandle;

bool Noisy(const std::vector<uint8_t>* noisy_edge, int e) {
  return noisy_edge != nullptr && (*noisy_edge)[e];
}

// The side (0: the face of e's halfedge 0, 1: of its halfedge 1) of e away
// from edge g: the face whose far vertex lies less toward g's midpoint.
int SideAwayFrom(const TriMesh& mesh, int e, int g) {
  const Vec3 toward = mesh.calc_edge_midpoint(TriMesh::EdgeHandle(g)) -
                      mesh.calc_edge_midpoint(TriMesh::EdgeHandle(e));
  double reach[2] = {0, 0};
  for (int j = 0; j < 2; ++j) {
    const HalfedgeHandle h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), j);
    const Vec3 a = mesh.point(mesh.from_vertex_handle(h));
    const Vec3 d = (mesh.point(mesh.to_vertex_handle(h)) - a).normalized();
    const Vec3 r =
        mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h))) - a;
    const Vec3 out = r - dot(r, d) * d;  // Into the face, normal to e.
    const double n = out.norm();
    reach[j] = n > 0 ? dot(out, toward) / n : 0;
  }
  return reach[0] < reach[1] ? 0 : 1;
}

// The candidate of edge e in a list sorted by edge, or null; const or not.
template <typename Candidates>
auto Find(Candidates& candidates, int e) -> decltype(&candidates[0]) {
  auto it = std::lower_bound(
      candidates.begin(), candidates.end(), e,
      [](const RunCandidate& c, int edge) { return c.edge < edge; });
  return it != candidates.end() && it->edge == e ? &*it : nullptr;
}

// The width of the band beyond e, on its side away from g, that the round
// through g may take in as a chord of its own (0: none, a plane of the part
// there), or -1 when the round may go on there (a like line across that
// face, and no broad flat). A broad flat is a plane of the part; a band
// with no like line across it (none, or an unlike or theta_u-strong one at
// its far side) is a chord when no more than kBandWidthRatio times as wide
// as the round's band next to e (`near`), as the run rules read a run.
double BandBeyond(const TriMesh& mesh, const MeshMeasures& measures,
                  const std::vector<RunCandidate>& candidates, int e, int g,
                  double near) {
  const RunCandidate* c = Find(candidates, e);
  if (c == nullptr) return -1;
  const int far = SideAwayFrom(mesh, e, g);
  const bool like = c->side[far] >= 0;
  if (InBroadFlat(mesh, measures,
                  mesh.halfedge_handle(TriMesh::EdgeHandle(e), far),
                  kTangentFlatFaces)) {
    return 0;
  }
  if (like) return -1;
  const double w = c->side_width[far];
  return w > kBandWidthRatio * near ? 0 : w;
}

}  // namespace

std::vector<int> CutUntangentEnds(const TriMesh& mesh,
                                  const MeshMeasures& measures,
                                  const std::vector<double>& angle,
                                  double min_angle_rad,
                                  const std::vector<uint8_t>* noisy_edge,
                                  const std::vector<RunCandidate>& candidates,
                                  std::vector<RunCandidate>& runs) {
  struct Cut {
    int middle, k, end;
  };
  std::vector<Cut> cuts;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const RunCandidate& g = candidates[i];
    if (g.side[0] < 0 || g.side[1] < 0 || Noisy(noisy_edge, g.edge)) continue;
    const double total = g.side_width[0] + g.side_width[1];
    if (!(total > 0)) continue;
    for (int k = 0; k < 2; ++k) {
      const int e = g.side[k];
      if (angle[e] < min_angle_rad || Noisy(noisy_edge, e)) continue;
      // The round's turning per unit width, and e's fold as its line.
      const double per_width = 2 * angle[g.edge] / total;
      // Cheap first: even as a tangent line's, e folds too much?
      if (!(angle[e] > kTangentEndRatio * per_width * g.side_width[k] / 2))
        continue;
      const double beyond =
          BandBeyond(mesh, measures, candidates, e, g.edge, g.side_width[k]);
      if (beyond < 0) continue;
      const double as_line = per_width * (g.side_width[k] + beyond) / 2;
      if (!(angle[e] > kTangentEndRatio * as_line)) continue;
      cuts.push_back({static_cast<int>(i), k, e});
    }
  }
  runs = candidates;
  std::vector<int> ends;
  for (const Cut& cut : cuts) {
    RunCandidate& g = runs[cut.middle];
    ends.push_back(cut.end);
    // e is no member of g's run, either way.
    if (RunCandidate* end = Find(runs, cut.end)) {
      for (int& s : end->side) {
        if (s == g.edge) s = -1;
      }
    }
    g.side[cut.k] = -1;
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  return ends;
}

void DropEdges(const std::vector<int>& edges, std::vector<int>& from) {
  if (edges.empty()) return;
  std::vector<int> kept;
  std::set_difference(from.begin(), from.end(), edges.begin(), edges.end(),
                      std::back_inserter(kept));
  from = std::move(kept);
}

}  // namespace ridgeline
