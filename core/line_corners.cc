#include "core/line_corners.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/bounded_valence.h"
#include "core/line_smoothing.h"
#include "core/noise_amplitude.h"

namespace ridgeline {

LineCorners::LineCorners(const TriMesh& mesh,
                         const std::vector<double>& face_angle, bool on,
                         const std::vector<double>& signed_angle,
                         const std::vector<uint8_t>& at)
    : mesh_(mesh), face_angle_(face_angle) {
  if (!on) return;
  const auto asked = [&](TriMesh::VertexHandle v) {
    return at.empty() || at[v.idx()] != 0;
  };
  ending_.assign(mesh.n_vertices(), 0);
  for (auto v : mesh.vertices()) {
    if (!asked(v)) continue;
    if (mesh.valence(v) > kLineMaxValence) continue;  // A hub: no corner.
    int ending = 0;
    for (auto h : mesh.voh_range(v)) {
      if (Ends(v.idx(), mesh.edge_handle(h).idx())) ++ending;
    }
    ending_[v.idx()] = static_cast<uint8_t>(std::min(ending, 4));
  }
  if (signed_angle.empty()) return;
  on_noise_.assign(mesh.n_vertices(), 0);
  const double line_min = DegToRad(kLineRoundMinDeg);
  for (auto v : mesh.vertices()) {
    if (!asked(v)) continue;
    // Only a vertex of an edge bent by kLineRoundMinDeg can be on a line
    // between corners: only those are asked about.
    bool bent = false;
    for (auto h : mesh.voh_range(v)) {
      bent = bent || face_angle[mesh.edge_handle(h).idx()] >= line_min;
    }
    if (!bent) continue;
    on_noise_[v.idx()] =
        BendBalance(v.idx(), signed_angle) >= kCornerNoiseMinBalance;
  }
}

double LineCorners::BendBalance(int vertex,
                                const std::vector<double>& signed_angle) const {
  const double low = DegToRad(kAmplitudeFlatDeg);
  const double high = DegToRad(kLineCornerMinDeg);
  std::vector<int> ring;  // The two-ring's edges, each once.
  const auto v = TriMesh::VertexHandle(vertex);
  // A hub is no corner, and its star is not walked from a neighbour: that
  // would cost its valence for each of its neighbours.
  if (ValenceAbove(mesh_, v, kLineMaxValence)) return 0;
  for (auto h : mesh_.voh_range(v)) {
    const auto w = mesh_.to_vertex_handle(h);
    if (ValenceAbove(mesh_, w, kLineMaxValence)) continue;
    for (auto k : mesh_.voh_range(w)) {
      ring.push_back(mesh_.edge_handle(k).idx());
    }
  }
  std::sort(ring.begin(), ring.end());
  ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  double bend[2] = {0, 0};  // Concave, convex.
  for (const int e : ring) {
    const double a = std::fabs(signed_angle[e]);
    if (a >= low && a < high) bend[signed_angle[e] > 0] += a;
  }
  const double sum = bend[0] + bend[1];
  return sum > 0 ? std::min(bend[0], bend[1]) / sum : 0;
}

bool LineCorners::OnNoise(int vertex) const {
  return on_noise_.empty() || on_noise_[vertex] != 0;
}

bool LineCorners::Strong(int edge) const {
  // A boundary (or non-manifold) edge has face angle pi (measures.h).
  return face_angle_[edge] >= DegToRad(kLineCornerMinDeg);
}

bool LineCorners::Ends(int vertex, int edge) const {
  if (!Strong(edge)) return false;
  const auto v = TriMesh::VertexHandle(vertex);
  const auto dir = [&](int e) {
    const auto h = mesh_.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    const bool out = mesh_.from_vertex_handle(h) == v;
    const TriMesh::Point d = mesh_.point(mesh_.to_vertex_handle(h)) -
                             mesh_.point(mesh_.from_vertex_handle(h));
    const double len = d.norm();
    return len > 0 ? (out ? d : -d) / len : d;
  };
  const TriMesh::Point d = dir(edge);
  const double straight = std::cos(DegToRad(kLineStraightMaxDeg));
  for (auto h : mesh_.voh_range(v)) {
    const int g = mesh_.edge_handle(h).idx();
    if (g == edge || !Strong(g)) continue;
    if (OpenMesh::dot(d, dir(g)) <= -straight) return false;
  }
  return true;
}

bool LineCorners::StopsAt(int vertex, int in, int next) const {
  if (ending_.empty() || ending_[vertex] < kLineCornerCreases) return false;
  int third = ending_[vertex];
  if (Ends(vertex, in)) --third;
  if (next >= 0 && Ends(vertex, next)) --third;
  return third >= kLineCornerCreases;
}

}  // namespace ridgeline
