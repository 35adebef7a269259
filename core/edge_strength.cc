#include "core/edge_strength.h"

#include <cmath>

#include "core/geometric_order.h"

namespace ridgeline {
namespace {

// True when candidate a beats b on `key`, ties broken by geometry.
bool Better(const TriMesh& mesh, double key_a, TriMesh::HalfedgeHandle a,
            double key_b, TriMesh::HalfedgeHandle b) {
  if (key_a != key_b) return key_a > key_b;
  return EdgeBeforeByGeometry(mesh, mesh.edge_handle(a).idx(),
                              mesh.edge_handle(b).idx());
}

// UrlStrongestEdge at a hub, from the hub's index: the same rules, read
// from the two largest weighted angles and the largest face angle.
std::optional<StrongestEdge> AtHub(
    const TriMesh& mesh, const std::vector<double>& face_angle,
    const UrlThresholds& thresholds, TriMesh::HalfedgeHandle arriving,
    absl::FunctionRef<bool(int vertex)> far_end_ok, HubIndex& hubs) {
  const HubBest hub = hubs.Query(arriving, thresholds.ratio);
  auto passes = [&](const HubBest& b) {
    const double edge_angle = std::acos(b.best_cos);
    const double a = face_angle[mesh.edge_handle(b.best).idx()];
    return (edge_angle <= thresholds.straight_rad || a >= edge_angle) &&
           b.best_weighted >= thresholds.lower_rad;
  };
  if (!hub.best.is_valid()) return std::nullopt;
  if (hub.strong && passes(hub)) return StrongestEdge{hub.best, false};
  if (hub.largest.is_valid() &&
      face_angle[mesh.edge_handle(hub.largest).idx()] >= thresholds.upper_rad) {
    return StrongestEdge{hub.largest, false};
  }
  const HubBest exact = hub.strong ? hub : hubs.Query(arriving, 0);
  if (passes(exact) && far_end_ok(mesh.to_vertex_handle(exact.best).idx())) {
    return StrongestEdge{exact.best, true};
  }
  return std::nullopt;
}

}  // namespace

std::vector<EdgeCandidate> EdgeCandidates(const TriMesh& mesh,
                                          const std::vector<double>& face_angle,
                                          TriMesh::HalfedgeHandle arriving) {
  const auto v = mesh.to_vertex_handle(arriving);
  const auto back = mesh.opposite_halfedge_handle(arriving);
  const auto& pu = mesh.point(mesh.from_vertex_handle(arriving));
  const auto& pv = mesh.point(v);
  std::vector<EdgeCandidate> out;
  for (auto h : mesh.voh_range(v)) {
    if (h == back) continue;
    EdgeCandidate c;
    c.leaving = h;
    c.face_angle = face_angle[mesh.edge_handle(h).idx()];
    const double cos_b =
        TurningCosine(pu, pv, mesh.point(mesh.to_vertex_handle(h)));
    c.edge_angle = std::acos(cos_b);
    c.weighted = std::fabs(cos_b) * c.face_angle;
    out.push_back(c);
  }
  return out;
}

bool IsRThetaStrong(const std::vector<EdgeCandidate>& candidates, size_t g,
                    double ratio, double theta_rad, double straight_rad) {
  const EdgeCandidate& c = candidates[g];
  if (c.edge_angle > straight_rad && c.face_angle < c.edge_angle) return false;
  if (c.weighted < theta_rad) return false;
  for (size_t h = 0; h < candidates.size(); ++h) {
    if (h != g && c.weighted < ratio * candidates[h].weighted) return false;
  }
  return true;
}

std::optional<StrongestEdge> UrlStrongestEdge(
    const TriMesh& mesh, const std::vector<double>& face_angle,
    const UrlThresholds& thresholds, TriMesh::HalfedgeHandle arriving,
    absl::FunctionRef<bool(int vertex)> far_end_ok, HubIndex* hubs) {
  if (hubs != nullptr &&
      HubIndex::IsHub(mesh, mesh.to_vertex_handle(arriving))) {
    return AtHub(mesh, face_angle, thresholds, arriving, far_end_ok, *hubs);
  }
  const std::vector<EdgeCandidate> candidates =
      EdgeCandidates(mesh, face_angle, arriving);
  if (hubs != nullptr) hubs->Count(static_cast<int64_t>(candidates.size()));
  if (candidates.empty()) return std::nullopt;

  // The largest weighted face angle is the only one that can be r-strong
  // for r >= 1 (and, with r = 1, the relaxed step's pick).
  size_t best_w = 0;
  std::optional<size_t> best_upper;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const EdgeCandidate& c = candidates[i];
    if (Better(mesh, c.weighted, c.leaving, candidates[best_w].weighted,
               candidates[best_w].leaving)) {
      best_w = i;
    }
    if (c.face_angle >= thresholds.upper_rad &&
        (!best_upper.has_value() || Better(mesh, c.face_angle, c.leaving,
                                           candidates[*best_upper].face_angle,
                                           candidates[*best_upper].leaving))) {
      best_upper = i;
    }
  }
  if (IsRThetaStrong(candidates, best_w, thresholds.ratio, thresholds.lower_rad,
                     thresholds.straight_rad)) {
    return StrongestEdge{candidates[best_w].leaving, false};
  }
  if (best_upper.has_value()) {
    return StrongestEdge{candidates[*best_upper].leaving, false};
  }
  if (IsRThetaStrong(candidates, best_w, 1.0, thresholds.lower_rad,
                     thresholds.straight_rad) &&
      far_end_ok(mesh.to_vertex_handle(candidates[best_w].leaving).idx())) {
    return StrongestEdge{candidates[best_w].leaving, true};
  }
  return std::nullopt;
}

}  // namespace ridgeline
