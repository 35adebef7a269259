#include "core/edge_contrast.h"

#include <algorithm>
#include <cmath>

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;
using HalfedgeHandle = TriMesh::HalfedgeHandle;

constexpr double kRadPerDeg = M_PI / 180.0;
constexpr size_t kCheckEvery = 1 << 14;

struct Neighbour {
  int edge = -1;
  double angle = 0;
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
  for (auto g : mesh.voh_range(opposite_vertex)) {
    if (g == n2 || mesh.opposite_halfedge_handle(g) == n1) continue;
    consider(g);
  }
  return best;
}

// Does the edge of `h` (face angle a) continue nearly straight, at either
// end, into an edge of similar face angle? A crease is a line of such
// edges; the stray facet edges of an irregularly cut small cylinder are not.
bool ContinuesStraight(const TriMesh& mesh, const std::vector<double>& angle,
                       HalfedgeHandle h, double a) {
  const double min_cos = std::cos(kAlongMaxDeg * kRadPerDeg);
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

}  // namespace

absl::StatusOr<EdgeContrast> ClassifyEdgeContrast(
    const TriMesh& mesh, const MeshMeasures& m,
    const std::vector<double>& angle, const UrlThresholds& face,
    const StopToken* stop, const std::vector<int8_t>* convexity,
    double crisp_min_deg) {
  const size_t n_edges = mesh.n_edges();
  const double max_rad = kSmoothMaxDeg * kRadPerDeg;
  const double crisp_min =
      std::max(crisp_min_deg * kRadPerDeg,
               kCrispNoiseFactor * MedianInteriorFaceAngle(angle));
  const double min_cos = std::cos(kAcrossMaxDeg * kRadPerDeg);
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
    const bool may_crisp = a >= crisp_min && a < face.upper_rad;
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
    if (c.side[0] >= 0 || c.side[1] >= 0) candidates.push_back(c);
  }
  // Middles first, then the ends of their runs.
  for (const Candidate& c : candidates) {
    if (c.side[0] >= 0 && c.side[1] >= 0) smooth[c.edge] = 2;
  }
  for (const Candidate& c : candidates) {
    for (int g : c.side) {
      if (g >= 0 && smooth[g] == 2 && smooth[c.edge] == 0) smooth[c.edge] = 1;
    }
  }
  for (const Candidate& c : candidates) {
    if (smooth[c.edge] != 0) out.smooth_turning.push_back(c.edge);
  }
  return out;
}

}  // namespace ridgeline
