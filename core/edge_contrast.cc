#include "core/edge_contrast.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/angles.h"
#include "core/local_noise.h"

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;
using HalfedgeHandle = TriMesh::HalfedgeHandle;

constexpr size_t kCheckEvery = 1 << 14;
// See MarkSteadyMiddles.
constexpr double kBeyondFactor = 1.5;

struct Neighbour {
  int edge = -1;
  double angle = 0;
  // Distance from e's line to the far corner of the side's face: the width
  // of the facet band between e and its neighbour.
  double width = 0;
};

// The strongest near-parallel edge across face `inside` (a halfedge of e
// whose face is that side), see the header.
Neighbour Across(const TriMesh& mesh, const std::vector<double>& angle,
                 HalfedgeHandle inside, const Vec3& dir, double min_cos) {
  Neighbour best;
  const int e = mesh.edge_handle(inside).idx();
  auto consider = [&](HalfedgeHandle g) {
    const int ge = mesh.edge_handle(g).idx();
    if (ge == e) return;
    const Vec3 d = mesh.point(mesh.to_vertex_handle(g)) -
                   mesh.point(mesh.from_vertex_handle(g));
    const double len = d.norm();
    if (!(len > 0) || std::fabs(OpenMesh::dot(d, dir)) < min_cos * len) return;
    const double a = angle[ge];
    if (best.edge < 0 || a > best.angle) best = Neighbour{ge, a};
  };
  const HalfedgeHandle n1 = mesh.next_halfedge_handle(inside);
  const HalfedgeHandle n2 = mesh.next_halfedge_handle(n1);
  consider(n1);
  consider(n2);
  const auto opposite_vertex = mesh.to_vertex_handle(n1);
  const double width =
      OpenMesh::cross(mesh.point(opposite_vertex) -
                          mesh.point(mesh.from_vertex_handle(inside)),
                      dir)
          .norm();
  for (auto g : mesh.voh_range(opposite_vertex)) {
    if (g == n2 || mesh.opposite_halfedge_handle(g) == n1) continue;
    consider(g);
  }
  best.width = width;
  return best;
}

// Does the edge of `h` (face angle a) continue nearly straight, at either
// end, into an edge of similar face angle? A crease is a line of such
// edges; the stray facet edges of an irregularly cut small cylinder are not.
bool ContinuesStraight(const TriMesh& mesh, const std::vector<double>& angle,
                       HalfedgeHandle h, double a) {
  const double min_cos = std::cos(DegToRad(kAlongMaxDeg));
  for (auto arriving : {h, mesh.opposite_halfedge_handle(h)}) {
    const auto v = mesh.to_vertex_handle(arriving);
    const Vec3& pu = mesh.point(mesh.from_vertex_handle(arriving));
    const Vec3& pv = mesh.point(v);
    for (auto g : mesh.voh_range(v)) {
      if (g == mesh.opposite_halfedge_handle(arriving)) continue;
      const double b = angle[mesh.edge_handle(g).idx()];
      if (b * kSimilarRatio < a || a * kSimilarRatio < b) continue;
      if (TurningCosine(pu, pv, mesh.point(mesh.to_vertex_handle(g))) >=
          min_cos) {
        return true;
      }
    }
  }
  return false;
}

// Distance from the line through edge e to the midpoint of edge g.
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

// Raises each middle (smooth == 2) that turns steadily to 3: one below
// kOpenRunMaxDeg, or one of three middles in a row across (itself, a middle
// beside it, and a middle beyond that or on its other side). Four parallel
// 45-degree lines (a ring's outer chamfer, its narrow top and its inner
// chamfer) have two middles side by side; a coarse hexagonal or octagonal
// cylinder has all its lines, and keeps three in a row where noise spoils
// one.
template <typename Candidate>
void MarkSteadyMiddles(const TriMesh& mesh,
                       const std::vector<Candidate>& candidates,
                       const std::vector<double>& angle,
                       std::vector<uint8_t>& smooth) {
  const double steep = DegToRad(kOpenRunMaxDeg);
  // (edge, candidate position) of the steep middles, sorted by edge.
  std::vector<std::pair<int, int>> steep_middles;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const Candidate& c = candidates[i];
    if (smooth[c.edge] != 2) continue;
    if (angle[c.edge] < steep) {
      smooth[c.edge] = 3;
    } else {
      steep_middles.emplace_back(c.edge, static_cast<int>(i));
    }
  }
  std::sort(steep_middles.begin(), steep_middles.end());
  auto middle = [&](int g) -> const Candidate* {
    if (g < 0 || smooth[g] < 2) return nullptr;
    if (angle[g] < steep) return nullptr;  // Not in steep_middles.
    auto it = std::lower_bound(steep_middles.begin(), steep_middles.end(),
                               std::pair<int, int>{g, -1});
    if (it == steep_middles.end() || it->first != g) return nullptr;
    return &candidates[it->second];
  };
  std::vector<int> raise;
  for (const auto& [edge, at] : steep_middles) {
    const Candidate& c = candidates[at];
    const Candidate* beside[2] = {middle(c.side[0]), middle(c.side[1])};
    bool steady = beside[0] != nullptr && beside[1] != nullptr;
    for (const Candidate* b : beside) {
      if (steady || b == nullptr) continue;
      // Beyond b: farther from e's line than b (an edge next to e on e's
      // own line may be b's neighbour too).
      const double b_distance = LineDistance(mesh, edge, b->edge);
      for (int g : b->side) {
        if (middle(g) != nullptr &&
            LineDistance(mesh, edge, g) > kBeyondFactor * b_distance) {
          steady = true;
        }
      }
    }
    if (steady) raise.push_back(edge);
  }
  for (int e : raise) smooth[e] = 3;
}

}  // namespace

absl::StatusOr<EdgeContrast> ClassifyEdgeContrast(
    const TriMesh& mesh, const MeshMeasures& m,
    const std::vector<double>& angle, const UrlThresholds& face,
    const StopToken* stop, const std::vector<int8_t>* convexity,
    const std::vector<uint8_t>* noisy_edge) {
  const size_t n_edges = mesh.n_edges();
  const double max_rad = DegToRad(kSmoothMaxDeg);
  // The crisp floor: kCrispMinDeg, kNoisyCrispMinDeg on a noisy edge, and
  // at least kCrispNoiseFactor times the median angle around either end
  // (the level of whatever noise is there).
  auto crisp_min = [&](int e, HalfedgeHandle h) {
    const bool noisy = noisy_edge != nullptr && (*noisy_edge)[e];
    const double level =
        std::max(LocalNoiseLevel(mesh, angle, mesh.from_vertex_handle(h).idx()),
                 LocalNoiseLevel(mesh, angle, mesh.to_vertex_handle(h).idx()));
    return std::max(DegToRad(noisy ? kNoisyCrispMinDeg : kCrispMinDeg),
                    kCrispNoiseFactor * level);
  };
  const double min_cos = std::cos(DegToRad(kAcrossMaxDeg));
  EdgeContrast out;
  std::vector<uint8_t> smooth(n_edges, 0);

  auto convex_of = [&](int e) -> int {
    return convexity != nullptr ? (*convexity)[e] : EdgeConvexity(mesh, m, e);
  };
  auto similar = [&](int e, int g, int convex_e) {
    const double a = angle[e], b = angle[g];
    return b < max_rad && b * kSimilarRatio >= a && a * kSimilarRatio >= b &&
           convex_of(g) == convex_e;
  };
  // Edges with a similar neighbour, and which side(s) it is on.
  struct Candidate {
    int edge;
    int side[2];
  };
  std::vector<Candidate> candidates;
  for (size_t e = 0; e < n_edges; ++e) {
    if (e % kCheckEvery == 0 && stop != nullptr) {
      if (absl::Status s = stop->Check(); !s.ok()) return s;
    }
    const double a = angle[e];
    if (a < face.lower_rad || a >= M_PI) continue;
    const auto h0 = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    const auto h1 = mesh.opposite_halfedge_handle(h0);
    if (!mesh.face_handle(h0).is_valid() || !mesh.face_handle(h1).is_valid()) {
      continue;
    }
    const bool may_smooth = a < max_rad;
    const bool may_crisp = a >= DegToRad(kCrispMinDeg) && a < face.upper_rad &&
                           a >= crisp_min(static_cast<int>(e), h0);
    if (!may_smooth && !may_crisp) continue;
    Vec3 dir = mesh.point(mesh.to_vertex_handle(h0)) -
               mesh.point(mesh.from_vertex_handle(h0));
    const double len = dir.norm();
    if (!(len > 0)) continue;
    dir /= len;
    const Neighbour side[2] = {Across(mesh, angle, h0, dir, min_cos),
                               Across(mesh, angle, h1, dir, min_cos)};
    if (may_crisp) {
      bool crisp = true;
      for (const Neighbour& n : side) {
        if (n.edge >= 0 && n.angle * face.ratio > a &&
            n.angle < face.upper_rad) {
          crisp = false;
        }
      }
      if (crisp && ContinuesStraight(mesh, angle, h0, a)) {
        out.crisp.push_back(static_cast<int>(e));
      }
    }
    if (!may_smooth) continue;
    const int convex = convex_of(static_cast<int>(e));
    if (convex == 0) continue;
    Candidate c{static_cast<int>(e), {-1, -1}};
    for (int k = 0; k < 2; ++k) {
      if (side[k].edge >= 0 && similar(c.edge, side[k].edge, convex)) {
        c.side[k] = side[k].edge;
      }
    }
    // A middle turns like its neighbours *and* sits between bands of about
    // one width: a chamfer line has the narrow chamfer on one side and a
    // whole flat face on the other, whose far side may well be a parallel
    // chamfer of the same angle.
    if (c.side[0] >= 0 && c.side[1] >= 0 &&
        !(std::max(side[0].width, side[1].width) <=
          kBandWidthRatio * std::min(side[0].width, side[1].width))) {
      c.side[side[0].width > side[1].width ? 0 : 1] = -1;
    }
    if (c.side[0] >= 0 || c.side[1] >= 0) candidates.push_back(c);
  }
  // Middles first; a steep middle (kOpenRunMaxDeg or more) only in a run of
  // at least kSteepRunMiddles middles; then the ends of the runs.
  for (const Candidate& c : candidates) {
    if (c.side[0] >= 0 && c.side[1] >= 0) smooth[c.edge] = 2;
  }
  MarkSteadyMiddles(mesh, candidates, angle, smooth);
  for (const Candidate& c : candidates) {
    for (int g : c.side) {
      if (g >= 0 && smooth[g] == 3 && smooth[c.edge] < 3) smooth[c.edge] = 1;
    }
  }
  for (const Candidate& c : candidates) {
    if (smooth[c.edge] == 1 || smooth[c.edge] == 3) {
      out.smooth_turning.push_back(c.edge);
    }
  }
  return out;
}

}  // namespace ridgeline
