#include "core/corner_bridges.h"

#include <algorithm>

#include "core/angles.h"
#include "core/edge_across.h"
#include "core/measures.h"

namespace ridgeline {
namespace {

using VertexHandle = TriMesh::VertexHandle;

// What the kept curves are at one vertex: the far ends of its feature
// edges and the weakest feature edge's crease angle.
struct CurvesAt {
  std::vector<VertexHandle> far;
  double weakest = 0;
};

CurvesAt FeaturesAt(const TriMesh& mesh, const std::vector<double>& crease,
                    const std::vector<uint8_t>& feature, VertexHandle v) {
  CurvesAt at;
  for (auto h : mesh.voh_range(v)) {
    const int e = mesh.edge_handle(h).idx();
    if (!feature[e]) continue;
    at.weakest = at.far.empty() ? crease[e] : std::min(at.weakest, crease[e]);
    at.far.push_back(mesh.to_vertex_handle(h));
  }
  return at;
}

// A corner of the kept curves at v (header): rank 3 or more, or rank 2
// turning by kBridgeCornerTurnDeg.
bool IsCurveCorner(const TriMesh& mesh, const CurvesAt& at, VertexHandle v) {
  if (at.far.size() >= 3) return true;
  return at.far.size() == 2 &&
         TurningAngle(mesh.point(at.far[0]), mesh.point(v),
                      mesh.point(at.far[1])) >=
             kBridgeCornerTurnDeg * kRadPerDeg;
}

// The bridge from v to w leaves every feature edge at v turning by
// kBridgeMinTurnDeg or more.
bool LeavesCurves(const TriMesh& mesh, const CurvesAt& at, VertexHandle v,
                  VertexHandle w) {
  for (VertexHandle far : at.far) {
    if (TurningAngle(mesh.point(far), mesh.point(v), mesh.point(w)) <
        kBridgeMinTurnDeg * kRadPerDeg) {
      return false;
    }
  }
  return true;
}

// The kept curves at every vertex on a feature edge, looked up once: a
// vertex's star is scanned once however many bridges leave it, and a vertex
// on no feature (most of a CAD mesh) is neither scanned nor given a vector;
// it has a slot of 4 bytes, so a mesh that is mostly features (a hub of
// spokes) pays no hashing either.
struct Corners {
  struct At {
    int vertex = -1;
    CurvesAt curves;
    bool corner = false;
  };
  const TriMesh& mesh;
  const std::vector<double>& crease;
  const std::vector<uint8_t>& feature;
  std::vector<int> slot;  // By vertex: its index in `at`, or -1.
  std::vector<At> at;

  Corners(const TriMesh& m, const std::vector<double>& c,
          const std::vector<uint8_t>& f, const std::vector<uint8_t>* noisy)
      : mesh(m), crease(c), feature(f), slot(m.n_vertices(), -1) {
    for (size_t e = 0; e < feature.size(); ++e) {
      if (!feature[e]) continue;
      const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
      for (VertexHandle v :
           {mesh.from_vertex_handle(h), mesh.to_vertex_handle(h)}) {
        if (slot[v.idx()] >= 0) continue;
        slot[v.idx()] = static_cast<int>(at.size());
        At& a = at.emplace_back();
        a.vertex = v.idx();
        a.curves = FeaturesAt(mesh, crease, feature, v);
        a.corner = IsCurveCorner(mesh, a.curves, v) &&
                   !(noisy != nullptr && (*noisy)[v.idx()]);
      }
    }
  }

  bool IsCorner(VertexHandle v) const {
    const int i = slot[v.idx()];
    return i >= 0 && at[i].corner;
  }
};

// The step from corner v into its edge `h`, whose far end is w: sharp
// enough (header), leaving the curves at v, v clean.
bool StepOk(const Corners& c, TriMesh::HalfedgeHandle h) {
  const TriMesh& mesh = c.mesh;
  const auto e = mesh.edge_handle(h);
  const double angle = c.crease[e.idx()];
  const VertexHandle v = mesh.from_vertex_handle(h);
  if (c.feature[e.idx()] || mesh.is_boundary(e) ||
      angle < kBridgeMinDeg * kRadPerDeg || !c.IsCorner(v)) {
    return false;
  }
  const CurvesAt& at = c.at[c.slot[v.idx()]].curves;
  return angle >= kBridgeStrengthRatio * at.weakest &&
         LeavesCurves(mesh, at, v, mesh.to_vertex_handle(h));
}

// The one other edge of kBridgeMinDeg or more at m, a vertex on no
// feature, reached by `arriving`; invalid when m has none, more, or a
// feature edge.
TriMesh::HalfedgeHandle OnlyOtherSharp(const TriMesh& mesh,
                                       const std::vector<double>& crease,
                                       const std::vector<uint8_t>& feature,
                                       TriMesh::HalfedgeHandle arriving) {
  const VertexHandle m = mesh.to_vertex_handle(arriving);
  if (edge_across::IsHub(mesh, m)) return TriMesh::HalfedgeHandle();
  const auto back = mesh.opposite_halfedge_handle(arriving);
  TriMesh::HalfedgeHandle other;
  for (auto h : mesh.voh_range(m)) {
    const int e = mesh.edge_handle(h).idx();
    if (feature[e]) return TriMesh::HalfedgeHandle();
    if (h == back || crease[e] < kBridgeMinDeg * kRadPerDeg) continue;
    if (other.is_valid()) return TriMesh::HalfedgeHandle();
    other = h;
  }
  return other;
}

// Bridges of one or two edges leaving corner v by `h` (header), appended
// to `out`; each is found from both ends.
void BridgesFrom(const Corners& c, TriMesh::HalfedgeHandle h,
                 std::vector<int>& out) {
  const TriMesh& mesh = c.mesh;
  if (!StepOk(c, h)) return;
  const auto back = mesh.opposite_halfedge_handle(h);
  if (StepOk(c, back)) {
    out.push_back(mesh.edge_handle(h).idx());
    return;
  }
  const auto next = OnlyOtherSharp(mesh, c.crease, c.feature, h);
  if (!next.is_valid()) return;
  const VertexHandle w = mesh.to_vertex_handle(next);
  const auto w_back = mesh.opposite_halfedge_handle(next);
  if (w == mesh.from_vertex_handle(h) ||
      TurningAngle(mesh.point(mesh.from_vertex_handle(h)),
                   mesh.point(mesh.to_vertex_handle(h)),
                   mesh.point(w)) > kBridgeMaxBendDeg * kRadPerDeg ||
      !StepOk(c, w_back)) {
    return;
  }
  out.push_back(mesh.edge_handle(h).idx());
  out.push_back(mesh.edge_handle(next).idx());
}

}  // namespace

std::vector<int> CornerBridgeEdges(const TriMesh& mesh,
                                   const std::vector<double>& crease_angle,
                                   const std::vector<uint8_t>& feature,
                                   const std::vector<uint8_t>* noisy_vertex) {
  const Corners corners(mesh, crease_angle, feature, noisy_vertex);
  std::vector<int> bridges;
  for (const Corners::At& at : corners.at) {
    if (!at.corner) continue;
    for (auto h : mesh.voh_range(VertexHandle(at.vertex))) {
      BridgesFrom(corners, h, bridges);
    }
  }
  std::sort(bridges.begin(), bridges.end());
  bridges.erase(std::unique(bridges.begin(), bridges.end()), bridges.end());
  return bridges;
}

}  // namespace ridgeline
